with Ada.Exceptions;
with Ada.Strings.Fixed;
with AUnit.Test_Cases; use AUnit.Test_Cases;
with AUnit.Assertions;
with Test_Support;     use Test_Support;

package body M_Dart.Matrices.Tests is

   use AUnit.Test_Cases.Registration;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Matrices"));

   Exact : constant := 0.0;

   procedure Assert_Near
     (Actual, Expected : Matrix4; Tolerance : LARGE_FLOAT; Message : String)
   is
   begin
      AUnit.Assertions.Assert
        (Nearly_Equal (Actual, Expected, Tolerance),
         Message & ": expected " & Image (Expected) & ", got "
         & Image (Actual) & " (tolerance " & Image (Tolerance) & ")");
   end Assert_Near;

   --  The matrices worked by hand below.

   A : constant Matrix4 :=
     [[1.0,  2.0,  3.0,  4.0],
      [5.0,  6.0,  7.0,  8.0],
      [9.0,  10.0, 11.0, 12.0],
      [13.0, 14.0, 15.0, 16.0]];
   --  1 .. 16 row by row: singular (row 3 - row 2 = row 2 - row 1).

   B : constant Matrix4 :=
     [[1.0, 0.0, 2.0, 0.0],
      [0.0, 1.0, 0.0, 2.0],
      [3.0, 0.0, 1.0, 0.0],
      [0.0, 4.0, 0.0, 1.0]];
   --  Rows and columns 1, 3 and rows and columns 2, 4 do not mix: B is the
   --  blocks ((1, 2), (3, 1)) on {1, 3} and ((1, 2), (4, 1)) on {2, 4}.

   C : constant Matrix4 :=
     [[2.0, 0.0, 1.0, 3.0],
      [1.0, 1.0, 0.0, 2.0],
      [0.0, 3.0, 1.0, 1.0],
      [1.0, 0.0, 2.0, 1.0]];
   --  A general matrix of determinant -1 (worked in Test_Determinant).

   U : constant Matrix4 :=
     [[1.0, 2.0, 0.0, 0.0],
      [0.0, 1.0, 3.0, 0.0],
      [0.0, 0.0, 1.0, 4.0],
      [0.0, 0.0, 0.0, 1.0]];
   --  Unit upper triangular: U = I + N with N nilpotent.

   procedure Test_Sums (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Assert_Near
        (A + B,
         [[2.0,  2.0,  5.0,  4.0],
          [5.0,  7.0,  7.0,  10.0],
          [12.0, 10.0, 12.0, 12.0],
          [13.0, 18.0, 15.0, 17.0]], Exact, "A + B element by element");
      Assert_Near
        (A - B,
         [[0.0,  2.0,  1.0,  4.0],
          [5.0,  5.0,  7.0,  6.0],
          [6.0,  10.0, 10.0, 12.0],
          [13.0, 10.0, 15.0, 15.0]], Exact, "A - B element by element");
      Assert_Near
        (-B,
         [[-1.0, 0.0,  -2.0, 0.0],
          [0.0,  -1.0, 0.0,  -2.0],
          [-3.0, 0.0,  -1.0, 0.0],
          [0.0,  -4.0, 0.0,  -1.0]], Exact, "-B");
      Assert_Near
        (2.0 * B,
         [[2.0, 0.0, 4.0, 0.0],
          [0.0, 2.0, 0.0, 4.0],
          [6.0, 0.0, 2.0, 0.0],
          [0.0, 8.0, 0.0, 2.0]], Exact, "2 * B");
      Assert_Near
        (B * 0.5,
         [[0.5, 0.0, 1.0, 0.0],
          [0.0, 0.5, 0.0, 1.0],
          [1.5, 0.0, 0.5, 0.0],
          [0.0, 2.0, 0.0, 0.5]], Exact, "B * 0.5");
      Assert_Near (A - A, Zero, Exact, "A - A = 0");
   end Test_Sums;

   procedure Test_Product (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      --  Row r = (a1, a2, a3, a4) of A times B is
      --  (a1 + 3·a3, a2 + 4·a4, 2·a1 + a3, 2·a2 + a4):
      --  (1, 2, 3, 4)     -> (1 + 9, 2 + 16, 2 + 3, 4 + 4)
      --                    = (10, 18, 5, 8)
      --  (5, 6, 7, 8)     -> (5 + 21, 6 + 32, 10 + 7, 12 + 8)
      --                    = (26, 38, 17, 20)
      --  (9, 10, 11, 12)  -> (9 + 33, 10 + 48, 18 + 11, 20 + 12)
      --                    = (42, 58, 29, 32)
      --  (13, 14, 15, 16) -> (13 + 45, 14 + 64, 26 + 15, 28 + 16)
      --                    = (58, 78, 41, 44)
      Assert_Near
        (A * B,
         [[10.0, 18.0, 5.0,  8.0],
          [26.0, 38.0, 17.0, 20.0],
          [42.0, 58.0, 29.0, 32.0],
          [58.0, 78.0, 41.0, 44.0]], Exact, "A * B worked by hand");
      --  B * A: row 1 of B picks row 1 + 2 * row 3 of A, row 2 picks
      --  row 2 + 2 * row 4, row 3 picks 3 * row 1 + row 3, row 4 picks
      --  4 * row 2 + row 4.
      Assert_Near
        (B * A,
         [[19.0, 22.0, 25.0, 28.0],
          [31.0, 34.0, 37.0, 40.0],
          [12.0, 16.0, 20.0, 24.0],
          [33.0, 38.0, 43.0, 48.0]], Exact,
         "B * A worked by hand (differs from A * B)");
      Assert_Near (Identity * A, A, Exact, "I * A = A");
      Assert_Near (A * Identity, A, Exact, "A * I = A");
      Assert_Near (Zero * A, Zero, Exact, "0 * A = 0");
   end Test_Product;

   procedure Test_Transpose (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Assert_Near
        (Transpose (A),
         [[1.0, 5.0, 9.0,  13.0],
          [2.0, 6.0, 10.0, 14.0],
          [3.0, 7.0, 11.0, 15.0],
          [4.0, 8.0, 12.0, 16.0]], Exact, "transpose of 1 .. 16");
      Assert_Near (Transpose (Transpose (C)), C, Exact, "double transpose");
      --  (A·B)ᵀ = Bᵀ·Aᵀ, with A·B as worked in Test_Product.
      Assert_Near
        (Transpose (B) * Transpose (A),
         [[10.0, 26.0, 42.0, 58.0],
          [18.0, 38.0, 58.0, 78.0],
          [5.0,  17.0, 29.0, 41.0],
          [8.0,  20.0, 32.0, 44.0]], Exact, "Bᵀ·Aᵀ = (A·B)ᵀ");
      Assert_Near (Transpose (Identity), Identity, Exact, "Iᵀ = I");
   end Test_Transpose;

   procedure Test_Determinant (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Swap_12 : constant Matrix4 :=
        [[0.0, 1.0, 0.0, 0.0],
         [1.0, 0.0, 0.0, 0.0],
         [0.0, 0.0, 1.0, 0.0],
         [0.0, 0.0, 0.0, 1.0]];
      Diagonal : constant Matrix4 :=
        [[2.0, 0.0, 0.0, 0.0],
         [0.0, 3.0, 0.0, 0.0],
         [0.0, 0.0, 4.0, 0.0],
         [0.0, 0.0, 0.0, 5.0]];
   begin
      Assert_Near (Determinant (Identity), 1.0, Exact, "det I");
      Assert_Near (Determinant (Zero), 0.0, Exact, "det 0");
      Assert_Near (Determinant (Diagonal), 120.0, Exact,
                   "det diag (2, 3, 4, 5) = 2·3·4·5");
      Assert_Near (Determinant (Swap_12), -1.0, Exact,
                   "a row swap has det -1");
      Assert_Near (Determinant (U), 1.0, Exact,
                   "triangular: product of the diagonal");
      Assert_Near (Determinant (A), 0.0, Exact, "1 .. 16 is singular");
      --  B is block diagonal after the same permutation of rows and
      --  columns (no sign change): det ((1, 2), (3, 1)) = 1 - 6 = -5 and
      --  det ((1, 2), (4, 1)) = 1 - 8 = -7, so det B = (-5)·(-7) = 35.
      Assert_Near (Determinant (B), 35.0, Exact, "det B = 35");
      Assert_Near (Determinant (2.0 * B), 16.0 * 35.0, Exact,
                   "det (2B) = 2⁴ det B");
      Assert_Near (Determinant (Transpose (B)), 35.0, Exact, "det Bᵀ");
      --  C, expanded along column 2, whose only non-zero entries are
      --  C (2, 2) = 1 and C (3, 2) = 3:
      --  + 1 · det ((2, 1, 3), (0, 1, 1), (1, 2, 1))
      --      = 1 · (2·(1 - 2) - 1·(0 - 1) + 3·(0 - 1)) = -2 + 1 - 3 = -4
      --  - 3 · det ((2, 1, 3), (1, 0, 2), (1, 2, 1))
      --      = -3 · (2·(0 - 4) - 1·(1 - 2) + 3·(2 - 0)) = -3 · (-1) = 3
      --  det C = -4 + 3 = -1.
      Assert_Near (Determinant (C), -1.0, Exact, "det C = -1");
      Assert_Near (Determinant (Swap_12 * C), 1.0, Exact,
                   "swapping two rows of C flips the sign");
   end Test_Determinant;

   procedure Test_Inverse (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Tiny_Pivot : constant Matrix4 :=
        [[1.0, 0.0, 0.0, 0.0],
         [0.0, 1.0, 0.0, 0.0],
         [0.0, 0.0, 1.0, 0.0],
         [0.0, 0.0, 0.0, 2.0 ** (-43)]];
   begin
      Assert_Near (Inverse (Identity), Identity, Exact, "I⁻¹ = I");
      --  U = I + N with N³ ≠ 0 = N⁴, so U⁻¹ = I - N + N² - N³, where
      --  N (1, 2) = 2, N (2, 3) = 3, N (3, 4) = 4;
      --  N² (1, 3) = 2·3 = 6, N² (2, 4) = 3·4 = 12;  N³ (1, 4) = 2·3·4 = 24.
      Assert_Near
        (Inverse (U),
         [[1.0, -2.0, 6.0,  -24.0],
          [0.0, 1.0,  -3.0, 12.0],
          [0.0, 0.0,  1.0,  -4.0],
          [0.0, 0.0,  0.0,  1.0]], 1.0E-14, "U⁻¹ = I - N + N² - N³");
      --  B⁻¹ block by block, ((a, b), (c, d))⁻¹ = ((d, -b), (-c, a)) / det:
      --  ((1, 2), (3, 1))⁻¹ = ((1, -2), (-3, 1)) / -5
      --                     = ((-0.2, 0.4), (0.6, -0.2))  on {1, 3};
      --  ((1, 2), (4, 1))⁻¹ = ((1, -2), (-4, 1)) / -7
      --                     = ((-1/7, 2/7), (4/7, -1/7))  on {2, 4}.
      --  Gauss-Jordan must pivot here: B (3, 1) = 3 > B (1, 1) = 1.
      Assert_Near
        (Inverse (B),
         [[-0.2, 0.0,        0.4,        0.0],
          [0.0,  -1.0 / 7.0, 0.0,        2.0 / 7.0],
          [0.6,  0.0,        -0.2,       0.0],
          [0.0,  4.0 / 7.0,  0.0,        -1.0 / 7.0]], 1.0E-15,
         "B⁻¹ block by block");
      --  det C = -1, so C⁻¹ = -adj C is an integer matrix; check of one
      --  entry of C·C⁻¹: row 1 of C · column 1 of C⁻¹
      --  = 2·(-11) + 0·(-3) + 1·2 + 3·7 = -22 + 2 + 21 = 1.
      Assert_Near
        (Inverse (C),
         [[-11.0, 15.0, -5.0, 8.0],
          [-3.0,  4.0,  -1.0, 2.0],
          [2.0,   -3.0, 1.0,  -1.0],
          [7.0,   -9.0, 3.0,  -5.0]], 1.0E-13, "C⁻¹ worked by hand");
      Assert_Near (C * Inverse (C), Identity, 1.0E-13, "C·C⁻¹ = I");
      Assert_Near (Inverse (C) * C, Identity, 1.0E-13, "C⁻¹·C = I");
      Assert_Near (Inverse (Inverse (B)), B, 1.0E-14, "(B⁻¹)⁻¹ = B");
      --  A small but legitimate pivot (2⁻⁴³ ≈ 1.1E-13 of the largest
      --  element, above the threshold 1E-14) is inverted, not refused.
      Assert_Near (Inverse (Tiny_Pivot) (4, 4), 2.0 ** 43, Exact,
                   "1 / 2⁻⁴³");
      --  A tiny matrix is not singular: det (1E-90 · B) = 35E-360
      --  underflows to 0, but (1E-90 · B)⁻¹ = 1E90 · B⁻¹ is fine.
      Assert_Near
        (1.0E-90 * Inverse (1.0E-90 * B),
         [[-0.2, 0.0,        0.4,        0.0],
          [0.0,  -1.0 / 7.0, 0.0,        2.0 / 7.0],
          [0.6,  0.0,        -0.2,       0.0],
          [0.0,  4.0 / 7.0,  0.0,        -1.0 / 7.0]], 1.0E-15,
         "(1E-90 · B)⁻¹ = 1E90 · B⁻¹");
      Assert_Near (Inverse (2.0 ** 600 * C), 2.0 ** (-600) * Inverse (C),
                   Exact, "(2⁶⁰⁰ · C)⁻¹ = 2⁻⁶⁰⁰ · C⁻¹");
   end Test_Inverse;

   procedure Assert_Singular (M : Matrix4; Message : String) is
      Raised : Boolean := False;
   begin
      begin
         declare
            Result : constant Matrix4 := Inverse (M);
         begin
            Assert (False, Message & ": no exception, got " & Image (Result));
         end;
      exception
         when E : Singular_Matrix =>
            Raised := True;
            Assert (Ada.Strings.Fixed.Index
                      (Ada.Exceptions.Exception_Message (E), "no inverse")
                    > 0,
                    Message & ": unclear exception message """
                    & Ada.Exceptions.Exception_Message (E) & """");
      end;
      Assert (Raised, Message & ": Singular_Matrix expected");
   end Assert_Singular;

   procedure Test_Singular (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (1);
      Zero_Value : LARGE_FLOAT;
      Infinite, Not_A_Number : Matrix4 := Identity;
   begin
      --  0.0 drawn at run time (uniform in [0, 0)), so that 1 / 0 and 0 / 0
      --  are computed, not folded.
      Uniform (Source, 0.0, 0.0, Zero_Value);
      Infinite (2, 3) := 1.0 / Zero_Value;
      Not_A_Number (4, 1) := Zero_Value / Zero_Value;
      Assert_Singular (Infinite, "an infinite element");
      Assert_Singular (Not_A_Number, "a NaN element");
      Assert_Singular (A, "1 .. 16 (det 0)");
      Assert_Singular (2.0 ** (-600) * A, "2⁻⁶⁰⁰ · (1 .. 16)");
      Assert_Singular (Zero, "the zero matrix");
      Assert_Singular
        ([[1.0, 2.0, 3.0, 4.0],
          [0.0, 1.0, 0.0, 0.0],
          [1.0, 2.0, 3.0, 4.0],
          [0.0, 0.0, 0.0, 1.0]], "two equal rows");
      Assert_Singular
        ([[1.0, 0.0, 0.0, 0.0],
          [0.0, 1.0, 0.0, 0.0],
          [0.0, 0.0, 0.0, 0.0],
          [0.0, 0.0, 0.0, 1.0]], "scaling z by 0");
      --  det = 1E-15 is not 0, but the pivot is below the threshold.
      Assert_Singular
        ([[1.0, 0.0, 0.0, 0.0],
          [0.0, 1.0, 0.0, 0.0],
          [0.0, 0.0, 1.0, 0.0],
          [0.0, 0.0, 0.0, 1.0E-15]], "a pivot below the relative threshold");
      --  Row 3 = row 1 + row 2 in decimal, not quite in binary (0.1 + 0.2
      --  is not the double nearest 0.3): what is left of det is rounding
      --  noise, which the relative threshold must catch.
      Assert_Singular
        ([[0.1, 0.7, 0.3, 0.0],
          [0.2, 0.4, 0.6, 0.0],
          [0.3, 1.1, 0.9, 0.0],
          [0.0, 0.0, 0.0, 1.0]], "row 3 = row 1 + row 2");
   end Test_Singular;

   procedure Random_Matrix (Source : in out Random_Source; M : out Matrix4)
   is
   begin
      for I in Index loop
         for J in Index loop
            Uniform (Source, -1.0, 1.0, M (I, J));
         end loop;
      end loop;
   end Random_Matrix;

   procedure Test_Determinant_Of_Product (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (4_3_1);
      X, Y   : Matrix4;
   begin
      for I in 1 .. 3_000 loop
         Random_Matrix (Source, X);
         Random_Matrix (Source, Y);
         --  Elements in [-1, 1]: |det| <= 4² = 16 (Hadamard), and the
         --  rounding error of either side is far below 1E-12.
         Assert_Near (Determinant (X * Y), Determinant (X) * Determinant (Y),
                      1.0E-12,
                      "det (X·Y) = det X · det Y, sample" & I'Image);
         Assert_Near (Determinant (Transpose (X)), Determinant (X), 1.0E-14,
                      "det Xᵀ = det X, sample" & I'Image);
      end loop;
   end Test_Determinant_Of_Product;

   procedure Test_Inverse_Property (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (20_261_215);
      X      : Matrix4;
      Tested : Natural := 0;
   begin
      for I in 1 .. 3_000 loop
         Random_Matrix (Source, X);
         --  Keep the well-conditioned ones: with elements in [-1, 1] the
         --  elements of adj X are at most 3^(3/2) in size, so
         --  |det X| > 0.05 bounds the elements of X⁻¹ by about 100.
         if abs Determinant (X) > 0.05 then
            Tested := Tested + 1;
            declare
               Inv : constant Matrix4 := Inverse (X);
            begin
               Assert_Near (X * Inv, Identity, 1.0E-12,
                            "X·X⁻¹ = I, sample" & I'Image);
               Assert_Near (Inv * X, Identity, 1.0E-12,
                            "X⁻¹·X = I, sample" & I'Image);
            end;
         end if;
      end loop;
      Assert (Tested > 2_000, "too few samples tested:" & Tested'Image);
   end Test_Inverse_Property;

   procedure Test_Nearly_Equal_And_Image (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Off : Matrix4 := Identity;
   begin
      Off (2, 3) := 1.0E-10;
      Assert (Nearly_Equal (Identity, Off, 1.0E-9), "within 1E-9");
      Assert (not Nearly_Equal (Identity, Off, 1.0E-11), "not within 1E-11");
      Assert (Nearly_Equal (Identity, Identity, 0.0), "equal to itself");
      Assert_Near (Max_Abs (A - 2.0 * A), 16.0, Exact, "Max_Abs");
      Assert
        (Image (Identity) =
           "[( 1.0000000000000000E+00, 0.0000000000000000E+00,"
         & " 0.0000000000000000E+00, 0.0000000000000000E+00), "
         & "( 0.0000000000000000E+00, 1.0000000000000000E+00,"
         & " 0.0000000000000000E+00, 0.0000000000000000E+00), "
         & "( 0.0000000000000000E+00, 0.0000000000000000E+00,"
         & " 1.0000000000000000E+00, 0.0000000000000000E+00), "
         & "( 0.0000000000000000E+00, 0.0000000000000000E+00,"
         & " 0.0000000000000000E+00, 1.0000000000000000E+00)]",
         "Image (Identity) = " & Image (Identity));
   end Test_Nearly_Equal_And_Image;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Sums'Access, "+, -, scalar *");
      Register_Routine (T, Test_Product'Access, "matrix product by hand");
      Register_Routine (T, Test_Transpose'Access, "transpose");
      Register_Routine (T, Test_Determinant'Access, "determinants by hand");
      Register_Routine (T, Test_Inverse'Access, "inverses by hand");
      Register_Routine (T, Test_Singular'Access,
                        "singular matrices raise Singular_Matrix");
      Register_Routine (T, Test_Determinant_Of_Product'Access,
                        "det (X·Y) = det X · det Y over 3000 pairs");
      Register_Routine (T, Test_Inverse_Property'Access,
                        "X·X⁻¹ = I over random matrices");
      Register_Routine (T, Test_Nearly_Equal_And_Image'Access,
                        "Nearly_Equal, Max_Abs, Image");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Matrices.Tests;
