package body M_Dart.Graphics.Live_Canvases is

   protected body Frame_Buffer is

      procedure Resize (Width, Height : Positive) is
      begin
         Picture := Images.Create (Width, Height);
         Done := 0;
         Total := 0;
         Finished := False;
         Changes := Changes + 1;
      end Resize;

      procedure Put_Tile
        (Picture : Images.Image; X0, Y0, X1, Y1 : Natural) is
      begin
         for Y in Y0 .. Natural'Min (Y1, Frame_Buffer.Picture.Height - 1)
         loop
            for X in X0 .. Natural'Min (X1, Frame_Buffer.Picture.Width - 1)
            loop
               Frame_Buffer.Picture.Set (X, Y, Picture.Get (X, Y));
            end loop;
         end loop;
         Changes := Changes + 1;
      end Put_Tile;

      procedure Put_Pixel (X, Y : Natural; Color : RGB_Color) is
      begin
         if X < Picture.Width and then Y < Picture.Height then
            Picture.Set (X, Y, Color);
            Changes := Changes + 1;
         end if;
      end Put_Pixel;

      procedure Set_Progress (Done, Total : Natural) is
      begin
         Frame_Buffer.Done := Done;
         Frame_Buffer.Total := Total;
         Changes := Changes + 1;
      end Set_Progress;

      procedure Set_Finished is
      begin
         Finished := True;
         Changes := Changes + 1;
      end Set_Finished;

      function Version return Natural is (Changes);

      function Take return Snapshot is
        ((Picture  => Picture,
          Done     => Done,
          Total    => Total,
          Version  => Changes,
          Finished => Finished));

   end Frame_Buffer;

   overriding procedure Initialize
     (Target        : in out Live_Canvas;
      Width, Height : Positive;
      Path          : String;
      Transform     : Display_Transform := Default_Display;
      Show_Progress : Boolean := False) is
   begin
      File_Canvases.File_Canvas (Target).Initialize
        (Width, Height, Path, Transform, Show_Progress);
      if Target.Buffer = null then
         Target.Buffer := new Frame_Buffer;
      end if;
      Target.Buffer.Resize (Width, Height);
      Target.Display := Transform;
   end Initialize;

   overriding procedure Set_Pixel
     (Target : in out Live_Canvas; X, Y : Natural; Color : RGB_Color) is
   begin
      File_Canvases.File_Canvas (Target).Set_Pixel (X, Y, Color);
      Target.Buffer.Put_Pixel (X, Y, Color);
   end Set_Pixel;

   overriding procedure Report_Progress
     (Target : in out Live_Canvas; Done, Total : Natural) is
   begin
      File_Canvases.File_Canvas (Target).Report_Progress (Done, Total);
      Target.Buffer.Set_Progress (Done, Total);
   end Report_Progress;

   overriding procedure Show_Tile
     (Target  : in out Live_Canvas;
      Picture : Images.Image;
      X0, Y0  : Natural;
      X1, Y1  : Natural) is
   begin
      Target.Buffer.Put_Tile (Picture, X0, Y0, X1, Y1);
   end Show_Tile;

   overriding procedure Finish (Target : in out Live_Canvas) is
   begin
      File_Canvases.File_Canvas (Target).Finish;
      Target.Buffer.Set_Finished;
   exception
      when others =>
         Target.Buffer.Set_Finished;
         raise;
   end Finish;

   procedure Mark_Finished (Target : in out Live_Canvas) is
   begin
      Target.Buffer.Set_Finished;
   end Mark_Finished;

   function Frame (Target : Live_Canvas) return Frame_Access is
     (Target.Buffer);

   function Transform (Target : Live_Canvas) return Display_Transform is
     (Target.Display);

end M_Dart.Graphics.Live_Canvases;
