with Ada.Numerics;
with AUnit.Test_Cases;         use AUnit.Test_Cases;
with Interfaces;
with M_Dart.Objects.Boxes;
with M_Dart.Objects.Instances;
with M_Dart.Objects.Planes;
with M_Dart.Objects.Spheres;
with M_Dart.Transformations;   use M_Dart.Transformations;
with Test_Support;             use Test_Support;

package body M_Dart.Objects.CSG.Tests is

   use AUnit.Test_Cases.Registration;
   use type Interfaces.Unsigned_64;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Objects.CSG"));

   function P (X, Y, Z : LARGE_FLOAT) return Point3D
     renames ConstructPoint3D;
   function V (X, Y, Z : LARGE_FLOAT) return Vector3D
     renames ConstructVector3D;

   type Real_Array is array (Positive range <>) of LARGE_FLOAT;

   function Ball
     (X : LARGE_FLOAT; Radius : LARGE_FLOAT := 1.0) return Object_Access is
     (Instances.Create (Spheres.Create,
                        Translation (V (X, 0.0, 0.0)) * Scaling (Radius)));
   --  A sphere centred at (X, 0, 0).

   function Make (Op : Operation; A, B : Object_Access)
     return Object_Access is (Create (Op, [A, B]));
   function Make (Op : Operation; A, B, C : Object_Access)
     return Object_Access is (Create (Op, [A, B, C]));

   function X_Ray (From : LARGE_FLOAT := -5.0; Speed : LARGE_FLOAT := 1.0)
     return Ray is
     (Make_Ray (P (From, 0.0, 0.0), V (Speed, 0.0, 0.0)));
   --  The ray along +x from (From, 0, 0).

   Exact_Enough : constant := 1.0E-12;
   --  Hand-worked crossings on the x axis involve translations by ±0.5
   --  and square roots of perfect squares: exact up to a few ulps.

   procedure Check_Crossings
     (Obj           : Object_Access;
      R             : Ray;
      T_Min, T_Max  : LARGE_FLOAT;
      Expected_T    : Real_Array;
      Expected_NX   : Real_Array;
      Message       : String;
      Tolerance     : LARGE_FLOAT := Exact_Enough)
     with Pre => Expected_T'Length = Expected_NX'Length;
   --  Crossings of Obj along R (an axis-parallel ray: every normal is
   --  (NX, 0, 0) after the ray's axis) are exactly Expected_T with those
   --  normals, and Intersect finds the first (or nothing).

   procedure Check_Crossings
     (Obj           : Object_Access;
      R             : Ray;
      T_Min, T_Max  : LARGE_FLOAT;
      Expected_T    : Real_Array;
      Expected_NX   : Real_Array;
      Message       : String;
      Tolerance     : LARGE_FLOAT := Exact_Enough)
   is
      List  : Crossing_List;
      Hit   : Hit_Record;
      Found : Boolean;
      Axis  : constant Vector3D := Normalize (R.Direction);
   begin
      Obj.Crossings (R, T_Min, T_Max, List);
      Assert (List.Count = Expected_T'Length,
              Message & ": expected" & Expected_T'Length'Image
              & " crossings, got" & List.Count'Image);
      for K in 1 .. List.Count loop
         declare
            E  : constant Positive := Expected_T'First + K - 1;
            C  : Hit_Record renames List.Items (K);
            Id : constant String := Message & ", crossing" & K'Image;
         begin
            Assert_Near (C.T, Expected_T (E), Tolerance, Id & " t");
            Assert_Near (C.Geometric_Normal,
                         To_Normal (Axis * Expected_NX (E)),
                         1.0E-9, Id & " geometric normal");
            Assert_Near (C.Normal, To_Normal (Axis * Expected_NX (E)),
                         1.0E-9, Id & " shading normal");
            Assert_Near (C.Point, Point_At (R, C.T), 1.0E-9, Id & " point");
         end;
      end loop;
      Found := Obj.Intersect (R, T_Min, T_Max, Hit);
      Assert (Found = (Expected_T'Length > 0),
              Message & ": Intersect "
              & (if Found then "hit" else "missed"));
      if Found then
         Assert_Near (Hit.T, Expected_T (Expected_T'First), Tolerance,
                      Message & ": Intersect t");
         Assert_Near (Hit.Geometric_Normal,
                      To_Normal (Axis * Expected_NX (Expected_NX'First)),
                      1.0E-9, Message & ": Intersect normal");
      end if;
      Assert (Obj.Occluded (R, T_Min, T_Max) = Found,
              Message & ": Occluded agrees with Intersect");
   end Check_Crossings;

   ---------------------------------------------------------------------
   --  Two unit spheres A, B centred at x = -0.5 and x = +0.5.  On the x
   --  axis A spans (-1.5, 0.5) and B spans (-0.5, 1.5).  The ray from
   --  x = -5 along +x reaches x at t = x + 5:
   --    A's surface at x = -1.5 (t 3.5, normal -x) and 0.5 (t 5.5, +x);
   --    B's surface at x = -0.5 (t 4.5, normal -x) and 1.5 (t 6.5, +x).
   --  union:         every surface: 3.5 (-x), 4.5 (-x), 5.5 (+x), 6.5 (+x)
   --  merge:         the outer boundary: 3.5 (-x), 6.5 (+x)
   --  intersection:  (-0.5, 0.5): 4.5 (-x, B's), 5.5 (+x, A's)
   --  A - B:         (-1.5, -0.5): 3.5 (-x), 4.5 where B's outward normal
   --                 is -x, flipped to +x: out of A - B, into the hole B
   --  B - A:         (0.5, 1.5): 5.5 with A's +x flipped to -x, 6.5 (+x)
   ---------------------------------------------------------------------

   procedure Test_Two_Spheres (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A : constant Object_Access := Ball (-0.5);
      B : constant Object_Access := Ball (0.5);
      R : constant Ray := X_Ray;
   begin
      Check_Crossings (Make (Union, A, B), R, 0.0, Infinity,
                       [3.5, 4.5, 5.5, 6.5], [-1.0, -1.0, 1.0, 1.0],
                       "union");
      Check_Crossings (Make (Merge, A, B), R, 0.0, Infinity,
                       [3.5, 6.5], [-1.0, 1.0], "merge");
      Check_Crossings (Make (Intersection, A, B), R, 0.0, Infinity,
                       [4.5, 5.5], [-1.0, 1.0], "intersection");
      Check_Crossings (Make (Difference, A, B), R, 0.0, Infinity,
                       [3.5, 4.5], [-1.0, 1.0], "A - B");
      Check_Crossings (Make (Difference, B, A), R, 0.0, Infinity,
                       [5.5, 6.5], [-1.0, 1.0], "B - A");
      --  The ray from the opposite side, from x = +5 along -x: t = 5 - x;
      --  along the ray the normals read the other way round.
      Check_Crossings (Make (Difference, A, B),
                       Make_Ray (P (5.0, 0.0, 0.0), V (-1.0, 0.0, 0.0)),
                       0.0, Infinity, [5.5, 6.5], [-1.0, 1.0],
                       "A - B from +x (x = -0.5 then -1.5)");
   end Test_Two_Spheres;

   procedure Test_Intervals (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A     : constant Object_Access := Ball (-0.5);
      B     : constant Object_Access := Ball (0.5);
      U     : constant Object_Access := Make (Union, A, B);
      M     : constant Object_Access := Make (Merge, A, B);
      I     : constant Object_Access := Make (Intersection, A, B);
      AB    : constant Object_Access := Make (Difference, A, B);
      BA    : constant Object_Access := Make (Difference, B, A);
      Inner : constant Ray := X_Ray (From => 0.0);
      --  From the origin, inside both spheres: t = x.
   begin
      --  Starting inside: the leaving crossings only.
      Check_Crossings (U, Inner, 0.0, Infinity, [0.5, 1.5], [1.0, 1.0],
                       "union from inside");
      Check_Crossings (M, Inner, 0.0, Infinity, [1.5], [1.0],
                       "merge from inside");
      Check_Crossings (I, Inner, 0.0, Infinity, [0.5], [1.0],
                       "intersection from inside");
      Check_Crossings (AB, Inner, 0.0, Infinity, [], [],
                       "A - B from inside B: A - B lies behind");
      Check_Crossings (BA, Inner, 0.0, Infinity, [0.5, 1.5], [-1.0, 1.0],
                       "B - A from inside both: entered at x = 0.5");
      --  The whole line: T_Min = -Infinity, and IEEE infinities.
      for Low of Real_Array'[-Infinity, -Positive_Infinity, -1.0E300] loop
         for High of Real_Array'[Infinity, Positive_Infinity, 1.0E300] loop
            Check_Crossings (M, Inner, Low, High, [-1.5, 1.5], [-1.0, 1.0],
                             "merge over the whole line");
            Check_Crossings (I, Inner, Low, High, [-0.5, 0.5], [-1.0, 1.0],
                             "intersection over the whole line");
            Check_Crossings (AB, Inner, Low, High, [-1.5, -0.5],
                             [-1.0, 1.0], "A - B over the whole line");
            Check_Crossings (BA, Inner, Low, High, [0.5, 1.5], [-1.0, 1.0],
                             "B - A over the whole line");
         end loop;
      end loop;
      --  An open start before everything and an end inside the solids.
      Check_Crossings (M, X_Ray, 0.0, 5.0, [3.5], [-1.0],
                       "merge up to x = 0");
      Check_Crossings (I, X_Ray, 0.0, 5.0, [4.5], [-1.0],
                       "intersection up to x = 0");
      Check_Crossings (AB, X_Ray, 0.0, 5.0, [3.5, 4.5], [-1.0, 1.0],
                       "A - B up to x = 0");
      Check_Crossings (BA, X_Ray, 0.0, 5.0, [], [],
                       "B - A up to x = 0: not reached");
      Check_Crossings (BA, X_Ray, 5.0, 6.0, [5.5], [-1.0],
                       "B - A from x = 0 (inside both) to x = 1");
      --  A ray that starts on A's surface at x = -1.5 and goes in (as a
      --  refracted ray does), t = x + 1.5: at R (T_Min) the inside test
      --  may go either way; A's first crossing (leaving at x = 0.5) says
      --  the ray starts inside A.
      for Low of Real_Array'[0.0, Ray_Epsilon] loop
         Check_Crossings (M, X_Ray (From => -1.5), Low, Infinity, [3.0],
                          [1.0], "merge from A's surface, inwards");
         Check_Crossings (I, X_Ray (From => -1.5), Low, Infinity,
                          [1.0, 2.0], [-1.0, 1.0],
                          "intersection from A's surface, inwards");
         Check_Crossings (AB, X_Ray (From => -1.5), Low, Infinity, [1.0],
                          [1.0], "A - B from A's surface, inwards");
         Check_Crossings (AB, X_Ray (From => -1.5, Speed => -1.0), Low,
                          Infinity, [], [],
                          "A - B from A's surface, outwards");
      end loop;
      --  An interval with no crossing at all, inside the result: the state
      --  comes from Contains, and nothing is reported.
      Check_Crossings (M, X_Ray, 4.0, 6.0, [], [],
                       "merge: x in (-1, 1) lies inside");
      --  Far away: t = 1E6 ± 1.5.  The sphere's roots are accurate to a
      --  few ulps of 1E6 (about 1E-10); 1E-8 allows that.
      Check_Crossings (M, X_Ray (From => -1.0E6), 0.0, Infinity,
                       [1.0E6 - 1.5, 1.0E6 + 1.5], [-1.0, 1.0],
                       "merge from x = -1E6", Tolerance => 1.0E-8);
      Check_Crossings (AB, X_Ray (From => -1.0E6), 1.0E6, Infinity,
                       [], [], "A - B after t = 1E6 (x = 0)");
      Check_Crossings (BA, X_Ray (From => -1.0E6), 1.0E6, Infinity,
                       [1.0E6 + 0.5, 1.0E6 + 1.5], [-1.0, 1.0],
                       "B - A after t = 1E6 (x = 0)", Tolerance => 1.0E-8);
      Check_Crossings (M, Inner, 1.0E300, Infinity, [], [],
                       "merge far beyond");
      Check_Crossings (M, Inner, -Infinity, -1.0E300, [], [],
                       "merge far before");
      --  A slow ray: direction 1E-3, so t = (x + 5) * 1000.
      Check_Crossings (M, X_Ray (Speed => 1.0E-3), 0.0, Infinity,
                       [3500.0, 6500.0], [-1.0, 1.0], "merge, slow ray",
                       Tolerance => 1.0E-9);
      Check_Crossings (AB, X_Ray (Speed => 1.0E-3), 0.0, Infinity,
                       [3500.0, 4500.0], [-1.0, 1.0], "A - B, slow ray",
                       Tolerance => 1.0E-9);
      --  A ray that misses everything, and a tangent one (the spheres'
      --  tops at y = 1 touch it without crossing).
      Check_Crossings (M, Make_Ray (P (-5.0, 2.0, 0.0), V (1.0, 0.0, 0.0)),
                       0.0, Infinity, [], [], "merge, passing above");
      Check_Crossings (I, Make_Ray (P (-5.0, 1.0, 0.0), V (1.0, 0.0, 0.0)),
                       0.0, Infinity, [], [], "intersection, tangent");
   end Test_Intervals;

   ---------------------------------------------------------------------
   --  Three operands and nesting, on the same x axis (t = x + 5):
   --   C1 = ball (-1, r 0.25): (-1.25, -0.75), inside A - B.
   --   A - B - C1 = (-1.5, -1.25) ∪ (-0.75, -0.5): 3.5 (-x), 3.75 (+x,
   --     C1's -x flipped), 4.25 (-x, C1's +x flipped), 4.5 (+x, B's
   --     flipped).
   --   C0 = ball (0, r 0.25): (-0.25, 0.25), inside A ∩ B.
   --   A ∩ B ∩ C0 = C0: 4.75 (-x), 5.25 (+x).
   --   C2 = ball (2.5, r 0.5): (2, 3), apart: merge(A, B, C2) at 3.5,
   --     6.5, 7, 8; merge(A, B, C0) = merge(A, B): 3.5, 6.5.
   --   (A ∪ B) - C0: the union's inner walls (B's at -0.5, A's at 0.5)
   --     lie outside C0 and stay, as POV-Ray: 3.5 (-x), 4.5 (-x, inner),
   --     4.75 (+x), 5.25 (-x), 5.5 (+x, inner), 6.5 (+x).
   --   (A merge B) - C0: 3.5, 4.75 (+x), 5.25 (-x), 6.5.
   --   A ∩ (B - C0): B - C0 = (-0.5, -0.25) ∪ (0.25, 1.5), so
   --     (-0.5, -0.25) ∪ (0.25, 0.5): 4.5 (-x), 4.75 (+x), 5.25 (-x),
   --     5.5 (+x, A's).
   --   C3 = ball (1, r 0.4): (0.6, 1.4), inside B but not A.
   --   (A ∪ B) ∩ C3 = C3: 5.6 (-x), 6.4 (+x).  The union is inside over
   --     all of C3 though the ray has left A at 0.5: its state must not be
   --     read from "the last crossing left".
   --   C4 = ball (1, r 1): (0, 2):  (A ∪ B) ∩ C4 = (0, 1.5) with A's
   --     inner wall at 0.5 kept: 5 (-x), 5.5 (+x), 6.5 (+x).
   ---------------------------------------------------------------------

   procedure Test_Three_And_Nested (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A  : constant Object_Access := Ball (-0.5);
      B  : constant Object_Access := Ball (0.5);
      C0 : constant Object_Access := Ball (0.0, 0.25);
      C1 : constant Object_Access := Ball (-1.0, 0.25);
      C2 : constant Object_Access := Ball (2.5, 0.5);
      C3 : constant Object_Access := Ball (1.0, 0.4);
      C4 : constant Object_Access := Ball (1.0, 1.0);
      R  : constant Ray := X_Ray;
      Tol : constant := 1.0E-12;
   begin
      Check_Crossings (Make (Difference, A, B, C1), R, 0.0, Infinity,
                       [3.5, 3.75, 4.25, 4.5], [-1.0, 1.0, -1.0, 1.0],
                       "A - B - C1", Tol);
      Check_Crossings (Make (Intersection, A, B, C0), R, 0.0, Infinity,
                       [4.75, 5.25], [-1.0, 1.0], "A ∩ B ∩ C0", Tol);
      Check_Crossings (Make (Merge, A, B, C2), R, 0.0, Infinity,
                       [3.5, 6.5, 7.0, 8.0], [-1.0, 1.0, -1.0, 1.0],
                       "merge (A, B, C2)", Tol);
      Check_Crossings (Make (Merge, A, B, C0), R, 0.0, Infinity,
                       [3.5, 6.5], [-1.0, 1.0], "merge (A, B, C0)", Tol);
      Check_Crossings (Make (Difference, Make (Union, A, B), C0), R, 0.0,
                       Infinity, [3.5, 4.5, 4.75, 5.25, 5.5, 6.5],
                       [-1.0, -1.0, 1.0, -1.0, 1.0, 1.0],
                       "(A ∪ B) - C0", Tol);
      Check_Crossings (Make (Difference, Make (Merge, A, B), C0), R, 0.0,
                       Infinity, [3.5, 4.75, 5.25, 6.5],
                       [-1.0, 1.0, -1.0, 1.0], "(A merge B) - C0", Tol);
      Check_Crossings (Make (Intersection, A, Make (Difference, B, C0)), R,
                       0.0, Infinity, [4.5, 4.75, 5.25, 5.5],
                       [-1.0, 1.0, -1.0, 1.0], "A ∩ (B - C0)", Tol);
      Check_Crossings (Make (Intersection, Make (Union, A, B), C3), R, 0.0,
                       Infinity, [5.6, 6.4], [-1.0, 1.0],
                       "(A ∪ B) ∩ C3", Tol);
      Check_Crossings (Make (Intersection, C3, Make (Union, A, B)), R, 0.0,
                       Infinity, [5.6, 6.4], [-1.0, 1.0],
                       "C3 ∩ (A ∪ B)", Tol);
      Check_Crossings (Make (Intersection, Make (Union, A, B), C4), R, 0.0,
                       Infinity, [5.0, 5.5, 6.5], [-1.0, 1.0, 1.0],
                       "(A ∪ B) ∩ C4", Tol);
      --  The same through an instance of the union (moved by nothing):
      --  its inner surfaces are recognised through the instance.
      Check_Crossings (Make (Intersection,
                             Instances.Create (Make (Union, A, B), Identity),
                             C3), R, 0.0, Infinity, [5.6, 6.4], [-1.0, 1.0],
                       "instance of (A ∪ B), ∩ C3", Tol);
      --  From inside the union's overlap, and over the whole line.
      Check_Crossings (Make (Intersection, Make (Union, A, B), C3),
                       X_Ray (From => 0.0), -Infinity, Infinity,
                       [0.6, 1.4], [-1.0, 1.0], "(A ∪ B) ∩ C3, line", Tol);
      Check_Crossings (Make (Difference, Make (Union, A, B), C3),
                       X_Ray (From => 1.0), 0.0, Infinity,
                       [0.4, 0.5], [-1.0, 1.0],
                       "(A ∪ B) - C3 from inside C3: enter at x = 1.4",
                       Tol);
   end Test_Three_And_Nested;

   ---------------------------------------------------------------------
   --  Transformed CSG and CSG of transformed operands.
   --   An instance of merge/intersection/difference (A, B) scaled by 2,
   --   then moved by (0, 3, 0): spheres of radius 2 centred at
   --   (-1, 3, 0) and (1, 3, 0).  The ray from (-10, 3, 0) along +x:
   --   t = x + 10.  Merge: x = -3, 3 (t 7, 13); intersection x = -1, 1
   --   (t 9, 11); A - B: x = -3, -1 (t 7, 9; +x at -1).
   --   The same difference rotated by 90° about z (x -> y): A at
   --   (0, -0.5, 0), B at (0, 0.5, 0); the ray from y = -5 along +y:
   --   3.5 (-y), 4.5 (+y).
   --   An ellipsoid E = unit sphere scaled (2, 1, 1): x in (-2, 2) on the
   --   axis; F = ball (1.5): (0.5, 2.5); ray from x = -5: E ∩ F at x 0.5,
   --   2 (t 5.5, 7), E - F at x -2, 0.5 (t 3, 5.5, +x at 0.5).
   ---------------------------------------------------------------------

   procedure Test_Transformed (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A     : constant Object_Access := Ball (-0.5);
      B     : constant Object_Access := Ball (0.5);
      Place : constant Transformation :=
        Translation (V (0.0, 3.0, 0.0)) * Scaling (2.0);
      R     : constant Ray := Make_Ray (P (-10.0, 3.0, 0.0),
                                        V (1.0, 0.0, 0.0));
      E     : constant Object_Access :=
        Instances.Create (Spheres.Create, Scaling (V (2.0, 1.0, 1.0)));
      F     : constant Object_Access := Ball (1.5);
      Tol   : constant := 1.0E-12;
   begin
      Check_Crossings (Instances.Create (Make (Merge, A, B), Place), R,
                       0.0, Infinity, [7.0, 13.0], [-1.0, 1.0],
                       "moved merge", Tol);
      Check_Crossings (Instances.Create (Make (Intersection, A, B), Place),
                       R, 0.0, Infinity, [9.0, 11.0], [-1.0, 1.0],
                       "moved intersection", Tol);
      Check_Crossings (Instances.Create (Make (Difference, A, B), Place), R,
                       0.0, Infinity, [7.0, 9.0], [-1.0, 1.0],
                       "moved difference", Tol);
      Check_Crossings
        (Instances.Create (Make (Difference, A, B),
                           Rotation_Z (Ada.Numerics.Pi / 2.0)),
         Make_Ray (P (0.0, -5.0, 0.0), V (0.0, 1.0, 0.0)), 0.0, Infinity,
         [3.5, 4.5], [-1.0, 1.0], "rotated difference", 1.0E-9);
      Check_Crossings (Make (Intersection, E, F), X_Ray, 0.0, Infinity,
                       [5.5, 7.0], [-1.0, 1.0], "ellipsoid ∩ ball", Tol);
      Check_Crossings (Make (Difference, E, F), X_Ray, 0.0, Infinity,
                       [3.0, 5.5], [-1.0, 1.0], "ellipsoid - ball", Tol);
      declare
         Moved : constant Object_Access :=
           Instances.Create (Make (Difference, A, B), Place);
      begin
         Assert (Moved.Contains (P (-2.0, 3.0, 0.0)),
                 "moved difference contains (-2, 3, 0)");
         Assert (not Moved.Contains (P (0.0, 3.0, 0.0)),
                 "moved difference: (0, 3, 0) is in the hole");
         Assert_Near (Moved.Bounds.Min, P (-3.0, 1.0, -2.0), 1.0E-12,
                      "moved difference bounds: A's box, moved");
         Assert_Near (Moved.Bounds.Max, P (1.0, 5.0, 2.0), 1.0E-12,
                      "moved difference bounds max");
      end;
   end Test_Transformed;

   procedure Test_Bounds_And_Counts (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A   : constant Object_Access := Ball (-0.5);
      B   : constant Object_Access := Ball (0.5);
      Far : constant Object_Access := Ball (5.0);
      Objects, Triangles : Natural := 0;
      Nested : constant Object_Access :=
        Make (Difference, Make (Merge, A, B), Ball (0.0, 0.25));
   begin
      --  The instances' boxes are the unit box moved by ±0.5 in x.
      Assert_Near (Make (Union, A, B).Bounds.Min, P (-1.5, -1.0, -1.0),
                   0.0, "union bounds min");
      Assert_Near (Make (Merge, A, B).Bounds.Max, P (1.5, 1.0, 1.0),
                   0.0, "merge bounds max");
      Assert_Near (Make (Intersection, A, B).Bounds.Min,
                   P (-0.5, -1.0, -1.0), 0.0, "intersection bounds min");
      Assert_Near (Make (Intersection, A, B).Bounds.Max,
                   P (0.5, 1.0, 1.0), 0.0, "intersection bounds max");
      Assert_Near (Make (Difference, A, B).Bounds.Min,
                   P (-1.5, -1.0, -1.0), 0.0, "difference bounds min");
      Assert_Near (Make (Difference, A, B).Bounds.Max,
                   P (0.5, 1.0, 1.0), 0.0, "difference bounds: A's");
      declare
         Disjoint : constant Object_Access := Make (Intersection, A, Far);
      begin
         Assert (Is_Empty (Disjoint.Bounds),
                 "intersection of disjoint spheres: empty bounds");
         Check_Crossings (Disjoint, X_Ray, -Infinity, Infinity, [], [],
                          "intersection of disjoint spheres");
         Assert (not Disjoint.Contains (P (-0.5, 0.0, 0.0)),
                 "intersection of disjoint spheres contains nothing");
         --  As an operand of a difference it takes nothing away.
         Check_Crossings (Make (Difference, A, Disjoint), X_Ray, 0.0,
                          Infinity, [3.5, 5.5], [-1.0, 1.0],
                          "A minus an empty solid");
      end;
      Nested.Count_Primitives (Objects, Triangles);
      Assert (Objects = 3 and then Triangles = 0,
              "(A merge B) - C counts 3 objects, got" & Objects'Image);
      Assert (Make (Union, A, B).Kind_Name = "union", "kind union");
      Assert (Make (Merge, A, B).Kind_Name = "merge", "kind merge");
      Assert (Make (Intersection, A, B).Kind_Name = "intersection",
              "kind intersection");
      Assert (Nested.Kind_Name = "difference", "kind difference");
      Assert (CSG_Object (Nested.all).Op = Difference, "Op");
      Assert (Nested.Is_Closed, "a CSG result is closed");
   end Test_Bounds_And_Counts;

   ---------------------------------------------------------------------
   --  Boxes and planes.  H: the plane y = 0, as a solid the half-space
   --  y < 0; S: the unit sphere.  The ray Up from (0, -5, 0) along +y has
   --  t = y + 5; Down from (0, 5, 0) along -y has t = 5 - y.
   --   S ∩ H, Up: the lower half: y = -1 (t 4, -y), y = 0 (t 5, H's +y).
   --   S - H, Up: y = 0 (t 5, H's +y flipped to -y), y = 1 (t 6, +y).
   --   H - S (unbounded: a half-space with a dent), Up: starts inside H,
   --     enters S at y = -1 (t 4; S's -y flipped to +y, out of H - S);
   --     Down: enters H at y = 0 inside S (not a boundary), leaves S at
   --     y = -1 (t 6, S's -y flipped to +y).
   --   Along x at y = -0.5 from x = -5 (t = x + 5): S spans
   --     x = ±sqrt (0.75); S's normal there is (x, -0.5, 0).
   --     H - S: leaves at t = 5 - sqrt (0.75), normal -(S's) =
   --     (sqrt (0.75), 0.5, 0); enters at 5 + sqrt (0.75), normal
   --     (-sqrt (0.75), 0.5, 0).  S ∩ H: the same points, S's normals.
   --     (A plane's bounds are flat, y = 0, and hold none of these: the
   --     CSG must bound the half-space, not the plane.)
   --   B: the box [-1, 1]³.  Along X_Ray: B - ball (0, 0.5): x = -1, -0.5,
   --     0.5, 1 (t 4, 4.5, 5.5, 6; -x, +x, -x, +x).  B ∩ ball (0, 1.3):
   --     the faces x = ±1 (t 4, 6).  Along the diagonal from (-5, -5, -5)
   --     with direction (1, 1, 1) (points (t - 5)(1, 1, 1)): the ball at
   --     |t - 5| √3 = 1.3, t = 5 ∓ 1.3 / √3, inside the box's faces at
   --     t = 4, 6: B ∩ ball is the ball there, normals ∓(1, 1, 1) / √3.
   --   G: the plane x + y = 0 (normal (1, 1, 0)), solid x + y < 0.
   --     B ∩ G along x at y = 0.5: x = -1 (t 4, -x), x = -0.5 (t 4.5,
   --     normal (1, 1, 0) / √2).
   ---------------------------------------------------------------------

   procedure Check_Two
     (Obj : Object_Access; R : Ray; T_Min : LARGE_FLOAT;
      T1, T2 : LARGE_FLOAT; N1, N2 : Vector3D; Message : String);
   --  Obj's crossings along R are exactly T1 (normal N1), T2 (normal N2).

   procedure Check_Two
     (Obj : Object_Access; R : Ray; T_Min : LARGE_FLOAT;
      T1, T2 : LARGE_FLOAT; N1, N2 : Vector3D; Message : String)
   is
      List : Crossing_List;
      Hit  : Hit_Record;
   begin
      Obj.Crossings (R, T_Min, Infinity, List);
      Assert (List.Count = 2, Message & ": expected 2 crossings, got"
              & List.Count'Image);
      Assert_Near (List.Items (1).T, T1, 1.0E-12, Message & ": first t");
      Assert_Near (List.Items (2).T, T2, 1.0E-12, Message & ": second t");
      Assert_Near (List.Items (1).Geometric_Normal, To_Normal (N1), 1.0E-12,
                   Message & ": first normal");
      Assert_Near (List.Items (2).Geometric_Normal, To_Normal (N2), 1.0E-12,
                   Message & ": second normal");
      Assert (Obj.Intersect (R, T_Min, Infinity, Hit)
              and then abs (Hit.T - T1) <= 1.0E-12,
              Message & ": Intersect is the first");
   end Check_Two;

   procedure Test_Boxes_And_Planes (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      H    : constant Object_Access := Planes.Create (V (0.0, 1.0, 0.0), 0.0);
      S    : constant Object_Access := Ball (0.0);
      Up   : constant Ray := Make_Ray (P (0.0, -5.0, 0.0), V (0.0, 1.0, 0.0));
      Down : constant Ray := Make_Ray (P (0.0, 5.0, 0.0), V (0.0, -1.0, 0.0));
      Low  : constant Ray := Make_Ray (P (-5.0, -0.5, 0.0),
                                       V (1.0, 0.0, 0.0));
      Root : constant LARGE_FLOAT := 0.866_025_403_784_438_6;
      --  sqrt (0.75)
      B    : constant Object_Access :=
        Boxes.Create (P (-1.0, -1.0, -1.0), P (1.0, 1.0, 1.0));
      G    : constant Object_Access := Planes.Create (V (1.0, 1.0, 0.0), 0.0);
      SH   : constant Object_Access := Make (Intersection, S, H);
      HS   : constant Object_Access := Make (Difference, H, S);
      Diagonal : constant Ray :=
        Make_Ray (P (-5.0, -5.0, -5.0), V (1.0, 1.0, 1.0));
      Third    : constant LARGE_FLOAT := 1.3 / 1.732_050_807_568_877_3;
      Unit     : constant LARGE_FLOAT := 1.0 / 1.732_050_807_568_877_3;
   begin
      Check_Crossings (SH, Up, 0.0, Infinity, [4.0, 5.0], [-1.0, 1.0],
                       "sphere ∩ half-space");
      Check_Crossings (Make (Difference, S, H), Up, 0.0, Infinity,
                       [5.0, 6.0], [-1.0, 1.0], "sphere - half-space");
      Check_Crossings (HS, Up, 0.0, Infinity, [4.0], [1.0],
                       "half-space - sphere, from below");
      Check_Crossings (HS, Down, 0.0, Infinity, [6.0], [-1.0],
                       "half-space - sphere, from above");
      Check_Crossings (HS, Make_Ray (P (-5.0, -2.0, 0.0), V (1.0, 0.0, 0.0)),
                       -Infinity, Infinity, [], [],
                       "half-space - sphere, a line inside it");
      Assert (HS.Contains (P (0.0, -2.0, 0.0))
              and then not HS.Contains (P (0.0, -0.5, 0.0))
              and then not HS.Contains (P (0.0, 0.5, 0.0)),
              "half-space - sphere: Contains");
      for Start of Real_Array'[0.0, -Infinity] loop
         Check_Two (HS, Low, Start, 5.0 - Root, 5.0 + Root,
                    V (Root, 0.5, 0.0), V (-Root, 0.5, 0.0),
                    "half-space - sphere at y = -0.5");
         Check_Two (SH, Low, Start, 5.0 - Root, 5.0 + Root,
                    V (-Root, -0.5, 0.0), V (Root, -0.5, 0.0),
                    "sphere ∩ half-space at y = -0.5");
      end loop;
      Assert (not Is_Finite (HS.Bounds),
              "half-space - sphere is unbounded: " & Image (HS.Bounds));
      Assert_Near (SH.Bounds.Min, P (-1.0, -1.0, -1.0), 0.0,
                   "sphere ∩ half-space: the sphere's bounds (min)");
      Assert_Near (SH.Bounds.Max, P (1.0, 1.0, 1.0), 0.0,
                   "sphere ∩ half-space: the sphere's bounds (max)");
      Check_Crossings (Make (Difference, B, Ball (0.0, 0.5)), X_Ray, 0.0,
                       Infinity, [4.0, 4.5, 5.5, 6.0],
                       [-1.0, 1.0, -1.0, 1.0], "box - ball");
      Check_Crossings (Make (Intersection, B, Ball (0.0, 1.3)), X_Ray, 0.0,
                       Infinity, [4.0, 6.0], [-1.0, 1.0],
                       "box ∩ ball, axis");
      Check_Two (Make (Intersection, B, Ball (0.0, 1.3)), Diagonal, 0.0,
                 5.0 - Third, 5.0 + Third, V (-Unit, -Unit, -Unit),
                 V (Unit, Unit, Unit), "box ∩ ball, diagonal");
      Check_Two (Make (Intersection, B, G),
                 Make_Ray (P (-5.0, 0.5, 0.0), V (1.0, 0.0, 0.0)), 0.0,
                 4.0, 4.5, V (-1.0, 0.0, 0.0),
                 V (0.707_106_781_186_547_6, 0.707_106_781_186_547_6, 0.0),
                 "box ∩ tilted half-space");
   end Test_Boxes_And_Planes;

   ---------------------------------------------------------------------
   --  Material and shadows.  A (no material) and B (material 3) as above,
   --  the CSG given material 7: a hit on A's surface takes 7, one on B's
   --  keeps 3.  Along X_Ray: merge hits A at t 3.5 and B at 6.5; A - B
   --  hits A at 3.5 and B (the cut) at 4.5.
   ---------------------------------------------------------------------

   procedure Test_Materials (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A    : constant Object_Access := Ball (-0.5);
      B    : constant Object_Access := Ball (0.5);
      List : Crossing_List;
      Hit  : Hit_Record;
   begin
      B.Material := 3;
      declare
         M     : constant Object_Access := Make (Merge, A, B);
         D     : constant Object_Access := Make (Difference, A, B);
         U     : constant Object_Access := Make (Union, A, B);
         Outer : Object_Access;
      begin
         M.Material := 7;
         D.Material := 7;
         U.Material := 7;
         M.Crossings (X_Ray, 0.0, Infinity, List);
         Assert (List.Count = 2, "merge: two crossings");
         Assert (List.Items (1).Material = 7,
                 "A has none: takes the merge's 7, got"
                 & List.Items (1).Material'Image);
         Assert (List.Items (2).Material = 3, "B keeps its own 3");
         Assert (M.Intersect (X_Ray, 0.0, Infinity, Hit)
                 and then Hit.Material = 7, "merge Intersect: 7");
         Assert (M.Intersect (X_Ray, 4.0, Infinity, Hit)
                 and then Hit.Material = 3, "merge Intersect after x=-1: 3");
         Assert (D.Intersect (X_Ray, 4.0, Infinity, Hit)
                 and then Hit.Material = 3, "the cut is B's surface: 3");
         Assert (U.Intersect (X_Ray, 0.0, Infinity, Hit)
                 and then Hit.Material = 7, "union Intersect: 7");
         List.Count := 0;
         U.Crossings (X_Ray, 0.0, Infinity, List);
         Assert (List.Count = 4
                 and then List.Items (1).Material = 7
                 and then List.Items (2).Material = 3
                 and then List.Items (3).Material = 7
                 and then List.Items (4).Material = 3,
                 "union crossings: 7, 3, 7, 3");
         --  Nested: an inner CSG without material inherits the outer's.
         M.Material := No_Material;
         Outer := Make (Difference, M, Ball (0.0, 0.25));
         Outer.Material := 9;
         List.Count := 0;
         Outer.Crossings (X_Ray, 0.0, Infinity, List);
         Assert (List.Count = 4, "nested: 4 crossings");
         Assert (List.Items (1).Material = 9, "A through two levels: 9");
         Assert (List.Items (2).Material = 9, "the hole's ball: 9");
         Assert (List.Items (4).Material = 3, "B keeps 3 at any depth");
         --  An instance of a CSG gives its material to all inside.
         declare
            Inst : constant Object_Access :=
              Instances.Create (Make (Merge, A, Ball (0.5)), Identity);
         begin
            Inst.Material := 5;
            Assert (Inst.Intersect (X_Ray, 0.0, Infinity, Hit)
                    and then Hit.Material = 5, "instance of CSG: 5");
         end;
      end;
   end Test_Materials;

   procedure Test_Shadows (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A   : constant Object_Access := Ball (-0.5);
      B   : constant Object_Access := Ball (0.5);
      Hit : Hit_Record;
   begin
      A.Casts_Shadows := False;
      declare
         --  B - A spans x in (0.5, 1.5): its first surface (x = 0.5, t
         --  5.5) is A's and casts none; the second (x = 1.5, t 6.5) is B's.
         BA : constant Object_Access := Make (Difference, B, A);
         U  : constant Object_Access := Make (Union, A, B);
         M  : constant Object_Access := Make (Merge, A, B);
      begin
         Assert (BA.Occluded (X_Ray, 0.0, Infinity),
                 "B - A: B's far surface blocks");
         Assert (not BA.Occluded (X_Ray, 0.0, 6.0),
                 "B - A up to x = 1: only A's shadowless surface");
         Assert (BA.Intersect (X_Ray, 0.0, 6.0, Hit)
                 and then not Hit.Casts_Shadows
                 and then abs (Hit.T - 5.5) < 1.0E-12,
                 "B - A: the first hit is A's, without shadows");
         Assert (not U.Occluded (X_Ray, 0.0, 4.0),
                 "union up to x = -1: only A");
         Assert (U.Occluded (X_Ray, 0.0, Infinity), "union: B blocks");
         Assert (M.Occluded (X_Ray, 0.0, Infinity),
                 "merge: B's surface at x = 1.5 blocks");
         Assert (not M.Occluded (X_Ray, 0.0, 6.0),
                 "merge up to x = 1: only A's surface at -1.5");
         M.Casts_Shadows := False;
         U.Casts_Shadows := False;
         Assert (not M.Occluded (X_Ray, 0.0, Infinity),
                 "a merge that casts no shadows");
         Assert (not U.Occluded (X_Ray, 0.0, Infinity),
                 "a union that casts no shadows");
         Assert (M.Intersect (X_Ray, 5.0, Infinity, Hit)
                 and then not Hit.Casts_Shadows,
                 "its hits say so (B's surface)");
      end;
   end Test_Shadows;

   ---------------------------------------------------------------------
   --  Random ellipsoids and rays.
   ---------------------------------------------------------------------

   type Config_Kind is
     (Merge_2, Inter_2, Diff_2, Merge_3, Inter_3, Diff_3, Union_Minus,
      Merge_Minus, Inter_Of_Diff, Moved_Diff, Union_3,
      Cube_Minus, Inter_Cube, Merge_Cut, Minus_Half);
   --  Union_Minus: (A ∪ B) - C; Merge_Minus: (A merge B) - C;
   --  Inter_Of_Diff: A ∩ (B - C); Moved_Diff: an instance of A - B;
   --  with C a cube: Cube_Minus: C - A - B; Inter_Cube: A ∩ B ∩ C;
   --  with C a half-space: Merge_Cut: (A merge B) ∩ C; Minus_Half:
   --  (A merge B) - C.  A and B are always ellipsoids.

   type Shape_Kind is (Ellipsoid, Cube, Half_Space);
   --  The unit sphere, the box [-1, 1]³, the half-space y < 0, each
   --  placed by a random transformation.

   function Shape (Kind : Config_Kind; Part : Positive) return Shape_Kind is
     (if Part < 3 then Ellipsoid
      else (case Kind is
               when Cube_Minus | Inter_Cube => Cube,
               when Merge_Cut | Minus_Half  => Half_Space,
               when others                  => Ellipsoid));

   subtype Part_Index is Positive range 1 .. 3;
   type Placement_Array is array (Part_Index) of Transformation;
   type Inside_Array is array (Part_Index) of Boolean;

   function Part_Count (Kind : Config_Kind) return Part_Index is
     (case Kind is
         when Merge_2 | Inter_2 | Diff_2 | Moved_Diff => 2,
         when others => 3);

   function Formula (Kind : Config_Kind; In_P : Inside_Array)
     return Boolean is
     (case Kind is
         when Merge_2                   => In_P (1) or else In_P (2),
         when Inter_2                   => In_P (1) and then In_P (2),
         when Diff_2 | Moved_Diff       => In_P (1) and then not In_P (2),
         when Merge_3 | Union_3         =>
            In_P (1) or else In_P (2) or else In_P (3),
         when Inter_3                   =>
            In_P (1) and then In_P (2) and then In_P (3),
         when Diff_3                    =>
            In_P (1) and then not In_P (2) and then not In_P (3),
         when Union_Minus | Merge_Minus =>
            (In_P (1) or else In_P (2)) and then not In_P (3),
         when Inter_Of_Diff             =>
            In_P (1) and then In_P (2) and then not In_P (3),
         when Cube_Minus                =>
            In_P (3) and then not In_P (1) and then not In_P (2),
         when Inter_Cube                =>
            In_P (1) and then In_P (2) and then In_P (3),
         when Merge_Cut                 =>
            (In_P (1) or else In_P (2)) and then In_P (3),
         when Minus_Half                =>
            (In_P (1) or else In_P (2)) and then not In_P (3));
   --  The set formula, written here independently of the package.

   function Is_Hole (Kind : Config_Kind; Part : Part_Index) return Boolean is
     (case Kind is
         when Diff_2 | Moved_Diff => Part = 2,
         when Diff_3              => Part >= 2,
         when Union_Minus | Merge_Minus | Inter_Of_Diff | Minus_Half =>
            Part = 3,
         when Cube_Minus          => Part <= 2,
         when others              => False);
   --  Whether the part is taken away (its surface in the result is a cut).

   function Layered (Kind : Config_Kind) return Boolean is
     (Kind in Union_Minus | Union_3);
   --  Whether the result keeps inner surfaces (POV-Ray's union).

   type Config is record
      Kind  : Config_Kind;
      Obj   : Object_Access;
      Parts : Placement_Array;
      --  Each part is its Shape under this world placement.
      Twin  : Object_Access;
      --  For Union_Minus, the Merge_Minus of the same parts.
   end record;

   function F (Form : Shape_Kind; Place : Transformation; Q : Point3D)
     return LARGE_FLOAT
   is
      L : constant Point3D := Apply_Inverse (Place, Q);
   begin
      case Form is
         when Ellipsoid  =>
            return Length_Squared (To_Vector (L)) - 1.0;
         when Cube       =>
            return LARGE_FLOAT'Max (abs GetX (L),
                                    LARGE_FLOAT'Max (abs GetY (L),
                                                     abs GetZ (L))) - 1.0;
         when Half_Space =>
            return GetY (L);
      end case;
   end F;
   --  The implicit function of a part: negative inside, 0 on its surface.

   function F (C : Config; Part : Part_Index; Q : Point3D)
     return LARGE_FLOAT is (F (Shape (C.Kind, Part), C.Parts (Part), Q));

   function Inside (C : Config; Q : Point3D) return Boolean is
      In_P : Inside_Array := [others => False];
   begin
      for I in 1 .. Part_Count (C.Kind) loop
         In_P (I) := F (C, I, Q) < 0.0;
      end loop;
      return Formula (C.Kind, In_P);
   end Inside;
   --  The test's own inside test of the result.

   function Random (S : in out Random_Source; Low, High : LARGE_FLOAT)
     return LARGE_FLOAT
   is
      X : LARGE_FLOAT;
   begin
      Uniform (S, Low, High, X);
      return X;
   end Random;

   function Random_Direction (S : in out Random_Source) return Vector3D is
      D : Vector3D;
   begin
      loop
         D := V (Random (S, -1.0, 1.0), Random (S, -1.0, 1.0),
                 Random (S, -1.0, 1.0));
         exit when Length_Squared (D) in 0.01 .. 1.0;
      end loop;
      return Normalize (D);
   end Random_Direction;

   function Random_Placement (S : in out Random_Source)
     return Transformation
   is
      Center : constant Vector3D :=
        V (Random (S, -0.8, 0.8), Random (S, -0.8, 0.8),
           Random (S, -0.8, 0.8));
      Axis   : constant Vector3D := Random_Direction (S);
      Angle  : constant LARGE_FLOAT := Random (S, 0.0, 6.0);
      Size   : constant Vector3D :=
        V (Random (S, 0.7, 1.5), Random (S, 0.7, 1.5), Random (S, 0.7, 1.5));
   begin
      return Translation (Center) * Rotation (Axis, Angle) * Scaling (Size);
   end Random_Placement;
   --  An ellipsoid: semi-axes 0.7 .. 1.5, rotated, centred in
   --  [-0.8, 0.8]³, so that two or three of them usually overlap.

   function Build (Kind : Config_Kind; Parts : Placement_Array;
                   Move : Transformation) return Config
   is
      function Part (I : Part_Index) return Object_Access is
        (Instances.Create
           ((case Shape (Kind, I) is
               when Ellipsoid  => Spheres.Create,
               when Cube       => Boxes.Create (P (-1.0, -1.0, -1.0),
                                                P (1.0, 1.0, 1.0)),
               when Half_Space => Planes.Create (V (0.0, 1.0, 0.0), 0.0)),
            Parts (I)));
      Result : Config := (Kind, null, Parts, null);
   begin
      case Kind is
         when Merge_2       => Result.Obj := Make (Merge, Part (1), Part (2));
         when Inter_2       =>
            Result.Obj := Make (Intersection, Part (1), Part (2));
         when Diff_2        =>
            Result.Obj := Make (Difference, Part (1), Part (2));
         when Merge_3       =>
            Result.Obj := Make (Merge, Part (1), Part (2), Part (3));
         when Inter_3       =>
            Result.Obj := Make (Intersection, Part (1), Part (2), Part (3));
         when Diff_3        =>
            Result.Obj := Make (Difference, Part (1), Part (2), Part (3));
         when Union_3       =>
            Result.Obj := Make (Union, Part (1), Part (2), Part (3));
         when Union_Minus   =>
            Result.Obj := Make (Difference, Make (Union, Part (1), Part (2)),
                                Part (3));
            Result.Twin := Make (Difference,
                                 Make (Merge, Part (1), Part (2)), Part (3));
         when Merge_Minus   =>
            Result.Obj := Make (Difference, Make (Merge, Part (1), Part (2)),
                                Part (3));
         when Inter_Of_Diff =>
            Result.Obj := Make (Intersection, Part (1),
                                Make (Difference, Part (2), Part (3)));
         when Moved_Diff    =>
            --  The operands in the CSG's own space; the world sees them
            --  moved by Move.
            Result.Obj := Instances.Create
              (Make (Difference, Part (1), Part (2)), Move);
            Result.Parts (1) := Move * Parts (1);
            Result.Parts (2) := Move * Parts (2);
         when Cube_Minus    =>
            Result.Obj := Make (Difference, Part (3), Part (1), Part (2));
         when Inter_Cube    =>
            Result.Obj := Make (Intersection, Part (1), Part (2), Part (3));
         when Merge_Cut     =>
            Result.Obj := Make (Intersection,
                                Make (Merge, Part (1), Part (2)), Part (3));
         when Minus_Half    =>
            Result.Obj := Make (Difference,
                                Make (Merge, Part (1), Part (2)), Part (3));
      end case;
      return Result;
   end Build;

   Seed : constant Interfaces.Unsigned_64 := 16#C5_6000_0088#;

   procedure Test_Random_Contains (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      S       : Random_Source := Make (Seed);
      Checked : Natural := 0;
   begin
      for Set in 1 .. 20 loop
         declare
            Parts : constant Placement_Array :=
              [Random_Placement (S), Random_Placement (S),
               Random_Placement (S)];
            Move  : constant Transformation := Random_Placement (S);
         begin
            for Kind in Config_Kind loop
               declare
                  C : constant Config := Build (Kind, Parts, Move);
               begin
                  for K in 1 .. 200 loop
                     declare
                        Q    : constant Point3D :=
                          P (Random (S, -3.0, 3.0), Random (S, -3.0, 3.0),
                             Random (S, -3.0, 3.0));
                        Near : Boolean := False;
                     begin
                        --  Points within 1E-9 of a surface may go either
                        --  way (the contract); none is expected, but skip.
                        for I in 1 .. Part_Count (Kind) loop
                           Near := Near or else abs F (C, I, Q)
                                                < 1.0E-9;
                        end loop;
                        if not Near then
                           Checked := Checked + 1;
                           Assert (C.Obj.Contains (Q) = Inside (C, Q),
                                   Kind'Image & ": Contains at "
                                   & Image (Q) & " disagrees with the set"
                                   & " formula");
                           Assert (not C.Obj.Contains (Q)
                                   or else Contains (C.Obj.Bounds, Q),
                                   Kind'Image & ": inside but out of"
                                   & " bounds at " & Image (Q));
                        end if;
                     end;
                  end loop;
               end;
            end loop;
         end;
      end loop;
      Assert (Checked > 40_000, "points checked:" & Checked'Image);
   end Test_Random_Contains;

   ---------------------------------------------------------------------
   --  For each ray through each random configuration:
   --   1. every crossing lies in (T_Min, T_Max), in order, on a part's
   --      surface (|F| <= 1E-8: the roots are accurate to ~1E-15
   --      relative, F's gradient is below 2 / 0.7² at the surface), with
   --      its point R(T), a unit normal, inside the bounds;
   --   2. the test's own inside test at the midpoints between crossings
   --      alternates: outside before an entering crossing, inside after
   --      (a layered result may also have inner crossings, inside on both
   --      sides);
   --   3. at a boundary crossing, Q + eps N is outside and Q - eps N
   --      inside (eps = 1E-6); on a cut, Q + eps N is inside the hole —
   --      skipped within 1E-4 (in F) of another part's surface, where eps
   --      can cross into another region;
   --   4. the inside test sampled at 400 points is constant between
   --      crossings (no boundary missed);
   --   5. the first hit agrees with the first change of the inside test
   --      found by marching 400 steps of h and bisecting to ~1E-15: both
   --      locate the root of the same quadratic, to ~1E-15 relative for a
   --      transversal ray and at worst sqrt (epsilon) * scale (about 1E-7)
   --      for an exactly tangent one, so the tolerance is 2E-7.  A march
   --      can step over a sliver thinner than h; such rays (first two
   --      crossings closer than h) are counted, must stay rare (< 2 %),
   --      and are not compared;
   --   6. Occluded agrees with Intersect; a union's Intersect is the
   --      nearest of its parts', its crossings all of theirs; the boundary
   --      crossings of (A ∪ B) - C are those of (A merge B) - C.
   ---------------------------------------------------------------------

   procedure Test_Random_Rays (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      S          : Random_Source := Make (Seed + 1);
      World      : constant Bounding_Box :=
        Make (P (-7.0, -7.0, -7.0), P (7.0, 7.0, 7.0));
      --  Holds every part (centres within 0.8·√3, semi-axes <= 1.5).
      Rays_Done  : Natural := 0;
      Slivers    : Natural := 0;
      Skipped_N  : Natural := 0;
      Normals_N  : Natural := 0;
      Hits       : Natural := 0;
      Inner_Seen : Natural := 0;
      Steps      : constant := 400;
      Eps        : constant := 1.0E-6;

      procedure Check_Ray (C : Config; R : Ray; T_Min, T_Max : LARGE_FLOAT;
                           Id : String);

      procedure Check_Ray (C : Config; R : Ray; T_Min, T_Max : LARGE_FLOAT;
                           Id : String)
      is
         List    : Crossing_List;
         N       : Natural;
         T_S     : LARGE_FLOAT;
         T_E     : LARGE_FLOAT;
         Found   : Boolean;
         First   : Hit_Record;
         In_Box  : Boolean;
         Parts_N : constant Part_Index := Part_Count (C.Kind);
         Boundary_T    : Real_Array (1 .. Max_Crossings);
         Boundary_N    : Natural := 0;

         function At_T (X : LARGE_FLOAT) return Boolean is
           (Inside (C, Point_At (R, X)));

         function Gap_T (K : Natural) return LARGE_FLOAT is
           ((if K = 0 then T_S else List.Items (K).T) / 2.0
            + (if K = N then T_E else List.Items (K + 1).T) / 2.0);
         --  A point between crossings K and K + 1 (0: before the first,
         --  N: after the last), inside the world box.
      begin
         Rays_Done := Rays_Done + 1;
         C.Obj.Crossings (R, T_Min, T_Max, List);
         N := List.Count;
         In_Box := Hit (World, R, T_Min, T_Max, T_S, T_E);
         Found := C.Obj.Intersect (R, T_Min, T_Max, First);
         Assert (C.Obj.Occluded (R, T_Min, T_Max) = Found,
                 Id & ": Occluded disagrees with Intersect");
         if not In_Box then
            Assert (N = 0 and then not Found,
                    Id & ": crossings outside the world box");
            return;
         end if;
         Assert (Found = (N > 0), Id & ": Intersect and Crossings differ");
         if Found then
            Hits := Hits + 1;
            Assert (First.T = List.Items (1).T,
                    Id & ": Intersect is not the first crossing");
         end if;

         --  1. Where the crossings are.
         for K in 1 .. N loop
            declare
               H    : Hit_Record renames List.Items (K);
               Best : LARGE_FLOAT := LARGE_FLOAT'Last;
            begin
               Assert (H.T > T_Min and then H.T < T_Max,
                       Id & ": crossing outside (T_Min, T_Max)");
               Assert (K = 1 or else H.T >= List.Items (K - 1).T,
                       Id & ": crossings out of order");
               Assert_Near (H.Point, Point_At (R, H.T), 1.0E-9,
                            Id & ": point is R (T)");
               Assert_Near (Length (H.Geometric_Normal), 1.0, 1.0E-9,
                            Id & ": unit normal");
               for I in 1 .. Parts_N loop
                  Best := LARGE_FLOAT'Min (Best, abs F (C, I, H.Point));
               end loop;
               Assert (Best <= 1.0E-8,
                       Id & ": crossing on no part's surface, |F| ="
                       & Best'Image);
               Assert (Contains (C.Obj.Bounds, H.Point, 1.0E-9),
                       Id & ": crossing outside the bounds");
            end;
         end loop;

         --  2 and 3. Alternation and normals.
         for K in 1 .. N loop
            declare
               H      : Hit_Record renames List.Items (K);
               Before : constant Boolean := At_T (Gap_T (K - 1));
               After  : constant Boolean := At_T (Gap_T (K));
               On     : Part_Index := 1;
               Other  : LARGE_FLOAT := LARGE_FLOAT'Last;
               Up     : constant Point3D := H.Point + H.Geometric_Normal * Eps;
               Down   : constant Point3D :=
                 H.Point + H.Geometric_Normal * (-Eps);
            begin
               for I in 2 .. Parts_N loop
                  if abs F (C, I, H.Point)
                    < abs F (C, On, H.Point)
                  then
                     On := I;
                  end if;
               end loop;
               for I in 1 .. Parts_N loop
                  if I /= On then
                     Other := LARGE_FLOAT'Min
                       (Other, abs F (C, I, H.Point));
                  end if;
               end loop;
               if Before /= After then
                  Boundary_N := Boundary_N + 1;
                  Boundary_T (Boundary_N) := H.T;
                  Assert (Entering (H, R) = After,
                          Id & ": crossing" & K'Image & " is "
                          & (if Entering (H, R) then "entering" else
                             "leaving") & " but the inside test says "
                          & (if After then "inside" else "outside")
                          & " after it");
                  if Other < 1.0E-4 then
                     Skipped_N := Skipped_N + 1;
                  else
                     Normals_N := Normals_N + 1;
                     Assert (not Inside (C, Up) and then Inside (C, Down),
                             Id & ": the normal does not point out of the"
                             & " result at crossing" & K'Image);
                     if Is_Hole (C.Kind, On) then
                        Assert (F (C, On, Up) < 0.0,
                                Id & ": a cut's normal must point into the"
                                & " hole");
                     end if;
                  end if;
               else
                  Assert (Layered (C.Kind) and then Before,
                          Id & ": crossing" & K'Image & " at t ="
                          & H.T'Image & " with "
                          & (if Before then "inside" else "outside")
                          & " on both sides");
                  Inner_Seen := Inner_Seen + 1;
               end if;
            end;
         end loop;

         --  4 and 5. Marching.
         declare
            H         : constant LARGE_FLOAT :=
              (T_E - T_S) / LARGE_FLOAT (Steps);
            Start     : constant Boolean := At_T (T_S);
            Gap       : Natural := 0;
            Change    : Boolean := False;
            Lo, Hi, X : LARGE_FLOAT;
         begin
            for Step in 0 .. Steps loop
               X := T_S + H * LARGE_FLOAT (Step);
               while Gap < N and then List.Items (Gap + 1).T <= X loop
                  Gap := Gap + 1;
               end loop;
               if (Gap = 0 or else X - List.Items (Gap).T > 1.0E-9)
                 and then (Gap = N or else List.Items (Gap + 1).T - X > 1.0E-9)
               then
                  Assert (At_T (X) = At_T (Gap_T (Gap)),
                          Id & ": the inside test changes at t ="
                          & X'Image & " between crossings: a missed"
                          & " boundary");
               end if;
               if not Change and then Step > 0 and then At_T (X) /= Start
               then
                  Change := True;
                  Lo := X - H;
                  Hi := X;
                  for Unused in 1 .. 80 loop
                     declare
                        Mid : constant LARGE_FLOAT := Lo / 2.0 + Hi / 2.0;
                     begin
                        if At_T (Mid) = Start then
                           Lo := Mid;
                        else
                           Hi := Mid;
                        end if;
                     end;
                  end loop;
               end if;
            end loop;
            if Boundary_N >= 2 and then Boundary_T (2) - Boundary_T (1) < H
            then
               Slivers := Slivers + 1;
            elsif Change then
               Assert (Boundary_N > 0,
                       Id & ": the march finds a boundary near t ="
                       & Lo'Image & ", the CSG none");
               Assert_Near (Boundary_T (1), Lo / 2.0 + Hi / 2.0, 2.0E-7,
                            Id & ": first boundary against the march");
               if not Layered (C.Kind) then
                  Assert_Near (First.T, Lo / 2.0 + Hi / 2.0, 2.0E-7,
                               Id & ": first hit against the march");
               end if;
            else
               Assert (Boundary_N = 0,
                       Id & ": a boundary the march does not see at t ="
                       & (if Boundary_N > 0 then Boundary_T (1)'Image
                          else ""));
            end if;
         end;

         --  6. Union and the union nested in a difference.
         if C.Kind = Union_3 then
            declare
               Part_Hit : Hit_Record;
               Nearest  : LARGE_FLOAT := LARGE_FLOAT'Last;
               Total    : Natural := 0;
               Own      : Crossing_List;
            begin
               for I in 1 .. 3 loop
                  declare
                     Operand : constant Object_Access :=
                       CSG_Object (C.Obj.all).Operands (I);
                  begin
                     if Operand.Intersect (R, T_Min, T_Max, Part_Hit) then
                        Nearest := LARGE_FLOAT'Min (Nearest, Part_Hit.T);
                     end if;
                     Own.Count := 0;
                     Operand.Crossings (R, T_Min, T_Max, Own);
                     Total := Total + Own.Count;
                  end;
               end loop;
               Assert (Total = N, Id & ": union crossings are not all the"
                       & " operands'");
               Assert (Found = (Nearest < LARGE_FLOAT'Last)
                       and then (not Found or else First.T = Nearest),
                       Id & ": union Intersect is not the nearest part's");
            end;
         elsif C.Kind = Union_Minus then
            declare
               Twin_List : Crossing_List;
            begin
               C.Twin.Crossings (R, T_Min, T_Max, Twin_List);
               Assert (Twin_List.Count = Boundary_N,
                       Id & ": boundary crossings of (A ∪ B) - C differ"
                       & " from (A merge B) - C's");
               for K in 1 .. Boundary_N loop
                  Assert_Near (Twin_List.Items (K).T, Boundary_T (K),
                               1.0E-12, Id & ": twin crossing");
               end loop;
            end;
         end if;
      end Check_Ray;

   begin
      for Set in 1 .. 24 loop
         declare
            Parts : constant Placement_Array :=
              [Random_Placement (S), Random_Placement (S),
               Random_Placement (S)];
            Move  : constant Transformation := Random_Placement (S);
         begin
            for Kind in Config_Kind loop
               declare
                  C : constant Config := Build (Kind, Parts, Move);
               begin
                  for K in 1 .. 25 loop
                     declare
                        Choice : constant LARGE_FLOAT := Random (S, 0.0, 1.0);
                        O      : constant Point3D :=
                          P (Random (S, -4.0, 4.0), Random (S, -4.0, 4.0),
                             Random (S, -4.0, 4.0));
                        Target : constant Point3D :=
                          P (Random (S, -1.2, 1.2), Random (S, -1.2, 1.2),
                             Random (S, -1.2, 1.2));
                        --  Aimed near the parts (9 rays in 10), of
                        --  unnormalized lengths: t is not a distance.
                        D      : constant Vector3D :=
                          (if K mod 10 = 0 or else Distance (O, Target) < 0.1
                           then Random_Direction (S)
                           else Normalize (Target - O))
                          * Random (S, 0.5, 2.0);
                        T_Min  : constant LARGE_FLOAT :=
                          (if Choice < 0.15 then -Infinity
                           elsif Choice < 0.2 then -Positive_Infinity
                           elsif Choice < 0.3 then Ray_Epsilon
                           else 0.0);
                        T_Max  : constant LARGE_FLOAT :=
                          (if Choice > 0.8 then Random (S, 1.0, 6.0)
                           elsif Choice > 0.75 then Positive_Infinity
                           else Infinity);
                     begin
                        Check_Ray (C, Make_Ray (O, D), T_Min, T_Max,
                                   Kind'Image & " set" & Set'Image
                                   & " ray" & K'Image);
                     end;
                  end loop;
               end;
            end loop;
         end;
      end loop;
      Assert (Slivers * 50 < Rays_Done,
              "too many rays unresolved by the march:" & Slivers'Image
              & " of" & Rays_Done'Image);
      Assert (Skipped_N * 20 < Normals_N,
              "too many normals unchecked:" & Skipped_N'Image & " of"
              & Normals_N'Image);
      Assert (Hits * 3 > Rays_Done,
              "the rays should mostly hit:" & Hits'Image & " of"
              & Rays_Done'Image);
      Assert (Inner_Seen > 0, "no inner surface was ever met");
   end Test_Random_Rays;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Two_Spheres'Access,
                        "two spheres on the x axis, every operation");
      Register_Routine (T, Test_Intervals'Access,
                        "from inside, open, huge and short intervals");
      Register_Routine (T, Test_Three_And_Nested'Access,
                        "three operands, nested, union inner surfaces");
      Register_Routine (T, Test_Transformed'Access,
                        "transformed CSG, CSG of ellipsoids");
      Register_Routine (T, Test_Boxes_And_Planes'Access,
                        "boxes and half-spaces");
      Register_Routine (T, Test_Bounds_And_Counts'Access,
                        "bounds, counts, kind names");
      Register_Routine (T, Test_Materials'Access, "material inheritance");
      Register_Routine (T, Test_Shadows'Access, "shadows");
      Register_Routine (T, Test_Random_Contains'Access,
                        "Contains against the set formula, random points");
      Register_Routine (T, Test_Random_Rays'Access,
                        "random rays through random ellipsoids");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Objects.CSG.Tests;
