with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Images;
with M_Dart.Random;

--  Book chapter 9, "Ray Tracing as a Sampling Process": the dramatic
--  example of what sampling a continuous signal at discrete points does.
--
--  The signal is f(x, y) = ½ (1 + sin (x² y²)), whose value is always in
--  [0, 1].  Its rings get closer and closer together as x and y grow: over
--  [0, 4]² a picture of a few hundred pixels resolves most of them, over
--  [0, 10]² the rings are far finer than a pixel and one sample per pixel
--  shows false patterns (moiré, aliasing) that are not in the signal at
--  all.  Averaging several jittered samples per pixel removes them: what
--  remains is noise and, where the rings are finest, the correct average
--  gray of ½.

package M_Dart.Sampling_Demonstration is

   function F (X, Y : LARGE_FLOAT) return LARGE_FLOAT with Inline,
     Post => F'Result >= 0.0 and then F'Result <= 1.0;
   --  ½ (1 + sin (x² y²)).

   function Render
     (Extent           : LARGE_FLOAT;
      Width, Height    : Positive;
      Samples_Per_Axis : Positive := 1;
      Seed             : Random.Unsigned_64 := 1) return Images.Byte_Raster
     with Pre => Extent > 0.0,
          Post => Render'Result.Channels = 1
                  and then Render'Result.Width = Width
                  and then Render'Result.Height = Height;
   --  F sampled over [0, Extent]² (x to the right, y upwards, so the origin
   --  is the bottom-left corner) into a gray picture, each pixel the average
   --  of n × n samples mapped to 0 .. 255 (round (255 · f)).  With n = 1
   --  the sample is the pixel's centre; otherwise one jittered sample per
   --  cell of an n × n grid, drawn from Random.Sample_Stream (Seed, x, y, 0).

end M_Dart.Sampling_Demonstration;
