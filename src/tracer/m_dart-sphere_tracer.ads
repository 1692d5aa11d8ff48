with M_Dart.StdTypes;        use M_Dart.StdTypes;
with M_Dart.Math3D;          use M_Dart.Math3D;
with M_Dart.Colors;          use M_Dart.Colors;
with M_Dart.Rays;            use M_Dart.Rays;
with M_Dart.Transformations; use M_Dart.Transformations;
with M_Dart.Cameras;         use M_Dart.Cameras;
with M_Dart.Graphics;
with M_Dart.Random;

--  Book chapter 7, "A Simple Sphere Tracer": the first complete renderer.
--
--  7.1 A simple reflection model.  A surface of diffuse reflectance (albedo)
--  rho, lit by a point light of radiant intensity I (W/sr) at distance r,
--  receives the irradiance E = I · cos(theta) / r² and, being Lambertian,
--  reflects the radiance L = rho / pi · E in every direction.  To this an
--  ambient term rho · A is added, A standing for all the light that arrives
--  indirectly (the later chapters compute it).  A shadow ray towards the
--  light decides whether the light is seen at all.
--
--  7.2 Rendering the unit sphere.  The unit sphere |P| = 1 and the ray
--  P(t) = O + t·D meet where |O + t·D|² = 1, the quadratic
--  (D·D) t² + 2 (O·D) t + (O·O − 1) = 0.  A negative discriminant means a
--  miss, found before any square root is taken; otherwise the roots come
--  from M_Dart.Polynomials.Solve_Quadratic, which avoids the cancellation
--  of the schoolbook formula.
--
--  7.3 Transforming the unit sphere.  Any sphere or ellipsoid is the unit
--  sphere placed by an affine transformation M.  Instead of transforming
--  the sphere, the ray is moved into the sphere's own space by the inverse:
--  O' = M⁻¹ O, D' = M⁻¹ D.  Because M⁻¹ is affine, O + t·D maps to
--  O' + t·D' for the same t, provided D' is NOT renormalized (normalizing
--  it would scale t by |D'|).  So the t found in object space is the t of
--  the world-space hit, and the world hit point is simply O + t·D.  The
--  object-space normal at P' is P' itself; it is brought back by the
--  inverse transpose of M (Transformations.Apply on a Normal3D), which
--  keeps it perpendicular to the transformed surface, and then
--  renormalized.  The tests check all of this against the ellipsoid's
--  equation solved directly in world space.

package M_Dart.Sphere_Tracer is

   function Intersect_Unit_Sphere
     (R : Ray; T_Min, T_Max : LARGE_FLOAT; T : out LARGE_FLOAT)
      return Boolean
     with Pre => T_Min <= T_Max and then Length_Squared (R.Direction) > 0.0,
          Post => (if Intersect_Unit_Sphere'Result
                   then T > T_Min and then T < T_Max);
   --  The nearest parameter T in the open interval (T_Min, T_Max) where R
   --  meets the unit sphere centred at the origin; False if there is none.
   --  R.Direction need not have unit length.

   type Sphere is record
      Placement : Transformation;
      --  From the sphere's own space (the unit sphere) to the world.
      Color     : RGB_Color;
      --  Diffuse reflectance, each component in [0, 1].
   end record;
   --  A unit sphere placed in the world: a sphere, or an ellipsoid when the
   --  placement scales unevenly.

   function Make_Sphere
     (Center : Point3D; Radius : LARGE_FLOAT; Color : RGB_Color)
      return Sphere
     with Pre => Radius > 0.0;
   --  The sphere of the given centre and radius.

   function Intersect
     (S : Sphere; R : Ray; T_Min, T_Max : LARGE_FLOAT; Hit : out Hit_Record)
      return Boolean
     with Pre => T_Min <= T_Max and then Length_Squared (R.Direction) > 0.0;
   --  The nearest hit of the world-space ray R with S for t in
   --  (T_Min, T_Max), with the world-space point, unit outward normal and
   --  (u, v) of the unit sphere (u the longitude, v from the south pole).

   type Point_Light is record
      Position  : Point3D;
      Intensity : RGB_Color;
      --  Radiant intensity, W/sr.
   end record;

   type Sphere_Array is array (Positive range <>) of Sphere;

   type Scene (Sphere_Count : Natural) is record
      Spheres    : Sphere_Array (1 .. Sphere_Count);
      Light      : Point_Light;
      Ambient    : RGB_Color := Gray (0.1);
      --  The ambient radiance that every surface reflects as rho · Ambient.
      Background : RGB_Color := Black;
      --  The radiance of rays that hit nothing.
      Shadows    : Boolean := True;
      --  Whether shadow rays are traced towards the light.
   end record;

   function Closest_Hit
     (S : Scene; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : out Hit_Record; Index : out Natural) return Boolean;
   --  The nearest hit of R among all spheres; Index is the sphere hit.

   function Shade
     (S : Scene; Hit : Hit_Record; Albedo : RGB_Color) return RGB_Color;
   --  The radiance leaving the surface at Hit by the model of 7.1:
   --  Albedo · Ambient + Albedo / pi · I · max (0, N·L) / r², the second
   --  term only when the light is not shadowed.

   function Trace (S : Scene; R : Ray) return RGB_Color;
   --  The radiance arriving along R: the shaded nearest hit, or the
   --  background.

   procedure Render
     (S                 : Scene;
      Camera            : Pinhole_Camera;
      Target            : in out Graphics.Canvas'Class;
      Samples_Per_Pixel : Positive := 1;
      Seed              : Random.Unsigned_64 := 1);
   --  Render S on Target, row by row, reporting progress per row.  With one
   --  sample the ray passes through the pixel's centre; with n² samples the
   --  pixel is divided into an n × n grid with one jittered sample per cell;
   --  any other count takes independent uniform samples.  The samples are
   --  averaged (a box filter).  Sample k of pixel (x, y) draws from
   --  Random.Sample_Stream (Seed, x, y, k): the picture depends on nothing
   --  else.

   function Default_Scene return Scene;
   --  The picture `mdart render` makes without a scene file: a few spheres
   --  and ellipsoids, placed by scaling, rotation and translation, on a
   --  large ground sphere, lit by one point light.

   function Default_Camera (Aspect : LARGE_FLOAT) return Pinhole_Camera
     with Pre => Aspect > 0.0;
   --  The camera that frames Default_Scene, for an image of the given
   --  width / height.

end M_Dart.Sphere_Tracer;
