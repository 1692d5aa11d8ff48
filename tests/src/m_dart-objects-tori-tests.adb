with Ada.Numerics.Generic_Elementary_Functions;
with AUnit.Test_Cases;      use AUnit.Test_Cases;
with M_Dart.Bounding_Boxes; use M_Dart.Bounding_Boxes;
with Test_Support;          use Test_Support;
with Shape_Checks;          use Shape_Checks;

package body M_Dart.Objects.Tori.Tests is

   use AUnit.Test_Cases.Registration;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Objects.Tori"));

   Pi2 : constant LARGE_FLOAT := 2.0 * Ada.Numerics.Pi;

   function Ring return Object_Access is (Create (1.0, 0.25));
   --  The scene default: major radius 1, minor 0.25.

   function Distance_Function (Q : Point3D) return LARGE_FLOAT is
     (Sqrt ((Sqrt (GetX (Q) ** 2 + GetZ (Q) ** 2) - 1.0) ** 2
            + GetY (Q) ** 2) - 0.25);
   --  The signed distance from the default torus: from the core circle
   --  of radius 1, minus the tube radius.

   procedure Test_Known_Points (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C   : constant Object_Access := Ring;
      Hit : Hit_Record;
      X   : constant Ray := Make_Ray (P (-5.0, 0.0, 0.0), V (1.0, 0.0, 0.0));
      H   : constant LARGE_FLOAT := 1.25 * Sqrt (0.5);
   begin
      --  Along the x axis: the tube around (-1, 0, 0) from x = -1.25 to
      --  -0.75, the one around (1, 0, 0) from 0.75 to 1.25.
      Expect_Crossings (C, X, [3.75, 4.25, 5.75, 6.25], "along x", 1.0E-12);
      --  At (-1.25, 0, 0): u = ½ + atan2 (-1.25, 0) / 2 pi = ¼; the angle
      --  around the tube atan2 (y, ρ − R) = atan2 (0, 0.25) = 0: v = 0;
      --  dP/du = 2 pi (z, 0, -x) = (0, 0, 2.5 pi).
      Expect_Hit (C, X, 3.75, P (-1.25, 0.0, 0.0), N (-1.0, 0.0, 0.0),
                  "outer equator");
      Hit := Hit_Of (C, X, "outer equator");
      Expect_UV (Hit, 0.25, 0.0, "outer equator");
      Assert_Near (Hit.DPDU, V (0.0, 0.0, 1.25 * Pi2), 1.0E-12,
                   "outer equator dP/du");
      --  At (-0.75, 0, 0), leaving the tube: normal (1, 0, 0), towards the
      --  axis; atan2 (0, -0.25) = pi: v = ½.
      Hit := Hit_Of (C, X, "inner equator", T_Min => 4.0);
      Assert_Near (Hit.T, 4.25, 1.0E-12, "inner equator, t");
      Assert_Near (Hit.Normal, N (1.0, 0.0, 0.0), 1.0E-12, "inner normal");
      Expect_UV (Hit, 0.25, 0.5, "inner equator");
      --  Straight down at (1, ., 0): the top of the tube (1, 0.25, 0),
      --  t = 4.75 / 2; u = ½ + atan2 (1, 0) / 2 pi = ¾, v = atan2 (0.25, 0)
      --  / 2 pi = ¼.
      Hit := Hit_Of (C, Make_Ray (P (1.0, 5.0, 0.0), V (0.0, -2.0, 0.0)),
                     "top");
      Assert_Near (Hit.T, 2.375, 1.0E-12, "top, t");
      Assert_Near (Hit.Point, P (1.0, 0.25, 0.0), 1.0E-12, "top point");
      Assert_Near (Hit.Normal, N (0.0, 1.0, 0.0), 1.0E-12, "top normal");
      Expect_UV (Hit, 0.75, 0.25, "top");
      --  The bottom, v = ¾.
      Hit := Hit_Of (C, Make_Ray (P (1.0, -5.0, 0.0), V (0.0, 1.0, 0.0)),
                     "bottom");
      Expect_UV (Hit, 0.75, 0.75, "bottom");
      --  From the centre of the hole along +z: (0, 0, 0.75) at t = 0.75,
      --  normal (0, 0, -1); u = ½, v = ½.
      Expect_Hit (C, Make_Ray (P (0.0, 0.0, 0.0), V (0.0, 0.0, 1.0)), 0.75,
                  P (0.0, 0.0, 0.75), N (0.0, 0.0, -1.0), "from the hole");
      --  At 45° between x and z on the outer equator: u = ½ + (pi/4) / 2 pi.
      Hit := Hit_Of (C, Make_Ray (P (5.0, 0.0, 5.0), V (-1.0, 0.0, -1.0)),
                     "45 degrees");
      Assert_Near (Hit.Point, P (H, 0.0, H), 1.0E-12, "45 degrees point");
      Assert_Near (Hit.Normal, N (Sqrt (0.5), 0.0, Sqrt (0.5)), 1.0E-12,
                   "45 degrees normal");
      Expect_UV (Hit, 0.625, 0.0, "45 degrees");
      Expect_Miss (C, Make_Ray (P (0.0, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                   "through the hole");
      Expect_Miss (C, Make_Ray (P (-5.0, 0.3, 0.0), V (1.0, 0.0, 0.0)),
                   "above");
      Expect_Miss (C, Make_Ray (P (-5.0, 0.0, 0.0), V (-1.0, 0.0, 0.0)),
                   "pointing away");
      --  The open interval: only the 2nd and 3rd crossings in (4, 6).
      Assert (Crossings_Of (C, X, 4.0, 6.0).Count = 2, "crossings in (4, 6)");
      Expect_Miss (C, X, "(4.3, 5.7): in the hole", T_Min => 4.3,
                   T_Max => 5.7);
      Expect_Miss (C, X, "T_Max = 3.75", T_Max => 3.75);
      --  Bounds, Contains, name.
      Assert_Near (C.Bounds.Min, P (-1.25, -0.25, -1.25), 0.0, "bounds min");
      Assert_Near (C.Bounds.Max, P (1.25, 0.25, 1.25), 0.0, "bounds max");
      Assert (C.Contains (P (1.0, 0.0, 0.0)), "the core circle is inside");
      Assert (C.Contains (P (0.0, 0.2, -1.0)), "inside near the top");
      Assert (not C.Contains (P (0.0, 0.0, 0.0)), "the hole is outside");
      Assert (not C.Contains (P (1.0, 0.3, 0.0)), "above the tube");
      Assert (not C.Contains (P (1.3, 0.0, 0.0)), "beyond the tube");
      Assert (C.Is_Closed and then C.Kind_Name = "torus", "closed, torus");
   end Test_Known_Points;

   procedure Test_Tangents (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C    : constant Object_Access := Ring;
      List : Crossing_List;
      --  At height y = 0.25 − 1E-6 the tube's section is the annulus
      --  (ρ − 1)² <= 0.25² − y² = 5E-7 − 1E-12, ρ = 1 ± D.
      D    : constant LARGE_FLOAT := Sqrt (5.0E-7 - 1.0E-12);
      --  The line x = 1.25 − 1E-9 in the plane y = 0 crosses the outer
      --  equator ρ = 1.25 at z = ± sqrt (1.25² − (1.25 − 1E-9)²).
      Z    : constant LARGE_FLOAT := Sqrt (1.25 ** 2 - (1.25 - 1.0E-9) ** 2);
   begin
      --  y = 0.25 touches the top circle at x = -1 and x = 1.
      Expect_Hit (C, Make_Ray (P (-5.0, 0.25, 0.0), V (1.0, 0.0, 0.0)), 4.0,
                  P (-1.0, 0.25, 0.0), N (0.0, 1.0, 0.0), "tangent on top",
                  Tolerance => 1.0E-7);
      List := Crossings_Of (C, Make_Ray (P (-5.0, 0.25, 0.0),
                                         V (1.0, 0.0, 0.0)));
      Assert (List.Count = 0, "the tangent on top crosses nothing, got"
              & List.Count'Image);
      Expect_Crossings
        (C, Make_Ray (P (-5.0, 0.25 - 1.0E-6, 0.0), V (1.0, 0.0, 0.0)),
         [4.0 - D, 4.0 + D, 6.0 - D, 6.0 + D], "1E-6 below the top",
         1.0E-9);
      Expect_Miss (C, Make_Ray (P (-5.0, 0.25 + 1.0E-6, 0.0),
                                V (1.0, 0.0, 0.0)), "1E-6 above the top");
      --  The outer silhouette: x = 1.25 touches at (1.25, 0, 0).
      Expect_Hit (C, Make_Ray (P (1.25, 0.0, -5.0), V (0.0, 0.0, 1.0)), 5.0,
                  P (1.25, 0.0, 0.0), N (1.0, 0.0, 0.0), "outer silhouette",
                  Tolerance => 1.0E-7);
      Expect_Crossings
        (C, Make_Ray (P (1.25 - 1.0E-9, 0.0, -5.0), V (0.0, 0.0, 1.0)),
         [5.0 - Z, 5.0 + Z], "1E-9 inside the silhouette", 1.0E-9);
      Expect_Miss (C, Make_Ray (P (1.25 + 1.0E-9, 0.0, -5.0),
                                V (0.0, 0.0, 1.0)),
                   "1E-9 outside the silhouette");
      --  The line x = 0.75 in the plane y = 0, where the torus is the
      --  annulus 0.75 <= ρ <= 1.25: ρ² = 0.5625 + z², so it enters at
      --  z = -1 (ρ = 1.25, t = 4; the tube's centre there is (0.6, 0, -0.8)
      --  and so is the normal), touches the inner equator from inside at
      --  z = 0 without leaving, and leaves at z = 1, t = 6.
      Expect_Hit (C, Make_Ray (P (0.75, 0.0, -5.0), V (0.0, 0.0, 1.0)), 4.0,
                  P (0.75, 0.0, -1.0), N (0.6, 0.0, -0.8),
                  "along the inner silhouette");
      Expect_Crossings (C, Make_Ray (P (0.75, 0.0, -5.0), V (0.0, 0.0, 1.0)),
                        [4.0, 6.0], "along the inner silhouette", 1.0E-12);
      --  Rays starting on the surface.
      Expect_Miss (C, Make_Ray (P (-1.25, 0.0, 0.0), V (-1.0, 0.3, 0.2)),
                   "leaving the outer equator", T_Min => 1.0E-9);
      Expect_Hit (C, Make_Ray (P (-1.25, 0.0, 0.0), V (1.0, 0.0, 0.0)), 0.5,
                  P (-0.75, 0.0, 0.0), N (1.0, 0.0, 0.0),
                  "entering at the outer equator", T_Min => 1.0E-9);
      --  Leaving the inner equator outwards, across the hole: the other
      --  side at (0.75, 0, 0) is a real hit.
      Expect_Hit (C, Make_Ray (P (-0.75, 0.0, 0.0), V (1.0, 0.0, 0.0)), 1.5,
                  P (0.75, 0.0, 0.0), N (-1.0, 0.0, 0.0),
                  "across the hole", T_Min => 1.0E-9);
      --  From the top of the tube, leaving upwards and sideways.
      Expect_Miss (C, Make_Ray (P (1.0, 0.25, 0.0), V (0.1, 1.0, 0.3)),
                   "leaving the top", T_Min => 1.0E-9);
      Expect_Miss (C, Make_Ray (P (-1.25, 0.0, 0.0), V (-1.0, 0.3, 0.2)),
                   "leaving the outer equator, T_Min = 0", T_Min => 0.0);
   end Test_Tangents;

   procedure Test_Spindle (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  Major 0.5, minor 1: (ρ − 0.5)² + y² = 1, a self-intersecting
      --  "apple".  In the plane y = 0: ρ = 1.5 only (ρ − 0.5 = −1 has no
      --  ρ >= 0); the quartic's other factor (ρ + 0.5)² + y² = 1 is the
      --  inner "lemon", ρ = 0.5 at y = 0, not part of the surface.  On the
      --  axis: y = ± sqrt (1 − 0.25).
      C : constant Object_Access := Create (0.5, 1.0);
      Y : constant LARGE_FLOAT := Sqrt (0.75);
   begin
      Expect_Crossings (C, Make_Ray (P (-5.0, 0.0, 0.0), V (1.0, 0.0, 0.0)),
                        [3.5, 6.5], "spindle along x");
      Expect_Hit (C, Make_Ray (P (0.0, 0.0, 0.0), V (1.0, 0.0, 0.0)), 1.5,
                  P (1.5, 0.0, 0.0), N (1.0, 0.0, 0.0), "spindle from inside");
      Expect_Hit (C, Make_Ray (P (0.0, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                  5.0 - Y, P (0.0, Y, 0.0), N (0.0, 1.0, 0.0),
                  "spindle, down the axis", Tolerance => 1.0E-12);
      Expect_Crossings (C, Make_Ray (P (0.0, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                        [5.0 - Y, 5.0 + Y], "spindle, down the axis");
      Assert (C.Contains (P (0.0, 0.0, 0.0)), "the centre is inside");
      Assert (not C.Contains (P (0.0, 0.9, 0.0)), "above the pole outside");
      Assert_Near (C.Bounds.Max, P (1.5, 1.0, 1.5), 0.0, "spindle bounds");
      Check_Crossings (C, 401, 1_000, 1.5, "spindle torus");
   end Test_Spindle;

   procedure March
     (R : Ray; T0, T1 : LARGE_FLOAT; Steps : Positive;
      Found : out Boolean; T_First : out LARGE_FLOAT)
   is
      --  Sample the signed distance along R and bisect the first interval
      --  where it changes sign, each end clearly away from zero.
      function G (T : LARGE_FLOAT) return LARGE_FLOAT is
        (Distance_Function (Point_At (R, T)));
      Step : constant LARGE_FLOAT := (T1 - T0) / LARGE_FLOAT (Steps);
      A, B, GA, GB, M : LARGE_FLOAT;
   begin
      Found := False;
      T_First := 0.0;
      A := T0;
      GA := G (A);
      for I in 1 .. Steps loop
         B := T0 + Step * LARGE_FLOAT (I);
         GB := G (B);
         if abs GA > 1.0E-12 and then abs GB > 1.0E-12
           and then (GA > 0.0) /= (GB > 0.0)
         then
            for J in 1 .. 80 loop
               M := 0.5 * (A + B);
               if (G (M) > 0.0) = (GA > 0.0) then
                  A := M;
               else
                  B := M;
               end if;
            end loop;
            Found := True;
            T_First := 0.5 * (A + B);
            return;
         end if;
         A := B;
         GA := GB;
      end loop;
   end March;

   procedure Test_Marching (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C       : constant Object_Access := Ring;
      Box     : constant Bounding_Box := C.Bounds;
      Source  : Random_Source := Make (402);
      R       : Ray;
      Hit     : Hit_Record;
      T0, T1, T_First, Scale : LARGE_FLOAT;
      Found, Solved : Boolean;
      Hits, Marched, Slivers : Natural := 0;
      Steps   : constant := 2_000;
   begin
      for I in 1 .. 3_000 loop
         R := Random_Ray (Source, Origin, 1.25);
         if I mod 3 = 0 then
            --  From 1E2 to 1E5 away: the solver must not lose accuracy
            --  with the distance of the origin.
            declare
               Exponent : LARGE_FLOAT;
            begin
               Uniform (Source, 2.0, 5.0, Exponent);
               R.Origin := To_Point (-R.Direction * (10.0 ** Exponent))
                 + To_Vector (R.Origin) * 0.1;
            end;
         end if;
         Solved := C.Intersect (R, Ray_Epsilon, Infinity, Hit);
         if Solved then
            Hits := Hits + 1;
            if abs Distance_Function (Hit.Point) > 1.0E-7 then
               Assert (False, "hit off the surface by "
                       & Image (Distance_Function (Hit.Point)) & " at "
                       & Image (Hit.Point));
            end if;
         end if;
         if M_Dart.Bounding_Boxes.Hit (Box, R, 0.0, Infinity, T0, T1) then
            March (R, T0, T1, Steps, Found, T_First);
            Scale := (T1 - T0) / LARGE_FLOAT (Steps);
            if Found then
               Marched := Marched + 1;
               if not Solved then
                  Assert (False, "a speckle: the marching finds the surface"
                          & " at t = " & Image (T_First) & " but Intersect"
                          & " misses, ray " & Image (R.Origin) & " + t "
                          & Image (R.Direction));
               elsif Hit.T > T_First + 1.0E-9 then
                  Assert (False, "Intersect gives t = " & Image (Hit.T)
                          & ", after the first crossing at "
                          & Image (T_First));
               elsif Hit.T < T_First - 1.0E-9 then
                  --  An earlier hit must be a sliver between two samples,
                  --  thinner than the marching step.
                  if Hit.T < T_First - Scale then
                     Assert (Distance_Function (Point_At (R, Hit.T - Scale))
                             > 0.0, "an earlier hit that is no sliver");
                  end if;
                  Slivers := Slivers + 1;
               end if;
            elsif Solved then
               Slivers := Slivers + 1;
            end if;
         end if;
      end loop;
      Assert (Hits > 500 and then Marched > 500,
              "too few hits:" & Hits'Image & Marched'Image);
      Assert (Slivers <= Hits / 50, "too many hits the marching cannot see:"
              & Slivers'Image & " of" & Hits'Image);
   end Test_Marching;

   procedure Test_Grazing (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  Rays tangent to the outer (convex) half of the surface, their
      --  origin 3 units back along the tangent and moved in by Depth along
      --  the normal: a line that dips below a convex surface crosses it
      --  near the tangent point, so it must hit there or earlier.
      C      : constant Object_Access := Ring;
      Source : Random_Source := Make (403);
      Theta, Phi, Depth, Scale : LARGE_FLOAT;
      Hit    : Hit_Record;
   begin
      for I in 1 .. 2_000 loop
         Uniform (Source, 0.0, Pi2, Theta);
         Uniform (Source, -0.45 * Ada.Numerics.Pi, 0.45 * Ada.Numerics.Pi,
                  Phi);
         Uniform (Source, -6.0, -1.0, Depth);
         Depth := 10.0 ** Depth;
         Uniform (Source, 0.5, 2.0, Scale);
         declare
            --  The point of longitude Theta and tube angle Phi (|Phi| < pi/2:
            --  the outer half), its normal, and a random tangent.
            Out_Dir : constant Vector3D :=
              V (Cos (Theta) * Cos (Phi), Sin (Phi), Sin (Theta) * Cos (Phi));
            S       : constant Point3D :=
              P (Cos (Theta), 0.0, Sin (Theta)) + Out_Dir * 0.25;
            W       : constant Vector3D := Random_Unit (Source);
            Tangent : constant Vector3D :=
              Normalize (W - Out_Dir * (W * Out_Dir));
            R       : constant Ray :=
              Make_Ray (S - Tangent * 3.0 - Out_Dir * Depth,
                        Tangent * Scale);
         begin
            if not C.Intersect (R, Ray_Epsilon, Infinity, Hit) then
               Assert (False, "a hole: the grazing ray " & Image (R.Origin)
                       & " + t " & Image (R.Direction) & " dips "
                       & Image (Depth) & " below " & Image (S)
                       & " and misses");
            elsif Hit.T * Scale > 3.0 + 1.0E-3 then
               Assert (False, "the grazing ray dipping " & Image (Depth)
                       & " below " & Image (S) & " hits only at "
                       & Image (Hit.Point));
            end if;
         end;
      end loop;
   end Test_Grazing;

   procedure Test_Random (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C : constant Object_Access := Ring;
   begin
      Check_Bounds (C, 404, 3_000, 1.25, "torus");
      Check_Bounds (Create (0.5, 1.0), 405, 2_000, 1.5, "spindle torus");
      Check_Surface (C, Distance_Function'Access, null, 406, 2_000, 1.25,
                     "torus");
      Check_Instance (C, Distance_Function'Access, null, 407, 2_000,
                      "torus");
      Check_Crossings (C, 408, 2_000, 1.25, "torus");
      Check_Surface_Starts (C, 409, 2_000, 1.25, Closed, "torus");
      --  Even from T_Min = 0 the origin's own root is the end of the
      --  interval, not a hit.
      Check_Surface_Starts (C, 410, 2_000, 1.25, Closed, "torus from 0",
                            T_Min => 0.0);
   end Test_Random;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Known_Points'Access,
                        "crossings, normals, (u, v) at known points");
      Register_Routine (T, Test_Tangents'Access,
                        "tangent and grazing rays, surface starts");
      Register_Routine (T, Test_Spindle'Access, "the spindle torus");
      Register_Routine (T, Test_Marching'Access,
                        "3000 rays, near and far, against dense ray marching");
      Register_Routine (T, Test_Grazing'Access,
                        "2000 rays grazing the silhouette: no holes");
      Register_Routine (T, Test_Random'Access,
                        "bounds, surface, instance, crossings: random rays");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Objects.Tori.Tests;
