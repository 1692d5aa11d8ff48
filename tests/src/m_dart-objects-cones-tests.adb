with Ada.Numerics.Generic_Elementary_Functions;
with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;
with Shape_Checks;     use Shape_Checks;

package body M_Dart.Objects.Cones.Tests is

   use AUnit.Test_Cases.Registration;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Objects.Cones"));

   function Make
     (Base_Radius, Top_Radius : LARGE_FLOAT; Open : Boolean := False)
      return Object_Access is
     (Create (P (0.0, 0.0, 0.0), Base_Radius, P (0.0, 1.0, 0.0), Top_Radius,
              Open));
   --  Around the y axis from y = 0 to 1.

   function Rho (Q : Point3D) return LARGE_FLOAT is
     (Sqrt (GetX (Q) ** 2 + GetZ (Q) ** 2));

   function Slab (Q : Point3D) return LARGE_FLOAT is
     (abs (GetY (Q) - 0.5) - 0.5);

   --  The radius at height y is linear from the base radius to the top
   --  one; each function is 0 on that solid's surface, negative inside.
   function Cone_Function (Q : Point3D) return LARGE_FLOAT is
     (LARGE_FLOAT'Max (Rho (Q) - (1.0 - GetY (Q)), Slab (Q)));
   --  Radius 1 to 0.
   function Frustum_Function (Q : Point3D) return LARGE_FLOAT is
     (LARGE_FLOAT'Max (Rho (Q) - (1.0 - 0.5 * GetY (Q)), Slab (Q)));
   --  Radius 1 to 0.5.
   function Widening_Function (Q : Point3D) return LARGE_FLOAT is
     (LARGE_FLOAT'Max (Rho (Q) - (0.5 + 0.5 * GetY (Q)), Slab (Q)));
   --  Radius 0.5 to 1.
   function Inverted_Function (Q : Point3D) return LARGE_FLOAT is
     (LARGE_FLOAT'Max (Rho (Q) - GetY (Q), Slab (Q)));
   --  Radius 0 (the apex) to 1.
   function Open_Function (Q : Point3D) return LARGE_FLOAT is
     (Rho (Q) - (1.0 - 0.5 * GetY (Q)));
   function In_Height (Q : Point3D) return Boolean is
     (GetY (Q) in -1.0E-9 .. 1.0 + 1.0E-9);
   --  The open frustum of radius 1 to 0.5: its side only.

   procedure Test_Cone (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C    : constant Object_Access := Make (1.0, 0.0);
      Hit  : Hit_Record;
      S    : constant LARGE_FLOAT := Sqrt (0.5);
      List : Crossing_List;
   begin
      --  At y = 0.5 the radius is 0.5: down -z the side at z = 0.5,
      --  t = 4.5.  The gradient of ρ − (1 − y) is (x/ρ, 1, z/ρ) = (0, 1,
      --  1): normal (0, 1, 1)/√2.  u = ½, v = ½, dP/du = 2 pi (0.5, 0, 0).
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 4.5,
                  P (0.0, 0.5, 0.5), N (0.0, S, S), "side");
      Hit := Hit_Of (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)),
                     "side");
      Expect_UV (Hit, 0.5, 0.5, "side");
      Assert_Near (Hit.DPDU, V (Ada.Numerics.Pi, 0.0, 0.0), 1.0E-12,
                   "side dP/du");
      --  The base cap from below at (0.5, 0, 0): (0.75, 0.5).
      Hit := Hit_Of (C, Make_Ray (P (0.5, -5.0, 0.0), V (0.0, 1.0, 0.0)),
                     "base");
      Assert_Near (Hit.T, 5.0, 1.0E-12, "base, t");
      Assert_Near (Hit.Normal, N (0.0, -1.0, 0.0), 0.0, "base normal");
      Expect_UV (Hit, 0.75, 0.5, "base");
      --  Down the axis from y = 5: the apex (0, 1, 0) at t = 4, then out
      --  through the base at t = 5; up the axis: the base at 5, the apex
      --  at 6.
      Expect_Hit (C, Make_Ray (P (0.0, 5.0, 0.0), V (0.0, -1.0, 0.0)), 4.0,
                  P (0.0, 1.0, 0.0), N (0.0, 1.0, 0.0), "down the axis",
                  Tolerance => 1.0E-9);
      Expect_Crossings (C, Make_Ray (P (0.0, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                        [4.0, 5.0], "down the axis", 1.0E-9);
      Expect_Crossings (C, Make_Ray (P (0.0, -5.0, 0.0), V (0.0, 1.0, 0.0)),
                        [5.0, 6.0], "up the axis", 1.0E-9);
      --  Parallel to the axis at x = 0.25: the base at t = 5, the side at
      --  radius 0.25 = 1 − y, y = 0.75, t = 5.75.
      Expect_Crossings (C, Make_Ray (P (0.25, -5.0, 0.0), V (0.0, 1.0, 0.0)),
                        [5.0, 5.75], "parallel to the axis");
      --  From inside: the side at y = 0.5 along +x, (0.5, 0.5, 0).
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 0.0), V (1.0, 0.0, 0.0)), 0.5,
                  P (0.5, 0.5, 0.0), N (S, S, 0.0), "from inside");
      --  Tangent: the plane x = 0.5 cuts the cone in the hyperbola
      --  0.25 + z² = (1 − y)², which at y = 0.5 is the single point z = 0.
      Expect_Hit (C, Make_Ray (P (0.5, 0.5, 5.0), V (0.0, 0.0, -1.0)), 5.0,
                  P (0.5, 0.5, 0.0), N (S, S, 0.0), "tangent",
                  Tolerance => 1.0E-7);
      List := Crossings_Of (C, Make_Ray (P (0.5, 0.5, 5.0),
                                         V (0.0, 0.0, -1.0)));
      Assert (List.Count = 0, "a tangent ray crosses nothing, got"
              & List.Count'Image);
      Expect_Miss (C, Make_Ray (P (0.5 + 1.0E-9, 0.5, 5.0),
                                V (0.0, 0.0, -1.0)), "1E-9 outside");
      Expect_Miss (C, Make_Ray (P (0.0, 1.5, 5.0), V (0.0, 0.0, -1.0)),
                   "above the apex");
      Expect_Miss (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, 1.0)),
                   "pointing away");
      --  Interval: the side at 4.5 and 5.5.
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 5.5,
                  P (0.0, 0.5, -0.5), N (0.0, S, -S), "T_Min = 4.5",
                  T_Min => 4.5);
      Expect_Miss (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)),
                   "T_Max = 4.5", T_Max => 4.5);
      --  Starting on the side: outwards nothing, inwards the far side.
      Expect_Miss (C, Make_Ray (P (0.0, 0.5, 0.5), V (0.0, 1.0, 1.0)),
                   "leaving the side", T_Min => 1.0E-9);
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 0.5), V (0.0, 0.0, -1.0)), 1.0,
                  P (0.0, 0.5, -0.5), N (0.0, S, -S), "entering the side",
                  T_Min => 1.0E-9);
      Assert (C.Contains (P (0.0, 0.5, 0.4)), "inside");
      Assert (C.Contains (P (0.0, 0.99, 0.0)), "inside below the apex");
      Assert (not C.Contains (P (0.0, 0.5, 0.6)), "outside the side");
      Assert (not C.Contains (P (0.0, -0.1, 0.0)), "below");
      Assert (C.Kind_Name = "cone", "kind name");
   end Test_Cone;

   procedure Test_Frustums (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      F   : constant Object_Access := Make (1.0, 0.5);
      W   : constant Object_Access := Make (0.5, 1.0);
      Hit : Hit_Record;
      --  The gradients of ρ − (1 − y/2) and of ρ − (1/2 + y/2), at points
      --  of the xz direction e: (e, 1/2) and (e, −1/2), over √(5/4).
      A   : constant LARGE_FLOAT := 1.0 / Sqrt (1.25);
      B   : constant LARGE_FLOAT := 0.5 / Sqrt (1.25);
   begin
      --  Narrowing, radius 0.75 at y = 0.5: z = 0.75 at t = 4.25.
      Expect_Hit (F, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 4.25,
                  P (0.0, 0.5, 0.75), N (0.0, B, A), "narrowing side");
      --  Its top cap, radius 0.5, at (0.25, 1, 0): u = (0.25 / 0.5 + 1) / 2
      --  = 0.75, v = 0.5; dP/du = (2·0.5, 0, 0).
      Hit := Hit_Of (F, Make_Ray (P (0.25, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                     "narrowing top");
      Assert_Near (Hit.T, 4.0, 1.0E-12, "narrowing top, t");
      Assert_Near (Hit.Normal, N (0.0, 1.0, 0.0), 0.0, "narrowing top");
      Expect_UV (Hit, 0.75, 0.5, "narrowing top");
      Assert_Near (Hit.DPDU, V (1.0, 0.0, 0.0), 1.0E-12, "top dP/du");
      --  Past the top cap's rim: radius 0.6 at y = 1 is outside; the side
      --  at radius 0.6 = 1 − y/2, y = 0.8, t = 4.2.
      Expect_Hit (F, Make_Ray (P (0.6, 5.0, 0.0), V (0.0, -1.0, 0.0)), 4.2,
                  P (0.6, 0.8, 0.0), N (A, B, 0.0), "narrowing, past the rim");
      Expect_Crossings (F, Make_Ray (P (0.6, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                        [4.2, 5.0], "narrowing, side then base");
      --  Widening, radius 0.75 at y = 0.5: normal (0, −1/2, 1)/√(5/4).
      Expect_Hit (W, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 4.25,
                  P (0.0, 0.5, 0.75), N (0.0, -B, A), "widening side");
      --  From below at x = 0.9, beyond the base (radius 0.5): the underside
      --  at 0.9 = 0.5 + y/2, y = 0.8, t = 5.8, entering; out through the
      --  top cap at t = 6.
      Expect_Hit (W, Make_Ray (P (0.9, -5.0, 0.0), V (0.0, 1.0, 0.0)), 5.8,
                  P (0.9, 0.8, 0.0), N (A, -B, 0.0), "widening underside");
      Expect_Crossings (W, Make_Ray (P (0.9, -5.0, 0.0), V (0.0, 1.0, 0.0)),
                        [5.8, 6.0], "widening, side then top");
      --  Its top cap has radius 1: at (0.9, 1, 0), u = (0.9 + 1) / 2.
      Hit := Hit_Of (W, Make_Ray (P (0.9, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                     "widening top");
      Assert_Near (Hit.T, 4.0, 1.0E-12, "widening top, t");
      Expect_UV (Hit, 0.95, 0.5, "widening top");
      Assert (W.Contains (P (0.0, 0.9, 0.9)), "widening: inside near top");
      Assert (not W.Contains (P (0.0, 0.1, 0.6)), "widening: outside");
      --  Bounds: the boxes of the end disks.
      Assert_Near (W.Bounds.Min, P (-1.0, 0.0, -1.0), 1.0E-12, "W min");
      Assert_Near (W.Bounds.Max, P (1.0, 1.0, 1.0), 1.0E-12, "W max");
      declare
         --  Base (0, 0, 0) radius 1 to (1, 1, 0) radius 0.5: the axis
         --  (1, 1, 0)/√2; the base disk reaches √½ along x and y and 1
         --  along z, the top disk half as far around (1, 1, 0).
         Tilted : constant Object_Access :=
           Create (P (0.0, 0.0, 0.0), 1.0, P (1.0, 1.0, 0.0), 0.5, False);
         H      : constant LARGE_FLOAT := Sqrt (0.5);
         Pointed : constant Object_Access :=
           Create (P (0.0, 0.0, 0.0), 1.0, P (0.0, 0.0, 2.0), 0.0, False);
      begin
         Assert_Near (Tilted.Bounds.Min, P (-H, -H, -1.0), 1.0E-12,
                      "tilted min");
         Assert_Near (Tilted.Bounds.Max, P (1.0 + 0.5 * H, 1.0 + 0.5 * H,
                                            1.0), 1.0E-12, "tilted max");
         Assert_Near (Pointed.Bounds.Min, P (-1.0, -1.0, 0.0), 1.0E-12,
                      "pointed min");
         Assert_Near (Pointed.Bounds.Max, P (1.0, 1.0, 2.0), 1.0E-12,
                      "pointed max");
         --  Along -x at z = 1, where the radius is 0.5: x = 0.5 at t = 4.5.
         --  The radius falls by 1 over a height of 2: the gradient of
         --  ρ − (1 − z/2) is (x/ρ, 0, 1/2), normal (1, 0, 1/2)/√(5/4).
         Expect_Hit (Pointed, Make_Ray (P (5.0, 0.0, 1.0),
                                        V (-1.0, 0.0, 0.0)), 4.5,
                     P (0.5, 0.0, 1.0), N (A, 0.0, B), "pointed along z");
      end;
   end Test_Frustums;

   procedure Test_Inverted (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  Base radius 0: the apex at the origin, radius 1 at y = 1.
      C    : constant Object_Access := Make (0.0, 1.0);
      S    : constant LARGE_FLOAT := Sqrt (0.5);
      Hit  : Hit_Record;
   begin
      --  Radius y at height y: the side at z = 0.5 for y = 0.5; the
      --  gradient of ρ − y is (x/ρ, −1, z/ρ).  v is the height from Base.
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 4.5,
                  P (0.0, 0.5, 0.5), N (0.0, -S, S), "inverted side");
      Hit := Hit_Of (C, Make_Ray (P (0.0, 0.25, 5.0), V (0.0, 0.0, -1.0)),
                     "inverted, low");
      Assert_Near (Hit.T, 4.75, 1.0E-12, "inverted, low, t");
      Assert_Near (GetY (Hit.UV), 0.25, 1.0E-12, "inverted, v from Base");
      Expect_Hit (C, Make_Ray (P (0.5, 5.0, 0.0), V (0.0, -1.0, 0.0)), 4.0,
                  P (0.5, 1.0, 0.0), N (0.0, 1.0, 0.0), "inverted top cap");
      --  Up the axis: the apex at t = 5, out through the top at 6.
      Expect_Crossings (C, Make_Ray (P (0.0, -5.0, 0.0), V (0.0, 1.0, 0.0)),
                        [5.0, 6.0], "inverted, up the axis", 1.0E-9);
      Assert_Near (C.Bounds.Min, P (-1.0, 0.0, -1.0), 1.0E-12,
                   "inverted min");
      Assert_Near (C.Bounds.Max, P (1.0, 1.0, 1.0), 1.0E-12, "inverted max");
      Assert (C.Contains (P (0.0, 0.5, 0.4)), "inverted: inside");
      Assert (not C.Contains (P (0.0, 0.2, 0.4)), "inverted: outside");
      Check_Surface (C, Inverted_Function'Access, null, 317, 2_000, 1.0,
                     "inverted cone");
      Check_Crossings (C, 318, 2_000, 1.0, "inverted cone");
   end Test_Inverted;

   procedure Test_Open (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C : constant Object_Access := Make (1.0, 0.0, Open => True);
      S : constant LARGE_FLOAT := Sqrt (0.5);
   begin
      Assert (not C.Is_Closed, "an open cone is not closed");
      Assert (Make (1.0, 0.0).Is_Closed, "a capped cone is closed");
      --  Up at x = 0.25 through the open base: the side from inside at
      --  y = 0.75, t = 5.75, the normal outward by definition.
      Expect_Hit (C, Make_Ray (P (0.25, -5.0, 0.0), V (0.0, 1.0, 0.0)), 5.75,
                  P (0.25, 0.75, 0.0), N (S, S, 0.0), "through the base");
      Expect_Hit (C, Make_Ray (P (0.0, 0.5, 5.0), V (0.0, 0.0, -1.0)), 4.5,
                  P (0.0, 0.5, 0.5), N (0.0, S, S), "open side");
      --  ρ = sqrt (0.64 + 0.49) > 1: outside the base rim.
      Expect_Miss (C, Make_Ray (P (0.8, -5.0, 0.7), V (0.0, 1.0, 0.0)),
                   "outside the base rim, parallel");
   end Test_Open;

   procedure Test_Random (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C : constant Object_Access := Make (1.0, 0.0);
      F : constant Object_Access := Make (1.0, 0.5);
      W : constant Object_Access := Make (0.5, 1.0);
      O : constant Object_Access := Make (1.0, 0.5, Open => True);
   begin
      Check_Bounds (C, 301, 3_000, 1.0, "cone");
      Check_Bounds (Create (P (1.0, -1.0, 0.5), 0.7, P (-1.0, 2.0, 1.0), 0.2,
                            False), 302, 3_000, 2.0, "oblique frustum");
      Check_Bounds (Create (P (1.0, -1.0, 0.5), 0.2, P (-1.0, 2.0, 1.0), 0.9,
                            True), 303, 3_000, 2.0, "oblique open widening");
      Check_Surface (C, Cone_Function'Access, null, 304, 2_000, 1.0, "cone");
      Check_Surface (F, Frustum_Function'Access, null, 305, 2_000, 1.0,
                     "frustum");
      Check_Surface (W, Widening_Function'Access, null, 306, 2_000, 1.0,
                     "widening frustum");
      Check_Surface (O, Open_Function'Access, In_Height'Access, 307, 2_000,
                     1.0, "open frustum");
      Check_Instance (C, Cone_Function'Access, null, 308, 2_000, "cone");
      Check_Instance (W, Widening_Function'Access, null, 309, 2_000,
                      "widening frustum");
      Check_Instance (O, Open_Function'Access, In_Height'Access, 310, 2_000,
                      "open frustum");
      Check_Crossings (C, 311, 2_000, 1.0, "cone");
      Check_Crossings (F, 312, 2_000, 1.0, "frustum");
      Check_Crossings (W, 313, 2_000, 1.0, "widening frustum");
      Check_Surface_Starts (C, 314, 1_000, 1.0, Closed, "cone");
      Check_Surface_Starts (W, 315, 1_000, 1.0, Closed, "widening frustum");
      Check_Surface_Starts (O, 316, 1_000, 1.0, Open_Curved, "open frustum");
   end Test_Random;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Cone'Access,
                        "the cone: side, base, apex, axis, tangents");
      Register_Routine (T, Test_Frustums'Access,
                        "frustums narrowing and widening, bounds");
      Register_Routine (T, Test_Inverted'Access,
                        "base radius 0: the apex at Base");
      Register_Routine (T, Test_Open'Access, "open cones");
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

end M_Dart.Objects.Cones.Tests;
