with M_Dart.Images;
with M_Dart.Graphics.Live_Canvases;

--  The terminal preview (`mdart render --preview terminal`): a task draws
--  a live canvas's frame buffer on standard output with 24-bit color
--  half-block characters (U+2580 "▀", its foreground the upper pixel, its
--  background the lower one), scaled to fit the terminal, redrawn a few
--  times a second while the picture changes, with a status line under it.
--  The cursor is hidden while it draws; Stop (and Restore_Now) show it
--  again and reset the colors.

package M_Dart.Graphics.Terminal_Views is

   type Terminal_Size is record
      Columns, Lines : Positive;
   end record;

   function Size return Terminal_Size;
   --  The size of the terminal on standard output (TIOCGWINSZ), else
   --  $COLUMNS × $LINES, else 80 × 24.

   function Draw
     (Picture   : Images.Byte_Raster;
      Room      : Terminal_Size;
      Status    : String) return String
     with Pre => Picture.Channels = 3 and then Picture.Width > 0
                 and then Picture.Height > 0;
   --  The escape sequences that draw Picture from the terminal's top-left
   --  corner, scaled (nearest pixel) to fit Room less two lines, then
   --  Status on the line below, colors reset.  Each character cell shows
   --  two pixels one above the other; a color is sent only when it
   --  changes.

   procedure Start
     (Frame     : Live_Canvases.Frame_Access;
      Transform : Display_Transform;
      Every     : Duration := 0.25);
   --  Clear the screen, hide the cursor and draw Frame every Every
   --  seconds while it changes, until Stop.

   procedure Stop;
   --  Draw the last picture, then restore the terminal (colors reset,
   --  cursor shown, the cursor on the line under the picture).  Nothing
   --  happens if Start was not called.

   procedure Restore_Now;
   --  Only the terminal restoration, written at once with write (2): for
   --  an exit that cannot wait for the drawing task (a second Ctrl-C).

   function Is_Running return Boolean;
   --  Between Start and Stop.

end M_Dart.Graphics.Terminal_Views;
