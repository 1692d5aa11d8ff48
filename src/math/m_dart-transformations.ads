with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Math3D;   use M_Dart.Math3D;
with M_Dart.Matrices;

--  Book sections 4.3.2 to 4.3.7: translation, scaling, rotation, skewing,
--  their combination, and the transformation of points, vectors and normals.
--
--  A Transformation holds its 4 x 4 matrix M and the inverse M⁻¹, both made
--  once by the constructor: exactly where the inverse is known in closed
--  form (the negative translation, the reciprocal scale, the transposed
--  rotation), by Matrices.Inverse only for Skewing and From_Matrix.  The
--  convention is the column vector: the point p maps to M·p.
--
--  Why normals transform by the inverse transpose.  A normal n is defined
--  by being perpendicular to every tangent t of the surface: n · t = 0,
--  which is the matrix product nᵀ·t = 0.  A transformation maps tangents
--  like any vector, t' = M·t (M here is the upper-left 3 x 3 block; the
--  translation does not act on directions).  If normals were mapped by M as
--  well, n' · t' = nᵀ·Mᵀ·M·t, which is 0 only when Mᵀ·M is a multiple of the
--  identity, that is for rotations and uniform scalings; a non-uniform
--  scaling tilts such a "normal" off the surface.  Mapping the normal by a
--  matrix S instead gives n'ᵀ·t' = nᵀ·Sᵀ·M·t, and this is nᵀ·t = 0 for
--  every tangent exactly when Sᵀ·M = I, so S = (M⁻¹)ᵀ.  Hence
--  Apply (T, N) multiplies by the transpose of the stored inverse, which
--  costs nothing extra since the inverse is already there; the result is
--  perpendicular to the transformed surface but in general not of unit
--  length, and it is NOT renormalized here.

package M_Dart.Transformations is

   type Transformation is private;
   --  An invertible affine (or projective, through From_Matrix) map of
   --  3-D space, with its inverse.

   Identity : constant Transformation;
   --  The transformation that changes nothing.

   ------------------
   -- Constructors --
   ------------------

   function Translation (V : Vector3D) return Transformation with Inline;
   --  p -> p + V.  Vectors and normals are unchanged.  Inverse: -V.

   function Scaling (V : Vector3D) return Transformation
     with Inline,
          Pre => GetX (V) /= 0.0 and then GetY (V) /= 0.0
                 and then GetZ (V) /= 0.0;
   --  (x, y, z) -> (Vx·x, Vy·y, Vz·z), about the origin.  A zero factor
   --  would flatten space and has no inverse.  Inverse: 1/Vx, 1/Vy, 1/Vz.
   --  A negative factor mirrors.

   function Scaling (S : LARGE_FLOAT) return Transformation
     with Inline, Pre => S /= 0.0;
   --  The uniform scaling Scaling ((S, S, S)).

   function Rotation_X (Angle : LARGE_FLOAT) return Transformation
     with Inline;
   function Rotation_Y (Angle : LARGE_FLOAT) return Transformation
     with Inline;
   function Rotation_Z (Angle : LARGE_FLOAT) return Transformation
     with Inline;
   --  The rotation by Angle RADIANS about the coordinate axis, by the
   --  right-hand rule (counter-clockwise when the axis points at the
   --  viewer): Rotation_X (pi/2) maps y to z, Rotation_Y (pi/2) maps z to x,
   --  Rotation_Z (pi/2) maps x to y.  Inverse: the transpose.

   function Rotation (Axis : Vector3D; Angle : LARGE_FLOAT)
      return Transformation
     with Pre => Length_Squared (Axis) > 0.0;
   --  The rotation by Angle radians about the line through the origin in
   --  the direction Axis, by the right-hand rule (Rodrigues' formula
   --  R = cos·I + sin·[k]x + (1 - cos)·k·kᵀ with k = Axis normalized, so
   --  Axis need not be a unit vector).  Inverse: the transpose.

   function Skewing
     (XY, XZ, YX, YZ, ZX, ZY : LARGE_FLOAT := 0.0) return Transformation;
   --  The shear in which "skew XY by N adds N·y to x":
   --     x' = x + XY·y + XZ·z
   --     y' = y + YX·x + YZ·z
   --     z' = z + ZX·x + ZY·y
   --  The inverse is computed by Matrices.Inverse; raises
   --  Matrices.Singular_Matrix when the shear is singular (for instance
   --  XY = YX = 1).

   function From_Matrix (M : Matrices.Matrix4) return Transformation;
   --  The transformation whose matrix is M (column-vector convention), its
   --  inverse computed by Matrices.Inverse.  Raises Matrices.Singular_Matrix
   --  when M is singular.

   function Degrees_To_Radians (Degrees : LARGE_FLOAT) return LARGE_FLOAT
     with Inline;
   --  Degrees · pi / 180, for scene files that give angles in degrees.

   -----------------
   -- Combination --
   -----------------

   function "*" (Left, Right : Transformation) return Transformation
     with Inline;
   --  The composition "Right first, then Left", as in function composition:
   --  Apply (Left * Right, P) = Apply (Left, Apply (Right, P)).  Its matrix
   --  is Left.M·Right.M, its inverse Right.M⁻¹·Left.M⁻¹.  Not commutative:
   --  Translation (V) * Scaling (S) scales first, then translates.

   function Then_Apply (First, Second : Transformation) return Transformation
     with Inline;
   --  Second * First: apply First, then Second, in the order a scene file
   --  lists them.

   function Inverse (T : Transformation) return Transformation with Inline;
   --  The inverse transformation: the two stored matrices exchanged.

   ---------------
   -- Accessors --
   ---------------

   function Matrix (T : Transformation) return Matrices.Matrix4 with Inline;
   --  The matrix M of T.
   function Inverse_Matrix (T : Transformation) return Matrices.Matrix4
     with Inline;
   --  The stored inverse M⁻¹ of T.

   function Is_Identity
     (T : Transformation; Tolerance : LARGE_FLOAT := 0.0) return Boolean
     with Inline;
   --  Every element of M, and of M⁻¹, is within Tolerance of the identity
   --  (exactly the identity with the default 0).

   -----------------
   -- Application --
   -----------------

   function Apply (T : Transformation; P : Point3D) return Point3D
     with Inline;
   --  M·(x, y, z, 1).  For an affine M (row 4 = (0, 0, 0, 1)) that is the
   --  result; otherwise the first three coordinates are divided by the
   --  fourth, w, unless w is 0 (a point at infinity, returned undivided).
   function Apply (T : Transformation; V : Vector3D) return Vector3D
     with Inline;
   --  M·(x, y, z, 0): the upper-left 3 x 3 block only; a vector is a
   --  displacement and ignores the translation.
   function Apply (T : Transformation; N : Normal3D) return Normal3D
     with Inline;
   --  (M⁻¹)ᵀ·N, the upper-left 3 x 3 block: the transformed normal stays
   --  perpendicular to the transformed surface (see the top of this spec).
   --  The result is NOT renormalized; call Normalize if a unit normal is
   --  needed.

   function Apply_Inverse (T : Transformation; P : Point3D) return Point3D
     with Inline;
   function Apply_Inverse (T : Transformation; V : Vector3D) return Vector3D
     with Inline;
   function Apply_Inverse (T : Transformation; N : Normal3D) return Normal3D
     with Inline;
   --  Apply (Inverse (T), ...), using the stored inverse: M⁻¹·P (divided by
   --  w as for Apply), M⁻¹·V, and Mᵀ·N (again not renormalized).  This is
   --  how a ray is brought into an object's own space.

   function Image (T : Transformation) return String;
   --  "M = ..., inverse = ..." with both matrices as Matrices.Image gives
   --  them; for messages.

private

   use type Matrices.Matrix4;

   type Transformation is record
      M   : Matrices.Matrix4 := Matrices.Identity;
      Inv : Matrices.Matrix4 := Matrices.Identity;
   end record;

   Identity : constant Transformation :=
     (M => Matrices.Identity, Inv => Matrices.Identity);

   function Transform_Point (M : Matrices.Matrix4; P : Point3D)
      return Point3D with Inline;
   --  M·(P, 1), divided by w when w is neither 1 nor 0.

   function Transform_Vector (M : Matrices.Matrix4; V : Vector3D)
      return Vector3D is
     (ConstructVector3D
        (M (1, 1) * GetX (V) + M (1, 2) * GetY (V) + M (1, 3) * GetZ (V),
         M (2, 1) * GetX (V) + M (2, 2) * GetY (V) + M (2, 3) * GetZ (V),
         M (3, 1) * GetX (V) + M (3, 2) * GetY (V) + M (3, 3) * GetZ (V)))
     with Inline;
   --  The upper-left 3 x 3 block of M times V.

   function Transform_Normal (M : Matrices.Matrix4; N : Normal3D)
      return Normal3D is
     (ConstructNormal3D
        (M (1, 1) * GetX (N) + M (2, 1) * GetY (N) + M (3, 1) * GetZ (N),
         M (1, 2) * GetX (N) + M (2, 2) * GetY (N) + M (3, 2) * GetZ (N),
         M (1, 3) * GetX (N) + M (2, 3) * GetY (N) + M (3, 3) * GetZ (N)))
     with Inline;
   --  The transpose of the upper-left 3 x 3 block of M times N.

   function Translation (V : Vector3D) return Transformation is
     (M   => [1 => [1.0, 0.0, 0.0, GetX (V)],
              2 => [0.0, 1.0, 0.0, GetY (V)],
              3 => [0.0, 0.0, 1.0, GetZ (V)],
              4 => [0.0, 0.0, 0.0, 1.0]],
      Inv => [1 => [1.0, 0.0, 0.0, -GetX (V)],
              2 => [0.0, 1.0, 0.0, -GetY (V)],
              3 => [0.0, 0.0, 1.0, -GetZ (V)],
              4 => [0.0, 0.0, 0.0, 1.0]]);

   function Scaling (V : Vector3D) return Transformation is
     (M   => [1 => [GetX (V), 0.0, 0.0, 0.0],
              2 => [0.0, GetY (V), 0.0, 0.0],
              3 => [0.0, 0.0, GetZ (V), 0.0],
              4 => [0.0, 0.0, 0.0, 1.0]],
      Inv => [1 => [1.0 / GetX (V), 0.0, 0.0, 0.0],
              2 => [0.0, 1.0 / GetY (V), 0.0, 0.0],
              3 => [0.0, 0.0, 1.0 / GetZ (V), 0.0],
              4 => [0.0, 0.0, 0.0, 1.0]]);

   function Scaling (S : LARGE_FLOAT) return Transformation is
     (Scaling (ConstructVector3D (S, S, S)));

   function Degrees_To_Radians (Degrees : LARGE_FLOAT) return LARGE_FLOAT is
     (Degrees * (MyPI / 180.0));

   function "*" (Left, Right : Transformation) return Transformation is
     (M => Left.M * Right.M, Inv => Right.Inv * Left.Inv);

   function Then_Apply (First, Second : Transformation) return Transformation
     is (Second * First);

   function Inverse (T : Transformation) return Transformation is
     (M => T.Inv, Inv => T.M);

   function Matrix (T : Transformation) return Matrices.Matrix4 is (T.M);
   function Inverse_Matrix (T : Transformation) return Matrices.Matrix4 is
     (T.Inv);

   function Is_Identity
     (T : Transformation; Tolerance : LARGE_FLOAT := 0.0) return Boolean is
     (Matrices.Nearly_Equal (T.M, Matrices.Identity, Tolerance)
      and then Matrices.Nearly_Equal (T.Inv, Matrices.Identity, Tolerance));

   function Apply (T : Transformation; P : Point3D) return Point3D is
     (Transform_Point (T.M, P));
   function Apply (T : Transformation; V : Vector3D) return Vector3D is
     (Transform_Vector (T.M, V));
   function Apply (T : Transformation; N : Normal3D) return Normal3D is
     (Transform_Normal (T.Inv, N));

   function Apply_Inverse (T : Transformation; P : Point3D) return Point3D is
     (Transform_Point (T.Inv, P));
   function Apply_Inverse (T : Transformation; V : Vector3D) return Vector3D
     is (Transform_Vector (T.Inv, V));
   function Apply_Inverse (T : Transformation; N : Normal3D) return Normal3D
     is (Transform_Normal (T.M, N));

end M_Dart.Transformations;
