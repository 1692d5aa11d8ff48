with M_Dart.Scenes;
with M_Dart.Graphics;
with M_Dart.Images;
with M_Dart.Integrators;
with M_Dart.Random;

--  Rendering a world: pixels, samples and tasks.
--
--  Sample k of pixel (x, y) takes the first two dimensions of a
--  Samplers.Pixel_Sampler of Settings.Sampler (its position), the next two
--  (the lens), and hands the sampler to the integrator for the rest, so it
--  is the same whatever the number of threads, the tile size and the order
--  tiles are done in.  Its position is the pixel's centre plus an offset
--  drawn from the reconstruction filter (Settings.Filter and
--  Filter_Radius; M_Dart.Filters) over its whole support, with the weight
--  f / pdf, and the pixel is Σ w·L / Σ w over its own samples (clamped at
--  0): each sample belongs to one pixel, so tiles need no seams.  With one
--  sample per pixel in all (one sample, and a single pass or a Pass_Plan of
--  at most one pass) the sample is the pixel's centre (the midpoint rule).
--  Film points a camera does not see (outside a fisheye's circle) are
--  black.  The image is cut into square tiles handed out by a protected
--  queue to a pool of Ada tasks, one per processor by default; each task
--  has its own sampler and counts its own rays, and nothing is shared on
--  the hot path.
--
--  Progressive rendering (a Pass_Plan with a time limit or a number of
--  passes): the pixels get passes of P = Settings.Samples samples each,
--  one pass over the whole image after the other, until the plan says
--  stop; the first pass always completes.  Each pixel keeps its running
--  sums (Σ w·L, Σ w, ...) in 64-bit floats between passes and adds its
--  samples in the order of their index, exactly as a single-pass render
--  does, so the picture depends only on the number of passes, never on
--  threads, tiles or timing.  How passes map onto sample indices:
--
--  random, sobol  the values of sample k do not depend on the sampler's
--                 sample count (sobol: Burley's index shuffle keeps every
--                 prefix of 2^m samples a (0, m, 2)-net), so pass j takes
--                 samples j·P .. j·P + P - 1 of one sequence: after k
--                 passes the picture is bit for bit the single-pass render
--                 with Settings.Samples = k·P (except when P = 1 and more
--                 than one pass is planned: the first pass is then
--                 filtered, where a single pass of 1 sample takes the
--                 pixel's centre).  With sobol, P a power of two
--                 keeps every pass boundary a complete net.
--  the others     (regular, jittered, nrooks, multijittered, hammersley)
--                 build their strata for a known count n (an n-cell grid,
--                 permutations of n): the first k·P samples of a set of n
--                 are not a stratified set, and no set of k·P is a prefix
--                 of a larger one.  So pass j is a complete stratified set
--                 of P samples of its own, drawn with the seed
--                 Pass_Seed (Settings.Seed, j): after one pass the picture
--                 is bit for bit the single-pass render with P samples;
--                 after k passes it is the filtered mean of k independent
--                 stratified sets, not the render with k·P samples.
--
--  Auxiliary outputs (AOVs) are computed only when asked for, from the
--  camera ray of each sample (W.Root.Intersect, no sampler dimension used,
--  so the picture is unchanged), and filtered with the same weights as the
--  picture (Σ w·a / Σ w):
--
--  Albedo  BRDFs.Albedo of the first surface hit, seen from the ray; when
--          every lobe of it is a delta (mirror, glass) the ray follows the
--          delta lobe (glass: the refraction when there is one, else the
--          reflection), up to Max_Delta_Follow surfaces, and the albedo is
--          the product of the delta surfaces' albedos and that of the
--          first non-delta one; a path that leaves the scene after a delta
--          surface keeps the delta surfaces' product.  As Open Image
--          Denoise expects it.  Misses: black.
--  Normal  the world-space shading normal at the first hit, turned towards
--          the camera, components in [-1, 1] (the filtered mean is not
--          renormalized).  Misses: (0, 0, 0).
--  Depth   the distance along the camera ray from its origin to the first
--          hit, in scene units, in R, G and B.  Misses: 0 (not infinity,
--          which the filter's negative lobes would turn into NaN).

package M_Dart.Rendering is

   type Statistics is record
      Seconds : Duration := 0.0;
      --  Wall-clock time of the render: the passes, from the first ray to
      --  the last pixel given to the canvas (of this run only, for a
      --  resumed render).
      Preparation : Duration := 0.0;
      --  Wall-clock time spent before that preparing the world's light set
      --  (Scenes.Lighting.Prepare), a serial step like building the BVH:
      --  not part of Seconds.
      Radiosity_Solve : Duration := 0.0;
      --  Wall-clock time of the radiosity solve this render made before
      --  its passes (`integrator radiosity` with no solution yet,
      --  Radiosity.Solvers.Ensure_Solved); 0 otherwise.  Not part of
      --  Seconds nor Preparation.
      Rays    : Integrators.Ray_Counters;
      --  Every ray traced, by kind.
      Threads : Positive := 1;
      Tiles   : Positive := 1;
      Samples_Per_Pixel : Positive := 1;
      --  The samples each pixel got: Passes × Settings.Samples.
      Passes  : Positive := 1;
      --  The passes done (1 for a single-pass render); for a stopped
      --  render the passes every pixel has had (but at least 1), those of
      --  the earlier runs of a resumed one included.
   end record;

   Default_Tile_Size : constant := 32;

   type Pass_Plan is record
      Time_Limit : Duration := 0.0;
      --  Seconds of rendering after which no pass is started; 0: none.  A
      --  pass is started only when the last one, done again, would end
      --  within the limit.  A resumed render (Rendering.Control) counts
      --  the time its earlier runs spent: the limit is for all the runs.
      Passes     : Natural := 0;
      --  The most passes; 0: no limit on their number.
   end record;
   --  When to stop a progressive render.  Both 0: a single-pass render of
   --  Settings.Samples samples.  Either given: passes of Settings.Samples
   --  samples until the first limit reached (and at most
   --  Max_Samples_Per_Pixel samples in all), at least one pass.

   Single_Pass : constant Pass_Plan := (others => <>);

   function Is_Progressive (Plan : Pass_Plan) return Boolean is
     (Plan.Time_Limit > 0.0 or else Plan.Passes > 0);

   Max_Samples_Per_Pixel : constant := 2 ** 30;
   --  A progressive render stops before its pixels get more samples.

   function Pass_Seed
     (Seed : Random.Unsigned_64; Pass : Natural) return Random.Unsigned_64;
   --  The seed of pass Pass for the samplers whose strata depend on their
   --  sample count: Seed itself for pass 0, a hash of (Seed, Pass) after.

   type AOV_Kind is (Albedo, Normal, Depth);
   --  The auxiliary outputs (the package comment says what each holds).

   type AOV_Selection is array (AOV_Kind) of Boolean;
   No_AOVs : constant AOV_Selection := [others => False];

   type AOV_Pictures is array (AOV_Kind) of Images.Image;
   --  The auxiliary pictures, of the Target's size; those not asked for
   --  are empty (0 × 0).

   Max_Delta_Follow : constant := 8;
   --  The most delta surfaces the albedo output follows.

   type Pixel_Region is record
      X0, Y0, X1, Y1 : Natural := 0;
   end record;
   --  The pixels X0 .. X1 - 1 of the rows Y0 .. Y1 - 1 (X1 and Y1
   --  exclusive, in pixels of the whole image; (0, 0) is the top-left
   --  corner).  X1 = 0 stands for the whole image.

   Whole_Image : constant Pixel_Region := (others => 0);

   function Is_Whole (Region : Pixel_Region) return Boolean is
     (Region.X1 = 0);

   procedure Render
     (W         : Scenes.World;
      Target    : in out Graphics.Canvas'Class;
      Stats     : out Statistics;
      Threads   : Natural := 0;
      Tile_Size : Positive := Default_Tile_Size)
     with Pre => Target.Width > 0 and then Target.Height > 0;
   --  Render W on Target (its size, not Settings.Width/Height, decides the
   --  resolution), with the camera of W.Camera, in tiles of Tile_Size ×
   --  Tile_Size pixels, reporting progress per tile and calling nothing but
   --  Set_Pixel and Report_Progress on Target (the caller finishes it),
   --  and Show_Tile, from the worker tasks, as each tile finishes.  After
   --  Rendering.Control.Request_Stop (read before every sample) each
   --  worker drops the pixel it is in and Render returns, each pixel
   --  resolved with the whole passes it had (black if none);
   --  Rendering.Control also makes a progressive render resumable.
   --  Threads = 0: one per processor.  The caller accelerates W.Root
   --  first if it wants to (Groups.Accelerate); Render prepares W's light
   --  set itself (Scenes.Lighting.Prepare) before the first ray, and for
   --  `integrator radiosity` solves W (Radiosity.Solvers.Ensure_Solved,
   --  quietly) unless W holds a solution already.

   procedure Render
     (W         : Scenes.World;
      Target    : in out Graphics.Canvas'Class;
      Stats     : out Statistics;
      Plan      : Pass_Plan;
      Wanted    : AOV_Selection;
      Auxiliary : out AOV_Pictures;
      Threads   : Natural := 0;
      Tile_Size : Positive := Default_Tile_Size;
      Region    : Pixel_Region := Whole_Image)
     with Pre => Target.Width > 0 and then Target.Height > 0
       and then (Is_Whole (Region)
                 or else (Region.X0 < Region.X1
                          and then Region.Y0 < Region.Y1
                          and then Region.X1 <= Target.Width
                          and then Region.Y1 <= Target.Height));
   --  The same, progressively by Plan (a single pass for Single_Pass), and
   --  the auxiliary outputs Wanted in Auxiliary.  Progress is reported as
   --  the time spent of Plan.Time_Limit (in milliseconds) when there is a
   --  limit, else as the tiles done of all passes.  Settings.Samples
   --  must be at most Max_Samples_Per_Pixel.  Only the pixels of Region
   --  are rendered (the others stay black); each gets exactly the value
   --  the whole render gives it, since a pixel's samples depend on nothing
   --  but the pixel (a partial render: mdart render --tile, --region).

end M_Dart.Rendering;
