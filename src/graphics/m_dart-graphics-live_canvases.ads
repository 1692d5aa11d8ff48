with M_Dart.Images;
with M_Dart.Graphics.File_Canvases;

--  A file canvas whose picture can be watched while it forms: every tile
--  the renderer finishes (Show_Tile), every final pixel and the progress go
--  into a protected Frame_Buffer, from which the viewers (the preview
--  window, the terminal preview, the checkpoint writer) take snapshots in
--  their own tasks.  The renderer's tasks only copy tiles into the buffer;
--  nothing waits for a viewer.

package M_Dart.Graphics.Live_Canvases is

   type Snapshot is record
      Picture : Images.Image;
      --  Linear radiance, the canvas's size; black where nothing is done.
      Done, Total : Natural := 0;
      --  The last progress reported (0 of 0: none yet).
      Version : Natural := 0;
      --  Grows with every change of the buffer.
      Finished : Boolean := False;
      --  The canvas has been finished (the render has ended).
   end record;
   --  The frame buffer as it was at one moment.

   protected type Frame_Buffer is
      procedure Resize (Width, Height : Positive);
      --  Make the picture Width × Height, black.
      procedure Put_Tile
        (Picture : Images.Image; X0, Y0, X1, Y1 : Natural);
      --  Copy that rectangle of Picture (of the buffer's size).
      procedure Put_Pixel (X, Y : Natural; Color : RGB_Color);
      procedure Set_Progress (Done, Total : Natural);
      procedure Set_Finished;
      function Version return Natural;
      function Take return Snapshot;
      --  A copy of everything.
   private
      Picture  : Images.Image;
      Done     : Natural := 0;
      Total    : Natural := 0;
      Changes  : Natural := 0;
      Finished : Boolean := False;
   end Frame_Buffer;

   type Frame_Access is access all Frame_Buffer;

   type Live_Canvas is new File_Canvases.File_Canvas with private;

   overriding procedure Initialize
     (Target        : in out Live_Canvas;
      Width, Height : Positive;
      Path          : String;
      Transform     : Display_Transform := Default_Display;
      Show_Progress : Boolean := False);
   --  As a file canvas, with an empty frame buffer of the same size.

   overriding procedure Set_Pixel
     (Target : in out Live_Canvas; X, Y : Natural; Color : RGB_Color);
   overriding procedure Report_Progress
     (Target : in out Live_Canvas; Done, Total : Natural);
   overriding procedure Show_Tile
     (Target  : in out Live_Canvas;
      Picture : Images.Image;
      X0, Y0  : Natural;
      X1, Y1  : Natural);
   --  As a file canvas, and into the frame buffer.

   overriding procedure Finish (Target : in out Live_Canvas);
   --  Write the file (as a file canvas), then mark the frame finished.

   procedure Mark_Finished (Target : in out Live_Canvas);
   --  Mark the frame finished without writing (the render failed).

   function Frame (Target : Live_Canvas) return Frame_Access;
   --  The frame buffer the viewers read (it lives as long as the program).

   function Transform (Target : Live_Canvas) return Display_Transform;
   --  The display transform of the file (for the viewers' 8-bit pictures).

private

   type Live_Canvas is new File_Canvases.File_Canvas with record
      Buffer  : Frame_Access;
      Display : Display_Transform;
   end record;

end M_Dart.Graphics.Live_Canvases;
