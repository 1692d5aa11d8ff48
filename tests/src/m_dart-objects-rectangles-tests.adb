with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;
with Shape_Checks;     use Shape_Checks;

package body M_Dart.Objects.Rectangles.Tests is

   use AUnit.Test_Cases.Registration;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Objects.Rectangles"));

   function Level (Q : Point3D) return LARGE_FLOAT is (GetY (Q));
   function In_Square (Q : Point3D) return Boolean is
     (abs GetX (Q) <= 1.0 + 1.0E-9 and then abs GetZ (Q) <= 1.0 + 1.0E-9);
   --  The scene default: the square [-1, 1]² of the plane y = 0.

   function Square return Object_Access is
     (Create (P (-1.0, 0.0, -1.0), V (0.0, 0.0, 2.0), V (2.0, 0.0, 0.0)));
   --  Edge1 × Edge2 = (0, 0, 2) × (2, 0, 0) = (0, 4, 0): facing +y.

   procedure Test_Hits (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Sq  : constant Object_Access := Square;
      --  In the plane z = 0: Edge1 × Edge2 = (2, 0, 0) × (1, 1, 0) =
      --  (0, 0, 2), facing +z.  The point Corner + a·Edge1 + b·Edge2 has
      --  y = b and x = 2a + b.
      Pg  : constant Object_Access :=
        Create (P (0.0, 0.0, 0.0), V (2.0, 0.0, 0.0), V (1.0, 1.0, 0.0));
      Hit : Hit_Record;
   begin
      --  (0.5, 0, 0) = Corner + a (0, 0, 2) + b (2, 0, 0): a = (z + 1) / 2
      --  = 0.5, b = (x + 1) / 2 = 0.75.
      Expect_Hit (Sq, Make_Ray (P (0.5, 5.0, 0.0), V (0.0, -1.0, 0.0)), 5.0,
                  P (0.5, 0.0, 0.0), N (0.0, 1.0, 0.0), "square");
      Hit := Hit_Of (Sq, Make_Ray (P (0.5, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                     "square");
      Expect_UV (Hit, 0.5, 0.75, "square");
      Assert_Near (Hit.DPDU, V (0.0, 0.0, 2.0), 0.0, "dP/du = Edge1");
      Expect_Hit (Sq, Make_Ray (P (0.5, -5.0, 0.0), V (0.0, 1.0, 0.0)), 5.0,
                  P (0.5, 0.0, 0.0), N (0.0, 1.0, 0.0), "from below");
      Expect_Miss (Sq, Make_Ray (P (1.5, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                   "beside");
      --  The edge a = 1 and the corner a = b = 0 belong to it.
      Hit := Hit_Of (Sq, Make_Ray (P (0.0, 5.0, 1.0), V (0.0, -1.0, 0.0)),
                     "edge");
      Expect_UV (Hit, 1.0, 0.5, "edge");
      Hit := Hit_Of (Sq, Make_Ray (P (-1.0, 5.0, -1.0), V (0.0, -1.0, 0.0)),
                     "corner");
      Expect_UV (Hit, 0.0, 0.0, "corner");
      Expect_Miss (Sq, Make_Ray (P (0.0, 1.0, 0.0), V (1.0, 0.0, 0.0)),
                   "parallel");
      Expect_Miss (Sq, Make_Ray (P (0.5, 5.0, 0.0), V (0.0, -1.0, 0.0)),
                   "T_Max = 5", T_Max => 5.0);
      --  The parallelogram at y = 0.5: b = 0.5, a = (x − 0.5) / 2.
      Hit := Hit_Of (Pg, Make_Ray (P (2.4, 0.5, 5.0), V (0.0, 0.0, -1.0)),
                     "parallelogram");
      Assert_Near (Hit.Normal, N (0.0, 0.0, 1.0), 1.0E-15,
                   "parallelogram normal");
      Expect_UV (Hit, 0.95, 0.5, "parallelogram");
      Expect_Miss (Pg, Make_Ray (P (0.4, 0.5, 5.0), V (0.0, 0.0, -1.0)),
                   "left of the slanted edge (a = -0.05)");
      Expect_Miss (Pg, Make_Ray (P (3.1, 0.5, 5.0), V (0.0, 0.0, -1.0)),
                   "right of it (a = 1.3)");
      Assert_Near (Pg.Bounds.Min, P (0.0, 0.0, 0.0), 0.0, "bounds min");
      Assert_Near (Pg.Bounds.Max, P (3.0, 1.0, 0.0), 0.0, "bounds max");
      Assert_Near (Sq.Bounds.Min, P (-1.0, 0.0, -1.0), 0.0, "square min");
      Assert_Near (Sq.Bounds.Max, P (1.0, 0.0, 1.0), 0.0, "square max");
      Expect_Miss (Sq, Make_Ray (P (0.5, 0.0, 0.2), V (0.1, 1.0, 0.0)),
                   "leaving", T_Min => 1.0E-9);
      Assert (not Sq.Is_Closed and then Sq.Kind_Name = "rectangle",
              "open, rectangle");
   end Test_Hits;

   procedure Test_Random (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Sq : constant Object_Access := Square;
   begin
      Check_Bounds (Create (P (0.5, -1.0, 2.0), V (1.0, -2.0, 0.5),
                            V (0.3, 0.4, -1.5)), 701, 3_000, 1.5,
                    "oblique parallelogram");
      Check_Surface (Sq, Level'Access, In_Square'Access, 702, 2_000, 1.0,
                     "square");
      Check_Instance (Sq, Level'Access, In_Square'Access, 703, 2_000,
                      "square");
      Check_Surface_Starts (Sq, 704, 1_000, 1.0, Flat, "square");
   end Test_Random;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Hits'Access,
                        "hits, edges, (u, v), parallelograms, bounds");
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

end M_Dart.Objects.Rectangles.Tests;
