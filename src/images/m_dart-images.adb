with Ada.Streams.Stream_IO;
with Ada.Strings.Unbounded;
with Ada.Unchecked_Deallocation;
with GNAT.OS_Lib;

package body M_Dart.Images is

   procedure Free is new Ada.Unchecked_Deallocation
     (Float_Array, Float_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Sample_Array, Sample_Array_Access);

   function Create
     (Width, Height : Natural; Fill : RGB_Color := Black) return Image
   is
      N : constant Natural := 3 * Width * Height;
   begin
      return Img : Image do
         Img.W := Width;
         Img.H := Height;
         Img.Pixels := new Float_Array (0 .. N - 1);
         for I in 0 .. Width * Height - 1 loop
            Img.Pixels (3 * I)     := SMALL_FLOAT (Fill.R);
            Img.Pixels (3 * I + 1) := SMALL_FLOAT (Fill.G);
            Img.Pixels (3 * I + 2) := SMALL_FLOAT (Fill.B);
         end loop;
      end return;
   end Create;

   procedure Set (Img : in out Image; X, Y : Natural; C : RGB_Color) is
      I : constant Natural := 3 * (Y * Img.W + X);
   begin
      Img.Pixels (I)     := SMALL_FLOAT (C.R);
      Img.Pixels (I + 1) := SMALL_FLOAT (C.G);
      Img.Pixels (I + 2) := SMALL_FLOAT (C.B);
   end Set;

   overriding procedure Adjust (Img : in out Image) is
   begin
      if Img.Pixels /= null then
         Img.Pixels := new Float_Array'(Img.Pixels.all);
      end if;
   end Adjust;

   overriding procedure Finalize (Img : in out Image) is
   begin
      Free (Img.Pixels);
   end Finalize;

   function Create
     (Width, Height : Natural; Channels : Channel_Count) return Byte_Raster is
   begin
      return R : Byte_Raster do
         R.W := Width;
         R.H := Height;
         R.C := Channels;
         R.Samples :=
           new Sample_Array'(0 .. Channels * Width * Height - 1 => 0);
      end return;
   end Create;

   procedure Set_Sample
     (R : in out Byte_Raster; X, Y : Natural; Channel : Channel_Count;
      Value : Byte) is
   begin
      R.Samples (R.C * (Y * R.W + X) + Channel - 1) := Value;
   end Set_Sample;

   overriding procedure Adjust (R : in out Byte_Raster) is
   begin
      if R.Samples /= null then
         R.Samples := new Sample_Array'(R.Samples.all);
      end if;
   end Adjust;

   overriding procedure Finalize (R : in out Byte_Raster) is
   begin
      Free (R.Samples);
   end Finalize;

   function To_Raster
     (Img : Image'Class; Transform : Display_Transform := Default_Display)
      return Byte_Raster
   is
   begin
      return R : Byte_Raster := Create (Img.W, Img.H, 3) do
         for Y in 0 .. Img.H - 1 loop
            for X in 0 .. Img.W - 1 loop
               declare
                  P : constant Byte_RGB :=
                    To_Display (Img.Get (X, Y), Transform);
               begin
                  R.Set_Sample (X, Y, 1, P.R);
                  R.Set_Sample (X, Y, 2, P.G);
                  R.Set_Sample (X, Y, 3, P.B);
               end;
            end loop;
         end loop;
      end return;
   end To_Raster;

   function To_Image
     (R : Byte_Raster'Class; Decode : Boolean := True) return Image
   is
      function Value (B : Byte) return LARGE_FLOAT is
        (if Decode then Decode_SRGB (B) else LARGE_FLOAT (B) / 255.0);
      Color_Channels : constant Channel_Count :=
        (if R.C <= 2 then 1 else 3);
   begin
      return Img : Image := Create (R.W, R.H) do
         for Y in 0 .. R.H - 1 loop
            for X in 0 .. R.W - 1 loop
               if Color_Channels = 1 then
                  Img.Set (X, Y, Gray (Value (R.Sample (X, Y, 1))));
               else
                  Img.Set (X, Y, (Value (R.Sample (X, Y, 1)),
                                  Value (R.Sample (X, Y, 2)),
                                  Value (R.Sample (X, Y, 3))));
               end if;
            end loop;
         end loop;
      end return;
   end To_Image;

   function Read_File (Path : String) return Byte_Array is
      use Ada.Streams;
      use Ada.Streams.Stream_IO;
      File : File_Type;
   begin
      begin
         Open (File, In_File, Path);
      exception
         when Name_Error | Use_Error =>
            raise Format_Error with Path & ": cannot open the file";
      end;
      declare
         Size : constant Stream_Element_Offset :=
           Stream_Element_Offset (Stream_IO.Size (File));
         Data : Stream_Element_Array (1 .. Size);
         Last : Stream_Element_Offset;
      begin
         Read (File, Data, Last);
         Close (File);
         if Last /= Size then
            raise Format_Error with Path & ": could not read the whole file";
         end if;
         return Data;
      end;
   exception
      when Device_Error | End_Error | Data_Error =>
         if Is_Open (File) then
            Close (File);
         end if;
         raise Format_Error with Path & ": read error";
   end Read_File;

   procedure Write_File_Atomically (Path : String; Data : Byte_Array) is
      use GNAT.OS_Lib;
      use type Ada.Streams.Stream_Element_Offset;
      function Fsync (FD : File_Descriptor) return Integer
        with Import, Convention => C, External_Name => "fsync";
      Pid  : constant String :=
        Integer'Image (Pid_To_Integer (Current_Process_Id));
      Temp : constant String := Path & ".part" & Pid (2 .. Pid'Last);
      Chunk : constant := 2 ** 26;
      --  Bytes per write call (its count is an Integer).
      FD   : File_Descriptor;
      Next : Ada.Streams.Stream_Element_Offset := Data'First;
      Ok, Closed, Renamed : Boolean := True;
      Failure : Ada.Strings.Unbounded.Unbounded_String;
      --  Why the write or the fsync failed (errno at once).
      use Ada.Strings.Unbounded;
   begin
      if Is_Directory (Path) then
         raise Output_Error with Path & ": is a folder, not a file name";
      end if;
      FD := Create_File (Temp, Binary);
      if FD = Invalid_FD then
         raise Output_Error with Path & ": cannot create the file: "
           & Errno_Message & " (does the folder exist and is it writable?)";
      end if;
      while Ok and then Next <= Data'Last loop
         declare
            Count : constant Integer := Integer
              (Ada.Streams.Stream_Element_Offset'Min
                 (Chunk, Data'Last - Next + 1));
            Done  : constant Integer := Write (FD, Data (Next)'Address, Count);
         begin
            --  A short write (the disk filling up) is followed by another,
            --  which fails with the reason (ENOSPC).
            Ok := Done > 0;
            if Ok then
               Next := Next + Ada.Streams.Stream_Element_Offset (Done);
            else
               Failure := To_Unbounded_String (Errno_Message);
            end if;
         end;
      end loop;
      --  On the disk before the rename, so that a crash or a power cut
      --  leaves the old file or the new one, never a truncated one.
      if Ok and then Fsync (FD) /= 0 then
         Ok := False;
         Failure := To_Unbounded_String (Errno_Message);
      end if;
      Close (FD, Closed);
      if not (Ok and Closed) then
         declare
            Reason : constant String :=
              (if Ok then Errno_Message else To_String (Failure));
         begin
            Delete_File (Temp, Renamed);
            raise Output_Error with Path & ": write failed: " & Reason
              & " (disk full?); any earlier file of that name is untouched";
         end;
      end if;
      Rename_File (Temp, Path, Renamed);
      if not Renamed then
         Delete_File (Temp, Renamed);
         raise Output_Error with Path & ": cannot replace the file";
      end if;
      --  The rename itself is made durable by syncing the folder.
      declare
         Slash  : Natural := 0;
         Folder : File_Descriptor;
         Ignore : Integer;
      begin
         for I in reverse Path'Range loop
            if Path (I) = '/' then
               Slash := I;
               exit;
            end if;
         end loop;
         Folder := Open_Read
           ((if Slash = 0 then "." elsif Slash = Path'First then "/"
             else Path (Path'First .. Slash - 1)), Binary);
         if Folder /= Invalid_FD then
            Ignore := Fsync (Folder);
            Close (Folder);
         end if;
      end;
   end Write_File_Atomically;

end M_Dart.Images;
