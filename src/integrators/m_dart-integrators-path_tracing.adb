with M_Dart.Math3D;     use M_Dart.Math3D;
with M_Dart.Materials;
with M_Dart.BRDFs;
with M_Dart.Frames;
with M_Dart.Textures;
with M_Dart.Lights.Sampling;
with M_Dart.Integrators.Ray_Cast;
with M_Dart.Integrators.Area_Lighting;

package body M_Dart.Integrators.Path_Tracing is

   package LS renames Lights.Sampling;
   use type Materials.Material_Kind;

   function Side (Ng : Normal3D; D : Vector3D) return Normal3D
     renames Ray_Cast.Leaving_Side;
   function Attenuation (Absorption : RGB_Color; Distance : LARGE_FLOAT)
     return RGB_Color renames Ray_Cast.Beer_Lambert;

   function Trace
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Ray_Counters;
      Using    : Strategy) return RGB_Color;
   --  The path tracer proper; Radiance guards its result.

   function Trace
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Ray_Counters;
      Using    : Strategy) return RGB_Color
   is
      function Weight (Sampled, Other : LARGE_FLOAT) return LARGE_FLOAT is
        (case Using is
            when Multiple_Importance => Area_Lighting.Power_Heuristic
                                          (Sampled, Other),
            when Light_Sampling      => 0.0,
            when BSDF_Sampling       => 1.0);
      --  The weight of emission found by a BSDF sample of density Sampled,
      --  light sampling having density Other there.


      Set        : LS.Light_Set renames W.Light_Set.all;
      Result     : RGB_Color := Black;
      Throughput : RGB_Color := White;
      Current    : Ray := R;
      Depth      : Natural := 0;
      --  Bounces made so far.
      Whole      : Boolean := True;
      --  Whether emission found next counts whole: at the camera and after
      --  a delta lobe, where no light sample competed for it.
      Last_Pdf   : LARGE_FLOAT := 0.0;
      --  The BSDF density of the direction of Current (non-delta).
      Last_Point : Point3D := Origin;
      --  Where Current starts (the vertex the light sample was taken at).
      Eta_Scale  : LARGE_FLOAT := 1.0;
      --  The product of the squared relative indices crossed, which undoes
      --  the 1 / eta² radiance scaling of refraction for Russian roulette.
      Absorption : RGB_Color := Black;
      --  Of the medium Current travels in (inside glass).
      Cone       : Textures.Ray_Cone := Scenes.Camera_Cone (W);
      --  The ray cone of Current (from the pixel, widened at each bounce),
      --  over which image textures are filtered.
   begin
      Counters.Camera := Counters.Camera + 1;
      loop
         declare
            Hit     : Hit_Record;
            Towards : Vector3D;
         begin
            if not W.Root.Intersect (Current, 0.0, Infinity, Hit) then
               declare
                  D : constant Vector3D := Normalize (Current.Direction);
               begin
                  if not W.Environment.Present then
                     --  The background is seen, but lights nothing.
                     return (if Whole
                             then Result + Throughput * W.Settings.Background
                             else Result);
                  end if;
                  return Result + Throughput
                    * LS.Environment_Radiance (Set, D)
                    * (if Whole then 1.0
                       else Weight (Last_Pdf, LS.Environment_Pdf (Set, D)));
               end;
            end if;
            Towards := -Normalize (Current.Direction);
            Scenes.Apply_Bump (W, Hit);
            if not Is_Black (Absorption) then
               Throughput := Throughput * Attenuation
                 (Absorption, Hit.T * Length (Current.Direction));
            end if;

            declare
               M  : constant Materials.Material :=
                 Scenes.Material_At (W, Hit, Current, Cone);
               B  : constant BRDFs.BSDF := BRDFs.For_Material (M);
               P  : constant Point3D := Hit.Point;
               Ng : constant Normal3D :=
                 Face_Forward (Hit.Geometric_Normal, Towards);
               --  The geometric normal on the viewer's side.
               Frame    : Frames.Frame;
               Wo       : Vector3D;
               Found    : Boolean;
               BS       : BRDFs.Sample_Record;
               UL, U, V : LARGE_FLOAT;
            begin
               if M.Kind = Materials.Emissive then
                  declare
                     Le : constant RGB_Color :=
                       LS.Emitted (M, Hit.Geometric_Normal, Towards);
                  begin
                     if not Is_Black (Le) then
                        Result := Result + Throughput * Le
                          * (if Whole
                               or else not LS.Is_Area_Light (Set, Hit.Emitter)
                             then 1.0
                             else Weight
                                    (Last_Pdf,
                                     LS.Area_Pdf
                                       (Set, Hit.Emitter, Last_Point, P,
                                        Hit.Geometric_Normal)));
                     end if;
                  end;
               end if;
               if Depth >= W.Settings.Max_Depth or else BRDFs.Is_Black (B)
               then
                  return Result;
               end if;
               Depth := Depth + 1;
               Frame := Ray_Cast.Shading_Frame (Hit, B, Towards);
               Wo := Frames.To_Local (Frame, Towards);

               --  Next-event estimation: one light, chosen by power.
               if not BRDFs.Is_Specular_Only (B) then
                  declare
                     S     : LS.Light_Sample;
                     Pick  : LARGE_FLOAT;
                  begin
                     Samplers.Get_1D (Sampler, Pick);
                     Samplers.Get_2D (Sampler, U, V);
                     LS.Sample (Set, P, Pick, U, V, S, Found);
                     if Found then
                        Result := Result + Throughput
                          * Area_Lighting.Light_Contribution
                              (W, B, Frame, Wo, P, Ng, S,
                               (case Using is
                                   when Multiple_Importance =>
                                     Area_Lighting.Combined,
                                   when Light_Sampling => Area_Lighting.Alone,
                                   when BSDF_Sampling  =>
                                     Area_Lighting.Delta_Only),
                               Counters);
                     end if;
                  end;
               end if;

               --  The BSDF sample: the way on.
               Samplers.Get_1D (Sampler, UL);
               Samplers.Get_2D (Sampler, U, V);
               BRDFs.Sample (B, Wo, UL, U, V, BS, Found);
               if not Found then
                  return Result;
               end if;
               declare
                  Wi : constant Vector3D := Frames.To_World (Frame, BS.Wi);
               begin
                  if not BS.Transmission
                    and then Hit.Geometric_Normal * Wi
                             * (Hit.Geometric_Normal * Towards) <= 0.0
                  then
                     --  A reflection that the shading normal sends below
                     --  the true surface: no light comes that way.
                     return Result;
                  end if;
                  Throughput := Throughput * BS.F
                    * (abs GetZ (BS.Wi) / BS.Pdf);
                  if Is_Black (Throughput) then
                     return Result;
                  end if;
                  Whole := BS.Specular;
                  Last_Pdf := BS.Pdf;
                  Last_Point := P;
                  if BS.Transmission then
                     Eta_Scale := Eta_Scale * BS.Eta * BS.Eta;
                     --  Entering the object (against its outward normal)
                     --  or leaving it.
                     Absorption :=
                       (if Hit.Geometric_Normal * Wi < 0.0
                        then M.Absorption else Black);
                  end if;
                  Counters.Secondary := Counters.Secondary + 1;
                  Cone :=
                    (if BS.Transmission
                     then Textures.Refracted_Cone
                            (Cone, Hit.T * Length (Current.Direction),
                             Hit.Curvature, BS.Eta)
                     else Textures.Reflected_Cone
                            (Cone, Hit.T * Length (Current.Direction),
                             Hit.Curvature));
                  Current := Make_Ray
                    (P + Side (Hit.Geometric_Normal, Wi)
                       * Ray_Cast.Offset (P), Wi);
               end;

               --  Russian roulette, from the `russian_roulette` bounce on.
               if W.Settings.Russian_Roulette > 0
                 and then Depth >= W.Settings.Russian_Roulette
               then
                  declare
                     Survive : constant LARGE_FLOAT :=
                       Max_Component (Throughput) * Eta_Scale;
                     X       : LARGE_FLOAT;
                  begin
                     Samplers.Get_1D (Sampler, X);
                     if Survive < 1.0 then
                        if X >= Survive then
                           return Result;
                        end if;
                        Throughput := Throughput / Survive;
                     end if;
                  end;
               end if;
            end;
         end;
      end loop;
   end Trace;

   function Radiance
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Ray_Counters;
      Using    : Strategy := Multiple_Importance) return RGB_Color
   is
      L : constant RGB_Color := Trace (W, R, Sampler, Counters, Using);
   begin
      if not Is_Finite (L) or else L.R < 0.0 or else L.G < 0.0
        or else L.B < 0.0
      then
         Counters.Discarded := Counters.Discarded + 1;
         return Black;
      end if;
      if W.Settings.Clamp > 0.0 and then Max_Component (L) > W.Settings.Clamp
      then
         return L * (W.Settings.Clamp / Max_Component (L));
      end if;
      return L;
   end Radiance;

end M_Dart.Integrators.Path_Tracing;
