with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Math3D;   use M_Dart.Math3D;
with M_Dart.Colors;   use M_Dart.Colors;
with M_Dart.Rays;     use M_Dart.Rays;
with M_Dart.Lights.Sampling;
with M_Dart.BRDFs;
with M_Dart.Frames;
with M_Dart.Samplers;
with M_Dart.Scenes;

--  `integrator arealight` (book chapter 11): direct lighting from every
--  light of the scene, area lights and the environment included, with soft
--  shadows — the first integrator that samples lights.
--
--  Along a camera ray:
--
--  * an emissive surface hit shows its emission (Lights.Sampling.Emitted);
--    a ray that escapes sees the environment, or the background;
--  * at the first other surface, the light reflected towards the camera is
--    the ambient term (ambient · color · the ambient lights, ambient
--    occlusion included: Ambient_Occlusion.Ambient_Light; nothing for a
--    surface with delta lobes only, as in ray casting) plus the direct
--    light of the BSDF's non-delta lobes (BRDFs.Evaluate), estimated by
--    multiple importance sampling with the power heuristic (Veach) from
--      - one light sample of every light of W.Light_Set (Sample_Light:
--        point, spot and directional lights with hard shadows, area lights
--        and the environment with soft ones), each with one shadow ray,
--      - one BSDF sample (BRDFs.Sample) traced to what it meets: the
--        emission of an area light or the environment found there is
--        weighed against that light's own sampling density
--        (Lights.Sampling.Area_Pdf, Environment_Pdf), the emission of a
--        glowing surface that is not light-sampled is counted whole;
--    each light is thus estimated by two strategies whose weights add up
--    to one, so the estimate converges to the direct light alone (no
--    bounce of light off other surfaces: that is the path tracer's);
--  * when the BSDF sample chooses a delta lobe (mirror, glass, the mirror
--    term of reflective), the ray follows it, as the Whitted integrator
--    does, and the same is done at the next surface (its emission now
--    counted whole), up to `max_depth` delta bounces; inside glass the
--    light is attenuated by the Beer–Lambert law of its `absorption`.
--    Light that reaches a diffuse surface through glass or by a mirror
--    (caustics) is not found: glass and mirrors cast shadows, as in
--    Whitted ray tracing.
--
--  The background of the settings is seen but does not light the scene;
--  the environment does.  Every random number comes from the pixel's
--  sampler: per surface 2 per ambient-occlusion ray, 2 per light, 3 for the
--  BSDF sample.

package M_Dart.Integrators.Area_Lighting is

   function Radiance
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Ray_Counters) return RGB_Color;
   --  The radiance arriving along the camera ray R, W's light set having
   --  been prepared (Scenes.Lighting.Prepare, which Rendering.Render
   --  calls).

   procedure Shadow_Ray
     (P      : Point3D;
      Ng     : Normal3D;
      Sample : Lights.Sampling.Light_Sample;
      R      : out Ray;
      Limit  : out LARGE_FLOAT);
   --  The visibility test of a light sample taken at P, a point of a
   --  surface of unit geometric normal Ng (either side): R leaves from P
   --  moved off the surface by Ray_Cast.Offset on the side Sample.Wi goes
   --  to, along Sample.Wi, and the light is visible when nothing that casts
   --  shadows lies on R in (0, Limit).  Limit stops short of the sampled
   --  point by its own offset, measured along R from the moved origin (the
   --  move shortens the way when Wi is not along Ng); Infinity for
   --  directional lights and the environment; 0 or less when the point is
   --  too close to tell.

   type Light_Weighting is (Combined, Alone, Delta_Only);
   --  How a light sample counts: Combined, weighed by the power heuristic
   --  against the BSDF's density for the same direction (delta lights
   --  whole); Alone, whole (light sampling is the only strategy);
   --  Delta_Only, only when it is a delta light (BSDF sampling finds the
   --  others).

   function Light_Contribution
     (W         : Scenes.World;
      B         : BRDFs.BSDF;
      Frame     : Frames.Frame;
      Wo        : Vector3D;
      P         : Point3D;
      Ng        : Normal3D;
      S         : Lights.Sampling.Light_Sample;
      Weighting : Light_Weighting;
      Counters  : in out Ray_Counters) return RGB_Color;
   --  The light the light sample S (taken at P, where Ng is the geometric
   --  normal on the viewer's side) brings to the direction Wo (local to
   --  Frame, B's shading frame): f · Li · |cos theta| · weight / pdf when
   --  nothing shadows it (one shadow ray, Shadow_Ray, counted in
   --  Counters), black otherwise or when B reflects nothing that way.
   --  For a textured light (S.Textured) the shadow ray goes on to the
   --  light's surface (a little past S.Point) and Li is the emission of
   --  the material it meets there (Scenes.Material_At: the texture's value
   --  at that point); S.Li, the texture's mean, only if rounding lets it
   --  slip past.

   function Power_Heuristic (F, G : LARGE_FLOAT) return LARGE_FLOAT is
     (if not (F > 0.0) then 0.0
      elsif not (G > 0.0) or else G < F * 1.0E-100 then 1.0
      elsif F < G * 1.0E-100 then 0.0
      else 1.0 / (1.0 + (G / F) * (G / F)))
     with Post => Power_Heuristic'Result in 0.0 .. 1.0;
   --  Veach's power heuristic (exponent 2) for one sample of a strategy of
   --  density F against one of a strategy of density G (infinite or huge
   --  densities handled: the weight is then 0 or 1).

end M_Dart.Integrators.Area_Lighting;
