with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Math3D;   use M_Dart.Math3D;
with M_Dart.Colors;   use M_Dart.Colors;
with M_Dart.Rays;     use M_Dart.Rays;
with M_Dart.Scenes;

--  The ray-cast integrator: chapter 7's reflection model for every object
--  of chapter 8.  The radiance leaving the nearest hit towards the eye is
--
--     ambient · color · A                        (A: all ambient lights)
--   + sum over the lights that are not shadowed of
--       ( diffuse · color / pi                   (Lambert)
--       + specular · specular_color · (n + 2) / (2 pi) · cos^n alpha )
--                                                 (normalized Phong, phong)
--       · E · cos theta
--
--  with E the light's irradiance on a surface facing it (Lights.Illuminate)
--  and theta the angle between the shading normal and the light.  Surfaces
--  are shaded on the side the ray arrives from.  Emissive surfaces show
--  their emission.  Materials this integrator does not model are shaded by
--  Materials.Diffuse_Approximation.  Rays that hit nothing see the
--  environment color, or the background.
--
--  Shadow rays leave the surface from a point moved off it along the
--  geometric normal by Offset (P), far enough to clear the rounding error
--  of the hit point (mesh vertices are single precision) and too little to
--  be seen; the tests check that no surface shadows itself.

package M_Dart.Integrators.Ray_Cast is

   function Radiance
     (W : Scenes.World; R : Ray; Counters : in out Ray_Counters)
      return RGB_Color;
   --  The radiance arriving along R (a camera ray) in W; the rays traced
   --  are added to Counters.

   function Shade
     (W : Scenes.World; Hit : Hit_Record; Towards_Eye : Vector3D;
      Counters : in out Ray_Counters) return RGB_Color
     with Pre => abs (Length (Towards_Eye) - 1.0) < 1.0E-9;
   --  The radiance leaving the surface at Hit in the unit direction
   --  Towards_Eye; the shadow rays traced are added to Counters.

   function Escaped (W : Scenes.World) return RGB_Color;
   --  What a ray that hits nothing sees.

   function Offset (P : Point3D) return LARGE_FLOAT with Inline;
   --  The distance a secondary ray's origin is moved off the surface at P:
   --  1e-6 · (1 + the largest |coordinate| of P).

end M_Dart.Integrators.Ray_Cast;
