with M_Dart.Colors; use M_Dart.Colors;
with M_Dart.Images;

--  Book chapter 3, "A Simple Graphics Layer".
--
--  Renderers draw on a Canvas and never talk to a file format or a window
--  directly: they set pixels as they are computed, report how far along
--  they are, and say when they are done.  What the canvas does with that —
--  keep the picture in memory, write a file, show a window — is its own
--  business (children: Image_Canvases, File_Canvases).

package M_Dart.Graphics is

   type Canvas is limited interface;
   --  Something a renderer draws a Width × Height picture on.  Pixel (0, 0)
   --  is the top-left corner.

   function Width (Target : Canvas) return Natural is abstract;
   function Height (Target : Canvas) return Natural is abstract;
   --  The size of the picture, in pixels.

   procedure Set_Pixel
     (Target : in out Canvas; X, Y : Natural; Color : RGB_Color) is abstract
     with Pre'Class => X < Target.Width and then Y < Target.Height;
   --  The final linear radiance of pixel (X, Y).

   procedure Report_Progress
     (Target : in out Canvas; Done, Total : Natural) is abstract
     with Pre'Class => Done <= Total;
   --  Done of Total units of work (rows, tiles, passes) are finished.

   procedure Show_Tile
     (Target  : in out Canvas;
      Picture : Images.Image;
      X0, Y0  : Natural;
      X1, Y1  : Natural) is null;
   --  Pixels X0 .. X1, Y0 .. Y1 of Picture (linear radiance, the size of
   --  the canvas) are the picture as rendered so far: a tile has just
   --  finished, in the first pass or a later one.  Only for showing the
   --  picture while it forms (Live_Canvases); Set_Pixel still gives every
   --  final pixel.  Called by the renderer's worker tasks, several at once
   --  for distinct tiles: a canvas that overrides it protects its own
   --  state.  The null default ignores it.

   procedure Finish (Target : in out Canvas) is abstract;
   --  The picture is complete: show it, save it.  May raise the canvas's
   --  own errors (a file canvas raises Images.Output_Error).

end M_Dart.Graphics;
