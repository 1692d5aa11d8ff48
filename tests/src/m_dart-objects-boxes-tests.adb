with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;
with Shape_Checks;     use Shape_Checks;

package body M_Dart.Objects.Boxes.Tests is

   use AUnit.Test_Cases.Registration;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Objects.Boxes"));

   function Cube return Object_Access is
     (Create (P (-1.0, -1.0, -1.0), P (1.0, 1.0, 1.0)));
   --  The scene default, [-1, 1]³.

   function Cube_Function (Q : Point3D) return LARGE_FLOAT is
     (LARGE_FLOAT'Max (abs GetX (Q), LARGE_FLOAT'Max (abs GetY (Q),
                                                      abs GetZ (Q))) - 1.0);
   --  0 on the surface of [-1, 1]³, negative inside, growing outwards.

   procedure Test_Hits (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C   : constant Object_Access := Cube;
      B   : constant Object_Access := Create (P (1.0, 2.0, 3.0),
                                              P (2.0, 4.0, 7.0));
      Hit : Hit_Record;
   begin
      --  From z = 5 down the z axis at y = 0.5: the +z face at t = 4.  On
      --  the +z face u comes from x, v from y: ((0 + 1) / 2, (0.5 + 1) / 2);
      --  dP/du is the x extent, 2.
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 4.0,
                  P (0.0, 0.5, 1.0), N (0.0, 0.0, 1.0), "+z face");
      Hit := Hit_Of (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)),
                     "+z face");
      Expect_UV (Hit, 0.5, 0.75, "+z face");
      Assert_Near (Hit.DPDU, V (2.0, 0.0, 0.0), 0.0, "+z face dP/du");
      --  A direction of length 2 halves t.
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -2.0)), 2.0,
                  P (0.0, 0.5, 1.0), N (0.0, 0.0, 1.0),
                  "direction of length 2");
      --  From the centre along +x: the +x face from inside, outward normal;
      --  u from y, v from z, both 0.5; dP/du = (0, 2, 0).
      Hit := Hit_Of (C, Make_Ray (P (0.0, 0.0, 0.0), V (1.0, 0.0, 0.0)),
                     "from inside");
      Assert_Near (Hit.T, 1.0, 0.0, "from inside, t");
      Assert_Near (Hit.Geometric_Normal, N (1.0, 0.0, 0.0), 0.0,
                   "from inside, outward normal");
      Expect_UV (Hit, 0.5, 0.5, "from inside");
      Assert_Near (Hit.DPDU, V (0.0, 2.0, 0.0), 0.0, "+x face dP/du");
      --  The -y face from below at (0.5, -1, -0.5): u from x = 0.75, v from
      --  z = 0.25.
      Hit := Hit_Of (C, Make_Ray (P (0.5, -3.0, -0.5), V (0.0, 1.0, 0.0)),
                     "-y face");
      Assert_Near (Hit.T, 2.0, 0.0, "-y face, t");
      Assert_Near (Hit.Normal, N (0.0, -1.0, 0.0), 0.0, "-y face normal");
      Expect_UV (Hit, 0.75, 0.25, "-y face");
      --  The box [1, 2] x [2, 4] x [3, 7].  Down z at (1.5, 3): the +z face
      --  at z = 7, t = 3; u = (1.5 - 1) / 1, v = (3 - 2) / 2.
      Hit := Hit_Of (B, Make_Ray (P (1.5, 3.0, 10.0), V (0.0, 0.0, -1.0)),
                     "box +z");
      Assert_Near (Hit.T, 3.0, 0.0, "box +z, t");
      Expect_UV (Hit, 0.5, 0.5, "box +z");
      Assert_Near (Hit.DPDU, V (1.0, 0.0, 0.0), 0.0, "box +z dP/du");
      --  Down y at (1.25, ., 6): +y face at y = 4, t = 6; u from x: 0.25,
      --  v from z: (6 - 3) / 4 = 0.75.
      Hit := Hit_Of (B, Make_Ray (P (1.25, 10.0, 6.0), V (0.0, -1.0, 0.0)),
                     "box +y");
      Assert_Near (Hit.T, 6.0, 0.0, "box +y, t");
      Assert_Near (Hit.Normal, N (0.0, 1.0, 0.0), 0.0, "box +y normal");
      Expect_UV (Hit, 0.25, 0.75, "box +y");
      --  Along -x at (., 3, 4): +x face at x = 2, t = 3; u from y: 0.5, v
      --  from z: 0.25; dP/du = (0, 2, 0), the y extent.
      Hit := Hit_Of (B, Make_Ray (P (5.0, 3.0, 4.0), V (-1.0, 0.0, 0.0)),
                     "box +x");
      Assert_Near (Hit.T, 3.0, 0.0, "box +x, t");
      Expect_UV (Hit, 0.5, 0.25, "box +x");
      Assert_Near (Hit.DPDU, V (0.0, 2.0, 0.0), 0.0, "box +x dP/du");
      --  Oblique: (-3, -2, 0) + t (1, 1, 0) enters the x slab at t = 2 and
      --  the y slab at t = 1, so the box at t = 2 through -x, at (-1, 0, 0);
      --  it leaves the y slab at 3 and the x slab at 4: out through +y at
      --  (0, 1, 0).
      Expect_Hit (C, Make_Ray (P (-3.0, -2.0, 0.0), V (1.0, 1.0, 0.0)), 2.0,
                  P (-1.0, 0.0, 0.0), N (-1.0, 0.0, 0.0), "oblique");
      Expect_Crossings (C, Make_Ray (P (-3.0, -2.0, 0.0), V (1.0, 1.0, 0.0)),
                        [2.0, 3.0], "oblique");
      Expect_Hit (C, Make_Ray (P (-3.0, -2.0, 0.0), V (1.0, 1.0, 0.0)), 3.0,
                  P (0.0, 1.0, 0.0), N (0.0, 1.0, 0.0), "oblique, leaving",
                  T_Min => 2.5);
   end Test_Hits;

   procedure Test_Misses (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C    : constant Object_Access := Cube;
      List : Crossing_List;
   begin
      Expect_Miss (C, Make_Ray (P (0.0, 2.0, 5.0), V (0.0, 0.0, -1.0)),
                   "passes above");
      Expect_Miss (C, Make_Ray (P (0.0, 0.0, 5.0), V (0.0, 0.0, 1.0)),
                   "box behind the ray");
      Expect_Miss (C, Make_Ray (P (2.0, 0.0, 0.0), V (0.0, 1.0, 0.0)),
                   "parallel to the x slab, outside it");
      --  Grazing the top face 1E-12 above and below.
      Expect_Miss (C, Make_Ray (P (-5.0, 1.0 + 1.0E-12, 0.0),
                                V (1.0, 0.0, 0.0)), "1E-12 above the top");
      Expect_Hit (C, Make_Ray (P (-5.0, 1.0 - 1.0E-12, 0.0),
                               V (1.0, 0.0, 0.0)), 4.0,
                  P (-1.0, 1.0 - 1.0E-12, 0.0), N (-1.0, 0.0, 0.0),
                  "1E-12 below the top");
      --  (2, 0, 1) + t (-1, 1, 0) stays in the plane z = 1 and has x <= 1
      --  only for t >= 1, y <= 1 only for t <= 1: it touches the corner
      --  (1, 1, 1) at t = 1 and never enters.
      Expect_Hit (C, Make_Ray (P (2.0, 0.0, 1.0), V (-1.0, 1.0, 0.0)), 1.0,
                  P (1.0, 1.0, 1.0), N (1.0, 0.0, 0.0), "touching a corner");
      List := Crossings_Of (C, Make_Ray (P (2.0, 0.0, 1.0),
                                         V (-1.0, 1.0, 0.0)));
      Assert (List.Count = 0, "touching a corner crosses nothing, got"
              & List.Count'Image);
   end Test_Misses;

   procedure Test_Interval (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C    : constant Object_Access := Cube;
      R    : constant Ray := Make_Ray (P (0.0, 0.0, 5.0), V (0.0, 0.0, -1.0));
      List : Crossing_List;
   begin
      --  R meets the cube at t = 4 (entering) and t = 6 (leaving); the
      --  interval (T_Min, T_Max) is open.
      Expect_Miss (C, R, "T_Max = 4 excludes 4", T_Max => 4.0);
      Expect_Hit (C, R, 4.0, P (0.0, 0.0, 1.0), N (0.0, 0.0, 1.0),
                  "T_Max = 4.5", T_Max => 4.5);
      Expect_Hit (C, R, 6.0, P (0.0, 0.0, -1.0), N (0.0, 0.0, -1.0),
                  "T_Min = 4 excludes 4: the far face", T_Min => 4.0);
      Expect_Miss (C, R, "T_Min = 6", T_Min => 6.0);
      Expect_Miss (C, R, "(5, 5.5) inside the box", T_Min => 5.0,
                   T_Max => 5.5);
      List := Crossings_Of (C, R, T_Min => 4.5);
      Assert (List.Count = 1, "from 4.5: one crossing");
      Assert_Near (List.Items (1).T, 6.0, 0.0, "from 4.5: the far face");
      Assert (not Entering (List.Items (1), R), "from 4.5: leaving");
   end Test_Interval;

   procedure Test_Surface_Origins (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C : constant Object_Access := Cube;
   begin
      --  From the +x face outwards: no hit, even from T_Min = 0.
      Expect_Miss (C, Make_Ray (P (1.0, 0.2, 0.3), V (1.0, 0.5, 0.0)),
                   "leaving the +x face", T_Min => 0.0);
      Expect_Miss (C, Make_Ray (P (1.0, 0.2, 0.3), V (1.0, 0.5, 0.0)),
                   "leaving the +x face, T_Min = 1E-9", T_Min => 1.0E-9);
      --  Inwards: the -x face at t = 2.
      Expect_Hit (C, Make_Ray (P (1.0, 0.2, 0.3), V (-1.0, 0.0, 0.0)), 2.0,
                  P (-1.0, 0.2, 0.3), N (-1.0, 0.0, 0.0),
                  "entering at the +x face", T_Min => 1.0E-9);
   end Test_Surface_Origins;

   procedure Test_Solid (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      B   : constant Object_Access := Create (P (1.0, 2.0, 3.0),
                                              P (2.0, 4.0, 7.0));
      Hit : Hit_Record;
   begin
      Assert_Near (B.Bounds.Min, P (1.0, 2.0, 3.0), 0.0, "bounds min");
      Assert_Near (B.Bounds.Max, P (2.0, 4.0, 7.0), 0.0, "bounds max");
      Assert (B.Is_Closed, "a box is closed");
      Assert (B.Kind_Name = "box", "kind name");
      Assert (B.Contains (P (1.5, 3.0, 5.0)), "centre inside");
      Assert (B.Contains (P (1.999, 3.999, 6.999)), "near a corner inside");
      Assert (not B.Contains (P (0.5, 3.0, 5.0)), "left of it");
      Assert (not B.Contains (P (1.5, 4.5, 5.0)), "above it");
      Assert (not B.Contains (P (1.5, 3.0, 7.5)), "in front of it");
      --  Material and shadows reach the hit (Set_Object_Properties).
      B.Material := 3;
      B.Casts_Shadows := False;
      Hit := Hit_Of (B, Make_Ray (P (1.5, 3.0, 10.0), V (0.0, 0.0, -1.0)),
                     "material");
      Assert (Hit.Material = 3, "the box's material");
      Assert (not Hit.Casts_Shadows, "no shadows");
      Assert (not B.Occluded (Make_Ray (P (1.5, 3.0, 10.0),
                                        V (0.0, 0.0, -1.0)),
                              Ray_Epsilon, Infinity),
              "a box that casts no shadows occludes nothing");
   end Test_Solid;

   procedure Test_Random (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C : constant Object_Access := Cube;
   begin
      Check_Bounds (Create (P (1.0, 2.0, 3.0), P (2.0, 4.0, 7.0)), 101,
                    3_000, 4.0, "box");
      Check_Surface (C, Cube_Function'Access, null, 102, 2_000, 1.0, "cube");
      Check_Instance (C, Cube_Function'Access, null, 103, 2_000, "cube");
      Check_Crossings (C, 104, 2_000, 1.0, "cube");
      Check_Surface_Starts (C, 105, 1_000, 1.0, Closed, "cube");
   end Test_Random;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Hits'Access, "hits and (u, v) by hand");
      Register_Routine (T, Test_Misses'Access,
                        "misses, grazing and touching rays");
      Register_Routine (T, Test_Interval'Access, "the open t interval");
      Register_Routine (T, Test_Surface_Origins'Access,
                        "rays starting on the surface");
      Register_Routine (T, Test_Solid'Access,
                        "bounds, Contains, material, shadows");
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

end M_Dart.Objects.Boxes.Tests;
