with M_Dart.Materials;
with M_Dart.BRDFs;
with M_Dart.Frames;
with M_Dart.Lights.Sampling;
with M_Dart.Samplers.Mappings;
with M_Dart.Integrators.Ray_Cast;
with M_Dart.Integrators.Area_Lighting;
with M_Dart.Radiosity.Solvers;

package body M_Dart.Radiosity.Display is

   package RC renames Integrators.Ray_Cast;
   package LS renames Lights.Sampling;

   function Gathered
     (W        : Scenes.World;
      S        : Solution;
      Hit      : Hit_Record;
      B        : BRDFs.BSDF;
      Wo       : Vector3D;
      Side     : Vector3D;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Integrators.Ray_Counters) return RGB_Color
   is
      Set      : LS.Light_Set renames W.Light_Set.all;
      Rho      : constant RGB_Color := BRDFs.Diffuse_Reflectance (B);
      Result   : RGB_Color := Black;
      Lit_Sky  : constant Boolean := LS.Environment_Index (Set) > 0;
      G        : constant Positive := W.Settings.Gather_Rays;
      Sum      : RGB_Color := Black;
      Around   : constant Frames.Frame := Frames.From_Normal (Side);
      Origin   : constant Point3D := Hit.Point + Side * RC.Offset (Hit.Point);
      U, V, U_Select : LARGE_FLOAT;
   begin
      --  Direct light: one light sample.
      Samplers.Get_1D (Sampler, U_Select);
      Samplers.Get_2D (Sampler, U, V);
      if LS.Count (Set) > 0 then
         declare
            Sample : LS.Light_Sample;
            Found  : Boolean;
            Shading : constant Frames.Frame := RC.Shading_Frame (Hit, B, Wo);
         begin
            LS.Sample (Set, Hit.Point, U_Select, U, V, Sample, Found);
            if Found then
               Result := Integrators.Area_Lighting.Light_Contribution
                 (W, B, Shading, Frames.To_Local (Shading, Wo), Hit.Point,
                  To_Normal (Side), Sample, Integrators.Area_Lighting.Alone,
                  Counters);
            end if;
         end;
      end if;
      if Is_Black (Rho) then
         return Result;
      end if;
      --  Indirect light: gathered from the solution.
      for K in 1 .. G loop
         Samplers.Get_2D (Sampler, U, V);
         declare
            D   : constant Vector3D := Frames.To_World
              (Around, Samplers.Mappings.Cosine_Hemisphere (U, V));
            Y   : Hit_Record;
         begin
            Counters.Secondary := Counters.Secondary + 1;
            if W.Root.Intersect (Make_Ray (Origin, D), 0.0, Infinity, Y) then
               declare
                  Facing : constant Vector3D :=
                    To_Vector (RC.Leaving_Side (Y.Geometric_Normal, -D));
                  Found  : Boolean;
                  J      : Positive;
                  Value  : RGB_Color;
               begin
                  Lookup (S, Y.Point, Facing, Found, J, Value);
                  if Found then
                     if Y.Emitter /= No_Emitter
                       and then Y.Emitter <= LS.Count (Set)
                     then
                        Value := Value - S.Patches (J).Emission;
                     end if;
                     Sum := Sum + Value;
                  end if;
               end;
            elsif W.Environment.Present and then not Lit_Sky then
               Sum := Sum + RC.Escaped (W, D);
            end if;
         end;
      end loop;
      return Result + Rho * Sum / LARGE_FLOAT (G);
   end Gathered;

   function Radiance
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Integrators.Ray_Counters) return RGB_Color
   is
      S      : constant Solution_Access := Solvers.Solution_Of (W);
      Now    : Ray := R;
      Weight : RGB_Color := White;
   begin
      if S = null then
         return RC.Radiance (W, R, Sampler, Counters);
      end if;
      for Depth in 0 .. W.Settings.Max_Depth loop
         declare
            Hit : Hit_Record;
            Dir : constant Vector3D := Normalize (Now.Direction);
         begin
            if Depth = 0 then
               Counters.Camera := Counters.Camera + 1;
            else
               Counters.Secondary := Counters.Secondary + 1;
            end if;
            if not W.Root.Intersect (Now, 0.0, Infinity, Hit) then
               return Weight * RC.Escaped (W, Dir);
            end if;
            declare
               M  : constant Materials.Material :=
                 (if Depth = 0 then Scenes.Material_At (W, Hit, R)
                  else Scenes.Material_At (W, Hit));
               B  : constant BRDFs.BSDF := BRDFs.For_Material (M);
               Wo : constant Vector3D := -Dir;
               Front : constant Boolean := Hit.Geometric_Normal * Wo > 0.0;
               Side  : constant Vector3D :=
                 To_Vector (RC.Leaving_Side (Hit.Geometric_Normal, Wo));
            begin
               if BRDFs.Is_Specular_Only (B)
                 and then not BRDFs.Is_Black (B)
               then
                  declare
                     Shading : constant Frames.Frame :=
                       RC.Shading_Frame (Hit, B, Wo);
                     Reflected, Transmitted : BRDFs.Delta_Ray;
                     Chosen : BRDFs.Delta_Ray;
                     U      : LARGE_FLOAT;
                  begin
                     BRDFs.Delta_Rays (B, Frames.To_Local (Shading, Wo),
                                       Reflected, Transmitted);
                     Samplers.Get_1D (Sampler, U);
                     if Reflected.Present and then Transmitted.Present then
                        declare
                           PR : constant LARGE_FLOAT :=
                             Luminance (Reflected.Weight);
                           PT : constant LARGE_FLOAT :=
                             Luminance (Transmitted.Weight);
                           P  : constant LARGE_FLOAT :=
                             (if PR + PT > 0.0 then PR / (PR + PT) else 0.5);
                        begin
                           if U < P then
                              Chosen := Reflected;
                              Chosen.Weight := Chosen.Weight / P;
                           else
                              Chosen := Transmitted;
                              Chosen.Weight := Chosen.Weight / (1.0 - P);
                           end if;
                        end;
                     elsif Reflected.Present then
                        Chosen := Reflected;
                     elsif Transmitted.Present then
                        Chosen := Transmitted;
                     else
                        return Black;
                     end if;
                     Weight := Weight * Chosen.Weight;
                     if Is_Black (Weight) then
                        return Black;
                     end if;
                     declare
                        D : constant Vector3D :=
                          Frames.To_World (Shading, Chosen.Wi);
                     begin
                        Now := Make_Ray
                          (Hit.Point + To_Vector
                             (RC.Leaving_Side (Hit.Geometric_Normal, D))
                           * RC.Offset (Hit.Point), D);
                     end;
                  end;
               else
                  declare
                     Emission : constant RGB_Color :=
                       Materials.Emitted (M, Front);
                  begin
                     if W.Settings.Final_Gather then
                        return Weight * (Emission + Gathered
                          (W, S.all, Hit, B, Wo, Side, Sampler, Counters));
                     end if;
                     declare
                        Found : Boolean;
                        J     : Positive;
                        Value : RGB_Color;
                     begin
                        Lookup (S.all, Hit.Point, Side, Found, J, Value);
                        return Weight * (if Found then Value else Emission);
                     end;
                  end;
               end if;
            end;
         end;
      end loop;
      return Black;
   end Radiance;

end M_Dart.Radiosity.Display;
