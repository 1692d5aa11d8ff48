with M_Dart.Colors;   use M_Dart.Colors;
with M_Dart.Materials;
with M_Dart.Rays;     use M_Dart.Rays;
with M_Dart.Samplers;
with M_Dart.Scenes;

--  The integrator a world asks for (`settings { integrator ... }`), behind
--  one call: what M_Dart.Rendering calls for every pixel sample.

package M_Dart.Integrators.Dispatch is

   function Radiance
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Ray_Counters) return RGB_Color;
   --  The radiance arriving along the camera ray R, computed by the
   --  integrator of W.Settings.Integrator, drawing its random numbers from
   --  Sampler (positioned on the current pixel sample, past the pixel and
   --  lens dimensions) and counting its rays in Counters.  Integrators not
   --  implemented yet fall back to ray casting (the scene loader warns).
   --  Always finite: a NaN or infinite sample is replaced by black and
   --  counted in Counters.Discarded.

   function Material_Warning
     (Integrator : Scenes.Integrator_Kind;
      Kind       : Materials.Material_Kind) return String;
   --  "" when the integrator that renders a scene asking for Integrator
   --  shades materials of Kind as they are defined; else a warning saying
   --  what it draws instead ("the raycast integrator shades glass
   --  materials by a diffuse approximation ...").

end M_Dart.Integrators.Dispatch;
