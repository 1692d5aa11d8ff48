with Interfaces;
with M_Dart.StdTypes;        use M_Dart.StdTypes;
with M_Dart.Math3D;          use M_Dart.Math3D;
with M_Dart.Rays;            use M_Dart.Rays;
with M_Dart.Objects;         use M_Dart.Objects;
with M_Dart.Transformations; use M_Dart.Transformations;
with Test_Support;           use Test_Support;

--  Property checks shared by the tests of the shapes of chapter 8: each
--  compares a shape with an independent description of it (an implicit
--  function written in the test, or Contains against Crossings), over
--  seeded random rays, and fails with the ray that broke the property.

package Shape_Checks is

   type Root_Like_Array is array (Positive range <>) of LARGE_FLOAT;
   --  Expected ray parameters.

   type Surface_Function is access function (Q : Point3D) return LARGE_FLOAT;
   --  A function of object space that is 0 exactly on the shape's surface
   --  (or on the plane of a flat shape), smooth away from edges, and that
   --  grows in the direction of the shape's Geometric_Normal: for a closed
   --  shape, negative inside.  Written in the test from the shape's
   --  definition, not from its code.

   type Membership is access function (Q : Point3D) return Boolean;
   --  For a flat or open shape: whether Q (on the surface function's zero
   --  set) belongs to the shape, with a small tolerance.

   function Random_Ray
     (Source : in out Random_Source; Center : Point3D; Size : LARGE_FLOAT)
      return Ray;
   --  A ray from a random point of the cube of side 6·Size around Center,
   --  towards a random point of the cube of side 2·Size (so most hit a
   --  shape of that size), with a direction of random length in
   --  [0.5, 2] (the shapes must not assume unit directions).

   function Random_Unit (Source : in out Random_Source) return Vector3D;
   --  A uniformly distributed unit vector.

   procedure Check_Record (Hit : Hit_Record; R : Ray; Message : String);
   --  Unit normals, Normal in Geometric_Normal's hemisphere, (u, v) in
   --  [0, 1]², Point = Point_At (R, T) (to 1E-9 relative), finite DPDU.

   procedure Check_Bounds
     (Obj : Object_Access; Seed : Interfaces.Unsigned_64; Count : Positive;
      Size : LARGE_FLOAT; Name : String; Min_Hits : Natural := 100);
   --  Every hit of Count random rays lies in Obj.Bounds (to 1E-9), and is a
   --  complete record (Check_Record); at least Min_Hits of them hit.  Then,
   --  with Obj's Material set to 9 and Casts_Shadows to False (restored
   --  afterwards), a hit carries both and Occluded is False.

   procedure Check_Surface
     (Obj : Object_Access; F : Surface_Function; Inside : Membership;
      Seed : Interfaces.Unsigned_64; Count : Positive; Size : LARGE_FLOAT;
      Name : String);
   --  For the hits of Count random rays in Obj's own space: |F| <= 1E-9 at
   --  the point, Inside holds there (when not null), and the normal is the
   --  normalized gradient of F (central differences) to 1E-6.

   procedure Check_Instance
     (Obj : Object_Access; F : Surface_Function; Inside : Membership;
      Seed : Interfaces.Unsigned_64; Count : Positive; Name : String);
   --  Obj through an instance scaled non-uniformly, sheared and rotated and
   --  translated: every world-space hit P of Count random rays satisfies
   --  the world implicit equation G (P) = F (M⁻¹ P) = 0 (to 1E-9), its
   --  normal is parallel to the world gradient of G by central differences
   --  (not through the code's normal transformation) to 1E-6, and the hit
   --  lies in the instance's bounds.

   procedure Check_Crossings
     (Obj : Object_Access; Seed : Interfaces.Unsigned_64; Count : Positive;
      Size : LARGE_FLOAT; Name : String);
   --  For the closed Obj, over Count random rays (half from outside the
   --  bounds, half from random points that may be inside): the crossings
   --  alternate between entering and leaving, the first enters exactly
   --  when the origin is outside, Contains agrees at every midpoint
   --  between consecutive crossings and past the last, and the first
   --  crossing is Intersect's hit.  The crossings carry Obj's material.

   type Shape_Kind is (Flat, Open_Curved, Closed);
   --  Flat: a plane, disk, rectangle, triangle; Open_Curved: an open
   --  cylinder or cone; Closed: a solid.

   procedure Check_Surface_Starts
     (Obj : Object_Access; Seed : Interfaces.Unsigned_64; Count : Positive;
      Size : LARGE_FLOAT; Kind : Shape_Kind; Name : String;
      T_Min : LARGE_FLOAT := 1.0E-9);
   --  From Count random hit points, rays with T_Min = 1E-9 (far below
   --  Ray_Epsilon, so that self-intersection is not hidden; the torus is
   --  also tested from 0): going out
   --  (Geometric_Normal · D >= 0.1 |D|) they never hit again closer than
   --  1E-3 (a legitimate re-hit of a surface of curvature κ needs
   --  t >= 0.2 / κ); going in (<= -0.1 |D|)
   --  they hit a closed shape again, and any shape only beyond 1E-6.  A
   --  flat shape is never hit again.

   ---------------------------------------
   -- Helpers for the hand-worked cases --
   ---------------------------------------

   function P (X, Y, Z : LARGE_FLOAT) return Point3D renames
     ConstructPoint3D;
   function V (X, Y, Z : LARGE_FLOAT) return Vector3D renames
     ConstructVector3D;
   function N (X, Y, Z : LARGE_FLOAT) return Normal3D renames
     ConstructNormal3D;
   --  Short names for the literals of the tests.

   function Hit_Of
     (Obj : Object_Access; R : Ray; Message : String;
      T_Min : LARGE_FLOAT := Ray_Epsilon; T_Max : LARGE_FLOAT := Infinity)
      return Hit_Record;
   --  Obj's hit of R (failing with Message when there is none), checked
   --  with Check_Record.

   procedure Expect_Hit
     (Obj       : Object_Access;
      R         : Ray;
      T         : LARGE_FLOAT;
      Point     : Point3D;
      Normal    : Normal3D;
      Message   : String;
      T_Min     : LARGE_FLOAT := Ray_Epsilon;
      T_Max     : LARGE_FLOAT := Infinity;
      Tolerance : LARGE_FLOAT := 1.0E-12);
   --  Obj's hit of R is at T, Point, with both normals Normal.

   procedure Expect_UV
     (Hit : Hit_Record; U, V : LARGE_FLOAT; Message : String;
      Tolerance : LARGE_FLOAT := 1.0E-12);
   --  The hit's (u, v).

   procedure Expect_Miss
     (Obj : Object_Access; R : Ray; Message : String;
      T_Min : LARGE_FLOAT := Ray_Epsilon; T_Max : LARGE_FLOAT := Infinity);
   --  Obj reports no hit of R, and leaves its Hit argument unchanged.

   function Crossings_Of
     (Obj : Object_Access; R : Ray;
      T_Min : LARGE_FLOAT := 0.0; T_Max : LARGE_FLOAT := Infinity)
      return Crossing_List;
   --  Obj's crossings of R, from an empty list.

   procedure Expect_Crossings
     (Obj : Object_Access; R : Ray; Expected : Root_Like_Array;
      Message : String; Tolerance : LARGE_FLOAT := 1.0E-12);
   --  Obj's crossings of R from t = 0 are at the parameters Expected, in
   --  that order, alternately entering and leaving (the first entering
   --  unless R starts inside).

   function Placement return Transformation;
   --  The transformation of Check_Instance: Translation (0.5, -1, 2) after
   --  a rotation of 0.7 rad about (1, 2, 3), after the shear x += 0.3 y,
   --  z -= 0.2 x, after the scaling (2, 0.5, 1.5).

end Shape_Checks;
