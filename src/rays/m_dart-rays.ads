with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Math3D;   use M_Dart.Math3D;
with M_Dart.Transformations;

--  Book chapter 6, "Ray Tracing Principles": the ray, a half-line
--  P(t) = Origin + t · Direction for t >= 0, and what a ray hits.

package M_Dart.Rays is

   type Ray is record
      Origin    : Point3D;
      Direction : Vector3D;
      --  Not necessarily of unit length: a ray moved into an object's space
      --  by an inverse transformation keeps its parameter t only if its
      --  direction is left unnormalized (see M_Dart.Sphere_Tracer).
   end record;

   function Make_Ray (Origin : Point3D; Direction : Vector3D) return Ray is
     ((Origin, Direction)) with Inline;

   function Point_At (R : Ray; T : LARGE_FLOAT) return Point3D is
     (R.Origin + R.Direction * T) with Inline;
   --  The point P(T) of the ray.

   Infinity : constant LARGE_FLOAT := LARGE_FLOAT'Last;
   --  The far end of an unbounded ray interval.

   Ray_Epsilon : constant LARGE_FLOAT := 1.0E-6;
   --  The smallest t accepted for rays that leave a surface, so that a
   --  shadow or reflected ray does not hit the surface it starts on.

   subtype Material_Id is Natural;
   --  A material of the scene, by its index in the scene's material table
   --  (M_Dart.Scenes).  No_Material: the object has none of its own and
   --  takes its parent's (a CSG, group or instance), else the default.
   No_Material : constant Material_Id := 0;

   subtype Emitter_Id is Natural;
   --  A light of the scene's light set (M_Dart.Lights.Sampling), by its
   --  index there: which area light a ray has hit, so that a path tracer
   --  can weigh the emission it finds against light sampling (multiple
   --  importance sampling).  Set by M_Dart.Scenes.Lighting.Prepare.
   No_Emitter  : constant Emitter_Id := 0;
   --  Not on a light-sampled surface.
   Not_Sampled : constant Emitter_Id := Emitter_Id'Last;
   --  On a surface that may glow but is not light-sampled (a cylinder, a
   --  CSG result, ...): only BSDF sampling finds its light.  Any id that is
   --  not a light of the set means the same.

   type Hit_Record is record
      T                : LARGE_FLOAT := Infinity;
      --  The ray parameter of the hit.
      Point            : Point3D;
      --  The hit point, in the space of the ray.
      Object_Point     : Point3D;
      --  The hit point in the own space of the shape hit (the space of
      --  its innermost placement), where 3-D textures are evaluated: set
      --  by the shapes, kept unchanged by instances, groups and CSG.
      Placement        : access constant Transformations.Transformation;
      --  The placement of that space (object to the ray's space), set by
      --  the innermost instance on the way out (null: the identity), so
      --  that bump mapping can move object-space offsets to the ray's
      --  space.
      Normal           : Normal3D;
      --  The unit shading normal (interpolated on smooth meshes).
      Geometric_Normal : Normal3D;
      --  The unit normal of the true surface.  For closed objects it points
      --  outwards; for open ones (disk, rectangle, triangle, open cylinder)
      --  it is the side given by the object's definition.  Normal lies in
      --  the same hemisphere.
      UV               : Point2D;
      --  Surface coordinates, each in [0, 1] for bounded shapes.
      DPDU             : Vector3D;
      --  The tangent dP/du (not normalized), for bump mapping.
      DPDV             : Vector3D := Zero_Vector;
      --  The tangent dP/dv (not normalized), for bump mapping of (u, v)
      --  textures; Zero_Vector: unknown (taken as N x dP/du, as long).
      Curvature        : LARGE_FLOAT := 0.0;
      --  The larger absolute principal curvature of the surface at the
      --  hit (1 / radius, in inverse units of the ray's space; 0 for a flat
      --  surface), which widens the ray cones of reflected and refracted
      --  rays (M_Dart.Textures.Cones).
      Material         : Material_Id := No_Material;
      --  The material of the surface hit.
      Casts_Shadows    : Boolean := True;
      --  False for an object marked `shadows false`.
      Emitter          : Emitter_Id := No_Emitter;
      --  The light whose surface this is (see Emitter_Id), from the
      --  innermost object on the way to the hit that names one.
   end record;
   --  The nearest intersection found along a ray, and the surface there.

   function Entering (Hit : Hit_Record; R : Ray) return Boolean is
     (Hit.Geometric_Normal * R.Direction < 0.0) with Inline;
   --  Whether R crosses the surface from outside to inside at Hit.

end M_Dart.Rays;
