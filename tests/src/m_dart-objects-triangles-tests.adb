with Ada.Numerics.Generic_Elementary_Functions;
with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;
with Shape_Checks;     use Shape_Checks;

package body M_Dart.Objects.Triangles.Tests is

   use AUnit.Test_Cases.Registration;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Objects.Triangles"));

   function Level (Q : Point3D) return LARGE_FLOAT is (GetZ (Q));
   function In_Triangle (Q : Point3D) return Boolean is
     (GetX (Q) >= -1.0E-9 and then GetY (Q) >= -1.0E-9
      and then GetX (Q) + GetY (Q) <= 1.0 + 1.0E-9);
   --  The triangle (0, 0, 0), (1, 0, 0), (0, 1, 0) of the plane z = 0.

   function Unit return Object_Access is
     (Create (P (0.0, 0.0, 0.0), P (1.0, 0.0, 0.0), P (0.0, 1.0, 0.0)));
   --  (P2 − P1) × (P3 − P1) = x × y = z: facing +z.

   procedure Test_Hits (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Tri  : constant Object_Access := Unit;
      Hit  : Hit_Record;
      Down : constant Ray :=
        Make_Ray (P (0.25, 0.25, 5.0), V (0.0, 0.0, -1.0));
   begin
      --  (0.25, 0.25, 0) = P1 + u (P2 − P1) + v (P3 − P1): u = v = 0.25.
      Expect_Hit (Tri, Down, 5.0, P (0.25, 0.25, 0.0), N (0.0, 0.0, 1.0),
                  "front");
      Hit := Hit_Of (Tri, Down, "front");
      Expect_UV (Hit, 0.25, 0.25, "front");
      Assert_Near (Hit.DPDU, V (1.0, 0.0, 0.0), 0.0, "dP/du = P2 − P1");
      Expect_Hit (Tri, Make_Ray (P (0.25, 0.25, -5.0), V (0.0, 0.0, 2.0)),
                  2.5, P (0.25, 0.25, 0.0), N (0.0, 0.0, 1.0), "from behind");
      Expect_Miss (Tri, Make_Ray (P (0.6, 0.6, 5.0), V (0.0, 0.0, -1.0)),
                   "beyond the hypotenuse (u + v = 1.2)");
      Expect_Miss (Tri, Make_Ray (P (-0.1, 0.5, 5.0), V (0.0, 0.0, -1.0)),
                   "left of it (u = -0.1)");
      Hit := Hit_Of (Tri, Make_Ray (P (0.5, 0.5, 5.0), V (0.0, 0.0, -1.0)),
                     "on the hypotenuse");
      Expect_UV (Hit, 0.5, 0.5, "on the hypotenuse");
      Expect_Miss (Tri, Make_Ray (P (-1.0, 0.2, 0.0), V (1.0, 0.0, 0.0)),
                   "in its plane (parallel)");
      Expect_Miss (Tri, Down, "T_Max = 5", T_Max => 5.0);
      --  The other winding: P1, P3, P2 faces −z, u belongs to (0, 1, 0)
      --  and v to (1, 0, 0): at (0.25, 0.5), (u, v) = (0.5, 0.25).
      declare
         Other : constant Object_Access :=
           Create (P (0.0, 0.0, 0.0), P (0.0, 1.0, 0.0), P (1.0, 0.0, 0.0));
      begin
         Hit := Hit_Of (Other, Make_Ray (P (0.25, 0.5, 5.0),
                                         V (0.0, 0.0, -1.0)), "clockwise");
         Assert_Near (Hit.Normal, N (0.0, 0.0, -1.0), 0.0,
                      "clockwise normal");
         Expect_UV (Hit, 0.5, 0.25, "clockwise");
         Assert_Near (Hit.DPDU, V (0.0, 1.0, 0.0), 0.0, "clockwise dP/du");
      end;
      --  (1, 0, 0), (0, 1, 0), (0, 0, 1): normal (−1, 1, 0) × (−1, 0, 1) =
      --  (1, 1, 1) over √3; from the origin along (1, 1, 1) at t = 1/3, the
      --  centroid, u = v = 1/3.
      declare
         Slanted : constant Object_Access :=
           Create (P (1.0, 0.0, 0.0), P (0.0, 1.0, 0.0), P (0.0, 0.0, 1.0));
         S3      : constant LARGE_FLOAT := 1.0 / Sqrt (3.0);
         Third   : constant LARGE_FLOAT := 1.0 / 3.0;
      begin
         Expect_Hit (Slanted, Make_Ray (P (0.0, 0.0, 0.0),
                                        V (1.0, 1.0, 1.0)), Third,
                     P (Third, Third, Third), N (S3, S3, S3), "slanted",
                     Tolerance => 1.0E-15);
         Hit := Hit_Of (Slanted, Make_Ray (P (0.0, 0.0, 0.0),
                                           V (1.0, 1.0, 1.0)), "slanted");
         Expect_UV (Hit, Third, Third, "slanted", 1.0E-15);
      end;
      Assert_Near (Tri.Bounds.Min, P (0.0, 0.0, 0.0), 0.0, "bounds min");
      Assert_Near (Tri.Bounds.Max, P (1.0, 1.0, 0.0), 0.0, "bounds max");
      Expect_Miss (Tri, Make_Ray (P (0.25, 0.25, 0.0), V (0.1, 0.2, 1.0)),
                   "leaving", T_Min => 1.0E-9);
      Assert (not Tri.Is_Closed and then Tri.Kind_Name = "triangle",
              "open, triangle");
   end Test_Hits;

   procedure Test_Far_Away (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  The unit triangle moved to (1E6, 1E6, 1E6), where coordinates
      --  are spaced 1.2E-10: double precision keeps t and (u, v) to 1E-9.
      Far : constant LARGE_FLOAT := 1.0E6;
      Tri : constant Object_Access :=
        Create (P (Far, Far, Far), P (Far + 1.0, Far, Far),
                P (Far, Far + 1.0, Far));
      Hit : Hit_Record;
   begin
      Hit := Hit_Of (Tri, Make_Ray (P (Far + 0.25, Far + 0.25, Far + 5.0),
                                    V (0.0, 0.0, -1.0)), "far away");
      Assert_Near (Hit.T, 5.0, 1.0E-9, "far away, t");
      Expect_UV (Hit, 0.25, 0.25, "far away", 1.0E-9);
      --  And seen from the origin, 1.7E6 away.
      Hit := Hit_Of (Tri, Make_Ray (P (0.0, 0.0, 0.0),
                                    V (Far + 0.25, Far + 0.25, Far)),
                     "from the origin");
      Assert_Near (Hit.T, 1.0, 1.0E-12, "from the origin, t");
      Expect_UV (Hit, 0.25, 0.25, "from the origin", 1.0E-9);
   end Test_Far_Away;

   procedure Test_Random (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Tri : constant Object_Access := Unit;
   begin
      Check_Bounds (Create (P (0.5, -1.0, 2.0), P (1.0, -2.0, 0.5),
                            P (-0.3, 0.4, 1.5)), 801, 3_000, 1.5,
                    "oblique triangle");
      Check_Surface (Tri, Level'Access, In_Triangle'Access, 802, 2_000, 1.0,
                     "triangle");
      Check_Instance (Tri, Level'Access, In_Triangle'Access, 803, 2_000,
                      "triangle");
      Check_Surface_Starts (Tri, 804, 1_000, 1.0, Flat, "triangle");
   end Test_Random;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Hits'Access,
                        "hits, edges, winding, (u, v), bounds");
      Register_Routine (T, Test_Far_Away'Access,
                        "double precision far from the origin");
      Register_Routine (T, Test_Random'Access,
                        "bounds, surface, instance: random rays");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Objects.Triangles.Tests;
