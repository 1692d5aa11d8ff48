with M_Dart.Colors;
with M_Dart.Graphics.Live_Canvases;

--  The preview window of `mdart render --preview` (book chapter 3: the
--  picture on screen as it is traced).  Two bodies: window_gtk/ (GtkAda,
--  built by app/mdart_gtk.gpr when GtkAda is installed) and window_none/
--  (app/mdart.gpr: no window, --preview says so).  The window shows a
--  live canvas's frame buffer scaled to fit, with the progress in its
--  title; closing it stops the render as Ctrl-C does
--  (Rendering.Control.Request_Stop).  GTK runs in one task of its own; the
--  renderer's tasks never call it.

package Mdart_Window is

   function Available return Boolean;
   --  Whether this build has a window (GtkAda).

   procedure Open
     (Frame     : M_Dart.Graphics.Live_Canvases.Frame_Access;
      Transform : M_Dart.Colors.Display_Transform;
      Title     : String;
      Opened    : out Boolean);
   --  Open the window on Frame, titled "mdart: Title".  When there is no
   --  window (no GtkAda, DISPLAY unset or unreachable) print one line on
   --  standard error saying so, set Opened to False and return: the render
   --  goes on without it.

   procedure Close (Hold : Duration);
   --  The render is over: go on showing the picture for Hold seconds
   --  (less if the user closes the window), then close the window and
   --  wait for its task to end.  Nothing happens if Open did not open it.

end Mdart_Window;
