with Ada.Assertions;
with Ada.Numerics;
with AUnit.Test_Cases; use AUnit.Test_Cases;
with AUnit.Assertions;
with Test_Support;     use Test_Support;

package body M_Dart.Transformations.Tests is

   use AUnit.Test_Cases.Registration;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Transformations"));

   Exact : constant := 0.0;
   Trig  : constant := 1.0E-15;
   --  sin and cos of pi/2, pi/6, ... are off by an ulp or so.

   Pi : constant := Ada.Numerics.Pi;

   function P (X, Y, Z : LARGE_FLOAT) return Point3D
     renames ConstructPoint3D;
   function V (X, Y, Z : LARGE_FLOAT) return Vector3D
     renames ConstructVector3D;
   function N (X, Y, Z : LARGE_FLOAT) return Normal3D
     renames ConstructNormal3D;

   procedure Assert_Near
     (Actual, Expected : Matrices.Matrix4; Tolerance : LARGE_FLOAT;
      Message : String) is
   begin
      AUnit.Assertions.Assert
        (Matrices.Nearly_Equal (Actual, Expected, Tolerance),
         Message & ": expected " & Matrices.Image (Expected) & ", got "
         & Matrices.Image (Actual));
   end Assert_Near;

   procedure Test_Identity (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Assert (Is_Identity (Identity), "Identity is the identity");
      Assert (Is_Identity (Translation (Zero_Vector)),
              "a zero translation is the identity");
      Assert (Is_Identity (Scaling (1.0)), "scaling by 1 is the identity");
      Assert (not Is_Identity (Translation (V (0.0, 1.0E-300, 0.0))),
              "a tiny translation is not exactly the identity");
      Assert (Is_Identity (Rotation_Z (2.0 * Pi), Trig),
              "a full turn is the identity to rounding");
      Assert_Near (Apply (Identity, P (1.0, -2.0, 3.0)), P (1.0, -2.0, 3.0),
                   Exact, "Identity on a point");
      Assert_Near (Matrix (Identity), Matrices.Identity, Exact,
                   "Matrix (Identity)");
   end Test_Identity;

   procedure Test_Translation (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Tr : constant Transformation := Translation (V (1.0, 2.0, 3.0));
   begin
      Assert_Near (Apply (Tr, P (4.0, 5.0, 6.0)), P (5.0, 7.0, 9.0), Exact,
                   "(4, 5, 6) + (1, 2, 3)");
      Assert_Near (Apply_Inverse (Tr, P (5.0, 7.0, 9.0)), P (4.0, 5.0, 6.0),
                   Exact, "inverse: (5, 7, 9) - (1, 2, 3)");
      Assert_Near (Apply (Tr, V (4.0, 5.0, 6.0)), V (4.0, 5.0, 6.0), Exact,
                   "a vector ignores the translation");
      Assert_Near (Apply_Inverse (Tr, V (4.0, 5.0, 6.0)), V (4.0, 5.0, 6.0),
                   Exact, "... and so does the inverse");
      Assert_Near (Apply (Tr, N (0.0, 0.0, 1.0)), N (0.0, 0.0, 1.0), Exact,
                   "a normal ignores the translation");
      Assert_Near
        (Matrix (Tr),
         [[1.0, 0.0, 0.0, 1.0],
          [0.0, 1.0, 0.0, 2.0],
          [0.0, 0.0, 1.0, 3.0],
          [0.0, 0.0, 0.0, 1.0]], Exact,
         "the translation is column 4 (column-vector convention)");
      Assert_Near
        (Inverse_Matrix (Tr),
         [[1.0, 0.0, 0.0, -1.0],
          [0.0, 1.0, 0.0, -2.0],
          [0.0, 0.0, 1.0, -3.0],
          [0.0, 0.0, 0.0, 1.0]], Exact, "the inverse is the negative");
   end Test_Translation;

   procedure Test_Scaling (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      S : constant Transformation := Scaling (V (2.0, 3.0, 4.0));
   begin
      Assert_Near (Apply (S, P (1.0, 1.0, 1.0)), P (2.0, 3.0, 4.0), Exact,
                   "scale (1, 1, 1)");
      Assert_Near (Apply (S, V (1.0, -1.0, 2.0)), V (2.0, -3.0, 8.0), Exact,
                   "scale a vector");
      Assert_Near (Apply_Inverse (S, P (2.0, 3.0, 4.0)), P (1.0, 1.0, 1.0),
                   1.0E-15, "inverse scale");
      --  The normal of the plane x + y + z = 1 is (1, 1, 1); scaled by
      --  (2, 3, 4) the plane becomes x/2 + y/3 + z/4 = 1, whose normal is
      --  (1/2, 1/3, 1/4): the reciprocal scale, not renormalized.
      Assert_Near (Apply (S, N (1.0, 1.0, 1.0)),
                   N (0.5, 1.0 / 3.0, 0.25), 1.0E-16,
                   "normal by the inverse transpose");
      Assert_Near (Apply_Inverse (S, N (1.0, 1.0, 1.0)), N (2.0, 3.0, 4.0),
                   Exact, "inverse on a normal: by Mᵀ");
      Assert_Near (Inverse_Matrix (S) (1, 1), 0.5, Exact, "1 / 2");
      Assert_Near (Inverse_Matrix (S) (3, 3), 0.25, Exact, "1 / 4");
      Assert_Near (Apply (Scaling (2.0), P (1.0, 2.0, 3.0)),
                   P (2.0, 4.0, 6.0), Exact, "uniform scaling");
      Assert_Near (Apply (Scaling (V (-1.0, 1.0, 1.0)), P (1.0, 2.0, 3.0)),
                   P (-1.0, 2.0, 3.0), Exact, "a negative factor mirrors");
   end Test_Scaling;

   procedure Test_Preconditions (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source      : Random_Source := Make (1);
      Zero_Factor : LARGE_FLOAT;
      --  0.0, but drawn at run time (uniform in [0, 0)), so that the
      --  compiler cannot see the precondition fail.

      procedure Expect_Failure (Which : Natural; Message : String) is
         Raised : Boolean := False;
         Result : Transformation;
      begin
         begin
            case Which is
               when 1 => Result := Scaling (V (1.0, Zero_Factor, 1.0));
               when 2 => Result := Scaling (Zero_Factor);
               when others =>
                  Result := Rotation (V (Zero_Factor, 0.0, 0.0), 1.0);
            end case;
            Assert (False, Message & ": accepted, gave " & Image (Result));
         exception
            when Ada.Assertions.Assertion_Error =>
               Raised := True;
         end;
         Assert (Raised, Message & ": precondition expected to fail");
      end Expect_Failure;

   begin
      Uniform (Source, 0.0, 0.0, Zero_Factor);
      Expect_Failure (1, "Scaling with a zero component");
      Expect_Failure (2, "Scaling by 0");
      Expect_Failure (3, "Rotation about a zero axis");
   end Test_Preconditions;

   procedure Test_Axis_Rotations (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      RX : constant Transformation := Rotation_X (Pi / 2.0);
      RY : constant Transformation := Rotation_Y (Pi / 2.0);
      RZ : constant Transformation := Rotation_Z (Pi / 2.0);
   begin
      --  Right-hand rule: a quarter turn about z takes x to y and y to -x.
      Assert_Near (Apply (RZ, P (1.0, 0.0, 0.0)), P (0.0, 1.0, 0.0), Trig,
                   "Rotation_Z (pi/2): x -> y");
      Assert_Near (Apply (RZ, V (0.0, 1.0, 0.0)), V (-1.0, 0.0, 0.0), Trig,
                   "Rotation_Z (pi/2): y -> -x");
      Assert_Near (Apply (RZ, V (0.0, 0.0, 1.0)), V (0.0, 0.0, 1.0), Trig,
                   "Rotation_Z keeps z");
      Assert_Near (Apply (RX, V (0.0, 1.0, 0.0)), V (0.0, 0.0, 1.0), Trig,
                   "Rotation_X (pi/2): y -> z");
      Assert_Near (Apply (RX, V (0.0, 0.0, 1.0)), V (0.0, -1.0, 0.0), Trig,
                   "Rotation_X (pi/2): z -> -y");
      Assert_Near (Apply (RY, V (0.0, 0.0, 1.0)), V (1.0, 0.0, 0.0), Trig,
                   "Rotation_Y (pi/2): z -> x");
      Assert_Near (Apply (RY, V (1.0, 0.0, 0.0)), V (0.0, 0.0, -1.0), Trig,
                   "Rotation_Y (pi/2): x -> -z");
      --  30 degrees: (2, 0, 5) -> (2 cos 30°, 2 sin 30°, 5) = (√3, 1, 5).
      Assert_Near (Apply (Rotation_Z (Pi / 6.0), P (2.0, 0.0, 5.0)),
                   P (1.732_050_807_568_877_3, 1.0, 5.0), 2.0 * Trig,
                   "Rotation_Z (pi/6)");
      Assert_Near (Apply (Rotation_Z (Degrees_To_Radians (90.0)),
                          P (1.0, 0.0, 0.0)),
                   P (0.0, 1.0, 0.0), Trig, "Rotation_Z (90 degrees)");
      Assert_Near (Degrees_To_Radians (180.0), Pi, 4.0E-16, "180° = pi");
      Assert_Near (Apply_Inverse (RZ, P (0.0, 1.0, 0.0)), P (1.0, 0.0, 0.0),
                   Trig, "inverse of Rotation_Z: y -> x");
      --  A rotation keeps normals perpendicular as it keeps angles: the
      --  normal transforms like a vector.
      Assert_Near (Apply (RX, N (0.0, 0.0, 1.0)), N (0.0, -1.0, 0.0), Trig,
                   "normal under Rotation_X (pi/2)");
      Assert_Near (Inverse_Matrix (RY), Matrices.Transpose (Matrix (RY)),
                   Exact, "the inverse of a rotation is its transpose");
   end Test_Axis_Rotations;

   procedure Test_Axis_Angle (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  A turn of 120° about (1, 1, 1) is the cyclic permutation
      --  x -> y -> z -> x of the axes: (x, y, z) -> (z, x, y).
      R : constant Transformation :=
        Rotation (V (1.0, 1.0, 1.0), 2.0 * Pi / 3.0);
   begin
      Assert_Near (Apply (R, V (1.0, 0.0, 0.0)), V (0.0, 1.0, 0.0), 1.0E-15,
                   "120° about (1, 1, 1): x -> y");
      Assert_Near (Apply (R, V (0.0, 1.0, 0.0)), V (0.0, 0.0, 1.0), 1.0E-15,
                   "120° about (1, 1, 1): y -> z");
      Assert_Near (Apply (R, V (0.0, 0.0, 1.0)), V (1.0, 0.0, 0.0), 1.0E-15,
                   "120° about (1, 1, 1): z -> x");
      Assert_Near (Apply (R, P (1.0, 2.0, 3.0)), P (3.0, 1.0, 2.0), 4.0E-15,
                   "120° about (1, 1, 1): (1, 2, 3) -> (3, 1, 2)");
      Assert_Near (Apply (R, P (2.0, 2.0, 2.0)), P (2.0, 2.0, 2.0), 4.0E-15,
                   "the axis is fixed");
      --  The axis is normalized inside: a long z axis is Rotation_Z.
      Assert_Near (Apply (Rotation (V (0.0, 0.0, 5.0), Pi / 2.0),
                          P (1.0, 0.0, 0.0)),
                   P (0.0, 1.0, 0.0), Trig, "about (0, 0, 5): x -> y");
      --  About -y a quarter turn is Rotation_Y (-pi/2): z -> -x.
      Assert_Near (Apply (Rotation (V (0.0, -2.0, 0.0), Pi / 2.0),
                          V (0.0, 0.0, 1.0)),
                   V (-1.0, 0.0, 0.0), Trig, "about -y: z -> -x");
      Assert_Near (Apply_Inverse (R, V (0.0, 1.0, 0.0)), V (1.0, 0.0, 0.0),
                   1.0E-15, "inverse: y -> x");
   end Test_Axis_Angle;

   procedure Test_Skewing (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      S  : constant Transformation := Skewing (XY => 2.0);
      --  x' = x + y + 2z, y' = 3x + y + 4z, z' = 5x + 6y + z;
      --  det ((1, 1, 2), (3, 1, 4), (5, 6, 1))
      --    = 1·(1 - 24) - 1·(3 - 20) + 2·(18 - 5) = -23 + 17 + 26 = 20.
      S6 : constant Transformation :=
        Skewing (XY => 1.0, XZ => 2.0, YX => 3.0, YZ => 4.0, ZX => 5.0,
                 ZY => 6.0);
      Raised : Boolean := False;
   begin
      Assert_Near (Apply (S, P (0.0, 1.0, 0.0)), P (2.0, 1.0, 0.0), Exact,
                   "skew xy 2: (0, 1, 0) -> (2, 1, 0)");
      Assert_Near (Apply (S, P (1.0, 0.0, 0.0)), P (1.0, 0.0, 0.0), Exact,
                   "skew xy 2 keeps the x axis");
      Assert_Near (Apply (S, P (1.0, 2.0, 3.0)), P (5.0, 2.0, 3.0), Exact,
                   "skew xy 2: (1, 2, 3) -> (1 + 4, 2, 3)");
      Assert_Near (Inverse_Matrix (S) (1, 2), -2.0, Exact,
                   "the inverse skews by -2");
      --  The plane x = 0 (normal (1, 0, 0), tangents y and z) becomes the
      --  plane through (2, 1, 0) and (0, 0, 1): normal (1, -2, 0).
      Assert_Near (Apply (S, N (1.0, 0.0, 0.0)), N (1.0, -2.0, 0.0), Exact,
                   "normal of x = 0 under skew xy 2");
      --  The plane y = 0 maps to itself: its normal stays (0, 1, 0).
      Assert_Near (Apply (S, N (0.0, 1.0, 0.0)), N (0.0, 1.0, 0.0), Exact,
                   "normal of y = 0 under skew xy 2");
      --  (1, 1, 1) -> (1 + 1 + 2, 3 + 1 + 4, 5 + 6 + 1) = (4, 8, 12);
      --  (1, 2, 3) -> (1 + 2 + 6, 3 + 2 + 12, 5 + 12 + 3) = (9, 17, 20).
      Assert_Near (Apply (S6, P (1.0, 1.0, 1.0)), P (4.0, 8.0, 12.0), Exact,
                   "six skews on (1, 1, 1)");
      Assert_Near (Apply (S6, P (1.0, 2.0, 3.0)), P (9.0, 17.0, 20.0), Exact,
                   "six skews on (1, 2, 3)");
      Assert_Near (Apply_Inverse (S6, P (9.0, 17.0, 20.0)),
                   P (1.0, 2.0, 3.0), 1.0E-13, "inverse of the six skews");
      --  x' = x + y, y' = x + y: the plane x = y collapses to a line.
      begin
         declare
            Flat : constant Transformation := Skewing (XY => 1.0, YX => 1.0);
         begin
            Assert (False, "singular skew accepted: " & Image (Flat));
         end;
      exception
         when Matrices.Singular_Matrix =>
            Raised := True;
      end;
      Assert (Raised, "a singular skew must raise Singular_Matrix");
   end Test_Skewing;

   procedure Test_From_Matrix (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  (x, y, z, w) -> (x, y, z + w, z): a perspective-like matrix whose
      --  inverse, solved by hand, is (a, b, c, d) -> (a, b, d, c - d).
      Persp : constant Transformation :=
        From_Matrix ([[1.0, 0.0, 0.0, 0.0],
                      [0.0, 1.0, 0.0, 0.0],
                      [0.0, 0.0, 1.0, 1.0],
                      [0.0, 0.0, 1.0, 0.0]]);
      Double : constant Transformation := From_Matrix (2.0 * Matrices.Identity);
      Raised : Boolean := False;
   begin
      Assert_Near
        (Inverse_Matrix (Persp),
         [[1.0, 0.0, 0.0, 0.0],
          [0.0, 1.0, 0.0, 0.0],
          [0.0, 0.0, 0.0, 1.0],
          [0.0, 0.0, 1.0, -1.0]], Exact, "inverse solved by hand");
      --  (2, 4, 2, 1) -> (2, 4, 3, 2), divided by w = 2: (1, 2, 1.5).
      Assert_Near (Apply (Persp, P (2.0, 4.0, 2.0)), P (1.0, 2.0, 1.5),
                   Exact, "projective point divided by w");
      --  (1, 2, 1.5, 1) -> (1, 2, 1, 0.5), divided by 0.5: (2, 4, 2).
      Assert_Near (Apply_Inverse (Persp, P (1.0, 2.0, 1.5)),
                   P (2.0, 4.0, 2.0), Exact, "and back");
      --  (1, 2, 0, 1) -> (1, 2, 1, 0): w = 0, a point at infinity, is
      --  returned undivided.
      Assert_Near (Apply (Persp, P (1.0, 2.0, 0.0)), P (1.0, 2.0, 1.0),
                   Exact, "w = 0 is not divided by");
      --  2·I maps (x, y, z, 1) to (2x, 2y, 2z, 2): the same point.
      Assert_Near (Apply (Double, P (1.0, 2.0, 3.0)), P (1.0, 2.0, 3.0),
                   Exact, "homogeneous 2·I is the identity on points");
      Assert_Near (Apply (Double, V (1.0, 2.0, 3.0)), V (2.0, 4.0, 6.0),
                   Exact, "... but doubles vectors");
      begin
         declare
            Bad : constant Transformation :=
              From_Matrix ([[1.0, 2.0, 3.0, 0.0],
                            [4.0, 5.0, 6.0, 0.0],
                            [7.0, 8.0, 9.0, 0.0],
                            [0.0, 0.0, 0.0, 1.0]]);
         begin
            Assert (False, "singular matrix accepted: " & Image (Bad));
         end;
      exception
         when Matrices.Singular_Matrix =>
            Raised := True;
      end;
      Assert (Raised, "From_Matrix of a singular matrix must raise");
   end Test_From_Matrix;

   procedure Test_Combination (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Move  : constant Transformation := Translation (V (1.0, 0.0, 0.0));
      Twice : constant Transformation := Scaling (2.0);
      TS    : constant Transformation := Move * Twice;
   begin
      --  Move * Twice scales first: (1, 1, 1) -> (2, 2, 2) -> (3, 2, 2).
      Assert_Near (Apply (TS, P (1.0, 1.0, 1.0)), P (3.0, 2.0, 2.0), Exact,
                   "Translation * Scaling scales first");
      --  Twice * Move translates first: (1, 1, 1) -> (2, 1, 1) -> (4, 2, 2).
      Assert_Near (Apply (Twice * Move, P (1.0, 1.0, 1.0)),
                   P (4.0, 2.0, 2.0), Exact,
                   "Scaling * Translation translates first");
      Assert_Near (Apply (Then_Apply (Twice, Move), P (1.0, 1.0, 1.0)),
                   P (3.0, 2.0, 2.0), Exact,
                   "Then_Apply (Scaling, Translation) scales first");
      Assert_Near
        (Matrix (TS),
         [[2.0, 0.0, 0.0, 1.0],
          [0.0, 2.0, 0.0, 0.0],
          [0.0, 0.0, 2.0, 0.0],
          [0.0, 0.0, 0.0, 1.0]], Exact, "matrix of Translation * Scaling");
      --  The inverse undoes the translation first: (3, 2, 2) -> (2, 2, 2)
      --  -> (1, 1, 1).
      Assert_Near (Apply_Inverse (TS, P (3.0, 2.0, 2.0)), P (1.0, 1.0, 1.0),
                   Exact, "inverse of the composition");
      Assert_Near
        (Inverse_Matrix (TS),
         [[0.5, 0.0, 0.0, -0.5],
          [0.0, 0.5, 0.0, 0.0],
          [0.0, 0.0, 0.5, 0.0],
          [0.0, 0.0, 0.0, 1.0]], Exact, "inverse matrix of the composition");
      --  Translate the origin to (1, 0, 0), then turn it to (0, 1, 0).
      Assert_Near (Apply (Rotation_Z (Pi / 2.0) * Move, Origin),
                   P (0.0, 1.0, 0.0), Trig, "rotate after translating");
      Assert_Near (Apply (Move * Rotation_Z (Pi / 2.0), Origin),
                   P (1.0, 0.0, 0.0), Trig, "translate after rotating");
      Assert_Near (Apply (Inverse (Translation (V (1.0, 2.0, 3.0))), Origin),
                   P (-1.0, -2.0, -3.0), Exact, "Inverse (T)");
      Assert_Near (Matrix (Inverse (TS)), Inverse_Matrix (TS), Exact,
                   "Inverse swaps the matrices");
      Assert_Near (Inverse_Matrix (Inverse (TS)), Matrix (TS), Exact,
                   "Inverse swaps the matrices (2)");
      Assert (Is_Identity (TS * Inverse (TS)), "T * T⁻¹ = I");
      --  Vectors ignore the translation of a composition too.
      Assert_Near (Apply (TS, V (1.0, 1.0, 1.0)), V (2.0, 2.0, 2.0), Exact,
                   "vector under Translation * Scaling");
   end Test_Combination;

   procedure Test_Non_Uniform_Normal (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      S  : constant Transformation := Scaling (V (1.0, 2.0, 4.0));
      --  The plane x + y + z = 0: normal (1, 1, 1), tangents (1, -1, 0)
      --  and (1, 0, -1).  Scaled: tangents (1, -2, 0) and (1, 0, -4),
      --  normal (1, 1/2, 1/4), and indeed 1 - 1 = 0 for both.
      N0 : constant Normal3D := N (1.0, 1.0, 1.0);
      T1 : constant Vector3D := V (1.0, -1.0, 0.0);
      T2 : constant Vector3D := V (1.0, 0.0, -1.0);
   begin
      Assert_Near (Apply (S, N0), N (1.0, 0.5, 0.25), Exact,
                   "normal under scaling (1, 2, 4)");
      Assert_Near (Apply (S, T1), V (1.0, -2.0, 0.0), Exact, "tangent 1");
      Assert_Near (Apply (S, T2), V (1.0, 0.0, -4.0), Exact, "tangent 2");
      Assert_Near (Apply (S, N0) * Apply (S, T1), 0.0, Exact,
                   "normal stays perpendicular to tangent 1");
      Assert_Near (Apply (S, N0) * Apply (S, T2), 0.0, Exact,
                   "normal stays perpendicular to tangent 2");
      --  Transforming the normal like a vector would be wrong:
      --  (1, 2, 4) · (1, -2, 0) = -3.
      Assert_Near (Apply (S, To_Vector (N0)) * Apply (S, T1), -3.0, Exact,
                   "a normal mapped like a vector leaves the surface");
      Assert_Near (Length (Apply (Scaling (3.0), N (0.0, 1.0, 0.0))),
                   1.0 / 3.0, 1.0E-16, "the normal is not renormalized");
   end Test_Non_Uniform_Normal;

   ---------------------------------------------
   -- Properties over random transformations  --
   ---------------------------------------------

   procedure Random_Vector
     (Source : in out Random_Source; Low, High : LARGE_FLOAT;
      Result : out Vector3D)
   is
      X, Y, Z : LARGE_FLOAT;
   begin
      Uniform (Source, Low, High, X);
      Uniform (Source, Low, High, Y);
      Uniform (Source, Low, High, Z);
      Result := V (X, Y, Z);
   end Random_Vector;

   procedure Random_Factor
     (Source : in out Random_Source; Result : out LARGE_FLOAT)
   is
      Sign : LARGE_FLOAT;
   begin
      Uniform (Source, 0.5, 2.0, Result);
      Uniform (Source, -1.0, 1.0, Sign);
      if Sign < 0.0 then
         Result := -Result;
      end if;
   end Random_Factor;

   procedure Random_Primitive
     (Source : in out Random_Source; Result : out Transformation)
   is
      Choice, Angle, SX, SY, SZ : LARGE_FLOAT;
      Axis : Vector3D;
      type Six is array (1 .. 6) of LARGE_FLOAT;
      K : Six;
   begin
      Uniform (Source, 0.0, 7.0, Choice);
      Uniform (Source, -Pi, Pi, Angle);
      case Integer (LARGE_FLOAT'Floor (Choice)) is
         when 0 =>
            Random_Vector (Source, -10.0, 10.0, Axis);
            Result := Translation (Axis);
         when 1 =>
            Random_Factor (Source, SX);
            Random_Factor (Source, SY);
            Random_Factor (Source, SZ);
            Result := Scaling (V (SX, SY, SZ));
         when 2 =>
            Result := Rotation_X (Angle);
         when 3 =>
            Result := Rotation_Y (Angle);
         when 4 =>
            Result := Rotation_Z (Angle);
         when 5 =>
            Random_Vector (Source, -1.0, 1.0, Axis);
            Result := Rotation (Axis + V (0.0, 0.0, 1.0E-3), Angle);
         when others =>
            --  Off-diagonal sums below 1: diagonally dominant, invertible.
            for I in K'Range loop
               Uniform (Source, -0.3, 0.3, K (I));
            end loop;
            Result := Skewing (K (1), K (2), K (3), K (4), K (5), K (6));
      end case;
   end Random_Primitive;

   procedure Random_Composition
     (Source : in out Random_Source; Result : out Transformation)
   is
      Next : Transformation;
   begin
      Random_Primitive (Source, Result);
      for I in 2 .. 3 loop
         Random_Primitive (Source, Next);
         Result := Next * Result;
      end loop;
   end Random_Composition;

   Samples : constant := 3_000;

   procedure Test_Round_Trips (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (4_3_6);
      Tr     : Transformation;
      Pt     : Point3D;
      D      : Vector3D;
   begin
      for I in 1 .. Samples loop
         Random_Composition (Source, Tr);
         Random_Vector (Source, -10.0, 10.0, D);
         Pt := To_Point (D);
         declare
            Image_Pt : constant Point3D := Apply (Tr, Pt);
            Scale    : constant LARGE_FLOAT :=
              LARGE_FLOAT'Max (1.0, Distance_Org (Image_Pt))
              + Distance_Org (Pt);
            Tol      : constant LARGE_FLOAT := 1.0E-12 * Scale;
         begin
            Assert_Near (Apply_Inverse (Tr, Image_Pt), Pt, Tol,
                         "T⁻¹ (T (p)) = p, sample" & I'Image);
            Assert_Near (Apply (Tr, Apply_Inverse (Tr, Pt)), Pt, Tol,
                         "T (T⁻¹ (p)) = p, sample" & I'Image);
            Assert_Near (Apply_Inverse (Tr, Apply (Tr, D)), D, Tol,
                         "vector round trip, sample" & I'Image);
            Assert_Near (Apply_Inverse (Tr, Apply (Tr, To_Normal (D))),
                         To_Normal (D), Tol,
                         "normal round trip, sample" & I'Image);
            Assert_Near (Apply (Inverse (Tr), Image_Pt), Pt, Tol,
                         "Inverse (T) (T (p)) = p, sample" & I'Image);
            Assert (Is_Identity (Tr * Inverse (Tr), 1.0E-12 * Scale),
                    "T * T⁻¹ = I, sample" & I'Image & ": "
                    & Image (Tr * Inverse (Tr)));
            --  A vector is a difference of points: the translation cancels.
            Assert_Near (Apply (Tr, Pt + V (1.0, 2.0, 3.0)) - Image_Pt,
                         Apply (Tr, V (1.0, 2.0, 3.0)), Tol,
                         "vectors ignore translation, sample" & I'Image);
         end;
      end loop;
   end Test_Round_Trips;

   procedure Test_Composition_Order (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (2_718_281);
      First, Second : Transformation;
      D : Vector3D;
   begin
      for I in 1 .. Samples loop
         Random_Primitive (Source, First);
         Random_Primitive (Source, Second);
         Random_Vector (Source, -10.0, 10.0, D);
         declare
            Pt       : constant Point3D := To_Point (D);
            Expected : constant Point3D := Apply (Second, Apply (First, Pt));
            Tol      : constant LARGE_FLOAT :=
              1.0E-12 * (1.0 + Distance_Org (Expected));
         begin
            Assert_Near (Apply (Second * First, Pt), Expected, Tol,
                         "(S * F) (p) = S (F (p)), sample" & I'Image);
            Assert_Near (Apply (Then_Apply (First, Second), Pt), Expected,
                         Tol, "Then_Apply (F, S) (p) = S (F (p)), sample"
                         & I'Image);
         end;
      end loop;
   end Test_Composition_Order;

   procedure Test_Normals_Perpendicular (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (1_618_033);
      Tr     : Transformation;
      R, D   : Vector3D;
   begin
      for I in 1 .. Samples loop
         Random_Composition (Source, Tr);
         --  A plane: normal D, tangents T1 = D × R and T2 = D × T1.
         Random_Vector (Source, -1.0, 1.0, D);
         Random_Vector (Source, -1.0, 1.0, R);
         D := D + V (0.0, 1.0E-3, 0.0);
         declare
            T1 : constant Vector3D := D ** R;
            T2 : constant Vector3D := D ** T1;
            NT : constant Normal3D := Apply (Tr, To_Normal (D));
            A1 : constant Vector3D := Apply (Tr, T1);
            A2 : constant Vector3D := Apply (Tr, T2);
         begin
            if Length (T1) > 1.0E-3 then
               Assert_Near ((NT * A1) / (Length (NT) * Length (A1)), 0.0,
                            1.0E-12,
                            "normal ⟂ tangent 1, sample" & I'Image);
               Assert_Near ((NT * A2) / (Length (NT) * Length (A2)), 0.0,
                            1.0E-12,
                            "normal ⟂ tangent 2, sample" & I'Image);
            end if;
         end;
      end loop;
   end Test_Normals_Perpendicular;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Identity'Access, "Identity, Is_Identity");
      Register_Routine (T, Test_Translation'Access, "Translation");
      Register_Routine (T, Test_Scaling'Access, "Scaling");
      Register_Routine (T, Test_Preconditions'Access,
                        "zero scale and zero axis violate Pre");
      Register_Routine (T, Test_Axis_Rotations'Access,
                        "Rotation_X, _Y, _Z, right-handed, in radians");
      Register_Routine (T, Test_Axis_Angle'Access,
                        "Rotation about an arbitrary axis");
      Register_Routine (T, Test_Skewing'Access, "Skewing");
      Register_Routine (T, Test_From_Matrix'Access,
                        "From_Matrix, division by w");
      Register_Routine (T, Test_Combination'Access,
                        "order of *, Then_Apply, Inverse");
      Register_Routine (T, Test_Non_Uniform_Normal'Access,
                        "normals under a non-uniform scale");
      Register_Routine (T, Test_Round_Trips'Access,
                        "round trips over 3000 random compositions");
      Register_Routine (T, Test_Composition_Order'Access,
                        "composition order over 3000 random pairs");
      Register_Routine (T, Test_Normals_Perpendicular'Access,
                        "normals stay perpendicular, 3000 compositions");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Transformations.Tests;
