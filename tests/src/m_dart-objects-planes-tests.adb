with Ada.Numerics.Generic_Elementary_Functions;
with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;
with Shape_Checks;     use Shape_Checks;

package body M_Dart.Objects.Planes.Tests is

   use AUnit.Test_Cases.Registration;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Objects.Planes"));

   Big : constant LARGE_FLOAT := LARGE_FLOAT'Last;

   function Level (Q : Point3D) return LARGE_FLOAT is (GetY (Q) - 1.0);
   --  The plane y = 1, growing along its normal +y.

   procedure Test_Hits (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Pl   : constant Object_Access := Create (V (0.0, 1.0, 0.0), 1.0);
      Hit  : Hit_Record;
      Down : constant Ray := Make_Ray (P (0.25, 5.0, 0.5), V (0.0, -1.0, 0.0));
      S    : constant LARGE_FLOAT := Sqrt (0.5);
      List : Crossing_List;
   begin
      --  y = 1 from above at t = 4; the tangents of the normal +y are x and
      --  z, so (u, v) = (x, z) mod 1 and dP/du = (1, 0, 0).
      Expect_Hit (Pl, Down, 4.0, P (0.25, 1.0, 0.5), N (0.0, 1.0, 0.0),
                  "from above");
      Hit := Hit_Of (Pl, Down, "from above");
      Expect_UV (Hit, 0.25, 0.5, "from above");
      Assert_Near (Hit.DPDU, V (1.0, 0.0, 0.0), 0.0, "dP/du");
      --  From below the normal is still +y, the half-space's outside.
      Expect_Hit (Pl, Make_Ray (P (0.25, -5.0, 0.5), V (0.0, 1.0, 0.0)), 6.0,
                  P (0.25, 1.0, 0.5), N (0.0, 1.0, 0.0), "from below");
      --  Modulo 1: x = 3.75 gives 0.75, z = -0.25 gives 0.75.
      Hit := Hit_Of (Pl, Make_Ray (P (3.75, 5.0, -0.25), V (0.0, -1.0, 0.0)),
                     "modulo 1");
      Expect_UV (Hit, 0.75, 0.75, "modulo 1");
      Expect_Miss (Pl, Make_Ray (P (0.0, 5.0, 0.0), V (1.0, 0.0, 0.0)),
                   "parallel");
      Expect_Miss (Pl, Make_Ray (P (0.0, 5.0, 0.0), V (0.0, 1.0, 0.0)),
                   "pointing away");
      Expect_Miss (Pl, Down, "T_Max = 4", T_Max => 4.0);
      Expect_Miss (Pl, Down, "T_Min = 4", T_Min => 4.0);
      --  The normal (0, 2, 0) with distance 2 is the same plane y = 1.
      Expect_Hit (Create (V (0.0, 2.0, 0.0), 2.0), Down, 4.0,
                  P (0.25, 1.0, 0.5), N (0.0, 1.0, 0.0), "normal of length 2");
      --  (1, 1, 0)·p = 2 is x + y = 2: from the origin along (1, 1, 0)
      --  at t = 1.
      Expect_Hit (Create (V (1.0, 1.0, 0.0), 2.0),
                  Make_Ray (P (0.0, 0.0, 0.0), V (1.0, 1.0, 0.0)), 1.0,
                  P (1.0, 1.0, 0.0), N (S, S, 0.0), "tilted");
      --  Starting on the plane, either way: nothing.
      Expect_Miss (Pl, Make_Ray (P (0.3, 1.0, 0.2), V (0.1, 1.0, 0.0)),
                   "leaving upwards", T_Min => 1.0E-9);
      Expect_Miss (Pl, Make_Ray (P (0.3, 1.0, 0.2), V (0.1, -1.0, 0.0)),
                   "leaving downwards", T_Min => 1.0E-9);
      --  The half-space behind the plane: y < 1.
      Assert (Pl.Is_Closed, "a plane is closed (a half-space)");
      Assert (Pl.Contains (P (0.0, 0.0, 0.0)), "below is inside");
      Assert (not Pl.Contains (P (0.0, 2.0, 0.0)), "above is outside");
      List := Crossings_Of (Pl, Down);
      Assert (List.Count = 1 and then Entering (List.Items (1), Down),
              "from above: one crossing, entering");
      List := Crossings_Of (Pl, Make_Ray (P (0.0, 0.0, 0.0),
                                          V (0.0, 1.0, 0.0)));
      Assert (List.Count = 1
              and then not Entering (List.Items (1),
                                     Make_Ray (P (0.0, 0.0, 0.0),
                                               V (0.0, 1.0, 0.0))),
              "from below: one crossing, leaving");
      Assert (Pl.Kind_Name = "plane", "kind name");
   end Test_Hits;

   procedure Test_Bounds (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Flat_Y : constant Object_Access := Create (V (0.0, 1.0, 0.0), 1.0);
      Flat_Z : constant Object_Access := Create (V (0.0, 0.0, -3.0), 6.0);
      Tilted : constant Object_Access := Create (V (1.0, 1.0, 0.0), 2.0);
   begin
      --  y = 1: flat along y, infinite along x and z.
      Assert_Near (Flat_Y.Bounds.Min, P (-Big, 1.0, -Big), 0.0, "y = 1 min");
      Assert_Near (Flat_Y.Bounds.Max, P (Big, 1.0, Big), 0.0, "y = 1 max");
      --  -3 z = 6 is z = -2.
      Assert_Near (Flat_Z.Bounds.Min, P (-Big, -Big, -2.0), 0.0, "z min");
      Assert_Near (Flat_Z.Bounds.Max, P (Big, Big, -2.0), 0.0, "z max");
      Assert_Near (Tilted.Bounds.Min, P (-Big, -Big, -Big), 0.0,
                   "tilted: everything");
      Assert_Near (Tilted.Bounds.Max, P (Big, Big, Big), 0.0,
                   "tilted: everything");
   end Test_Bounds;

   procedure Test_Random (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Pl : constant Object_Access := Create (V (0.0, 1.0, 0.0), 1.0);
   begin
      Check_Bounds (Pl, 501, 2_000, 2.0, "plane");
      Check_Surface (Pl, Level'Access, null, 502, 2_000, 2.0, "plane");
      Check_Instance (Pl, Level'Access, null, 503, 2_000, "plane");
      Check_Crossings (Pl, 504, 2_000, 2.0, "plane");
      Check_Surface_Starts (Pl, 505, 1_000, 2.0, Flat, "plane");
   end Test_Random;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Hits'Access,
                        "hits, (u, v), the half-space, surface starts");
      Register_Routine (T, Test_Bounds'Access, "flat and infinite bounds");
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

end M_Dart.Objects.Planes.Tests;
