with M_Dart.Samplers;
with M_Dart.Integrators;

--  `integrator radiosity`: the picture of a radiosity solution (book
--  chapter 16), by ray casting into the true geometry (W.Root).
--
--  A camera ray's hit on a surface with a non-delta BSDF shows:
--
--  final_gather false  the solution there: Radiosity.Lookup, the corner
--     radiances (per-vertex averages) interpolated across the patch under
--     the point, plus the ambient correction; its emission where no patch
--     is (objects radiosity does not mesh).
--  final_gather true   one bounce of gathering from the solution:
--     L = Le + direct + rho (x) · (1/G) Σ_k R (y_k), the direct light of
--     every light of the light set (point, spot, directional, area lights
--     and the environment) by one light sample per camera sample
--     (Area_Lighting.Light_Contribution), and G = `gather` cosine-weighted
--     rays whose hits y_k are looked up in the solution, less their
--     emission when the hit is on a light-sampled emitter (that light was
--     counted as direct); rays that escape see the environment unless it
--     is light-sampled (the background lights nothing).  rho (x) is the
--     diffuse reflectance at the point, textures included, so textures
--     show; the patches' artefacts
--     (interpolation, blocky shadows) are gone, at the cost of G rays per
--     sample.
--
--  Mirrors and glass (BSDFs with only delta lobes) are traced on top: the
--  ray follows the mirror reflection, or one of glass's reflection and
--  refraction chosen in proportion to their weights (the choice compensated
--  by its probability), up to max_depth surfaces, and the surface it
--  reaches is shown as above.  Glass absorption is not applied.  Without a
--  solution (none solved or loaded) the ray-cast integrator stands in.

package M_Dart.Radiosity.Display is

   function Radiance
     (W        : Scenes.World;
      R        : Ray;
      Sampler  : in out Samplers.Pixel_Sampler;
      Counters : in out Integrators.Ray_Counters) return RGB_Color;
   --  The radiance arriving along the camera ray R in W, from W's radiosity
   --  solution (see the package comment); random numbers from Sampler,
   --  rays counted in Counters.  Allocates nothing.

end M_Dart.Radiosity.Display;
