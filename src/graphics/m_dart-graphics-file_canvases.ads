with Ada.Calendar;
with Ada.Strings.Unbounded;
with M_Dart.Graphics.Image_Canvases;

--  A canvas that writes its picture to a file when it is finished, in the
--  format its extension names (.png, .ppm: tone-mapped sRGB; .pfm, .hdr:
--  linear radiance).  The file is written whole or not at all.  Progress
--  can be shown on standard error as a percentage.

package M_Dart.Graphics.File_Canvases is

   type File_Canvas is new Image_Canvases.Image_Canvas with private;

   procedure Initialize
     (Target        : in out File_Canvas;
      Width, Height : Positive;
      Path          : String;
      Transform     : Display_Transform := Default_Display;
      Show_Progress : Boolean := False);
   --  Make the canvas, to be saved to Path with Transform.  Raises
   --  Images.Output_Error at once if Path names no supported format or its
   --  folder does not exist, so no time is spent rendering a picture that
   --  cannot be saved.

   overriding procedure Report_Progress
     (Target : in out File_Canvas; Done, Total : Natural);
   --  With Show_Progress, a bar on standard error with the percentage, the
   --  time elapsed since the first report and an estimate of the time
   --  left, redrawn in place at most four times a second (and at the end).

   overriding procedure Finish (Target : in out File_Canvas);
   --  Write the file (Images.Files.Write); Images.Output_Error if it cannot.

   function Path (Target : File_Canvas) return String;

private

   type File_Canvas is new Image_Canvases.Image_Canvas with record
      Path          : Ada.Strings.Unbounded.Unbounded_String;
      Transform     : Display_Transform;
      Show_Progress : Boolean := False;
      Started       : Boolean := False;
      Start         : Ada.Calendar.Time;
      Last_Shown    : Ada.Calendar.Time;
   end record;

end M_Dart.Graphics.File_Canvases;
