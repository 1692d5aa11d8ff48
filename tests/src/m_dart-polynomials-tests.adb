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

   ---------------------------
   -- Cubics and quartics   --
   ---------------------------

   type Value_Array is array (Positive range <>) of LARGE_FLOAT;

   function From_Roots (Lead : LARGE_FLOAT; Roots : Value_Array)
     return Polynomial
   is
      Result : Polynomial := [0 => Lead, others => 0.0];
   begin
      --  Multiply by (t − r) for each root: the coefficients are rounded
      --  once per product, which moves a simple root by a few eps times
      --  its condition number.
      for R of Roots loop
         for I in reverse 1 .. 4 loop
            Result (I) := Result (I - 1) - R * Result (I);
         end loop;
         Result (0) := -R * Result (0);
      end loop;
      return Result;
   end From_Roots;
   --  Lead · Π (t − Roots (i)), as coefficients by power.

   procedure Check_Roots
     (Actual : Root_Array; Count : Natural; Expected : Value_Array;
      Relative : LARGE_FLOAT; Message : String) is
   begin
      Assert (Count = Expected'Length, Message & ": expected"
              & Expected'Length'Image & " roots, got" & Count'Image);
      for I in Expected'Range loop
         Assert_Near (Actual (I - Expected'First + 1), Expected (I),
                      Relative * LARGE_FLOAT'Max (abs Expected (I), 1.0E-300),
                      Message & ", root" & I'Image);
      end loop;
      for I in Count + 1 .. Actual'Last loop
         Assert_Near (Actual (I), 0.0, Exact,
                      Message & ", unused entry" & I'Image);
      end loop;
   end Check_Roots;
   --  Each root to Relative of its own size.

   procedure Cubic
     (P : Polynomial; Expected : Value_Array; Relative : LARGE_FLOAT;
      Message : String)
   is
      Roots : Root_Array;
      Count : Natural;
   begin
      Solve_Cubic (P (3), P (2), P (1), P (0), Roots, Count);
      Check_Roots (Roots, Count, Expected, Relative, Message);
   end Cubic;

   procedure Quartic
     (P : Polynomial; Expected : Value_Array; Relative : LARGE_FLOAT;
      Message : String)
   is
      Roots : Root_Array;
      Count : Natural;
   begin
      Solve_Quartic (P (4), P (3), P (2), P (1), P (0), Roots, Count);
      Check_Roots (Roots, Count, Expected, Relative, Message);
   end Quartic;

   procedure Test_Cubic (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      --  (t − 1)(t − 2)(t − 3) = t³ − 6t² + 11t − 6.
      Cubic ([-6.0, 11.0, -6.0, 1.0, 0.0], [1.0, 2.0, 3.0], 1.0E-14,
             "(t - 1)(t - 2)(t - 3)");
      --  2 (t + 1)(t − ½)(t − 4) = 2t³ − 7t² − 5t + 4.
      Cubic ([4.0, -5.0, -7.0, 2.0, 0.0], [-1.0, 0.5, 4.0], 1.0E-14,
             "2 (t + 1)(t - 1/2)(t - 4)");
      --  t³ − 8: one real root, 2 (the others are −1 ± i√3).
      Cubic ([-8.0, 0.0, 0.0, 1.0, 0.0], [2.0], 1.0E-15, "t³ - 8");
      --  (t − 1)² (t + 2) = t³ − 3t + 2: the double root once.
      Cubic ([2.0, -3.0, 0.0, 1.0, 0.0], [-2.0, 1.0], 1.0E-8,
             "(t - 1)² (t + 2)");
      --  (t − 1)³: once, to about eps^(1/3).
      Cubic ([-1.0, 3.0, -3.0, 1.0, 0.0], [1.0], 1.0E-4, "(t - 1)³");
      --  t³: the triple root 0.
      Cubic ([0.0, 0.0, 0.0, 1.0, 0.0], [0.0], Exact, "t³");
      --  2t³ − 2t = 2t (t − 1)(t + 1).
      Cubic ([0.0, -2.0, 0.0, 2.0, 0.0], [-1.0, 0.0, 1.0], 1.0E-15,
             "2t³ - 2t");
      --  A = 0: the quadratic t² − 3t + 2.
      Cubic ([2.0, -3.0, 1.0, 0.0, 0.0], [1.0, 2.0], Exact, "A = 0");
      --  (t − 1E-3)(t − 1)(t − 1E3) = t³ − 1001.001 t² + 1001.001 t − 1:
      --  each root to 1E-12 of its size.
      Cubic (From_Roots (1.0, [1.0E-3, 1.0, 1.0E3]), [1.0E-3, 1.0, 1.0E3],
             1.0E-12, "roots 1E-3, 1, 1E3");
      Cubic (From_Roots (-3.0, [-1.0E4, 2.0E-5, 7.0]), [-1.0E4, 2.0E-5, 7.0],
             1.0E-11, "roots -1E4, 2E-5, 7, leading -3");
   end Test_Cubic;

   procedure Test_Quartic (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Roots    : Root_Array;
      Count    : Natural;
      Crossing : Root_Flags;
   begin
      --  (t − 1)(t − 2)(t − 3)(t − 4) = t⁴ − 10t³ + 35t² − 50t + 24.
      Quartic ([24.0, -50.0, 35.0, -10.0, 1.0], [1.0, 2.0, 3.0, 4.0],
               1.0E-13, "1, 2, 3, 4");
      --  The default torus along the x axis from -5: (t − 3.75)(t − 6.25)
      --  = u + 23.4375 and (t − 4.25)(t − 5.75) = u + 24.4375 with u =
      --  t² − 10t; their product is t⁴ − 20t³ + 147.875t² − 478.75t +
      --  572.75390625 (every number exact in binary).
      Quartic ([572.753_906_25, -478.75, 147.875, -20.0, 1.0],
               [3.75, 4.25, 5.75, 6.25], 1.0E-13, "the torus along x");
      --  (t − 1)² (t − 2)(t − 3) = t⁴ − 7t³ + 17t² − 17t + 6: the double
      --  root once, to about sqrt (eps).
      Quartic ([6.0, -17.0, 17.0, -7.0, 1.0], [1.0, 2.0, 3.0], 1.0E-7,
               "(t - 1)² (t - 2)(t - 3)");
      --  (t + 5)² (t − 7)² = (t² − 2t − 35)² = t⁴ − 4t³ − 66t² + 140t + 1225.
      Quartic ([1225.0, 140.0, -66.0, -4.0, 1.0], [-5.0, 7.0], 1.0E-7,
               "two double roots");
      --  A double root whose coefficients are rounded: (t − 0.1)² (t − 2)
      --  (t + 3).
      Quartic (From_Roots (1.0, [0.1, 0.1, 2.0, -3.0]), [-3.0, 0.1, 2.0],
               1.0E-7, "rounded double root 0.1");
      --  (t − 2)⁴: once, to about eps^(1/4).
      Quartic ([16.0, -32.0, 24.0, -8.0, 1.0], [2.0], 1.0E-3, "(t - 2)⁴");
      --  (t² + 1)(t − 1)(t + 3) = t⁴ + 2t³ − 2t² + 2t − 3.
      Quartic ([-3.0, 2.0, -2.0, 2.0, 1.0], [-3.0, 1.0], 1.0E-14,
               "two real, two complex");
      Quartic ([1.0, 0.0, 0.0, 0.0, 1.0], [1 .. 0 => 0.0], Exact, "t⁴ + 1");
      --  (t² + 1)(t² + 4).
      Quartic ([4.0, 0.0, 5.0, 0.0, 1.0], [1 .. 0 => 0.0], Exact,
               "(t² + 1)(t² + 4)");
      --  t⁴ − t² = t² (t − 1)(t + 1): 0 where it touches zero.
      Quartic ([0.0, 0.0, -1.0, 0.0, 1.0], [-1.0, 0.0, 1.0], 1.0E-15,
               "t⁴ - t²");
      Quartic ([0.0, 0.0, 0.0, 0.0, 5.0], [0.0], Exact, "5 t⁴");
      --  A = 0: the cubic (t − 1)(t − 2)(t − 3).
      Quartic ([-6.0, 11.0, -6.0, 1.0, 0.0], [1.0, 2.0, 3.0], 1.0E-14,
               "A = 0");
      --  Widely separated roots, each to 1E-11 of its size.
      Quartic (From_Roots (1.0, [1.0E-4, 1.0, 1.0E2, 1.0E4]),
               [1.0E-4, 1.0, 1.0E2, 1.0E4], 1.0E-11, "1E-4 .. 1E4");
      Quartic (From_Roots (2.0, [-1.0E6, 1.0E-6, 1.0E-3, 1.0]),
               [-1.0E6, 1.0E-6, 1.0E-3, 1.0], 1.0E-11, "-1E6 .. 1E-6");
      --  Roots_Between: only the roots in the open interval.
      Roots_Between ([24.0, -50.0, 35.0, -10.0, 1.0], 1.5, 3.5, Roots, Count,
                     Crossing);
      Check_Roots (Roots, Count, [2.0, 3.0], 1.0E-14, "roots in (1.5, 3.5)");
      Assert (Crossing (1) and then Crossing (2), "simple roots cross");
      Roots_Between ([24.0, -50.0, 35.0, -10.0, 1.0], 2.0, 4.0, Roots, Count,
                     Crossing);
      Check_Roots (Roots, Count, [3.0], 1.0E-14, "roots in (2, 4), open");
      --  (t − 1)² (t − 3) = t³ − 5t² + 7t − 3: 1 touches, 3 crosses.
      Roots_Between ([-3.0, 7.0, -5.0, 1.0, 0.0], 0.0, 5.0, Roots, Count,
                     Crossing);
      Check_Roots (Roots, Count, [1.0, 3.0], 1.0E-8, "touch and cross");
      Assert (not Crossing (1) and then Crossing (2),
              "the double root touches, the simple one crosses");
      --  t² − 1E-20 has the roots ±1E-10; when the constant is known only
      --  to 1E-18, the minimum at 0 is zero within that: one touch.
      Roots_Between ([-1.0E-20, 0.0, 1.0, 0.0, 0.0], -1.0, 1.0, Roots, Count,
                     Crossing);
      Check_Roots (Roots, Count, [-1.0E-10, 1.0E-10], 1.0E-14,
                   "exact t² - 1E-20");
      Roots_Between ([-1.0E-20, 0.0, 1.0, 0.0, 0.0], -1.0, 1.0, Roots, Count,
                     Crossing, Uncertainty => [1.0E-18, 0.0, 0.0, 0.0, 0.0]);
      Assert (Count = 1 and then not Crossing (1)
              and then abs Roots (1) < 1.0E-15,
              "uncertain t² - 1E-20: one touching root at 0, got"
              & Count'Image);
      Roots_Between ([3.0, 0.0, 0.0, 0.0, 0.0], -1.0, 1.0, Roots, Count,
                     Crossing);
      Assert (Count = 0, "a constant has no roots");
   end Test_Quartic;

   procedure Test_Random_Quartics (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (4_4);
      R      : Value_Array (1 .. 4);
      Lead   : LARGE_FLOAT;
      Sorted : Boolean;
   begin
      for I in 1 .. 3_000 loop
         --  Four roots in [-10, 10] at least 0.1 apart, sorted; the
         --  rounding of the coefficients moves each by less than
         --  eps · Σ |a_i| |r|^i / |p'(r)| <= about 1E-10 here.
         loop
            for J in R'Range loop
               Uniform (Source, -10.0, 10.0, R (J));
            end loop;
            for J in 2 .. 4 loop
               for K in reverse J .. 4 loop
                  if R (K - 1) > R (K) then
                     declare
                        Swap : constant LARGE_FLOAT := R (K);
                     begin
                        R (K) := R (K - 1);
                        R (K - 1) := Swap;
                     end;
                  end if;
               end loop;
            end loop;
            Sorted := (for all J in 2 .. 4 => R (J) - R (J - 1) > 0.1);
            exit when Sorted;
         end loop;
         Uniform (Source, 0.5, 2.0, Lead);
         if I mod 2 = 0 then
            Lead := -Lead;
         end if;
         Quartic (From_Roots (Lead, R), R, 1.0E-9,
                  "random quartic" & I'Image);
         Cubic (From_Roots (Lead, R (1 .. 3)), R (1 .. 3), 1.0E-10,
                "random cubic" & I'Image);
         --  With R (2) doubled: three distinct roots, the double once.
         Quartic (From_Roots (Lead, [R (1), R (2), R (2), R (4)]),
                  [R (1), R (2), R (4)], 1.0E-6,
                  "random quartic with a double root" & I'Image);
      end loop;
   end Test_Random_Quartics;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Two_Roots'Access, "two roots by hand");
      Register_Routine (T, Test_Cancellation'Access,
                        "no catastrophic cancellation");
      Register_Routine (T, Test_Degenerate'Access,
                        "D < 0, D = 0, A = 0, A = B = 0");
      Register_Routine (T, Test_Random_Roots'Access,
                        "roots of 5000 constructed quadratics");
      Register_Routine (T, Test_Cubic'Access,
                        "cubics from known roots: double, triple, wide");
      Register_Routine (T, Test_Quartic'Access,
                        "quartics from known roots, Roots_Between");
      Register_Routine (T, Test_Random_Quartics'Access,
                        "3000 random cubics and quartics, double roots");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Polynomials.Tests;
