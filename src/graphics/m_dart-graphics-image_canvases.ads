with M_Dart.Images;

--  A canvas that keeps the picture in memory as a floating-point Image:
--  the base of the file canvas, and what tests render into.

package M_Dart.Graphics.Image_Canvases is

   type Image_Canvas is new Canvas with private;

   procedure Initialize
     (Target : in out Image_Canvas; Width, Height : Positive);
   --  Make the canvas Width × Height, every pixel black.

   overriding function Width (Target : Image_Canvas) return Natural;
   overriding function Height (Target : Image_Canvas) return Natural;

   overriding procedure Set_Pixel
     (Target : in out Image_Canvas; X, Y : Natural; Color : RGB_Color);

   overriding procedure Report_Progress
     (Target : in out Image_Canvas; Done, Total : Natural) is null;
   --  An in-memory canvas shows no progress.

   overriding procedure Finish (Target : in out Image_Canvas) is null;

   function Picture (Target : Image_Canvas) return Images.Image;
   --  What has been drawn so far.

private

   type Image_Canvas is new Canvas with record
      Picture : Images.Image;
   end record;

end M_Dart.Graphics.Image_Canvases;
