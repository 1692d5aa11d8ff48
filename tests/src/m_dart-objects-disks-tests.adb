with Ada.Numerics.Generic_Elementary_Functions;
with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;
with Shape_Checks;     use Shape_Checks;

package body M_Dart.Objects.Disks.Tests is

   use AUnit.Test_Cases.Registration;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Objects.Disks"));

   Pi : constant LARGE_FLOAT := Ada.Numerics.Pi;

   function Level (Q : Point3D) return LARGE_FLOAT is (GetY (Q));
   function In_Annulus (Q : Point3D) return Boolean is
     (Sqrt (GetX (Q) ** 2 + GetZ (Q) ** 2) in 0.5 - 1.0E-9 .. 1.0 + 1.0E-9);
   --  The annulus of radii 0.5 and 1 around the y axis in y = 0.

   procedure Test_Hits (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Ring : constant Object_Access :=
        Create (P (0.0, 0.0, 0.0), V (0.0, 1.0, 0.0), 1.0, 0.5);
      Full : constant Object_Access :=
        Create (P (1.0, 2.0, 3.0), V (0.0, 0.0, 2.0), 2.0, 0.0);
      Hit  : Hit_Record;
   begin
      --  At (0.75, 0, 0): u = ½ + atan2 (0.75, 0) / 2 pi = ¾, v = (1 −
      --  0.75) / (1 − 0.5) = ½; in the frame (x, y, z) of the normal +y,
      --  dP/du = 2 pi (z U − x V) = (0, 0, −1.5 pi).
      Expect_Hit (Ring, Make_Ray (P (0.75, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                  5.0, P (0.75, 0.0, 0.0), N (0.0, 1.0, 0.0), "annulus");
      Hit := Hit_Of (Ring, Make_Ray (P (0.75, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                     "annulus");
      Expect_UV (Hit, 0.75, 0.5, "annulus");
      Assert_Near (Hit.DPDU, V (0.0, 0.0, -1.5 * Pi), 1.0E-12,
                   "annulus dP/du");
      Expect_Miss (Ring, Make_Ray (P (0.25, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                   "in the hole");
      Expect_Miss (Ring, Make_Ray (P (1.25, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                   "beyond the rim");
      --  Both rims belong to it: v = 0 on the outer, 1 on the inner.
      Hit := Hit_Of (Ring, Make_Ray (P (0.0, 5.0, -1.0), V (0.0, -1.0, 0.0)),
                     "outer rim");
      Assert_Near (GetY (Hit.UV), 0.0, 1.0E-12, "outer rim, v");
      Hit := Hit_Of (Ring, Make_Ray (P (0.0, 5.0, 0.5), V (0.0, -1.0, 0.0)),
                     "inner rim");
      Assert_Near (GetY (Hit.UV), 1.0, 1.0E-12, "inner rim, v");
      --  One-sided in geometry only: from below the normal stays +y.
      Expect_Hit (Ring, Make_Ray (P (0.0, -2.0, 0.75), V (0.0, 2.0, 0.0)),
                  1.0, P (0.0, 0.0, 0.75), N (0.0, 1.0, 0.0), "from below");
      Expect_Miss (Ring, Make_Ray (P (0.0, 1.0, 0.0), V (1.0, 0.0, 0.0)),
                   "parallel");
      Expect_Miss (Ring, Make_Ray (P (0.75, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                   "T_Max = 5", T_Max => 5.0);
      --  The full disk about (1, 2, 3) facing +z, radius 2.  Its frame
      --  turns y into z about x: U = x, V = −y.  The centre: u = ½ by
      --  convention, v = 1.
      Hit := Hit_Of (Full, Make_Ray (P (1.0, 2.0, 10.0), V (0.0, 0.0, -1.0)),
                     "centre");
      Assert_Near (Hit.T, 7.0, 1.0E-12, "centre, t");
      Assert_Near (Hit.Normal, N (0.0, 0.0, 1.0), 1.0E-12, "centre normal");
      Expect_UV (Hit, 0.5, 1.0, "centre");
      --  (2, 2, 3): local x = 1 along U, z = 0: u = ¾, v = (2 − 1) / 2.
      Hit := Hit_Of (Full, Make_Ray (P (2.0, 2.0, 10.0), V (0.0, 0.0, -1.0)),
                     "along U");
      Expect_UV (Hit, 0.75, 0.5, "along U");
      --  (1, 1, 3): local z = (0, −1, 0)·V = 1: u = ½ + atan2 (0, 1) / 2 pi.
      Hit := Hit_Of (Full, Make_Ray (P (1.0, 1.0, 10.0), V (0.0, 0.0, -1.0)),
                     "along V");
      Expect_UV (Hit, 0.5, 0.5, "along V");
      --  Leaving the surface: nothing.
      Expect_Miss (Ring, Make_Ray (P (0.75, 0.0, 0.0), V (0.3, 1.0, 0.0)),
                   "leaving", T_Min => 1.0E-9);
      Assert (not Ring.Is_Closed and then Ring.Kind_Name = "disk",
              "open, disk");
   end Test_Hits;

   procedure Test_Bounds (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Full   : constant Object_Access :=
        Create (P (1.0, 2.0, 3.0), V (0.0, 0.0, 2.0), 2.0, 0.0);
      --  Normal (1, 1, 0)/√2: the rim reaches 2 sqrt (1 − ½) = √2 along x
      --  and y and 2 along z.
      Tilted : constant Object_Access :=
        Create (P (0.0, 0.0, 0.0), V (1.0, 1.0, 0.0), 2.0, 1.0);
      S2     : constant LARGE_FLOAT := Sqrt (2.0);
   begin
      Assert_Near (Full.Bounds.Min, P (-1.0, 0.0, 3.0), 1.0E-12, "min");
      Assert_Near (Full.Bounds.Max, P (3.0, 4.0, 3.0), 1.0E-12, "max");
      Assert_Near (Tilted.Bounds.Min, P (-S2, -S2, -2.0), 1.0E-12,
                   "tilted min");
      Assert_Near (Tilted.Bounds.Max, P (S2, S2, 2.0), 1.0E-12, "tilted max");
   end Test_Bounds;

   procedure Test_Random (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Ring : constant Object_Access :=
        Create (P (0.0, 0.0, 0.0), V (0.0, 1.0, 0.0), 1.0, 0.5);
   begin
      Check_Bounds (Create (P (0.5, -1.0, 2.0), V (1.0, -2.0, 0.5), 1.5, 0.3),
                    601, 3_000, 1.5, "oblique annulus");
      Check_Surface (Ring, Level'Access, In_Annulus'Access, 602, 2_000, 1.0,
                     "annulus");
      Check_Instance (Ring, Level'Access, In_Annulus'Access, 603, 2_000,
                      "annulus");
      Check_Surface_Starts (Ring, 604, 1_000, 1.0, Flat, "annulus");
   end Test_Random;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Hits'Access, "hits, hole, rims, (u, v)");
      Register_Routine (T, Test_Bounds'Access, "exact bounds");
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

end M_Dart.Objects.Disks.Tests;
