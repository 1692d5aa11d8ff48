with M_Dart.StdTypes; use M_Dart.StdTypes;

--  Book section 4.3.1, "Matrices": the 4 x 4 matrices that represent affine
--  transformations in homogeneous coordinates.
--
--  M (Row, Col) is the element in row Row and column Col.  The convention of
--  the book is the column vector: a transformation M maps the point p to the
--  product M·p, so the translation of an affine matrix sits in column 4 and
--  its row 4 is (0, 0, 0, 1).  Nothing in this package depends on that:
--  these are general 4 x 4 matrices of LARGE_FLOAT.
--
--  The elements are stored as a plain constrained array, passed by value and
--  never allocated; the operators are short loops the compiler unrolls.

package M_Dart.Matrices is

   subtype Index is Integer range 1 .. 4;
   --  Row and column numbers.

   type Matrix4 is array (Index, Index) of LARGE_FLOAT;
   --  A 4 x 4 matrix, M (Row, Col).

   Identity : constant Matrix4;
   --  The unit matrix: 1 on the diagonal, 0 elsewhere.

   Zero : constant Matrix4;
   --  Every element 0.

   Singular_Matrix : exception;
   --  Raised by Inverse when the matrix has no (numerically reliable)
   --  inverse.

   Singular_Threshold : constant LARGE_FLOAT := 1.0E-14;
   --  Inverse treats a matrix as singular when, during the elimination, the
   --  best available pivot is at most Singular_Threshold times the largest
   --  absolute element of the matrix (or the pivot is not a number).

   function "+" (Left, Right : Matrix4) return Matrix4 with Inline;
   --  The element-wise sum.
   function "-" (Left, Right : Matrix4) return Matrix4 with Inline;
   --  The element-wise difference Left - Right.
   function "-" (Right : Matrix4) return Matrix4 with Inline;
   --  Every element negated.

   function "*" (Left, Right : Matrix4) return Matrix4 with Inline;
   --  The matrix product Left·Right: (Left·Right) (I, J) is the sum over K
   --  of Left (I, K) * Right (K, J).  Applying Left·Right to a column vector
   --  applies Right first.  Not commutative.

   function "*" (Left : LARGE_FLOAT; Right : Matrix4) return Matrix4
     with Inline;
   function "*" (Left : Matrix4; Right : LARGE_FLOAT) return Matrix4
     with Inline;
   --  Every element multiplied by the scalar.

   function Transpose (M : Matrix4) return Matrix4 with Inline;
   --  The matrix with rows and columns exchanged: Transpose (M) (I, J) =
   --  M (J, I).

   function Determinant (M : Matrix4) return LARGE_FLOAT;
   --  The determinant, by Laplace expansion along the first two rows (the
   --  six 2 x 2 minors of rows 1-2 times their complementary minors of rows
   --  3-4).  It uses only products and sums, no division, so it is exact
   --  whenever every intermediate product fits the 53-bit mantissa, as for
   --  integer matrices of small values.

   function Inverse (M : Matrix4) return Matrix4;
   --  The inverse M⁻¹ (M·M⁻¹ = M⁻¹·M = Identity up to rounding), by
   --  Gauss-Jordan elimination with partial pivoting.  Raises
   --  Singular_Matrix, with a message giving the reason and the matrix,
   --  when an element is infinite or NaN, when the determinant is exactly 0
   --  (computed on M scaled by a power of two, so that it neither loses
   --  exactness nor underflows for a tiny matrix), or when a pivot is below
   --  Singular_Threshold relative to the largest element (see there).

   function Nearly_Equal
     (Left, Right : Matrix4; Tolerance : LARGE_FLOAT := 1.0E-9)
      return Boolean;
   --  Every element of Left differs from the same element of Right by at
   --  most Tolerance (absolute).  False when an element is NaN.

   function Max_Abs (M : Matrix4) return LARGE_FLOAT;
   --  The largest absolute value of an element (the max norm).

   function Image (M : Matrix4) return String;
   --  "[(a11, a12, a13, a14), (a21, ...), ..., (..., a44)]", row by row,
   --  each element as StdTypes.Image gives it; for messages.

private

   Identity : constant Matrix4 :=
     [1 => [1.0, 0.0, 0.0, 0.0],
      2 => [0.0, 1.0, 0.0, 0.0],
      3 => [0.0, 0.0, 1.0, 0.0],
      4 => [0.0, 0.0, 0.0, 1.0]];

   Zero : constant Matrix4 := [others => [others => 0.0]];

end M_Dart.Matrices;
