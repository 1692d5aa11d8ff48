with Ada.Numerics.Generic_Elementary_Functions;

package body M_Dart.Transformations is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   function Rotation_Of (R : Matrices.Matrix4) return Transformation is
     (M => R, Inv => Matrices.Transpose (R));
   --  A rotation (an orthogonal matrix): its inverse is its transpose.

   function Transform_Point (M : Matrices.Matrix4; P : Point3D)
      return Point3D
   is
      X : constant LARGE_FLOAT := GetX (P);
      Y : constant LARGE_FLOAT := GetY (P);
      Z : constant LARGE_FLOAT := GetZ (P);
      RX : constant LARGE_FLOAT :=
        M (1, 1) * X + M (1, 2) * Y + M (1, 3) * Z + M (1, 4);
      RY : constant LARGE_FLOAT :=
        M (2, 1) * X + M (2, 2) * Y + M (2, 3) * Z + M (2, 4);
      RZ : constant LARGE_FLOAT :=
        M (3, 1) * X + M (3, 2) * Y + M (3, 3) * Z + M (3, 4);
      W : constant LARGE_FLOAT :=
        M (4, 1) * X + M (4, 2) * Y + M (4, 3) * Z + M (4, 4);
   begin
      if W = 1.0 or else W = 0.0 then
         return ConstructPoint3D (RX, RY, RZ);
      else
         return ConstructPoint3D (RX / W, RY / W, RZ / W);
      end if;
   end Transform_Point;

   function Rotation_X (Angle : LARGE_FLOAT) return Transformation is
      C : constant LARGE_FLOAT := Cos (Angle);
      S : constant LARGE_FLOAT := Sin (Angle);
   begin
      return Rotation_Of
        ([1 => [1.0, 0.0, 0.0, 0.0],
          2 => [0.0, C,   -S,  0.0],
          3 => [0.0, S,   C,   0.0],
          4 => [0.0, 0.0, 0.0, 1.0]]);
   end Rotation_X;

   function Rotation_Y (Angle : LARGE_FLOAT) return Transformation is
      C : constant LARGE_FLOAT := Cos (Angle);
      S : constant LARGE_FLOAT := Sin (Angle);
   begin
      return Rotation_Of
        ([1 => [C,   0.0, S,   0.0],
          2 => [0.0, 1.0, 0.0, 0.0],
          3 => [-S,  0.0, C,   0.0],
          4 => [0.0, 0.0, 0.0, 1.0]]);
   end Rotation_Y;

   function Rotation_Z (Angle : LARGE_FLOAT) return Transformation is
      C : constant LARGE_FLOAT := Cos (Angle);
      S : constant LARGE_FLOAT := Sin (Angle);
   begin
      return Rotation_Of
        ([1 => [C,   -S,  0.0, 0.0],
          2 => [S,   C,   0.0, 0.0],
          3 => [0.0, 0.0, 1.0, 0.0],
          4 => [0.0, 0.0, 0.0, 1.0]]);
   end Rotation_Z;

   function Rotation (Axis : Vector3D; Angle : LARGE_FLOAT)
      return Transformation
   is
      K  : constant Vector3D := Normalize (Axis);
      X  : constant LARGE_FLOAT := GetX (K);
      Y  : constant LARGE_FLOAT := GetY (K);
      Z  : constant LARGE_FLOAT := GetZ (K);
      C  : constant LARGE_FLOAT := Cos (Angle);
      S  : constant LARGE_FLOAT := Sin (Angle);
      T  : constant LARGE_FLOAT := 1.0 - C;
   begin
      --  R = C·I + S·[k]x + T·k·kᵀ, where [k]x is the cross-product matrix
      --  ((0, -z, y), (z, 0, -x), (-y, x, 0)).
      return Rotation_Of
        ([1 => [T * X * X + C,     T * X * Y - S * Z, T * X * Z + S * Y, 0.0],
          2 => [T * X * Y + S * Z, T * Y * Y + C,     T * Y * Z - S * X, 0.0],
          3 => [T * X * Z - S * Y, T * Y * Z + S * X, T * Z * Z + C,     0.0],
          4 => [0.0,               0.0,               0.0,               1.0]]);
   end Rotation;

   function Skewing
     (XY, XZ, YX, YZ, ZX, ZY : LARGE_FLOAT := 0.0) return Transformation
   is
      M : constant Matrices.Matrix4 :=
        [1 => [1.0, XY,  XZ,  0.0],
         2 => [YX,  1.0, YZ,  0.0],
         3 => [ZX,  ZY,  1.0, 0.0],
         4 => [0.0, 0.0, 0.0, 1.0]];
   begin
      return (M => M, Inv => Matrices.Inverse (M));
   end Skewing;

   function From_Matrix (M : Matrices.Matrix4) return Transformation is
     (M => M, Inv => Matrices.Inverse (M));

   function Image (T : Transformation) return String is
     ("M = " & Matrices.Image (T.M) & ", inverse = "
      & Matrices.Image (T.Inv));

end M_Dart.Transformations;
