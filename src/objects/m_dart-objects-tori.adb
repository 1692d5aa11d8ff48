with Ada.Numerics.Generic_Elementary_Functions;
with M_Dart.Polynomials;           use M_Dart.Polynomials;
with M_Dart.Objects.Shape_Support; use M_Dart.Objects.Shape_Support;

package body M_Dart.Objects.Tori is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   type Torus_Access is access all Torus;

   function Create (Major, Minor : LARGE_FLOAT) return Object_Access is
      Result : constant Torus_Access := new Torus;
   begin
      Result.Major := Major;
      Result.Minor := Minor;
      return Object_Access (Result);
   end Create;

   function Implicit (Obj : Torus; P : Point3D) return LARGE_FLOAT is
     ((Distance_Squared_Org (P) + Obj.Major ** 2 - Obj.Minor ** 2) ** 2
      - 4.0 * Obj.Major ** 2 * (GetX (P) ** 2 + GetZ (P) ** 2));
   --  The quartic (|p|² + R² − r²)² − 4 R² (x² + z²): negative inside.

   function Tube (Obj : Torus; P : Point3D) return LARGE_FLOAT is
     ((Sqrt (GetX (P) ** 2 + GetZ (P) ** 2) - Obj.Major) ** 2
      + GetY (P) ** 2 - Obj.Minor ** 2);
   --  (ρ − R)² + y² − r², ρ = sqrt (x² + z²): the torus of the spec; the
   --  quartic is its product with (ρ + R)² + y² − r², which is positive on
   --  it and vanishes only on the inner "lemon" of a spindle torus
   --  (Minor > Major), which is not part of the surface.

   type Root_Points is array (1 .. 4) of Point3D;

   type Surface_Roots is record
      Count    : Natural := 0;
      T        : Root_Array := [others => 0.0];
      Point    : Root_Points := [others => Origin];
      Crossing : Root_Flags := [others => False];
   end record;
   --  The ray's points on the torus by increasing T, and whether the ray
   --  crosses the surface there (False: it only touches).

   Eps : constant LARGE_FLOAT := LARGE_FLOAT'Model_Epsilon;

   function Solve (Obj : Torus; R : Ray; T_Min, T_Max : LARGE_FLOAT)
     return Surface_Roots
   is
      Major2 : constant LARGE_FLOAT := Obj.Major ** 2;
      Minor2 : constant LARGE_FLOAT := Obj.Minor ** 2;
      Outer  : constant LARGE_FLOAT := Obj.Major + Obj.Minor;
      Pad    : constant LARGE_FLOAT := 1.0E-7 * Outer;
      Box    : constant Bounding_Box :=
        Make (ConstructPoint3D (-Outer - Pad, -Obj.Minor - Pad, -Outer - Pad),
              ConstructPoint3D (Outer + Pad, Obj.Minor + Pad, Outer + Pad));
      Result : Surface_Roots;
      T0, T1 : LARGE_FLOAT;
      L      : LARGE_FLOAT;
   begin
      if not Hit (Box, R, T_Min, T_Max, T0, T1) then
         return Result;
      end if;
      L := Length (R.Direction);
      if not (L > 0.0) or else not (T1 > T0) then
         return Result;
      end if;
      declare
         --  The ray from its entry into the box, with a unit direction and
         --  the parameter s = (t − T0)·|D|, the distance from there: the
         --  coefficients then have the size of the torus, whatever the
         --  ray's origin and length.
         O      : constant Point3D := Point_At (R, T0);
         D      : constant Vector3D := R.Direction / L;
         S_End  : constant LARGE_FLOAT := (T1 - T0) * L;
         OX     : constant LARGE_FLOAT := GetX (O);
         OY     : constant LARGE_FLOAT := GetY (O);
         OZ     : constant LARGE_FLOAT := GetZ (O);
         DX     : constant LARGE_FLOAT := GetX (D);
         DY     : constant LARGE_FLOAT := GetY (D);
         DZ     : constant LARGE_FLOAT := GetZ (D);
         DD     : constant LARGE_FLOAT := DX * DX + DY * DY + DZ * DZ;
         B      : constant LARGE_FLOAT := OX * DX + OY * DY + OZ * DZ;
         B_Abs  : constant LARGE_FLOAT :=
           abs (OX * DX) + abs (OY * DY) + abs (OZ * DZ);
         OO     : constant LARGE_FLOAT := OX * OX + OY * OY + OZ * OZ;
         K      : constant LARGE_FLOAT := OO + Major2 - Minor2;
         K_Abs  : constant LARGE_FLOAT := OO + Major2 + Minor2;
         D_XZ   : constant LARGE_FLOAT := DX * DX + DZ * DZ;
         OD_XZ  : constant LARGE_FLOAT := OX * DX + OZ * DZ;
         OD_Abs : constant LARGE_FLOAT := abs (OX * DX) + abs (OZ * DZ);
         O_XZ   : constant LARGE_FLOAT := OX * OX + OZ * OZ;
         --  (DD s² + 2 B s + K)² − 4 R² ((OX + s DX)² + (OZ + s DZ)²).
         P : constant Polynomial :=
           [0 => K * K - 4.0 * Major2 * O_XZ,
            1 => 4.0 * B * K - 8.0 * Major2 * OD_XZ,
            2 => 4.0 * B * B + 2.0 * DD * K - 4.0 * Major2 * D_XZ,
            3 => 4.0 * DD * B,
            4 => DD * DD];
         --  Each coefficient is a sum of a few rounded products: its error
         --  is below 8 eps times the sum of the magnitudes of its terms.
         U : constant Polynomial :=
           [0 => 8.0 * Eps * (K_Abs * K_Abs + 4.0 * Major2 * O_XZ),
            1 => 8.0 * Eps * (4.0 * B_Abs * K_Abs + 8.0 * Major2 * OD_Abs),
            2 => 8.0 * Eps * (4.0 * B_Abs * B_Abs + 2.0 * DD * K_Abs
                              + 4.0 * Major2 * D_XZ),
            3 => 8.0 * Eps * 4.0 * DD * B_Abs,
            4 => 8.0 * Eps * DD * DD];
         Roots    : Root_Array;
         Count    : Natural;
         Crossing : Root_Flags;
         S, T     : LARGE_FLOAT;
         Q        : Point3D;
      begin
         Roots_Between (P, 0.0, S_End, Roots, Count, Crossing, U);
         for I in 1 .. Count loop
            S := Roots (I);
            Q := O + D * S;
            if Crossing (I) then
               --  Newton steps on the unexpanded quartic along the ray
               --  (its coefficients above cancel a little), kept only when
               --  they bring the value closer to zero.
               for Step in 1 .. 2 loop
                  declare
                     F     : constant LARGE_FLOAT := Implicit (Obj, Q);
                     Slope : constant LARGE_FLOAT :=
                       4.0 * (Distance_Squared_Org (Q) + Major2 - Minor2)
                           * (To_Vector (Q) * D)
                       - 8.0 * Major2 * (GetX (Q) * DX + GetZ (Q) * DZ);
                     S_New : LARGE_FLOAT;
                     Q_New : Point3D;
                  begin
                     exit when F = 0.0 or else Slope = 0.0;
                     S_New := S - F / Slope;
                     exit when abs (S_New - S) > 1.0E-6 * Outer;
                     Q_New := O + D * S_New;
                     exit when abs Implicit (Obj, Q_New) >= abs F;
                     S := S_New;
                     Q := Q_New;
                  end;
               end loop;
            end if;
            if not Crossing (I) then
               --  The quartic only touches zero here; the torus proper may
               --  still be crossed, where both factors vanish together (a
               --  spindle torus's poles, on the axis): look at the sign of
               --  (ρ − R)² + y² − r² on either side.
               declare
                  Delta_S : constant LARGE_FLOAT := 1.0E-6 * Outer;
               begin
                  Crossing (I) :=
                    (Tube (Obj, O + D * (S - Delta_S)) < 0.0)
                    /= (Tube (Obj, O + D * (S + Delta_S)) < 0.0);
               end;
            end if;
            T := T0 + S / L;
            if T > T_Min and then T < T_Max
              and then abs Tube (Obj, Q) <= abs
                ((Sqrt (GetX (Q) ** 2 + GetZ (Q) ** 2) + Obj.Major) ** 2
                 + GetY (Q) ** 2 - Minor2)
            then
               Result.Count := Result.Count + 1;
               Result.T (Result.Count) := T;
               Result.Point (Result.Count) := Q;
               Result.Crossing (Result.Count) := Crossing (I);
            end if;
         end loop;
      end;
      return Result;
   end Solve;
   --  The roots of the quartic along R for t in (T_Min, T_Max) that lie on
   --  the torus proper (not on a spindle torus's inner lemon).

   function Surface_Hit (Obj : Torus; T : LARGE_FLOAT; P : Point3D)
     return Hit_Record
   is
      X   : constant LARGE_FLOAT := GetX (P);
      Y   : constant LARGE_FLOAT := GetY (P);
      Z   : constant LARGE_FLOAT := GetZ (P);
      Rho : constant LARGE_FLOAT := Sqrt (X * X + Z * Z);
      N   : Normal3D;
      V   : LARGE_FLOAT;
   begin
      if Rho > 0.0 then
         --  From the nearest point of the core circle, R (x, 0, z) / ρ.
         declare
            W : constant Vector3D :=
              ConstructVector3D (X - Obj.Major * X / Rho, Y,
                                 Z - Obj.Major * Z / Rho);
         begin
            N := (if Length_Squared (W) > 0.0 then To_Normal (Normalize (W))
                  else ConstructNormal3D (X / Rho, 0.0, Z / Rho));
         end;
      else
         --  A pole of a spindle torus, on the y axis.
         N := ConstructNormal3D (0.0, (if Y >= 0.0 then 1.0 else -1.0), 0.0);
      end if;
      if Y = 0.0 and then Rho - Obj.Major = 0.0 then
         V := 0.0;
      else
         V := Arctan (Y, Rho - Obj.Major) * MyPI2_Inv;
         if V < 0.0 then
            V := V + 1.0;
         end if;
      end if;
      return (T                => T,
              Point            => P,
              Object_Point     => P,
              Placement        => null,
              Normal           => N,
              Geometric_Normal => N,
              UV               => ConstructPoint2D (Longitude (X, Z),
                                                    Clamp_Unit (V)),
              DPDU             =>
                (if Rho > 0.0
                 then ConstructVector3D (MyPI2 * Z, 0.0, -MyPI2 * X)
                 else ConstructVector3D (MyPI2, 0.0, 0.0)),
              --  v = atan2 (y, rho - major) / 2 pi, around the tube.
              DPDV             =>
                (if Rho > 0.0
                 then ConstructVector3D (-MyPI2 * Y * X / Rho,
                                         MyPI2 * (Rho - Obj.Major),
                                         -MyPI2 * Y * Z / Rho)
                 else Zero_Vector),
              Curvature        => 1.0 / Obj.Minor,
              Material         => No_Material,
              Casts_Shadows    => True,
              Emitter          => No_Emitter);
   end Surface_Hit;

   overriding function Intersect
     (Obj : Torus; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Roots : constant Surface_Roots := Solve (Obj, R, T_Min, T_Max);
   begin
      if Roots.Count = 0 then
         return False;
      end if;
      Hit := Surface_Hit (Obj, Roots.T (1), Roots.Point (1));
      Set_Object_Properties (Obj, Hit);
      return True;
   end Intersect;

   overriding function Bounds (Obj : Torus) return Bounding_Box is
     (Make (ConstructPoint3D (-(Obj.Major + Obj.Minor), -Obj.Minor,
                              -(Obj.Major + Obj.Minor)),
            ConstructPoint3D (Obj.Major + Obj.Minor, Obj.Minor,
                              Obj.Major + Obj.Minor)));

   overriding procedure Crossings
     (Obj : Torus; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      Roots : constant Surface_Roots := Solve (Obj, R, T_Min, T_Max);
      Hit   : Hit_Record;
   begin
      for I in 1 .. Roots.Count loop
         --  A root where the ray only touches the surface is no crossing.
         if Roots.Crossing (I) then
            Hit := Surface_Hit (Obj, Roots.T (I), Roots.Point (I));
            Set_Object_Properties (Obj, Hit);
            Add (List, Hit);
         end if;
      end loop;
   end Crossings;

   overriding function Contains (Obj : Torus; P : Point3D) return Boolean is
     (Tube (Obj, P) < 0.0);

end M_Dart.Objects.Tori;
