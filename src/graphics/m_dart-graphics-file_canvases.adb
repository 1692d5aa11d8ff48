with Ada.Directories;
with Ada.Text_IO;
with M_Dart.Images.Files;

package body M_Dart.Graphics.File_Canvases is

   use Ada.Strings.Unbounded;

   procedure Initialize
     (Target        : in out File_Canvas;
      Width, Height : Positive;
      Path          : String;
      Transform     : Display_Transform := Default_Display;
      Show_Progress : Boolean := False) is
   begin
      if not Images.Files.Is_Supported_Output (Path) then
         raise Images.Output_Error with Path
           & ": unknown picture format (use .png, .ppm, .pfm or .hdr)";
      end if;
      declare
         use Ada.Directories;
         Folder : constant String := Containing_Directory (Full_Name (Path));
      begin
         if not Exists (Folder) or else Kind (Folder) /= Directory then
            raise Images.Output_Error with Path & ": the folder " & Folder
              & " does not exist";
         end if;
      exception
         when Name_Error | Use_Error =>
            raise Images.Output_Error with Path & ": not a valid file name";
      end;
      Image_Canvases.Initialize
        (Image_Canvases.Image_Canvas (Target), Width, Height);
      Target.Path := To_Unbounded_String (Path);
      Target.Transform := Transform;
      Target.Show_Progress := Show_Progress;
      Target.Last_Percent := -1;
   end Initialize;

   overriding procedure Report_Progress
     (Target : in out File_Canvas; Done, Total : Natural)
   is
      Percent : constant Natural :=
        (if Total = 0 then 100 else 100 * Done / Total);
      Text    : constant String := Percent'Image;
   begin
      if Target.Show_Progress and then Percent /= Target.Last_Percent then
         Target.Last_Percent := Percent;
         Ada.Text_IO.Put
           (Ada.Text_IO.Standard_Error,
            ASCII.CR & "rendering " & [1 .. 4 - Text'Length => ' '] & Text
            & "%");
         if Done = Total then
            Ada.Text_IO.New_Line (Ada.Text_IO.Standard_Error);
         end if;
      end if;
   end Report_Progress;

   overriding procedure Finish (Target : in out File_Canvas) is
   begin
      Images.Files.Write (Target.Picture, To_String (Target.Path),
                          Target.Transform);
   end Finish;

   function Path (Target : File_Canvas) return String is
     (To_String (Target.Path));

end M_Dart.Graphics.File_Canvases;
