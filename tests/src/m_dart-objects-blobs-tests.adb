with Interfaces;
with Ada.Numerics.Generic_Elementary_Functions;
with AUnit.Test_Cases;      use AUnit.Test_Cases;
with M_Dart.Bounding_Boxes; use M_Dart.Bounding_Boxes;
with M_Dart.Objects.Boxes;
with M_Dart.Objects.CSG;
with Test_Support;          use Test_Support;
with Shape_Checks;          use Shape_Checks;

package body M_Dart.Objects.Blobs.Tests is

   use AUnit.Test_Cases.Registration;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Blobs"));

   function Image (X : LARGE_FLOAT) return String is (X'Image);

   function Segment_Distance (A, B, Q : Point3D) return LARGE_FLOAT is
      AB : constant Vector3D := B - A;
      H  : constant LARGE_FLOAT :=
        LARGE_FLOAT'Max (0.0, LARGE_FLOAT'Min
                           (1.0, ((Q - A) * AB) / Length_Squared (AB)));
   begin
      return Distance (Q, A + AB * H);
   end Segment_Distance;
   --  The distance from Q to the segment A–B, written here apart from the
   --  package's own.

   function Numerical_Normal (B : Blob'Class; Q : Point3D) return Vector3D
   is
      H : constant LARGE_FLOAT := 1.0E-6;
      function D (E : Vector3D) return LARGE_FLOAT is
        ((B.Field (Q + E * H) - B.Field (Q - E * H)) / (2.0 * H));
      G : constant Vector3D :=
        V (D (V (1.0, 0.0, 0.0)), D (V (0.0, 1.0, 0.0)),
           D (V (0.0, 0.0, 1.0)));
   begin
      return (if Length (G) > 0.0 then -(G / Length (G)) else G);
   end Numerical_Normal;
   --  The normalized negative gradient by central differences.

   ---------------------------
   -- One ball, one capsule --
   ---------------------------

   procedure Test_Ball (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C     : constant Point3D := P (0.3, -0.2, 0.1);
      --  R = 2, S = 4, T = 1: S (1 − d²/R²)² = T at 1 − d²/4 = ½, that is
      --  d = 2 sqrt (½) = sqrt 2.
      Obj   : constant Object_Access :=
        Create ([Make_Ball (C, 2.0, 4.0)], 1.0);
      D     : constant LARGE_FLOAT := Sqrt (2.0);
      Src   : Random_Source := Make (901);
      Hits  : Natural := 0;
   begin
      Expect_Hit (Obj, Make_Ray (P (0.3, -0.2, 5.1), V (0.0, 0.0, -2.0)),
                  (5.0 - D) / 2.0, P (0.3, -0.2, 0.1 + D), N (0.0, 0.0, 1.0),
                  "straight down z", Tolerance => 1.0E-12);
      Expect_Crossings (Obj, Make_Ray (P (-5.0, -0.2, 0.1),
                                       V (1.0, 0.0, 0.0)),
                        [5.3 - D, 5.3 + D], "along x");
      Assert (Obj.Contains (C) and then not Obj.Contains (P (2.0, 0.0, 0.0)),
              "Contains");
      for I in 1 .. 1_000 loop
         declare
            R     : constant Ray := Random_Ray (Src, C, 2.0);
            Hit   : Hit_Record;
            --  The sphere |p − C| = d along R, solved here.
            W     : constant Vector3D := R.Origin - C;
            A2    : constant LARGE_FLOAT := Length_Squared (R.Direction);
            B     : constant LARGE_FLOAT := W * R.Direction;
            Disc  : constant LARGE_FLOAT :=
              B * B - A2 * (Length_Squared (W) - 2.0);
            T_Hit : LARGE_FLOAT := -1.0;
         begin
            if Disc > 0.0 then
               T_Hit := (-B - Sqrt (Disc)) / A2;
               if T_Hit <= Ray_Epsilon then
                  T_Hit := (-B + Sqrt (Disc)) / A2;
               end if;
            end if;
            if Obj.Intersect (R, Ray_Epsilon, Infinity, Hit) then
               Hits := Hits + 1;
               Assert (T_Hit > Ray_Epsilon, "ray" & I'Image
                       & ": a hit where the sphere has none");
               Assert_Near (Hit.T, T_Hit, 1.0E-9 * (1.0 + T_Hit),
                            "ray" & I'Image & ": t");
               Assert_Near (Hit.Normal,
                            To_Normal ((Hit.Point - C) / D), 1.0E-9,
                            "ray" & I'Image & ": normal");
               Check_Record (Hit, R, "ray" & I'Image);
            else
               Assert (T_Hit <= Ray_Epsilon or else abs Disc < 1.0E-9,
                       "ray" & I'Image & ": missed the sphere at t ="
                       & Image (T_Hit));
            end if;
         end;
      end loop;
      Assert (Hits > 200, "too few hits:" & Hits'Image);
      Check_Crossings (Obj, 902, 300, 2.0, "ball");
   end Test_Ball;

   procedure Test_Capsule (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  R = 1, S = 2, T = 0.5: (1 − d²)² = ¼ at d = sqrt (½).
      D        : constant LARGE_FLOAT := Sqrt (0.5);
      Straight : constant Object_Access :=
        Create ([Make_Capsule (P (0.0, 0.0, 0.0), P (0.0, 2.0, 0.0),
                               1.0, 2.0)], 0.5);
      A        : constant Point3D := P (-1.0, 0.5, 0.2);
      B        : constant Point3D := P (1.0, -0.3, 0.7);
      Slanted  : constant Object_Access :=
        Create ([Make_Capsule (A, B, 1.0, 2.0)], 0.5);
      Src      : Random_Source := Make (911);
      Hits     : Natural := 0;
   begin
      Expect_Hit (Straight, Make_Ray (P (3.0, 1.0, 0.0), V (-1.0, 0.0, 0.0)),
                  3.0 - D, P (D, 1.0, 0.0), N (1.0, 0.0, 0.0), "side");
      Expect_Hit (Straight, Make_Ray (P (0.0, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                  3.0 - D, P (0.0, 2.0 + D, 0.0), N (0.0, 1.0, 0.0), "top");
      Expect_Crossings (Straight, Make_Ray (P (0.0, -3.0, 0.0),
                                            V (0.0, 1.0, 0.0)),
                        [3.0 - D, 5.0 + D], "along the axis");
      for I in 1 .. 1_500 loop
         declare
            R   : constant Ray := Random_Ray (Src, Origin, 1.5);
            Hit : Hit_Record;
         begin
            if Slanted.Intersect (R, Ray_Epsilon, Infinity, Hit) then
               Hits := Hits + 1;
               Assert_Near (Segment_Distance (A, B, Hit.Point), D, 1.0E-9,
                            "ray" & I'Image & ": distance to the segment");
               declare
                  AB : constant Vector3D := B - A;
                  H  : constant LARGE_FLOAT := LARGE_FLOAT'Max
                    (0.0, LARGE_FLOAT'Min
                       (1.0, ((Hit.Point - A) * AB) / Length_Squared (AB)));
               begin
                  Assert_Near (Hit.Normal,
                               To_Normal ((Hit.Point - (A + AB * H)) / D),
                               1.0E-8, "ray" & I'Image & ": normal");
               end;
            end if;
         end;
      end loop;
      Assert (Hits > 300, "too few hits:" & Hits'Image);
      Check_Crossings (Slanted, 912, 300, 1.5, "capsule");
   end Test_Capsule;

   ---------------------------------
   -- Random blobs of many parts  --
   ---------------------------------

   function Random_Blob (Seed : Interfaces.Unsigned_64; Balls, Capsules :
                         Positive; Hierarchy : Boolean := True)
     return Object_Access
   is
      Src   : Random_Source := Make (Seed);
      Parts : Component_Array (1 .. Balls + Capsules);
      function U (Lo, Hi : LARGE_FLOAT) return LARGE_FLOAT is
         X : LARGE_FLOAT;
      begin
         Uniform (Src, Lo, Hi, X);
         return X;
      end U;
      function Q return Point3D is
        (P (U (-1.5, 1.5), U (-1.5, 1.5), U (-1.5, 1.5)));
   begin
      for I in Parts'Range loop
         declare
            Centre   : constant Point3D := Q;
            Radius   : constant LARGE_FLOAT := U (0.4, 0.9);
            Strength : constant LARGE_FLOAT :=
              (if I mod 5 = 0 then -U (0.3, 1.0) else U (0.6, 1.5));
         begin
            if I <= Balls then
               Parts (I) := Make_Ball (Centre, Radius, Strength);
            else
               Parts (I) := Make_Capsule
                 (Centre, Centre + V (U (-0.6, 0.6), U (-0.6, 0.6),
                                      U (-0.6, 0.6)), Radius, Strength);
            end if;
         end;
      end loop;
      return Create (Parts, 0.5, Hierarchy);
   end Random_Blob;
   --  Balls and capsules in [-1.5, 1.5]³, one in five negative, threshold
   --  0.5 (the same blob for the same seed, with or without the
   --  hierarchy).

   procedure Test_Many (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Obj    : constant Object_Access := Random_Blob (921, 90, 30);
      Brute  : constant Object_Access := Random_Blob (921, 90, 30, False);
      B      : Blob'Class renames Blob'Class (Obj.all);
      Src    : Random_Source := Make (922);
      Hits, Marched : Natural := 0;
      Steps  : constant := 600;
   begin
      for I in 1 .. 3_000 loop
         declare
            R     : constant Ray := Random_Ray (Src, Origin, 1.5);
            Hit, Other : Hit_Record;
            Found : constant Boolean :=
              Obj.Intersect (R, Ray_Epsilon, Infinity, Hit);
            Where : constant String := "ray" & I'Image;
         begin
            Assert (Found = Brute.Intersect (R, Ray_Epsilon, Infinity, Other),
                    Where & ": hierarchy and brute force disagree");
            if Found then
               Hits := Hits + 1;
               Assert_Near (Hit.T, Other.T, 1.0E-9 * Hit.T,
                            Where & ": t, brute force");
               Assert (abs (B.Field (Hit.Point) - 0.5) <= 0.5E-6,
                       Where & ": field at the hit"
                       & Image (B.Field (Hit.Point)));
               Check_Record (Hit, R, Where);
               declare
                  G : constant Vector3D := B.Gradient (Hit.Point);
               begin
                  if Length (G) > 1.0E-2 then
                     Assert_Near (To_Vector (Hit.Normal),
                                  Numerical_Normal (B, Hit.Point), 1.0E-5,
                                  Where & ": normal against the numerical"
                                  & " gradient");
                  end if;
               end;
            end if;
            --  Dense marching of the field over the bounds (a third of
            --  the rays: it is slow).
            if I mod 3 = 0 then
               declare
                  T0, T1 : LARGE_FLOAT;
                  Inside : Boolean;
                  Prev   : LARGE_FLOAT;
               begin
                  if Bounding_Boxes.Hit (Obj.Bounds, R, Ray_Epsilon, Infinity, T0, T1) then
                     Prev := T0;
                     Inside := B.Field (Point_At (R, T0)) > 0.5;
                     for K in 1 .. Steps loop
                        declare
                           TK : constant LARGE_FLOAT :=
                             T0 + (T1 - T0) * LARGE_FLOAT (K) / 600.0;
                        begin
                           if (B.Field (Point_At (R, TK)) > 0.5) /= Inside
                           then
                              Marched := Marched + 1;
                              Assert (Found, Where & ": marching crosses "
                                      & "between t =" & Image (Prev)
                                      & " and" & Image (TK)
                                      & ", the blob reports a miss");
                              Assert (Hit.T <= TK + 1.0E-9,
                                      Where & ": the first hit (t ="
                                      & Image (Hit.T) & ") is beyond "
                                      & "marching's first crossing (before"
                                      & Image (TK) & ")");
                              exit;
                           end if;
                           Prev := TK;
                        end;
                     end loop;
                  end if;
               end;
            end if;
         end;
      end loop;
      Assert (Hits > 1_000 and then Marched > 300,
              "too few hits:" & Hits'Image & Marched'Image);
      Check_Crossings (Obj, 923, 400, 1.5, "random blob");
      Check_Bounds (Obj, 924, 400, 1.5, "random blob");
   end Test_Many;

   procedure Test_Crowded (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  400 balls along x, 0.01 apart, each of radius 0.8: a ray along
      --  the axis passes all 400 (more than Max_Pieces_Per_Ray), about 160
      --  at any one point.  Compared with marching and bisection of the
      --  field.
      Parts : Component_Array (1 .. 400);
      Src   : Random_Source := Make (931);
   begin
      for I in Parts'Range loop
         Parts (I) := Make_Ball
           (P (-2.0 + 4.0 * LARGE_FLOAT (I - 1) / 399.0, 0.0, 0.0), 0.8,
            0.01);
      end loop;
      declare
         Obj : constant Object_Access := Create (Parts, 0.5);
         B   : Blob'Class renames Blob'Class (Obj.all);
      begin
         for I in 1 .. 40 loop
            declare
               R : Ray;
               X : LARGE_FLOAT;
               Hit : Hit_Record;
               Where : constant String := "ray" & I'Image;
               Lo, Hi : LARGE_FLOAT;
               Found : Boolean := False;
            begin
               if I = 1 then
                  R := Make_Ray (P (-5.0, 0.01, 0.0), V (1.0, 0.0, 0.0));
               elsif I = 2 then
                  R := Make_Ray (P (0.1, 5.0, 0.0), V (0.0, -1.0, 0.0));
               else
                  Uniform (Src, -1.0, 1.0, X);
                  R := Make_Ray (P (X, 4.0, 3.0),
                                 P (0.0, 0.0, 0.0) - P (X * 0.9, 4.0, 3.0));
               end if;
               Lo := 0.0;
               for K in 1 .. 4_000 loop
                  Hi := LARGE_FLOAT (K) * 0.002;
                  if B.Field (Point_At (R, Hi)) > 0.5 then
                     Found := True;
                     exit;
                  end if;
                  Lo := Hi;
               end loop;
               Assert (Found, Where & ": the test's ray misses");
               for K in 1 .. 60 loop
                  declare
                     M : constant LARGE_FLOAT := 0.5 * (Lo + Hi);
                  begin
                     if B.Field (Point_At (R, M)) > 0.5 then
                        Hi := M;
                     else
                        Lo := M;
                     end if;
                  end;
               end loop;
               Assert (Obj.Intersect (R, Ray_Epsilon, Infinity, Hit),
                       Where & ": a miss");
               Assert_Near (Hit.T, Lo, 1.0E-7, Where & ": t");
               if I <= 2 then
                  declare
                     List : constant Crossing_List := Crossings_Of (Obj, R);
                  begin
                     Assert (List.Count = 2, Where & ":" & List.Count'Image
                             & " crossings");
                  end;
               end if;
            end;
         end loop;
      end;
      --  300 balls at one centre overlap everywhere: beyond the array,
      --  an approximation (256 of the 300), but an answer.  All 300: (1 −
      --  d²)² = 0.5 / 3, d = 0.769; 256 of them: d = 0.747.
      declare
         Same : constant Component_Array (1 .. 300) :=
           [others => Make_Ball (Origin, 1.0, 0.01)];
         Obj  : constant Object_Access := Create (Same, 0.5);
         Hit  : Hit_Record;
      begin
         Assert (Obj.Intersect (Make_Ray (P (0.0, 0.0, 5.0),
                                          V (0.0, 0.0, -1.0)),
                                Ray_Epsilon, Infinity, Hit),
                 "300 balls at one place: a miss");
         Assert (Hit.T in 5.0 - 0.775 .. 5.0 - 0.74,
                 "300 balls at one place: t =" & Image (Hit.T));
      end;
   end Test_Crowded;

   procedure Test_CSG (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Drops : constant Object_Access :=
        Create ([Make_Ball (P (-0.5, 0.0, 0.0), 1.0, 1.0),
                 Make_Ball (P (0.5, 0.0, 0.0), 1.0, 1.0)], 0.5);
      Cut   : constant Object_Access :=
        CSG.Create (CSG.Difference,
                    [Drops, Boxes.Create (P (0.0, -5.0, -5.0),
                                          P (5.0, 5.0, 5.0))]);
      --  At x = -0.5 only the first ball reaches z (the second is sqrt
      --  (1 + z²) > 1 away): (1 − z²)² = ½, z = sqrt (1 − sqrt ½).
      Z     : constant LARGE_FLOAT := Sqrt (1.0 - Sqrt (0.5));
   begin
      Expect_Hit (Cut, Make_Ray (P (5.0, 0.0, 0.0), V (-1.0, 0.0, 0.0)),
                  5.0, P (0.0, 0.0, 0.0), N (1.0, 0.0, 0.0),
                  "the box's face, inside the blob");
      Expect_Miss (Cut, Make_Ray (P (0.5, 0.0, 5.0), V (0.0, 0.0, -1.0)),
                   "through the part cut away");
      Expect_Hit (Cut, Make_Ray (P (-0.5, 0.0, 5.0), V (0.0, 0.0, -1.0)),
                  5.0 - Z, P (-0.5, 0.0, Z), N (0.0, 0.0, 1.0),
                  "the blob's own surface", Tolerance => 1.0E-9);
      Assert (Cut.Contains (P (-0.5, 0.0, 0.0))
              and then not Cut.Contains (P (0.5, 0.0, 0.0)), "Contains");
      Check_Crossings (Cut, 941, 300, 1.5, "blob minus box");
   end Test_CSG;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Ball'Access,
                        "Blobs: one ball is the sphere of the predicted "
                        & "radius, with its normals");
      Register_Routine (T, Test_Capsule'Access,
                        "Blobs: one capsule is the capsule of the predicted "
                        & "radius");
      Register_Routine (T, Test_Many'Access,
                        "Blobs: 120 parts, 3000 rays: on the surface, "
                        & "against marching, normals, brute force");
      Register_Routine (T, Test_Crowded'Access,
                        "Blobs: more overlapping parts than the per-ray "
                        & "array holds");
      Register_Routine (T, Test_CSG'Access, "Blobs: a blob minus a box");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Objects.Blobs.Tests;
