with Ada.Numerics.Generic_Elementary_Functions;

package body M_Dart.Objects.Shape_Support is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   Sqrt_Third : constant := 0.57735_02691_89625_76450_91487_80502;
   --  The coordinates of a unit vector along (1, 1, 1).

   Big : constant LARGE_FLOAT := LARGE_FLOAT'Last;

   procedure Perpendicular_Axes (Axis : Vector3D; U, V : out Vector3D) is
      Flip : constant Boolean := GetY (Axis) < 0.0;
      --  The rotation by pi about x, F (x, y, z) = (x, -y, -z), takes the
      --  problem for an axis below the xz-plane to one above it, where the
      --  formula below has no cancellation.
      AX : constant LARGE_FLOAT := GetX (Axis);
      AY : constant LARGE_FLOAT :=
        (if Flip then -GetY (Axis) else GetY (Axis));
      AZ : constant LARGE_FLOAT :=
        (if Flip then -GetZ (Axis) else GetZ (Axis));
      H  : constant LARGE_FLOAT := 1.0 / (1.0 + AY);
      --  The rotation about y × a by the angle between y and a
      --  (Rodrigues: R = I + K + K² / (1 + y·a), K = [y × a]x) applied to x
      --  and z.
      UX : constant LARGE_FLOAT := 1.0 - AX * AX * H;
      UY : constant LARGE_FLOAT := -AX;
      UZ : constant LARGE_FLOAT := -AX * AZ * H;
      VX : constant LARGE_FLOAT := -AX * AZ * H;
      VY : constant LARGE_FLOAT := -AZ;
      VZ : constant LARGE_FLOAT := 1.0 - AZ * AZ * H;
   begin
      if Flip then
         U := Normalize (ConstructVector3D (UX, -UY, -UZ));
         V := Normalize (ConstructVector3D (VX, -VY, -VZ));
      else
         U := Normalize (ConstructVector3D (UX, UY, UZ));
         V := Normalize (ConstructVector3D (VX, VY, VZ));
      end if;
   end Perpendicular_Axes;

   function Axis_Frame (Base, Top : Point3D; Radius : LARGE_FLOAT)
      return Transformation
   is
      Height : constant LARGE_FLOAT := Distance (Base, Top);
      A      : constant Vector3D := (Top - Base) / Height;
      U, V   : Vector3D;
   begin
      Perpendicular_Axes (A, U, V);
      return Translation (To_Vector (Base))
        * From_Matrix
            ([1 => [GetX (U), GetX (A), GetX (V), 0.0],
              2 => [GetY (U), GetY (A), GetY (V), 0.0],
              3 => [GetZ (U), GetZ (A), GetZ (V), 0.0],
              4 => [0.0, 0.0, 0.0, 1.0]])
        * Scaling (ConstructVector3D (Radius, Height, Radius));
   end Axis_Frame;

   function Disk_Bounds
     (Center : Point3D; Axis : Vector3D; Radius : LARGE_FLOAT)
      return Bounding_Box
   is
      function Extent (C : LARGE_FLOAT) return LARGE_FLOAT is
        (Radius * Sqrt (LARGE_FLOAT'Max (0.0, 1.0 - C * C)));
      E : constant Vector3D :=
        ConstructVector3D (Extent (GetX (Axis)), Extent (GetY (Axis)),
                           Extent (GetZ (Axis)));
   begin
      return Make (Center - E, Center + E);
   end Disk_Bounds;

   function Longitude (X, Z : LARGE_FLOAT) return LARGE_FLOAT is
     (if X = 0.0 and then Z = 0.0 then 0.5
      else Clamp_Unit (0.5 + Arctan (X, Z) * MyPI2_Inv));

   -----------------------
   -- The unit frustum  --
   -----------------------

   type Interval is record
      Low, High         : LARGE_FLOAT;
      Low_Part, High_Part : Frustum_Part;
   end record;
   --  Parameters Low .. High of a line, and the surface each end lies on.

   procedure Frustum_Intersections
     (R         : Ray;
      Ratio     : LARGE_FLOAT;
      Open      : Boolean;
      T_Min     : LARGE_FLOAT;
      T_Max     : LARGE_FLOAT;
      Hits      : out Frustum_Hit_Array;
      Count     : out Natural;
      Touching  : out Boolean)
   is
      M    : constant LARGE_FLOAT := LARGE_FLOAT'Max (1.0, Ratio);
      Pad  : constant LARGE_FLOAT := 1.0E-7 * M;
      Box  : constant Bounding_Box :=
        Make (ConstructPoint3D (-M - Pad, -Pad, -M - Pad),
              ConstructPoint3D (M + Pad, 1.0 + Pad, M + Pad));
      T0, T1 : LARGE_FLOAT;

      O      : Point3D;
      D      : constant Vector3D := R.Direction;
      OX, OY, OZ, DX, DY, DZ : LARGE_FLOAT;
      K1, S0, DS, A, HB, C, Disc, Q, R1, R2 : LARGE_FLOAT;
      Real_Roots : Boolean := False;

      procedure Add (S : LARGE_FLOAT; Part : Frustum_Part) is
         T : constant LARGE_FLOAT := T0 + S;
      begin
         if abs S < Big and then T > T_Min and then T < T_Max then
            Count := Count + 1;
            Hits (Count) := (T => T, Part => Part, Point => O + D * S);
         end if;
      end Add;
      --  Record the point at S (from the moved origin) if its t is in the
      --  interval.

      procedure Solid is
         Slab   : Interval;
         Pieces : array (1 .. 2) of Interval;
         N      : Natural := 0;
         Best   : Interval := (0.0, -1.0, Side, Side);
         Found  : Boolean := False;
         Lo, Hi : LARGE_FLOAT;
         Part_Lo, Part_Hi : Frustum_Part;
      begin
         --  The slab 0 <= y <= 1.
         if DY /= 0.0 then
            declare
               Y0 : constant LARGE_FLOAT := -OY / DY;
               Y1 : constant LARGE_FLOAT := (1.0 - OY) / DY;
            begin
               Slab := (if DY > 0.0 then (Y0, Y1, Base_Cap, Top_Cap)
                        else (Y1, Y0, Top_Cap, Base_Cap));
            end;
         elsif OY >= 0.0 and then OY <= 1.0 then
            Slab := (-Big, Big, Base_Cap, Top_Cap);
         else
            return;
         end if;
         --  Where the quadric function is negative: one interval, two
         --  half-lines (A < 0: the line crosses both nappes), or all.
         if A > 0.0 then
            if Real_Roots then
               N := 1;
               Pieces (1) := (R1, R2, Side, Side);
            end if;
         elsif A < 0.0 then
            if Real_Roots then
               N := 2;
               Pieces (1) := (-Big, R1, Side, Side);
               Pieces (2) := (R2, Big, Side, Side);
            else
               N := 1;
               Pieces (1) := (-Big, Big, Side, Side);
            end if;
         elsif HB /= 0.0 then
            N := 1;
            Pieces (1) := (if HB > 0.0 then (-Big, -C / (2.0 * HB), Side, Side)
                           else (-C / (2.0 * HB), Big, Side, Side));
         elsif C < 0.0 then
            N := 1;
            Pieces (1) := (-Big, Big, Side, Side);
         end if;
         --  Each piece clipped to the slab; within the slab the solid is
         --  convex, so at most one piece is really there: keep the longest
         --  (rounding may leave a sliver of the other nappe at an apex).
         for I in 1 .. N loop
            if Pieces (I).Low > Slab.Low then
               Lo := Pieces (I).Low;
               Part_Lo := Side;
            else
               Lo := Slab.Low;
               Part_Lo := Slab.Low_Part;
            end if;
            if Pieces (I).High < Slab.High then
               Hi := Pieces (I).High;
               Part_Hi := Side;
            else
               Hi := Slab.High;
               Part_Hi := Slab.High_Part;
            end if;
            if Lo <= Hi
              and then (not Found or else Hi - Lo > Best.High - Best.Low)
            then
               Best := (Lo, Hi, Part_Lo, Part_Hi);
               Found := True;
            end if;
         end loop;
         if Found then
            Touching := Best.Low = Best.High;
            Add (Best.Low, Best.Low_Part);
            if not Touching then
               Add (Best.High, Best.High_Part);
            end if;
         end if;
      end Solid;

      procedure Tube is
         procedure Try (S : LARGE_FLOAT) is
            Y : constant LARGE_FLOAT := OY + S * DY;
         begin
            if Y >= 0.0 and then Y <= 1.0 then
               Add (S, Side);
            end if;
         end Try;
      begin
         if A /= 0.0 then
            if Real_Roots then
               Try (R1);
               if R2 /= R1 then
                  Try (R2);
               else
                  Touching := True;
               end if;
            end if;
         elsif HB /= 0.0 then
            Try (-C / (2.0 * HB));
         end if;
      end Tube;

   begin
      Hits := [others => (T => 0.0, Part => Side, Point => Origin)];
      Count := 0;
      Touching := False;
      if not Hit (Box, R, T_Min, T_Max, T0, T1) then
         return;
      end if;
      O := Point_At (R, T0);
      OX := GetX (O);
      OY := GetY (O);
      OZ := GetZ (O);
      DX := GetX (D);
      DY := GetY (D);
      DZ := GetZ (D);
      --  f (s) = x² + z² − s (y)² along O + s D: A s² + 2 HB s + C.
      K1 := 1.0 - Ratio;
      S0 := 1.0 - K1 * OY;
      DS := -K1 * DY;
      A := DX * DX + DZ * DZ - DS * DS;
      HB := OX * DX + OZ * DZ - S0 * DS;
      C := OX * OX + OZ * OZ - S0 * S0;
      if A /= 0.0 then
         Disc := HB * HB - A * C;
         if abs Disc <= 8.0 * LARGE_FLOAT'Model_Epsilon
                         * (HB * HB + abs (A * C))
         then
            --  Zero within its rounding error: the line touches the
            --  quadric (a tangent ray), whichever sign rounding gave.
            Disc := 0.0;
         end if;
         if Disc >= 0.0 then
            Real_Roots := True;
            Q := -(HB + (if HB >= 0.0 then Sqrt (Disc) else -Sqrt (Disc)));
            if Disc = 0.0 then
               --  The double root, once (Q / A and C / Q may differ in the
               --  last place).
               R1 := -HB / A;
               R2 := R1;
            else
               R1 := LARGE_FLOAT'Min (Q / A, C / Q);
               R2 := LARGE_FLOAT'Max (Q / A, C / Q);
            end if;
         end if;
      end if;
      if Open then
         Tube;
      else
         Solid;
      end if;
   end Frustum_Intersections;

   function Frustum_Surface
     (Frame : Transformation; Ratio : LARGE_FLOAT; H : Frustum_Hit)
      return Hit_Record
   is
      X : constant LARGE_FLOAT := GetX (H.Point);
      Y : LARGE_FLOAT := GetY (H.Point);
      Z : constant LARGE_FLOAT := GetZ (H.Point);
      N        : Normal3D;
      UV       : Point2D;
      DPDU     : Vector3D;
      DPDV     : Vector3D := Zero_Vector;
      Bend     : LARGE_FLOAT := 0.0;
      --  The curvature in the unit frustum's space.
   begin
      case H.Part is
         when Side =>
            declare
               Rho : constant LARGE_FLOAT := Sqrt (X * X + Z * Z);
            begin
               if Rho > 0.0 then
                  --  The gradient of x² + z² − s (y)², divided by 2 Rho
                  --  (Rho = s (y) on the surface).
                  N := ConstructNormal3D (X / Rho, 1.0 - Ratio, Z / Rho);
                  DPDU := ConstructVector3D (MyPI2 * Z, 0.0, -MyPI2 * X);
                  --  v = y along the side, whose radius shrinks by
                  --  (1 - Ratio) per unit of y.
                  DPDV := ConstructVector3D (-(1.0 - Ratio) * X / Rho, 1.0,
                                             -(1.0 - Ratio) * Z / Rho);
                  Bend := 1.0 / Rho;
               else
                  --  The apex of a cone.
                  N := ConstructNormal3D (0.0, 1.0, 0.0);
                  DPDU := ConstructVector3D (MyPI2, 0.0, 0.0);
               end if;
               UV := ConstructPoint2D (Longitude (X, Z), Clamp_Unit (Y));
            end;
         when Base_Cap =>
            Y := 0.0;
            N := ConstructNormal3D (0.0, -1.0, 0.0);
            UV := ConstructPoint2D (Clamp_Unit (0.5 * (X + 1.0)),
                                    Clamp_Unit (0.5 * (Z + 1.0)));
            DPDU := ConstructVector3D (2.0, 0.0, 0.0);
            DPDV := ConstructVector3D (0.0, 0.0, 2.0);
         when Top_Cap =>
            Y := 1.0;
            N := ConstructNormal3D (0.0, 1.0, 0.0);
            if Ratio > 0.0 then
               UV := ConstructPoint2D (Clamp_Unit (0.5 * (X / Ratio + 1.0)),
                                       Clamp_Unit (0.5 * (Z / Ratio + 1.0)));
               DPDU := ConstructVector3D (2.0 * Ratio, 0.0, 0.0);
               DPDV := ConstructVector3D (0.0, 0.0, 2.0 * Ratio);
            else
               --  The "cap" of a cone is its apex, a point.
               UV := ConstructPoint2D (0.5, 0.5);
               DPDU := ConstructVector3D (2.0, 0.0, 0.0);
            end if;
      end case;
      return (T                => H.T,
              Point            => Apply (Frame, ConstructPoint3D (X, Y, Z)),
              Object_Point     => Apply (Frame, ConstructPoint3D (X, Y, Z)),
              Placement        => null,
              Normal           => Normalize (Apply (Frame, N)),
              Geometric_Normal => Normalize (Apply (Frame, N)),
              UV               => UV,
              DPDU             => Apply (Frame, DPDU),
              DPDV             => Apply (Frame, DPDV),
              Curvature        =>
                Bend / Length (Apply (Frame, ConstructVector3D
                                        (Sqrt_Third, Sqrt_Third,
                                         Sqrt_Third))),
              Material         => No_Material,
              Casts_Shadows    => True,
              Emitter          => No_Emitter);
   end Frustum_Surface;

   function Frustum_Contains (Ratio : LARGE_FLOAT; P : Point3D)
      return Boolean
   is
      X : constant LARGE_FLOAT := GetX (P);
      Y : constant LARGE_FLOAT := GetY (P);
      Z : constant LARGE_FLOAT := GetZ (P);
      S : constant LARGE_FLOAT := 1.0 - (1.0 - Ratio) * Y;
   begin
      return Y > 0.0 and then Y < 1.0 and then X * X + Z * Z < S * S;
   end Frustum_Contains;

end M_Dart.Objects.Shape_Support;
