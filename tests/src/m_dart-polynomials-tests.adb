with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;

package body M_Dart.Polynomials.Tests is

   use AUnit.Test_Cases.Registration;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Polynomials"));

   Exact : constant := 0.0;

   procedure Check
     (A, B, C   : LARGE_FLOAT;
      Expected  : Root_Array;
      Count     : Natural;
      Tolerance : LARGE_FLOAT;
      Message   : String)
   is
      Roots  : Root_Array;
      Actual : Natural;
   begin
      Solve_Quadratic (A, B, C, Roots, Actual);
      Assert (Actual = Count, Message & ": expected" & Count'Image
              & " roots, got" & Actual'Image);
      for I in 1 .. Count loop
         Assert_Near (Roots (I), Expected (I),
                      Tolerance * LARGE_FLOAT'Max (1.0, abs Expected (I)),
                      Message & ", root" & I'Image);
      end loop;
      for I in Count + 1 .. Roots'Last loop
         Assert_Near (Roots (I), 0.0, Exact,
                      Message & ", unused entry" & I'Image);
      end loop;
   end Check;
   --  Solve A·t² + B·t + C = 0 and compare the first Count roots with
   --  Expected, to Tolerance relative to the root (absolute below 1).

   None : constant Root_Array := [others => 0.0];

   procedure Test_Two_Roots (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      --  (t - 1)(t - 2) = t² - 3t + 2.
      Check (1.0, -3.0, 2.0, [1.0, 2.0, 0.0, 0.0], 2, Exact, "t² - 3t + 2");
      --  2(t - 1)(t + 2) = 2t² + 2t - 4: ascending, the negative first.
      Check (2.0, 2.0, -4.0, [-2.0, 1.0, 0.0, 0.0], 2, Exact,
             "2t² + 2t - 4");
      --  -(t - 2)(t - 3) = -t² + 5t - 6: A < 0 still sorts ascending.
      Check (-1.0, 5.0, -6.0, [2.0, 3.0, 0.0, 0.0], 2, Exact,
             "-t² + 5t - 6");
      --  t² - 4t = t (t - 4): the root 0 comes out exactly.
      Check (1.0, -4.0, 0.0, [0.0, 4.0, 0.0, 0.0], 2, Exact, "t² - 4t");
      --  t² - 2 = 0 (B = 0): ±√2.
      Check (1.0, 0.0, -2.0,
             [-1.414_213_562_373_095_1, 1.414_213_562_373_095_1, 0.0, 0.0],
             2, 1.0E-15, "t² - 2");
      --  The unit sphere and the ray (0, 0, -5) + t (0, 0, 1):
      --  t² - 10t + 24 = (t - 4)(t - 6).
      Check (1.0, -10.0, 24.0, [4.0, 6.0, 0.0, 0.0], 2, Exact,
             "ray through the unit sphere");
   end Test_Two_Roots;

   procedure Test_Cancellation (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  t² - 1E8 t + 1 = 0: the roots are (1E8 ± √(1E16 - 4)) / 2, their
      --  product is 1 and their sum 1E8, so the large root is 1E8 - 1E-8 and
      --  the small one 1 / (1E8 - 1E-8) = 1E-8 (1 + 1E-16 + ...).  The
      --  textbook formula (1E8 - √(1E16 - 4)) / 2 subtracts two numbers
      --  equal to 16 digits and gets 7.45E-9 or 1.49E-8.
   begin
      Check (1.0, -1.0E8, 1.0, [1.0E-8, 1.0E8, 0.0, 0.0], 2, 1.0E-15,
             "t² - 1E8 t + 1, relative");
      Check (1.0, 1.0E8, 1.0, [-1.0E8, -1.0E-8, 0.0, 0.0], 2, 1.0E-15,
             "t² + 1E8 t + 1 (B > 0), relative");
      declare
         Roots : Root_Array;
         Count : Natural;
      begin
         Solve_Quadratic (1.0, -1.0E8, 1.0, Roots, Count);
         Assert (Count = 2, "two roots");
         Assert_Near (Roots (1) / 1.0E-8, 1.0, 1.0E-15,
                      "small root / 1E-8, to 1E-15 relative");
      end;
   end Test_Cancellation;

   procedure Test_Degenerate (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      --  D < 0: t² + 1 has no real root.
      Check (1.0, 0.0, 1.0, None, 0, Exact, "t² + 1");
      --  D = 4 - 4·1·2 = -4 < 0.
      Check (1.0, 2.0, 2.0, None, 0, Exact, "t² + 2t + 2");
      --  D = 1/4 - 4·(1/8) = -1/4: only just negative.
      Check (1.0, 0.5, 0.125, None, 0, Exact, "t² + t/2 + 1/8");
      --  D = 0: (t - 1)² has the double root 1, returned once.
      Check (1.0, -2.0, 1.0, [1.0, 0.0, 0.0, 0.0], 1, Exact, "(t - 1)²");
      --  D = 144 - 4·4·9 = 0: (2t + 3)², root -3/2.
      Check (4.0, 12.0, 9.0, [-1.5, 0.0, 0.0, 0.0], 1, Exact, "(2t + 3)²");
      --  A = 0: 2t - 4 = 0 is linear, t = 2.
      Check (0.0, 2.0, -4.0, [2.0, 0.0, 0.0, 0.0], 1, Exact, "2t - 4");
      Check (0.0, -4.0, 1.0, [0.25, 0.0, 0.0, 0.0], 1, Exact, "-4t + 1");
      --  A = B = 0: no equation left.
      Check (0.0, 0.0, 3.0, None, 0, Exact, "3 = 0");
      Check (0.0, 0.0, 0.0, None, 0, Exact, "0 = 0");
   end Test_Degenerate;

   procedure Test_Random_Roots (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (7_0_1);
      R1, R2, A : LARGE_FLOAT;
      Roots : Root_Array;
      Count : Natural;
   begin
      for I in 1 .. 5_000 loop
         Uniform (Source, -10.0, 10.0, R1);
         Uniform (Source, -10.0, 10.0, R2);
         Uniform (Source, 0.5, 2.0, A);
         if abs (R1 - R2) > 0.1 then
            --  A (t - R1)(t - R2): the roots are known by construction.
            --  Rounding of B and C moves a root by about
            --  eps · (|A| r² + |B r| + |C|) / |A (R1 - R2)| < 1E-12.
            Solve_Quadratic (A, -A * (R1 + R2), A * R1 * R2, Roots, Count);
            Assert (Count = 2, "two roots, sample" & I'Image);
            Assert_Near (Roots (1), LARGE_FLOAT'Min (R1, R2), 1.0E-11,
                         "smaller root, sample" & I'Image);
            Assert_Near (Roots (2), LARGE_FLOAT'Max (R1, R2), 1.0E-11,
                         "larger root, sample" & I'Image);
         end if;
      end loop;
   end Test_Random_Roots;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Two_Roots'Access, "two roots by hand");
      Register_Routine (T, Test_Cancellation'Access,
                        "no catastrophic cancellation");
      Register_Routine (T, Test_Degenerate'Access,
                        "D < 0, D = 0, A = 0, A = B = 0");
      Register_Routine (T, Test_Random_Roots'Access,
                        "roots of 5000 constructed quadratics");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Polynomials.Tests;
