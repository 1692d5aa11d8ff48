with Ada.Numerics.Generic_Elementary_Functions;

package body M_Dart.Lights is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   function Spot_Factor (L : Light; Outgoing : Vector3D) return LARGE_FLOAT
   is
      --  Outgoing: the unit direction from the light to the point.
      Axis_Vector : constant Vector3D := L.Target - L.Position;
      Cos_Outer   : constant LARGE_FLOAT :=
        Elementary.Cos (L.Angle * MyPI / 180.0);
      Cos_Inner   : constant LARGE_FLOAT :=
        Elementary.Cos (LARGE_FLOAT'Min (L.Falloff_Angle, L.Angle)
                        * MyPI / 180.0);
      Cos_Theta   : LARGE_FLOAT;
      X           : LARGE_FLOAT;
   begin
      if Length_Squared (Axis_Vector) = 0.0 then
         return 0.0;
      end if;
      Cos_Theta := Outgoing * Normalize (Axis_Vector);
      if Cos_Theta >= Cos_Inner then
         return 1.0;
      elsif Cos_Theta <= Cos_Outer then
         return 0.0;
      end if;
      --  Smoothstep between the outer and the inner cone.
      X := (Cos_Theta - Cos_Outer) / (Cos_Inner - Cos_Outer);
      return X * X * (3.0 - 2.0 * X);
   end Spot_Factor;

   function Illuminate (L : Light; P : Point3D) return Incident_Light is
   begin
      case L.Kind is
         when Point | Spot =>
            declare
               To_Light : constant Vector3D := L.Position - P;
               R2       : constant LARGE_FLOAT := Length_Squared (To_Light);
            begin
               if R2 = 0.0 then
                  return (ConstructVector3D (0.0, 1.0, 0.0), 0.0, Black);
               end if;
               return
                 (Direction  => To_Light / Length (To_Light),
                  Distance   => Length (To_Light),
                  Irradiance =>
                    (case L.Falloff is
                        when Quadratic => L.Color * (L.Intensity / R2),
                        when None      => L.Color * L.Intensity)
                    * (if L.Kind = Spot
                       then Spot_Factor (L, -To_Light / Length (To_Light))
                       else 1.0));
            end;
         when Directional =>
            return (Direction  => -L.Direction,
                    Distance   => LARGE_FLOAT'Last,
                    Irradiance => L.Color * L.Intensity);
         when Ambient =>
            return (ConstructVector3D (0.0, 1.0, 0.0), 0.0, Black);
      end case;
   end Illuminate;

end M_Dart.Lights;
