with M_Dart.Materials;
with M_Dart.Textures;
with M_Dart.Integrators.Ray_Cast;
with M_Dart.Integrators.Ambient_Occlusion;

package body M_Dart.Integrators.Area_Lighting is

   package LS renames Lights.Sampling;
   use type Materials.Material_Kind;

   function Side (Ng : Normal3D; D : Vector3D) return Normal3D
     renames Ray_Cast.Leaving_Side;
   function Attenuation (Absorption : RGB_Color; Distance : LARGE_FLOAT)
     return RGB_Color renames Ray_Cast.Beer_Lambert;

   procedure Shadow_Ray
     (P      : Point3D;
      Ng     : Normal3D;
      Sample : Lights.Sampling.Light_Sample;
      R      : out Ray;
      Limit  : out LARGE_FLOAT)
   is
      Origin : constant Point3D :=
        P + Side (Ng, Sample.Wi) * Ray_Cast.Offset (P);
   begin
      R := Make_Ray (Origin, Sample.Wi);
      Limit :=
        (if Sample.Distance >= Infinity then Infinity
         else ((Sample.Point - Origin) * Sample.Wi) * (1.0 - 1.0E-7)
              - 2.0 * Ray_Cast.Offset (Sample.Point));
   end Shadow_Ray;

   function Light_Contribution
     (W         : Scenes.World;
      B         : BRDFs.BSDF;
      Frame     : Frames.Frame;
      Wo        : Vector3D;
      P         : Point3D;
      Ng        : Normal3D;
      S         : Lights.Sampling.Light_Sample;
      Weighting : Light_Weighting;
      Counters  : in out Ray_Counters) return RGB_Color
   is
      Wi     : constant Vector3D := Frames.To_Local (Frame, S.Wi);
      Weight : LARGE_FLOAT;
      F      : RGB_Color;
      Shadow : Ray;
      Limit  : LARGE_FLOAT;
   begin
      if not (S.Pdf > 0.0)
        or else (Ng * S.Wi <= 0.0 and then not BRDFs.Transmits (B))
      then
         return Black;
      end if;
      Weight :=
        (if S.Is_Delta then 1.0
         else (case Weighting is
                  when Combined   => Power_Heuristic
                                       (S.Pdf, BRDFs.Pdf (B, Wo, Wi)),
                  when Alone      => 1.0,
                  when Delta_Only => 0.0));
      if Weight = 0.0 then
         return Black;
      end if;
      F := BRDFs.Evaluate (B, Wo, Wi);
      if Is_Black (F) then
         return Black;
      end if;
      Shadow_Ray (P, Ng, S, Shadow, Limit);
      if not (Limit > 0.0) then
         return Black;
      end if;
      Counters.Shadow := Counters.Shadow + 1;
      if S.Textured then
         --  The emission at the sampled point: the shadow ray goes on to
         --  the light's surface, whose material gives it.
         declare
            Hit  : Hit_Record;
            Li   : RGB_Color := S.Li;
            --  The mean, should rounding let the ray slip past the light.
         begin
            if W.Root.Intersect
                 (Shadow, 0.0,
                  Limit + 4.0 * Ray_Cast.Offset (S.Point) + 1.0E-6 * Limit,
                  Hit)
            then
               if Hit.T < Limit then
                  return Black;
               end if;
               Li := Lights.Sampling.Emitted
                 (Scenes.Material_At (W, Hit), Hit.Geometric_Normal, -S.Wi);
            end if;
            return F * Li * (abs GetZ (Wi) * Weight / S.Pdf);
         end;
      end if;
      if W.Root.Occluded (Shadow, 0.0, Limit) then
         return Black;
      end if;
      return F * S.Li * (abs GetZ (Wi) * Weight / S.Pdf);
   end Light_Contribution;

   function Radiance
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Ray_Counters) return RGB_Color
   is
      Set        : LS.Light_Set renames W.Light_Set.all;
      Result     : RGB_Color := Black;
      Throughput : RGB_Color := White;
      Current    : Ray := R;
      Absorption : RGB_Color := Black;
      --  Of the medium the current ray travels in (inside glass).
      Bounces    : Natural := 0;
      --  Delta bounces so far.
      Cone       : Textures.Ray_Cone := Scenes.Camera_Cone (W);
      --  The ray cone of Current (image textures are filtered over it).
   begin
      Counters.Camera := Counters.Camera + 1;
      loop
         declare
            Hit       : Hit_Record;
            Towards   : Vector3D;
         begin
            if not W.Root.Intersect (Current, 0.0, Infinity, Hit) then
               --  A camera ray, or one that left a mirror or glass: what
               --  it sees.
               return Result + Throughput
                 * Ray_Cast.Escaped (W, Normalize (Current.Direction));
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
               Frame : Frames.Frame;
               Wo    : Vector3D;
               Found : Boolean;
               BS    : BRDFs.Sample_Record;
               UL, U, V : LARGE_FLOAT;
            begin
               if M.Kind = Materials.Emissive then
                  return Result + Throughput
                    * LS.Emitted (M, Hit.Geometric_Normal, Towards);
               elsif BRDFs.Is_Black (B) then
                  return Result;
               end if;
               Frame := Ray_Cast.Shading_Frame (Hit, B, Towards);
               Wo := Frames.To_Local (Frame, Towards);

               if not BRDFs.Is_Specular_Only (B) then
                  --  The ambient term, as ray casting gives it.
                  if M.Ambient > 0.0 then
                     Result := Result + Throughput * M.Color
                       * Ambient_Occlusion.Ambient_Light
                           (W, P,
                            Face_Forward (Hit.Normal, Towards), Ng,
                            Sampler, Counters)
                       * M.Ambient;
                  end if;

                  --  One sample of every light.
                  for Light in 1 .. LS.Count (Set) loop
                     declare
                        S : LS.Light_Sample;
                     begin
                        Samplers.Get_2D (Sampler, U, V);
                        LS.Sample_Light (Set, Light, P, U, V, S, Found);
                        if Found then
                           Result := Result + Throughput
                             * Light_Contribution
                                 (W, B, Frame, Wo, P, Ng, S, Combined,
                                  Counters);
                        end if;
                     end;
                  end loop;
               end if;

               --  The BSDF sample: the second strategy for the lights, or
               --  the way on through a mirror or glass.
               Samplers.Get_1D (Sampler, UL);
               Samplers.Get_2D (Sampler, U, V);
               BRDFs.Sample (B, Wo, UL, U, V, BS, Found);
               if not Found then
                  return Result;
               end if;
               declare
                  Wi     : constant Vector3D := Frames.To_World (Frame, BS.Wi);
                  Weight : constant RGB_Color :=
                    BS.F * (abs GetZ (BS.Wi) / BS.Pdf);
                  Next   : constant Ray :=
                    Make_Ray (P + Side (Hit.Geometric_Normal, Wi)
                                  * Ray_Cast.Offset (P), Wi);
               begin
                  Counters.Secondary := Counters.Secondary + 1;
                  if BS.Specular then
                     if Bounces >= W.Settings.Max_Depth then
                        return Result;
                     end if;
                     Bounces := Bounces + 1;
                     Throughput := Throughput * Weight;
                     if BS.Transmission then
                        --  Entering the object (against its outward
                        --  normal) or leaving it.
                        Absorption :=
                          (if Hit.Geometric_Normal * Wi < 0.0
                           then M.Absorption else Black);
                     end if;
                     if Is_Black (Throughput) then
                        return Result;
                     end if;
                     Cone :=
                       (if BS.Transmission
                        then Textures.Refracted_Cone
                               (Cone, Hit.T * Length (Current.Direction),
                                Hit.Curvature, BS.Eta)
                        else Textures.Reflected_Cone
                               (Cone, Hit.T * Length (Current.Direction),
                                Hit.Curvature));
                     Current := Next;
                  else
                     declare
                        Lit : Hit_Record;
                     begin
                        if W.Root.Intersect (Next, 0.0, Infinity, Lit) then
                           declare
                              Lamp : constant Materials.Material :=
                                Scenes.Material_At (W, Lit);
                              Le   : constant RGB_Color :=
                                LS.Emitted (Lamp, Lit.Geometric_Normal, -Wi);
                           begin
                              if not Is_Black (Le) then
                                 Result := Result + Throughput * Weight * Le
                                   * Power_Heuristic
                                       (BS.Pdf,
                                        (if LS.Is_Area_Light (Set, Lit.Emitter)
                                         then LS.Area_Pdf
                                           (Set, Lit.Emitter, P, Lit.Point,
                                            Lit.Geometric_Normal,
                                            With_Selection => False)
                                         else 0.0));
                              end if;
                           end;
                        elsif W.Environment.Present then
                           Result := Result + Throughput * Weight
                             * LS.Environment_Radiance (Set, Wi)
                             * Power_Heuristic
                                 (BS.Pdf,
                                  LS.Environment_Pdf
                                    (Set, Wi, With_Selection => False));
                        end if;
                     end;
                     return Result;
                  end if;
               end;
            end;
         end;
      end loop;
   end Radiance;

end M_Dart.Integrators.Area_Lighting;
