package body M_Dart.Graphics.Image_Canvases is

   procedure Initialize
     (Target : in out Image_Canvas; Width, Height : Positive) is
   begin
      Target.Picture := Images.Create (Width, Height);
   end Initialize;

   overriding function Width (Target : Image_Canvas) return Natural is
     (Target.Picture.Width);

   overriding function Height (Target : Image_Canvas) return Natural is
     (Target.Picture.Height);

   overriding procedure Set_Pixel
     (Target : in out Image_Canvas; X, Y : Natural; Color : RGB_Color) is
   begin
      Target.Picture.Set (X, Y, Color);
   end Set_Pixel;

   function Picture (Target : Image_Canvas) return Images.Image is
     (Target.Picture);

end M_Dart.Graphics.Image_Canvases;
