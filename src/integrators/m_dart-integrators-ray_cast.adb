with Ada.Numerics.Generic_Elementary_Functions;
with M_Dart.Lights;
with M_Dart.Lights.Sampling;
with M_Dart.Integrators.Ambient_Occlusion;

package body M_Dart.Integrators.Ray_Cast is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   use type Lights.Light_Kind;
   use type Materials.Material_Kind;

   function Offset (P : Point3D) return LARGE_FLOAT is
     (1.0E-6 * (1.0 + LARGE_FLOAT'Max
                  (abs GetX (P), LARGE_FLOAT'Max (abs GetY (P),
                                                  abs GetZ (P)))));

   function Beer_Lambert (Absorption : RGB_Color; Distance : LARGE_FLOAT)
     return RGB_Color is
     (Elementary.Exp (-Absorption.R * Distance),
      Elementary.Exp (-Absorption.G * Distance),
      Elementary.Exp (-Absorption.B * Distance));

   function Escaped (W : Scenes.World) return RGB_Color is
     (if W.Environment.Present
      then W.Environment.Color * W.Environment.Intensity
      else W.Settings.Background);

   function Escaped (W : Scenes.World; Direction : Vector3D)
     return RGB_Color is
     (if W.Environment.Present and then W.Environment.Picture.Width > 0
      then Lights.Sampling.Environment_Radiance (W.Light_Set.all, Direction)
      else Escaped (W));

   function Ambient_Term
     (W           : Scenes.World;
      M           : Materials.Material;
      B           : BRDFs.BSDF;
      Hit         : Hit_Record;
      Towards_Eye : Vector3D;
      Sampler     : in out Samplers.Pixel_Sampler;
      Counters    : in out Ray_Counters) return RGB_Color is
   begin
      if BRDFs.Is_Specular_Only (B) or else M.Ambient = 0.0 then
         return Black;
      end if;
      return M.Color * M.Ambient
        * Ambient_Occlusion.Ambient_Light
            (W, Hit.Point, Face_Forward (Hit.Normal, Towards_Eye),
             Face_Forward (Hit.Geometric_Normal, Towards_Eye),
             Sampler, Counters);
   end Ambient_Term;

   function Own_Sampler return Samplers.Pixel_Sampler is
   begin
      return S : Samplers.Pixel_Sampler :=
        Samplers.Create (Samplers.Random_Sampler, 1, 1)
      do
         Samplers.Start_Pixel_Sample (S, 0, 0, 0);
      end return;
   end Own_Sampler;
   --  For the calls that bring no sampler.

   function Shading_Frame
     (Hit : Hit_Record; B : BRDFs.BSDF; Towards_Eye : Vector3D)
      return Frames.Frame is
     (Frames.From_Normal
        (To_Vector (if BRDFs.Transmits (B) then Hit.Normal
                    else Face_Forward (Hit.Normal, Towards_Eye))));

   function Ambient_Term
     (W : Scenes.World; M : Materials.Material; B : BRDFs.BSDF)
      return RGB_Color is
     (if BRDFs.Is_Specular_Only (B) then Black
      else M.Color * Scenes.Ambient_Light (W) * M.Ambient);

   function Direct_Light
     (W           : Scenes.World;
      Hit         : Hit_Record;
      B           : BRDFs.BSDF;
      Shading     : Frames.Frame;
      Towards_Eye : Vector3D;
      Counters    : in out Ray_Counters) return RGB_Color
   is
      --  The geometric normal on the eye's side.
      Ng     : constant Normal3D :=
        Face_Forward (Hit.Geometric_Normal, Towards_Eye);
      Wo     : constant Vector3D := Frames.To_Local (Shading, Towards_Eye);
      Result : RGB_Color := Black;
   begin
      if BRDFs.Is_Specular_Only (B) then
         return Black;
      end if;
      for Index in 1 .. Natural (W.Lights.Length) loop
         --  Element, not "for ... of": no shared tampering counter.
         if W.Lights.Element (Index).Kind /= Lights.Ambient then
            declare
               Incoming : constant Lights.Incident_Light :=
                 Lights.Illuminate (W.Lights.Element (Index), Hit.Point);
               Front    : constant Boolean :=
                 Ng * Incoming.Direction > 0.0;
               Wi       : constant Vector3D :=
                 Frames.To_Local (Shading, Incoming.Direction);
               F        : RGB_Color := Black;
            begin
               if not Is_Black (Incoming.Irradiance)
                 and then (Front or else BRDFs.Transmits (B))
               then
                  F := BRDFs.Evaluate (B, Wo, Wi);
               end if;
               if not Is_Black (F) then
                  Counters.Shadow := Counters.Shadow + 1;
                  if not W.Root.Occluded
                    (Make_Ray (Hit.Point
                                 + (if Front then Ng else -Ng)
                                   * Offset (Hit.Point),
                               Incoming.Direction),
                     0.0,
                     (if Incoming.Distance = LARGE_FLOAT'Last
                      then Infinity
                      else Incoming.Distance * (1.0 - 1.0E-9)))
                  then
                     Result := Result
                       + F * Incoming.Irradiance * abs GetZ (Wi);
                  end if;
               end if;
            end;
         end if;
      end loop;
      return Result;
   end Direct_Light;

   function Shade
     (W           : Scenes.World;
      Hit         : Hit_Record;
      Towards_Eye : Vector3D;
      Sampler     : in out Samplers.Pixel_Sampler;
      Counters    : in out Ray_Counters;
      Footprint   : Textures.Footprint := Textures.No_Footprint)
      return RGB_Color
   is
      Given : constant Materials.Material :=
        Scenes.Material_At (W, Hit, Footprint);
   begin
      if Given.Kind = Materials.Emissive then
         return Materials.Emitted
           (Given, Hit.Geometric_Normal * Towards_Eye > 0.0);
      end if;
      declare
         Exact : constant BRDFs.BSDF := BRDFs.For_Material (Given);
         --  Mirror and glass reflect nothing but their surroundings, which
         --  this integrator does not follow: a diffuse approximation.
         M     : constant Materials.Material :=
           (if BRDFs.Is_Specular_Only (Exact)
            then Materials.Diffuse_Approximation (Given) else Given);
         B     : constant BRDFs.BSDF :=
           (if BRDFs.Is_Specular_Only (Exact) then BRDFs.For_Material (M)
            else Exact);
      begin
         return Ambient_Term (W, M, B, Hit, Towards_Eye, Sampler, Counters)
           + Direct_Light (W, Hit, B, Shading_Frame (Hit, B, Towards_Eye),
                           Towards_Eye, Counters);
      end;
   end Shade;

   function Shade
     (W : Scenes.World; Hit : Hit_Record; Towards_Eye : Vector3D;
      Counters : in out Ray_Counters) return RGB_Color
   is
      Sampler : Samplers.Pixel_Sampler := Own_Sampler;
   begin
      return Shade (W, Hit, Towards_Eye, Sampler, Counters);
   end Shade;

   function Radiance
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Ray_Counters) return RGB_Color
   is
      Hit : Hit_Record;
   begin
      Counters.Camera := Counters.Camera + 1;
      if W.Root.Intersect (R, 0.0, Infinity, Hit) then
         Scenes.Apply_Bump (W, Hit);
         return Shade (W, Hit, -Normalize (R.Direction), Sampler, Counters,
                       (if Scenes.Needs_Footprint (W, Hit)
                        then Scenes.Pixel_Footprint (W, R, Hit)
                        else Textures.No_Footprint));
      end if;
      return Escaped (W, Normalize (R.Direction));
   end Radiance;

   function Radiance
     (W : Scenes.World; R : Ray; Counters : in out Ray_Counters)
      return RGB_Color
   is
      Sampler : Samplers.Pixel_Sampler := Own_Sampler;
   begin
      return Radiance (W, R, Sampler, Counters);
   end Radiance;

end M_Dart.Integrators.Ray_Cast;
