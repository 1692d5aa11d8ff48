package body M_Dart.Matrices is

   function "+" (Left, Right : Matrix4) return Matrix4 is
     [for I in Index => [for J in Index => Left (I, J) + Right (I, J)]];

   function "-" (Left, Right : Matrix4) return Matrix4 is
     [for I in Index => [for J in Index => Left (I, J) - Right (I, J)]];

   function "-" (Right : Matrix4) return Matrix4 is
     [for I in Index => [for J in Index => -Right (I, J)]];

   function "*" (Left, Right : Matrix4) return Matrix4 is
      Result : Matrix4;
      Sum    : LARGE_FLOAT;
   begin
      for I in Index loop
         for J in Index loop
            Sum := 0.0;
            for K in Index loop
               Sum := Sum + Left (I, K) * Right (K, J);
            end loop;
            Result (I, J) := Sum;
         end loop;
      end loop;
      return Result;
   end "*";

   function "*" (Left : LARGE_FLOAT; Right : Matrix4) return Matrix4 is
     [for I in Index => [for J in Index => Left * Right (I, J)]];

   function "*" (Left : Matrix4; Right : LARGE_FLOAT) return Matrix4 is
     [for I in Index => [for J in Index => Left (I, J) * Right]];

   function Transpose (M : Matrix4) return Matrix4 is
     [for I in Index => [for J in Index => M (J, I)]];

   -----------------
   -- Determinant --
   -----------------

   function Determinant (M : Matrix4) return LARGE_FLOAT is
      --  Laplace's expansion along rows 1 and 2: the sum, over the six
      --  pairs of columns {a < b}, of the 2 x 2 minor of rows 1-2 in
      --  columns a, b times the complementary 2 x 2 minor of rows 3-4 in the
      --  other two columns, with the sign (-1) ** (1 + 2 + a + b).
      function Minor (Row, A, B : Index) return LARGE_FLOAT is
        (M (Row, A) * M (Row + 1, B) - M (Row, B) * M (Row + 1, A));

      S12 : constant LARGE_FLOAT := Minor (1, 1, 2);
      S13 : constant LARGE_FLOAT := Minor (1, 1, 3);
      S14 : constant LARGE_FLOAT := Minor (1, 1, 4);
      S23 : constant LARGE_FLOAT := Minor (1, 2, 3);
      S24 : constant LARGE_FLOAT := Minor (1, 2, 4);
      S34 : constant LARGE_FLOAT := Minor (1, 3, 4);

      C12 : constant LARGE_FLOAT := Minor (3, 1, 2);
      C13 : constant LARGE_FLOAT := Minor (3, 1, 3);
      C14 : constant LARGE_FLOAT := Minor (3, 1, 4);
      C23 : constant LARGE_FLOAT := Minor (3, 2, 3);
      C24 : constant LARGE_FLOAT := Minor (3, 2, 4);
      C34 : constant LARGE_FLOAT := Minor (3, 3, 4);
   begin
      return S12 * C34 - S13 * C24 + S14 * C23
           + S23 * C14 - S24 * C13 + S34 * C12;
   end Determinant;

   -------------
   -- Inverse --
   -------------

   function Inverse (M : Matrix4) return Matrix4 is

      procedure Fail (Reason : String) with No_Return;

      procedure Fail (Reason : String) is
      begin
         raise Singular_Matrix with
           "matrix has no inverse (" & Reason & "): " & Image (M);
      end Fail;

      A      : Matrix4 := M;         --  reduced to the identity ...
      Result : Matrix4 := Identity;  --  ... while this becomes M⁻¹
      Scale  : LARGE_FLOAT;
      Limit  : LARGE_FLOAT;
      Pivot_Row : Index;
      Pivot, Factor, Swap : LARGE_FLOAT;
   begin
      if not (for all E of M => E = E and then abs E <= LARGE_FLOAT'Last)
      then
         Fail ("an element is not finite");
      end if;

      Scale := Max_Abs (M);
      if Scale = 0.0 then
         Fail ("zero matrix");
      end if;
      Limit := Singular_Threshold * Scale;

      --  The exact test det = 0, on M scaled by a power of two so that its
      --  largest element is in [0.5, 1): the scaling is exact (it keeps
      --  an integer matrix's determinant exactly 0), and a tiny but
      --  invertible matrix (1E-90 · I) does not underflow to det 0.
      if Determinant
           ([for I in Index =>
               [for J in Index =>
                  LARGE_FLOAT'Scaling
                    (M (I, J), -LARGE_FLOAT'Exponent (Scale))]]) = 0.0
      then
         Fail ("determinant is 0");
      end if;

      for Col in Index loop
         --  Partial pivoting: the row at or below Col with the largest
         --  element in column Col.
         Pivot_Row := Col;
         for Row in Col + 1 .. Index'Last loop
            if abs A (Row, Col) > abs A (Pivot_Row, Col) then
               Pivot_Row := Row;
            end if;
         end loop;

         Pivot := A (Pivot_Row, Col);
         if not (abs Pivot > Limit) then   --  also true for a NaN pivot
            Fail ("pivot" & Image (Pivot) & " in column" & Col'Image
                  & " is below the threshold" & Image (Limit));
         end if;

         if Pivot_Row /= Col then
            for J in Index loop
               Swap := A (Col, J);
               A (Col, J) := A (Pivot_Row, J);
               A (Pivot_Row, J) := Swap;
               Swap := Result (Col, J);
               Result (Col, J) := Result (Pivot_Row, J);
               Result (Pivot_Row, J) := Swap;
            end loop;
         end if;

         for J in Index loop
            A (Col, J) := A (Col, J) / Pivot;
            Result (Col, J) := Result (Col, J) / Pivot;
         end loop;

         for Row in Index loop
            if Row /= Col then
               Factor := A (Row, Col);
               if Factor /= 0.0 then
                  for J in Index loop
                     A (Row, J) := A (Row, J) - Factor * A (Col, J);
                     Result (Row, J) := Result (Row, J)
                       - Factor * Result (Col, J);
                  end loop;
               end if;
            end if;
         end loop;
      end loop;

      return Result;
   end Inverse;

   ------------------
   -- Nearly_Equal --
   ------------------

   function Nearly_Equal
     (Left, Right : Matrix4; Tolerance : LARGE_FLOAT := 1.0E-9)
      return Boolean is
     (for all I in Index =>
        (for all J in Index =>
           abs (Left (I, J) - Right (I, J)) <= Tolerance));

   function Max_Abs (M : Matrix4) return LARGE_FLOAT is
      Result : LARGE_FLOAT := 0.0;
   begin
      for I in Index loop
         for J in Index loop
            Result := LARGE_FLOAT'Max (Result, abs M (I, J));
         end loop;
      end loop;
      return Result;
   end Max_Abs;

   -----------
   -- Image --
   -----------

   function Image (M : Matrix4) return String is

      function Row_Image (I : Index) return String is
        ("(" & Image (M (I, 1)) & "," & Image (M (I, 2)) & ","
         & Image (M (I, 3)) & "," & Image (M (I, 4)) & ")");

   begin
      return "[" & Row_Image (1) & ", " & Row_Image (2) & ", "
        & Row_Image (3) & ", " & Row_Image (4) & "]";
   end Image;

end M_Dart.Matrices;
