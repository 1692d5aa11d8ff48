with Ada.Numerics.Generic_Elementary_Functions;
with M_Dart.Lights;
with M_Dart.Materials; use M_Dart.Materials;

package body M_Dart.Integrators.Ray_Cast is

   use type Lights.Light_Kind;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   function Offset (P : Point3D) return LARGE_FLOAT is
     (1.0E-6 * (1.0 + LARGE_FLOAT'Max
                  (abs GetX (P), LARGE_FLOAT'Max (abs GetY (P),
                                                  abs GetZ (P)))));

   function Escaped (W : Scenes.World) return RGB_Color is
     (if W.Environment.Present
      then W.Environment.Color * W.Environment.Intensity
      else W.Settings.Background);

   function Shade
     (W : Scenes.World; Hit : Hit_Record; Towards_Eye : Vector3D;
      Counters : in out Ray_Counters) return RGB_Color
   is
      Given : constant Material := Scenes.Material_Of (W, Hit.Material);
      --  Shade the side the ray comes from.
      N     : constant Normal3D := Face_Forward (Hit.Normal, Towards_Eye);
      Ng    : constant Normal3D :=
        Face_Forward (Hit.Geometric_Normal, Towards_Eye);
      M     : Material;
      Result : RGB_Color;
   begin
      if Given.Kind = Emissive then
         if Given.Two_Sided or else Hit.Geometric_Normal * Towards_Eye > 0.0
         then
            return Given.Color * Given.Strength;
         else
            return Black;
         end if;
      end if;
      M := Diffuse_Approximation (Given);
      Result := M.Color * Scenes.Ambient_Light (W) * M.Ambient;
      for Index in 1 .. Natural (W.Lights.Length) loop
         --  Element, not "for ... of": no shared tampering counter.
         if W.Lights.Element (Index).Kind /= Lights.Ambient then
            declare
               Incoming  : constant Lights.Incident_Light :=
                 Lights.Illuminate (W.Lights.Element (Index), Hit.Point);
               Cos_Theta : constant LARGE_FLOAT := N * Incoming.Direction;
               Lit       : Boolean :=
                 Cos_Theta > 0.0
                 and then Ng * Incoming.Direction > 0.0
                 and then not Is_Black (Incoming.Irradiance);
            begin
               if Lit then
                  Counters.Shadow := Counters.Shadow + 1;
                  Lit := not W.Root.Occluded
                   (Make_Ray (Hit.Point + Ng * Offset (Hit.Point),
                              Incoming.Direction),
                    0.0,
                    (if Incoming.Distance = LARGE_FLOAT'Last
                     then Infinity
                     else Incoming.Distance * (1.0 - 1.0E-9)));
               end if;
               if Lit then
                  declare
                     E : constant RGB_Color :=
                       Incoming.Irradiance * Cos_Theta;
                  begin
                     Result := Result + (M.Color * E) * (M.Diffuse * MyPI_Inv);
                     if M.Kind = Phong and then M.Specular > 0.0 then
                        declare
                           Mirror    : constant Vector3D :=
                             To_Vector (N) * (2.0 * Cos_Theta)
                             - Incoming.Direction;
                           Cos_Alpha : constant LARGE_FLOAT :=
                             Mirror * Towards_Eye;
                        begin
                           if Cos_Alpha > 0.0 then
                              Result := Result
                                + (M.Specular_Color * E)
                                  * (M.Specular * (M.Exponent + 2.0)
                                     * 0.5 * MyPI_Inv
                                     * Elementary.Exp
                                         (M.Exponent
                                          * Elementary.Log (Cos_Alpha)));
                           end if;
                        end;
                     end if;
                  end;
               end if;
            end;
         end if;
      end loop;
      return Result;
   end Shade;

   function Radiance
     (W : Scenes.World; R : Ray; Counters : in out Ray_Counters)
      return RGB_Color
   is
      Hit : Hit_Record;
   begin
      Counters.Camera := Counters.Camera + 1;
      if W.Root.Intersect (R, 0.0, Infinity, Hit) then
         return Shade (W, Hit, -Normalize (R.Direction), Counters);
      end if;
      return Escaped (W);
   end Radiance;

end M_Dart.Integrators.Ray_Cast;
