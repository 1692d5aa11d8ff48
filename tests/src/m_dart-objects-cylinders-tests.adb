with Ada.Numerics.Generic_Elementary_Functions;
with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;
with Shape_Checks;     use Shape_Checks;

package body M_Dart.Objects.Cylinders.Tests is

   use AUnit.Test_Cases.Registration;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Objects.Cylinders"));

   function Unit (Open : Boolean := False) return Object_Access is
     (Create (P (0.0, 0.0, 0.0), P (0.0, 1.0, 0.0), 1.0, Open));
   --  The scene default: radius 1 around the y axis from y = 0 to 1.

   function Solid_Function (Q : Point3D) return LARGE_FLOAT is
     (LARGE_FLOAT'Max (Sqrt (GetX (Q) ** 2 + GetZ (Q) ** 2) - 1.0,
                       abs (GetY (Q) - 0.5) - 0.5));
   --  0 on the capped unit cylinder, negative inside.
   function Tube_Function (Q : Point3D) return LARGE_FLOAT is
     (Sqrt (GetX (Q) ** 2 + GetZ (Q) ** 2) - 1.0);
   function In_Tube (Q : Point3D) return Boolean is
     (GetY (Q) in -1.0E-9 .. 1.0 + 1.0E-9);
   --  The open tube: the side only, 0 <= y <= 1.

   Pi2 : constant LARGE_FLOAT := 2.0 * Ada.Numerics.Pi;

   procedure Test_Side_And_Caps (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C   : constant Object_Access := Unit;
      Hit : Hit_Record;
   begin
      --  Down -z at y = 0.5: the side at z = 1, t = 4.  u = ½ + atan2 (x,
      --  z) / 2 pi = ½ + atan2 (0, 1) / 2 pi = ½; v = y = ½; dP/du =
      --  2 pi (z, 0, -x) = (2 pi, 0, 0).
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 4.0,
                  P (0.0, 0.5, 1.0), N (0.0, 0.0, 1.0), "side +z");
      Hit := Hit_Of (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)),
                     "side +z");
      Expect_UV (Hit, 0.5, 0.5, "side +z");
      Assert_Near (Hit.DPDU, V (Pi2, 0.0, 0.0), 1.0E-12, "side +z dP/du");
      --  Along -x at y = 0.25: (1, 0.25, 0), u = ½ + atan2 (1, 0) / 2 pi
      --  = ¾, v = ¼, dP/du = 2 pi (0, 0, -1).
      Hit := Hit_Of (C, Make_Ray (P (5.0, 0.25, 0.0), V (-1.0, 0.0, 0.0)),
                     "side +x");
      Assert_Near (Hit.T, 4.0, 1.0E-12, "side +x, t");
      Assert_Near (Hit.Normal, N (1.0, 0.0, 0.0), 1.0E-12, "side +x normal");
      Expect_UV (Hit, 0.75, 0.25, "side +x");
      Assert_Near (Hit.DPDU, V (0.0, 0.0, -Pi2), 1.0E-12, "side +x dP/du");
      --  The top cap from above at (0.5, 1, 0): (u, v) = ((x + 1) / 2,
      --  (z + 1) / 2) = (0.75, 0.5); dP/du = (2, 0, 0).
      Hit := Hit_Of (C, Make_Ray (P (0.5, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                     "top cap");
      Assert_Near (Hit.T, 4.0, 1.0E-12, "top cap, t");
      Assert_Near (Hit.Point, P (0.5, 1.0, 0.0), 1.0E-12, "top cap point");
      Assert_Near (Hit.Normal, N (0.0, 1.0, 0.0), 0.0, "top cap normal");
      Expect_UV (Hit, 0.75, 0.5, "top cap");
      Assert_Near (Hit.DPDU, V (2.0, 0.0, 0.0), 1.0E-12, "top cap dP/du");
      --  The base cap from below at (0, 0, 0.5): (0.5, 0.75).
      Hit := Hit_Of (C, Make_Ray (P (0.0, -3.0, 0.5), V (0.0, 1.0, 0.0)),
                     "base cap");
      Assert_Near (Hit.T, 3.0, 1.0E-12, "base cap, t");
      Assert_Near (Hit.Normal, N (0.0, -1.0, 0.0), 0.0, "base cap normal");
      Expect_UV (Hit, 0.5, 0.75, "base cap");
      --  From the inside: the side at t = 1, the top cap at t = 0.5, both
      --  with the outward normal.
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 0.0), V (1.0, 0.0, 0.0)), 1.0,
                  P (1.0, 0.5, 0.0), N (1.0, 0.0, 0.0), "inside to the side");
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 0.0), V (0.0, 2.0, 0.0)), 0.25,
                  P (0.0, 1.0, 0.0), N (0.0, 1.0, 0.0), "inside to the top");
      --  Along the axis direction at (0.3, ., 0.4), inside the tube: in
      --  through the base at t = 2, out through the top at t = 3.
      Expect_Hit (C, Make_Ray (P (0.3, -2.0, 0.4), V (0.0, 1.0, 0.0)), 2.0,
                  P (0.3, 0.0, 0.4), N (0.0, -1.0, 0.0), "along the axis");
      Expect_Crossings (C, Make_Ray (P (0.3, -2.0, 0.4), V (0.0, 1.0, 0.0)),
                        [2.0, 3.0], "along the axis");
      --  (3, 0.2, 0) + t (-2, 0.5, 0): x = 1 at t = 1 with y = 0.7 (in
      --  through the side), y = 1 at t = 1.6 with x = -0.2 (out through
      --  the top cap).
      Expect_Crossings (C, Make_Ray (P (3.0, 0.2, 0.0), V (-2.0, 0.5, 0.0)),
                        [1.0, 1.6], "side then cap");
      Expect_Hit (C, Make_Ray (P (3.0, 0.2, 0.0), V (-2.0, 0.5, 0.0)), 1.6,
                  P (-0.2, 1.0, 0.0), N (0.0, 1.0, 0.0), "side then cap",
                  T_Min => 1.2);
      --  The same line the other way, (-1.4, 1.3, 0) + t (1.2, -0.3, 0):
      --  in through the top cap at (-0.2, 1, 0), t = 1, out through the
      --  side at (1, 0.7, 0), t = 2.
      Expect_Hit (C, Make_Ray (P (-1.4, 1.3, 0.0), V (1.2, -0.3, 0.0)), 1.0,
                  P (-0.2, 1.0, 0.0), N (0.0, 1.0, 0.0), "cap then side");
      Expect_Crossings (C, Make_Ray (P (-1.4, 1.3, 0.0), V (1.2, -0.3, 0.0)),
                        [1.0, 2.0], "cap then side");
   end Test_Side_And_Caps;

   procedure Test_Misses_And_Tangents (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C    : constant Object_Access := Unit;
      List : Crossing_List;
      --  Inside by 1E-9 the line x = 1 - 1E-9 meets the circle at z = ±
      --  sqrt (1 - (1 - 1E-9)²) = ± sqrt (2E-9 - 1E-18).
      Z    : constant LARGE_FLOAT := Sqrt (2.0E-9 - 1.0E-18);
   begin
      Expect_Miss (C, Make_Ray (P (0.0, 1.5, 5.0), V (0.0, 0.0, -1.0)),
                   "above");
      Expect_Miss (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, 1.0)),
                   "pointing away");
      Expect_Miss (C, Make_Ray (P (1.5, -2.0, 0.0), V (0.0, 1.0, 0.0)),
                   "parallel to the axis, outside");
      --  Tangent: x = 1 touches the side at (1, 0.5, 0), t = 5.
      Expect_Hit (C, Make_Ray (P (1.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 5.0,
                  P (1.0, 0.5, 0.0), N (1.0, 0.0, 0.0), "tangent");
      List := Crossings_Of (C, Make_Ray (P (1.0, 0.5, 5.0),
                                         V (0.0, 0.0, -1.0)));
      Assert (List.Count = 0, "a tangent ray crosses nothing");
      Expect_Miss (C, Make_Ray (P (1.0 + 1.0E-9, 0.5, 5.0),
                                V (0.0, 0.0, -1.0)), "1E-9 outside");
      Expect_Crossings (C, Make_Ray (P (1.0 - 1.0E-9, 0.5, 5.0),
                                     V (0.0, 0.0, -1.0)),
                        [5.0 - Z, 5.0 + Z], "1E-9 inside", 1.0E-12);
      --  The open interval: the side at 4 and 6.
      Expect_Miss (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)),
                   "T_Max = 4", T_Max => 4.0);
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 6.0,
                  P (0.0, 0.5, -1.0), N (0.0, 0.0, -1.0), "T_Min = 4",
                  T_Min => 4.0);
      --  Rays starting on the surface: outwards from the side and from the
      --  top cap they meet nothing; inwards, the far side at t = 2.
      Expect_Miss (C, Make_Ray (P (1.0, 0.5, 0.0), V (1.0, 0.1, 0.2)),
                   "leaving the side", T_Min => 1.0E-9);
      Expect_Miss (C, Make_Ray (P (0.3, 1.0, 0.2), V (0.0, 1.0, 0.3)),
                   "leaving the top cap", T_Min => 1.0E-9);
      Expect_Hit (C, Make_Ray (P (1.0, 0.5, 0.0), V (-1.0, 0.0, 0.0)), 2.0,
                  P (-1.0, 0.5, 0.0), N (-1.0, 0.0, 0.0), "entering the side",
                  T_Min => 1.0E-9);
   end Test_Misses_And_Tangents;

   procedure Test_Open (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C : constant Object_Access := Unit (Open => True);
   begin
      Assert (not C.Is_Closed, "an open cylinder is not closed");
      Assert (Unit.Is_Closed, "a capped cylinder is closed");
      --  Along the axis inside the tube: through both openings.
      Expect_Miss (C, Make_Ray (P (0.3, -2.0, 0.4), V (0.0, 1.0, 0.0)),
                   "through the tube");
      --  From the inside the normal is still the outward one of the
      --  definition.
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 0.0), V (0.0, 0.0, 1.0)), 1.0,
                  P (0.0, 0.5, 1.0), N (0.0, 0.0, 1.0), "inside the tube");
      --  (0, 1.5, 0) + t (1, -1, 0): in through the top opening, the side
      --  at (1, 0.5, 0), t = 1.  Capped, the top cap first at t = 0.5.
      Expect_Hit (C, Make_Ray (P (0.0, 1.5, 0.0), V (1.0, -1.0, 0.0)), 1.0,
                  P (1.0, 0.5, 0.0), N (1.0, 0.0, 0.0), "through the opening");
      Expect_Hit (Unit, Make_Ray (P (0.0, 1.5, 0.0), V (1.0, -1.0, 0.0)), 0.5,
                  P (0.5, 1.0, 0.0), N (0.0, 1.0, 0.0), "capped: the cap");
      --  Through the tube's wall twice: z = 1 at t = 4, z = -1 at t = 6.
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 4.0,
                  P (0.0, 0.5, 1.0), N (0.0, 0.0, 1.0), "the near wall");
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 6.0,
                  P (0.0, 0.5, -1.0), N (0.0, 0.0, -1.0), "the far wall",
                  T_Min => 4.5);
      Expect_Miss (C, Make_Ray (P (0.0, 1.5, 5.0), V (0.0, 0.0, -1.0)),
                   "above the tube");
   end Test_Open;

   procedure Test_Placed (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  Radius 0.5 from (1, 2, 3) to (1, 2, 5): the axis is +z.  The frame
      --  (U, axis, V) turns y into z by the smallest rotation, about x:
      --  U = x, V = -y (x × z = -y, right-handed).
      C   : constant Object_Access :=
        Create (P (1.0, 2.0, 3.0), P (1.0, 2.0, 5.0), 0.5, False);
      Hit : Hit_Record;
      R2  : constant LARGE_FLOAT := Sqrt (0.5);
      Tilted : constant Object_Access :=
        Create (P (0.0, 0.0, 0.0), P (1.0, 1.0, 0.0), 1.0, False);
   begin
      --  The side at (1.5, 2, 4): along U, so u = ½ + atan2 (1, 0) / 2 pi =
      --  ¾, v = (4 - 3) / 2 = ½; dP/du = frame (2 pi (0, 0, -1)) =
      --  0.5·V·(-2 pi) = (0, pi, 0).
      Hit := Hit_Of (C, Make_Ray (P (10.0, 2.0, 4.0), V (-1.0, 0.0, 0.0)),
                     "placed side");
      Assert_Near (Hit.T, 8.5, 1.0E-12, "placed side, t");
      Assert_Near (Hit.Point, P (1.5, 2.0, 4.0), 1.0E-12, "placed side");
      Assert_Near (Hit.Normal, N (1.0, 0.0, 0.0), 1.0E-12, "placed normal");
      Expect_UV (Hit, 0.75, 0.5, "placed side");
      Assert_Near (Hit.DPDU, V (0.0, Ada.Numerics.Pi, 0.0), 1.0E-12,
                   "placed side dP/du");
      --  The top cap at z = 5, (1.2, 2.1): local x = 0.2 / 0.5 = 0.4,
      --  local z = (0.1 · -1) / 0.5 = -0.2: (u, v) = (0.7, 0.4).
      Hit := Hit_Of (C, Make_Ray (P (1.2, 2.1, 10.0), V (0.0, 0.0, -1.0)),
                     "placed top cap");
      Assert_Near (Hit.T, 5.0, 1.0E-12, "placed top cap, t");
      Assert_Near (Hit.Normal, N (0.0, 0.0, 1.0), 1.0E-12, "placed top");
      Expect_UV (Hit, 0.7, 0.4, "placed top cap");
      --  From y = 10 down: the side at y = 2.5, t = 7.5.
      Expect_Hit (C, Make_Ray (P (1.0, 10.0, 4.0), V (0.0, -1.0, 0.0)), 7.5,
                  P (1.0, 2.5, 4.0), N (0.0, 1.0, 0.0), "placed, from above");
      --  Bounds: the box of the end disks.
      Assert_Near (C.Bounds.Min, P (0.5, 1.5, 3.0), 1.0E-12, "placed min");
      Assert_Near (C.Bounds.Max, P (1.5, 2.5, 5.0), 1.0E-12, "placed max");
      Assert_Near (Unit.Bounds.Min, P (-1.0, 0.0, -1.0), 1.0E-12,
                   "unit min");
      Assert_Near (Unit.Bounds.Max, P (1.0, 1.0, 1.0), 1.0E-12, "unit max");
      --  Axis (1, 1, 0) / √2: each end disk reaches sqrt (1 - a_i²) = √½
      --  along x and y, 1 along z.
      Assert_Near (Tilted.Bounds.Min, P (-R2, -R2, -1.0), 1.0E-12,
                   "tilted min");
      Assert_Near (Tilted.Bounds.Max, P (1.0 + R2, 1.0 + R2, 1.0), 1.0E-12,
                   "tilted max");
      --  Contains.
      Assert (Unit.Contains (P (0.0, 0.5, 0.0)), "centre inside");
      Assert (Unit.Contains (P (0.9, 0.5, 0.0)), "near the side inside");
      Assert (not Unit.Contains (P (0.8, 0.5, 0.8)), "r² = 1.28 outside");
      Assert (not Unit.Contains (P (0.0, 1.5, 0.0)), "above outside");
      Assert (not Unit.Contains (P (0.0, -0.1, 0.0)), "below outside");
      Assert (C.Contains (P (1.0, 2.0, 4.9)), "placed: inside");
      Assert (not C.Contains (P (1.0, 2.6, 4.0)), "placed: outside");
      Assert (C.Kind_Name = "cylinder", "kind name");
   end Test_Placed;

   procedure Test_Random (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C    : constant Object_Access := Unit;
      Tube : constant Object_Access := Unit (Open => True);
   begin
      Check_Bounds (C, 201, 3_000, 1.0, "cylinder");
      Check_Bounds (Create (P (0.0, 0.0, 0.0), P (1.0, 1.0, 0.0), 1.0, False),
                    202, 3_000, 2.0, "tilted cylinder");
      Check_Bounds (Create (P (-1.0, 2.0, 0.5), P (1.0, -1.0, 3.0), 0.3,
                            True), 203, 3_000, 2.0, "open oblique cylinder");
      Check_Surface (C, Solid_Function'Access, null, 204, 2_000, 1.0,
                     "cylinder");
      Check_Surface (Tube, Tube_Function'Access, In_Tube'Access, 205, 2_000,
                     1.0, "open cylinder");
      Check_Instance (C, Solid_Function'Access, null, 206, 2_000,
                      "cylinder");
      Check_Instance (Tube, Tube_Function'Access, In_Tube'Access, 207, 2_000,
                      "open cylinder");
      Check_Crossings (C, 208, 2_000, 1.0, "cylinder");
      Check_Surface_Starts (C, 209, 1_000, 1.0, Closed, "cylinder");
      Check_Surface_Starts (Tube, 210, 1_000, 1.0, Open_Curved,
                            "open cylinder");
   end Test_Random;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Side_And_Caps'Access,
                        "side and caps, (u, v), along the axis");
      Register_Routine (T, Test_Misses_And_Tangents'Access,
                        "misses, tangents, interval, surface starts");
      Register_Routine (T, Test_Open'Access, "open cylinders");
      Register_Routine (T, Test_Placed'Access,
                        "placed cylinders, bounds, Contains");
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

end M_Dart.Objects.Cylinders.Tests;
