with M_Dart.StdTypes;  use M_Dart.StdTypes;
with M_Dart.Math3D;    use M_Dart.Math3D;
with M_Dart.Materials;
with M_Dart.BRDFs;
with M_Dart.Frames;
with M_Dart.Textures;
with M_Dart.Integrators.Ray_Cast;

package body M_Dart.Integrators.Whitted is

   use type Materials.Material_Kind;

   function Trace
     (W          : Scenes.World;
      R          : Ray;
      Depth      : Natural;
      Throughput : LARGE_FLOAT;
      Medium     : RGB_Color;
      Cone       : Textures.Ray_Cone;
      Sampler    : in out Samplers.Pixel_Sampler;
      Counters   : in out Ray_Counters) return RGB_Color;
   --  The radiance arriving along R (unit direction), R being a ray of
   --  the given Depth whose radiance reaches the eye multiplied by at most
   --  Throughput, travelling in a medium of absorption Medium per unit
   --  length, carrying the ray cone Cone (which filters image textures).

   function Shade
     (W          : Scenes.World;
      R          : Ray;
      Hit        : Hit_Record;
      Depth      : Natural;
      Throughput : LARGE_FLOAT;
      Medium     : RGB_Color;
      Cone       : Textures.Ray_Cone;
      Sampler    : in out Samplers.Pixel_Sampler;
      Counters   : in out Ray_Counters) return RGB_Color
   is
      Towards_Eye : constant Vector3D := -R.Direction;
      Given       : constant Materials.Material :=
        Scenes.Material_At (W, Hit, R, Cone);
   begin
      if Given.Kind = Materials.Emissive then
         return Materials.Emitted
           (Given, Hit.Geometric_Normal * Towards_Eye > 0.0);
      end if;
      declare
         B       : constant BRDFs.BSDF := BRDFs.For_Material (Given);
         Shading : constant Frames.Frame :=
           Ray_Cast.Shading_Frame (Hit, B, Towards_Eye);
         Result  : RGB_Color :=
           Ray_Cast.Ambient_Term
             (W, Given, B, Hit, Towards_Eye, Sampler, Counters)
           + Ray_Cast.Direct_Light (W, Hit, B, Shading, Towards_Eye,
                                    Counters);
         Reflected, Transmitted : BRDFs.Delta_Ray;

         procedure Follow
           (D : BRDFs.Delta_Ray; Into : RGB_Color;
            Next : Textures.Ray_Cone)
         is
            Weight : constant LARGE_FLOAT :=
              Throughput * Max_Component (D.Weight);
         begin
            if D.Present and then Weight >= Cutoff then
               declare
                  Direction : constant Vector3D :=
                    Normalize (Frames.To_World (Shading, D.Wi));
                  Side      : constant Normal3D :=
                    Face_Forward (Hit.Geometric_Normal, Direction);
               begin
                  Counters.Secondary := Counters.Secondary + 1;
                  Result := Result
                    + D.Weight
                      * Trace (W,
                               Make_Ray (Hit.Point
                                           + Side * Ray_Cast.Offset
                                                      (Hit.Point),
                                         Direction),
                               Depth + 1, Weight, Into, Next, Sampler,
                               Counters);
               end;
            end if;
         end Follow;
         --  Add the radiance arriving along the delta lobe D, the new ray
         --  travelling in a medium of absorption Into with the cone Next.
      begin
         if Depth < W.Settings.Max_Depth then
            BRDFs.Delta_Rays
              (B, Frames.To_Local (Shading, Towards_Eye),
               Reflected, Transmitted);
            Follow (Reflected, Medium,
                    Textures.Reflected_Cone (Cone, Hit.T, Hit.Curvature));
            Follow (Transmitted,
                    (if Entering (Hit, R) then Given.Absorption else Black),
                    Textures.Refracted_Cone
                      (Cone, Hit.T, Hit.Curvature,
                       (if Entering (Hit, R) then Given.IOR
                        else 1.0 / Given.IOR)));
         end if;
         return Result;
      end;
   end Shade;

   function Trace
     (W          : Scenes.World;
      R          : Ray;
      Depth      : Natural;
      Throughput : LARGE_FLOAT;
      Medium     : RGB_Color;
      Cone       : Textures.Ray_Cone;
      Sampler    : in out Samplers.Pixel_Sampler;
      Counters   : in out Ray_Counters) return RGB_Color
   is
      Hit : Hit_Record;
   begin
      if not W.Root.Intersect (R, 0.0, Infinity, Hit) then
         --  A ray that escapes from inside an absorbing medium has gone
         --  through an infinite amount of it.
         return (if Is_Black (Medium) then Ray_Cast.Escaped (W, R.Direction)
                 else Black);
      end if;
      Scenes.Apply_Bump (W, Hit);
      declare
         L : constant RGB_Color :=
           Shade (W, R, Hit, Depth, Throughput, Medium, Cone, Sampler,
                  Counters);
      begin
         if Is_Black (Medium) then
            return L;
         end if;
         return L * Ray_Cast.Beer_Lambert (Medium, Hit.T);
      end;
   end Trace;

   function Radiance
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Ray_Counters) return RGB_Color is
   begin
      Counters.Camera := Counters.Camera + 1;
      return Trace (W, Make_Ray (R.Origin, Normalize (R.Direction)), 0, 1.0,
                    Black, Scenes.Camera_Cone (W), Sampler, Counters);
   end Radiance;

   function Radiance
     (W : Scenes.World; R : Ray; Counters : in out Ray_Counters)
      return RGB_Color
   is
      Sampler : Samplers.Pixel_Sampler :=
        Samplers.Create (Samplers.Random_Sampler, 1, 1);
   begin
      Samplers.Start_Pixel_Sample (Sampler, 0, 0, 0);
      return Radiance (W, R, Sampler, Counters);
   end Radiance;

end M_Dart.Integrators.Whitted;
