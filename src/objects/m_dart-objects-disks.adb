with Ada.Numerics.Generic_Elementary_Functions;
with M_Dart.Objects.Shape_Support; use M_Dart.Objects.Shape_Support;

package body M_Dart.Objects.Disks is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   type Disk_Access is access all Disk;

   function Create
     (Center : Point3D; Normal : Vector3D; Radius, Hole : LARGE_FLOAT)
      return Object_Access
   is
      Result : constant Disk_Access := new Disk;
      N      : constant Vector3D := Normalize (Normal);
   begin
      Result.Center := Center;
      Result.Normal := To_Normal (N);
      Perpendicular_Axes (N, Result.U_Axis, Result.V_Axis);
      Result.Radius := Radius;
      Result.Hole := Hole;
      return Object_Access (Result);
   end Create;

   overriding function Intersect
     (Obj : Disk; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Denominator : constant LARGE_FLOAT := Obj.Normal * R.Direction;
      T           : LARGE_FLOAT;
   begin
      if Denominator = 0.0 then
         return False;
      end if;
      T := (Obj.Normal * (Obj.Center - R.Origin)) / Denominator;
      if not (T > T_Min and then T < T_Max) then
         return False;
      end if;
      declare
         W  : constant Vector3D := Point_At (R, T) - Obj.Center;
         --  Local coordinates in the frame (U, Normal, V).
         X  : constant LARGE_FLOAT := W * Obj.U_Axis;
         Z  : constant LARGE_FLOAT := W * Obj.V_Axis;
         R2 : constant LARGE_FLOAT := X * X + Z * Z;
         Rho : LARGE_FLOAT;
      begin
         if R2 > Obj.Radius * Obj.Radius or else R2 < Obj.Hole * Obj.Hole
         then
            return False;
         end if;
         Rho := Elementary.Sqrt (R2);
         Hit := (T                => T,
                 Point            => Obj.Center + Obj.U_Axis * X
                                     + Obj.V_Axis * Z,
                 Object_Point     => Obj.Center + Obj.U_Axis * X
                                     + Obj.V_Axis * Z,
                 Placement        => null,
                 Normal           => Obj.Normal,
                 Geometric_Normal => Obj.Normal,
                 UV               => ConstructPoint2D
                   (Longitude (X, Z),
                    Clamp_Unit ((Obj.Radius - Rho)
                                / (Obj.Radius - Obj.Hole))),
                 DPDU             =>
                   (if Rho > 0.0
                    then MyPI2 * (Obj.U_Axis * Z - Obj.V_Axis * X)
                    else MyPI2 * Obj.U_Axis * Obj.Radius),
                 --  v = (radius - rho) / (radius - hole): inwards.
                 DPDV             =>
                   (if Rho > 0.0
                    then (Obj.U_Axis * X + Obj.V_Axis * Z)
                         * (-(Obj.Radius - Obj.Hole) / Rho)
                    else Zero_Vector),
                 Curvature        => 0.0,
                 Material         => No_Material,
                 Casts_Shadows    => True,
                 Emitter          => No_Emitter);
         Set_Object_Properties (Obj, Hit);
         return True;
      end;
   end Intersect;

   overriding function Bounds (Obj : Disk) return Bounding_Box is
     (Disk_Bounds (Obj.Center, To_Vector (Obj.Normal), Obj.Radius));

end M_Dart.Objects.Disks;
