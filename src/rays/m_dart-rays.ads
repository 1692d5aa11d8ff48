with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Math3D;   use M_Dart.Math3D;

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

   type Hit_Record is record
      T      : LARGE_FLOAT := Infinity;
      --  The ray parameter of the hit.
      Point  : Point3D;
      --  The hit point, in world space.
      Normal : Normal3D;
      --  The unit surface normal at Point, in world space, on the outside.
      UV     : Point2D;
      --  Surface coordinates in [0, 1]²: for a sphere, u the longitude and
      --  v the latitude.
   end record;
   --  The nearest intersection found along a ray.

end M_Dart.Rays;
