with M_Dart.Scenes;
with M_Dart.Graphics;
with M_Dart.Integrators;

--  Rendering a world: pixels, samples and tasks.
--
--  Every pixel is the average of Settings.Samples samples (a box filter):
--  with n² samples, one jittered sample in each cell of an n × n grid of
--  the pixel, otherwise independent uniform samples.  Sample k of pixel
--  (x, y) draws every random number it needs (film position, lens) from
--  Random.Sample_Stream (Settings.Seed, x, y, k), so the picture is the same
--  whatever the number of threads, the tile size and the order tiles are
--  done in.  The image is cut into square tiles handed out by a protected
--  queue to a pool of Ada tasks, one per processor by default; each task
--  counts its own rays, and nothing is shared on the hot path.

package M_Dart.Rendering is

   type Statistics is record
      Seconds : Duration := 0.0;
      --  Wall-clock time of the render.
      Rays    : Integrators.Ray_Counters;
      --  Every ray traced, by kind.
      Threads : Positive := 1;
      Tiles   : Positive := 1;
   end record;

   Default_Tile_Size : constant := 32;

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
   --  Set_Pixel and Report_Progress on Target (the caller finishes it).
   --  Threads = 0: one per processor.  The caller accelerates W.Root
   --  first if it wants to (Groups.Accelerate).

end M_Dart.Rendering;
