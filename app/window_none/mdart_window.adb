with Ada.Text_IO;

--  The build without GtkAda: no window.

package body Mdart_Window is

   function Available return Boolean is (False);

   procedure Open
     (Frame     : M_Dart.Graphics.Live_Canvases.Frame_Access;
      Transform : M_Dart.Colors.Display_Transform;
      Title     : String;
      Opened    : out Boolean)
   is
      pragma Unreferenced (Frame, Transform, Title);
   begin
      Ada.Text_IO.Put_Line
        (Ada.Text_IO.Standard_Error,
         "mdart: --preview is not available in this build (built without"
         & " GtkAda); rendering without a window");
      Opened := False;
   end Open;

   procedure Close (Hold : Duration) is
      pragma Unreferenced (Hold);
   begin
      null;
   end Close;

end Mdart_Window;
