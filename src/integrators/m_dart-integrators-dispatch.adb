with Ada.Characters.Handling;
with M_Dart.Integrators.Ray_Cast;
with M_Dart.Integrators.Whitted;
with M_Dart.Integrators.Area_Lighting;
with M_Dart.Integrators.Ambient_Occlusion;
with M_Dart.Integrators.Path_Tracing;
with M_Dart.Radiosity.Display;

package body M_Dart.Integrators.Dispatch is

   function Radiance
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Ray_Counters) return RGB_Color
   is
      L : constant RGB_Color :=
        (case W.Settings.Integrator is
            when Scenes.Whitted =>
               Whitted.Radiance (W, R, Sampler, Counters),
            when Scenes.Area_Light =>
               Area_Lighting.Radiance (W, R, Sampler, Counters),
            when Scenes.Ambient_Occlusion =>
               Ambient_Occlusion.Radiance (W, R, Sampler, Counters),
            when Scenes.Path =>
               Path_Tracing.Radiance (W, R, Sampler, Counters),
            when Scenes.Radiosity =>
               M_Dart.Radiosity.Display.Radiance (W, R, Sampler, Counters),
            when Scenes.Ray_Cast =>
               Ray_Cast.Radiance (W, R, Sampler, Counters));
   begin
      --  No NaN or infinity reaches a picture, whatever the integrator:
      --  such a sample is black and counted (the path tracer does the
      --  same already, with its negative ones).
      if not Is_Finite (L) then
         Counters.Discarded := Counters.Discarded + 1;
         return Black;
      end if;
      return L;
   end Radiance;

   function Material_Warning
     (Integrator : Scenes.Integrator_Kind;
      Kind       : Materials.Material_Kind) return String
   is
      use all type Materials.Material_Kind;
      Lower : constant String :=
        Ada.Characters.Handling.To_Lower (Kind'Image);
   begin
      case Integrator is
         when Scenes.Whitted | Scenes.Area_Light | Scenes.Ambient_Occlusion
            | Scenes.Path =>
            return "";
         when Scenes.Radiosity =>
            --  Mirrors and glass are traced; the rest by its diffuse part.
            if Kind in Matte | Emissive | Mirror | Glass then
               return "";
            else
               return "the radiosity integrator shades " & Lower
                 & " materials by their diffuse part (see M_Dart.Radiosity."
                 & "Meshing)";
            end if;
         when Scenes.Ray_Cast =>
            if Materials.Is_Shaded_Exactly (Kind) or else Kind = Emissive
            then
               return "";
            elsif Kind = Reflective then
               return "the raycast integrator shades reflective materials "
                 & "without their mirror reflection (integrator whitted "
                 & "follows it)";
            else
               return "the raycast integrator shades " & Lower
                 & " materials by a diffuse approximation (integrator "
                 & "whitted shades them exactly)";
            end if;
      end case;
   end Material_Warning;

end M_Dart.Integrators.Dispatch;
