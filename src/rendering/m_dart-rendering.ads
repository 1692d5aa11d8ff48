with M_Dart.Scenes;
with M_Dart.Graphics;

--  Rendering a world: pixels, samples and tasks.
--
--  Every pixel is the average of Settings.Samples samples (a box filter):
--  with n² samples, one jittered sample in each cell of an n × n grid of
--  the pixel, otherwise independent uniform samples.  Sample k of pixel
--  (x, y) draws every random number it needs (film position, lens) from
--  Random.Sample_Stream (Settings.Seed, x, y, k), so the picture is the same
--  whatever the number of threads and the order rows are done in.  Rows are
--  handed out to a pool of Ada tasks, one per processor by default.

package M_Dart.Rendering is

   type Statistics is record
      Seconds     : Duration := 0.0;
      --  Wall-clock time of the render.
      Camera_Rays : Long_Long_Integer := 0;
      Threads     : Positive := 1;
   end record;

   procedure Render
     (W       : Scenes.World;
      Target  : in out Graphics.Canvas'Class;
      Stats   : out Statistics;
      Threads : Natural := 0)
     with Pre => Target.Width > 0 and then Target.Height > 0;
   --  Render W on Target (its size, not Settings.Width/Height, decides the
   --  resolution), with the camera of W.Camera, reporting progress per row
   --  and calling nothing but Set_Pixel and Report_Progress on Target (the
   --  caller finishes it).  Threads = 0: one per processor.

end M_Dart.Rendering;
