with Ada.Exceptions;
with GNATCOLL.Coders.ZLib;
with GNATCOLL.Coders.ZLib.Thin;
with M_Dart.Images.Codecs; use M_Dart.Images.Codecs;

package body M_Dart.Images.PNG is

   use Ada.Streams;
   use type Interfaces.Unsigned_32;

   package ZLib renames GNATCOLL.Coders.ZLib;

   subtype Unsigned_32 is Interfaces.Unsigned_32;

   Signature : constant Byte_Array (1 .. 8) :=
     [137, 80, 78, 71, 13, 10, 26, 10];

   Max_Chunk_Length : constant := 2 ** 31 - 1;
   IDAT_Size        : constant := 2 ** 16;
   --  The encoder's largest IDAT chunk.

   function CRC (Data : Byte_Array) return Unsigned_32 is
      use GNATCOLL.Coders.ZLib.Thin;
   begin
      if Data'Length = 0 then
         return 0;
      end if;
      return Unsigned_32 (crc32 (0, Data'Address, UInt (Data'Length)));
   end CRC;
   --  The CRC-32 of ISO 3309 that PNG chunks carry.

   function Get_32 (Data : Byte_Array; At_Index : Offset) return Unsigned_32
   is
     (Interfaces.Shift_Left (Unsigned_32 (Data (At_Index)), 24)
      or Interfaces.Shift_Left (Unsigned_32 (Data (At_Index + 1)), 16)
      or Interfaces.Shift_Left (Unsigned_32 (Data (At_Index + 2)), 8)
      or Unsigned_32 (Data (At_Index + 3)));
   --  The big-endian 32-bit number at Data (At_Index .. At_Index + 3).

   procedure Put_32
     (Data : in out Byte_Array; At_Index : Offset; Value : Unsigned_32) is
   begin
      Data (At_Index)     :=
        Stream_Element (Interfaces.Shift_Right (Value, 24) and 255);
      Data (At_Index + 1) :=
        Stream_Element (Interfaces.Shift_Right (Value, 16) and 255);
      Data (At_Index + 2) :=
        Stream_Element (Interfaces.Shift_Right (Value, 8) and 255);
      Data (At_Index + 3) := Stream_Element (Value and 255);
   end Put_32;

   --  The Paeth predictor of the PNG specification, section 9.4.
   function Paeth_Predictor (A, B, C : Stream_Element) return Stream_Element
   is
      P  : constant Integer := Integer (A) + Integer (B) - Integer (C);
      PA : constant Integer := abs (P - Integer (A));
      PB : constant Integer := abs (P - Integer (B));
      PC : constant Integer := abs (P - Integer (C));
   begin
      if PA <= PB and then PA <= PC then
         return A;
      elsif PB <= PC then
         return B;
      else
         return C;
      end if;
   end Paeth_Predictor;

   --------------
   -- Encoding --
   --------------

   function Deflate (Raw : Byte_Array) return Byte_Array_Access is
      Coder    : ZLib.Coder_Type;
      Out_Buf  : Byte_Array_Access :=
        new Byte_Array (1 .. Raw'Length + Raw'Length / 16 + 64);
      In_First : Offset := Raw'First;
      Out_Last : Offset := 0;
      In_Last, Last : Offset;
   begin
      ZLib.Deflate_Init (Coder, Level => 6);
      loop
         if Out_Last = Out_Buf'Last then
            declare
               Bigger : constant Byte_Array_Access :=
                 new Byte_Array (1 .. 2 * Out_Buf'Length);
            begin
               Bigger (1 .. Out_Last) := Out_Buf (1 .. Out_Last);
               Free (Out_Buf);
               Out_Buf := Bigger;
            end;
         end if;
         ZLib.Transcode
           (Coder, Raw (In_First .. Raw'Last), In_Last,
            Out_Buf (Out_Last + 1 .. Out_Buf'Last), Last,
            GNATCOLL.Coders.Finish);
         In_First := In_Last + 1;
         Out_Last := Last;
         exit when ZLib.Finished (Coder);
      end loop;
      declare
         Result : constant Byte_Array_Access :=
           new Byte_Array'(Out_Buf (1 .. Out_Last));
      begin
         Free (Out_Buf);
         return Result;
      end;
   exception
      when others =>
         Free (Out_Buf);
         raise;
   end Deflate;
   --  Raw compressed into a zlib stream (a new heap array).

   function Filter_Rows
     (R : Byte_Raster'Class; Filter : Filter_Choice) return Byte_Array_Access
   is
      BPP    : constant Offset := Offset (R.C);
      Stride : constant Offset := BPP * Offset (R.W);
      Raw    : constant Byte_Array_Access :=
        new Byte_Array (0 .. Offset (R.H) * (Stride + 1) - 1);

      --  Sample I (0-based) of row Y, and 0 outside the picture.
      function At_Row (Y : Integer; I : Offset) return Stream_Element is
        (if Y < 0 or else I < 0 then 0
         else Stream_Element
                (R.Samples (Natural (Offset (Y) * Stride + I))));

      function Filtered
        (Kind : Filter_Choice; Y : Natural; I : Offset) return Stream_Element
      is
         X : constant Stream_Element := At_Row (Y, I);
         A : constant Stream_Element := At_Row (Y, I - BPP);
         B : constant Stream_Element := At_Row (Y - 1, I);
      begin
         case Kind is
            when Adaptive | None => return X;
            when Sub => return X - A;
            when Up => return X - B;
            when Average =>
               return X - Stream_Element ((Integer (A) + Integer (B)) / 2);
            when Paeth =>
               return X - Paeth_Predictor (A, B, At_Row (Y - 1, I - BPP));
         end case;
      end Filtered;

      function Cost
        (Kind : Filter_Choice; Y : Natural) return Long_Long_Integer
      is
         Sum : Long_Long_Integer := 0;
         V   : Stream_Element;
      begin
         for I in 0 .. Stride - 1 loop
            V := Filtered (Kind, Y, I);
            Sum := Sum + (if V < 128 then Long_Long_Integer (V)
                          else 256 - Long_Long_Integer (V));
         end loop;
         return Sum;
      end Cost;
      --  The sum of the absolute values of the filtered bytes, read as
      --  signed: the smaller, the better the row usually compresses.

      Kind : Filter_Choice;
      Base : Offset;
   begin
      for Y in 0 .. R.H - 1 loop
         if Filter = Adaptive then
            Kind := None;
            declare
               Best : Long_Long_Integer := Cost (None, Y);
               C    : Long_Long_Integer;
            begin
               for K in Sub .. Paeth loop
                  C := Cost (K, Y);
                  if C < Best then
                     Best := C;
                     Kind := K;
                  end if;
               end loop;
            end;
         else
            Kind := Filter;
         end if;
         Base := Offset (Y) * (Stride + 1);
         Raw (Base) := Filter_Choice'Pos (Kind) - Filter_Choice'Pos (None);
         for I in 0 .. Stride - 1 loop
            Raw (Base + 1 + I) := Filtered (Kind, Y, I);
         end loop;
      end loop;
      return Raw;
   end Filter_Rows;
   --  The scanlines of R, each a filter type byte and the filtered samples.

   function Encode
     (R : Byte_Raster'Class; Filter : Filter_Choice := Adaptive)
      return Byte_Array
   is
      Color_Type : constant array (Channel_Count) of Stream_Element :=
        [1 => 0, 2 => 4, 3 => 2, 4 => 6];
      Software   : constant Byte_Array :=
        To_Bytes ("Software") & 0 & To_Bytes ("M-DART " & M_Dart.Version);
      Raw, Z     : Buffer;
   begin
      Raw.Data := Filter_Rows (R, Filter);
      Z.Data := Deflate (Raw.Data.all);
      Free (Raw.Data);
      declare
         Z_Length : constant Offset := Z.Data'Length;
         IDATs    : constant Offset :=
           Offset'Max (1, (Z_Length + IDAT_Size - 1) / IDAT_Size);
         Total    : constant Offset :=
           8 + (12 + 13) + (12 + Software'Length) + 12 * IDATs + Z_Length
           + 12;
         Next     : Offset := 1;

         procedure Chunk (Result : in out Byte_Array; Kind : String;
                          Content : Byte_Array) is
         begin
            Put_32 (Result, Next, Unsigned_32 (Content'Length));
            Result (Next + 4 .. Next + 7) := To_Bytes (Kind);
            Result (Next + 8 .. Next + 7 + Content'Length) := Content;
            Put_32 (Result, Next + 8 + Content'Length,
                    CRC (Result (Next + 4 .. Next + 7 + Content'Length)));
            Next := Next + 12 + Content'Length;
         end Chunk;

         Header : Byte_Array (1 .. 13);
      begin
         Put_32 (Header, 1, Unsigned_32 (R.W));
         Put_32 (Header, 5, Unsigned_32 (R.H));
         Header (9 .. 13) := [8, Color_Type (R.C), 0, 0, 0];
         return Result : Byte_Array (1 .. Total) do
            Result (1 .. 8) := Signature;
            Next := 9;
            Chunk (Result, "IHDR", Header);
            Chunk (Result, "tEXt", Software);
            for K in 0 .. IDATs - 1 loop
               Chunk (Result, "IDAT",
                      Z.Data (1 + K * IDAT_Size
                              .. Offset'Min (Z_Length, (K + 1) * IDAT_Size)));
            end loop;
            Chunk (Result, "IEND", Z.Data (1 .. 0));
            pragma Assert (Next = Total + 1);
         end return;
      end;
   end Encode;

   procedure Write
     (R : Byte_Raster'Class; Path : String;
      Filter : Filter_Choice := Adaptive) is
   begin
      Check_Not_Empty (R, Path);
      Write_File_Atomically (Path, Encode (R, Filter));
   end Write;

   --------------
   -- Decoding --
   --------------

   type Pass_Geometry is record
      X0, Y0, DX, DY : Natural;
   end record;
   --  The pixels (X0 + i·DX, Y0 + j·DY) of one interlace pass.

   Adam7 : constant array (1 .. 7) of Pass_Geometry :=
     [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4),
      (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)];
   Whole : constant Pass_Geometry := (0, 0, 1, 1);

   function Pass_Size (Full, Start, Step : Natural) return Natural is
     (if Full <= Start then 0 else (Full - Start + Step - 1) / Step);
   --  How many of 0 .. Full - 1 are Start + k·Step.

   function Decode (Data : Byte_Array; Name : String) return Byte_Raster is

      procedure Fail is new Failure (Name, Data'First);
      --  Format_Error naming Name and the byte offset of At_Index in Data.

      function Is_Letter (B : Stream_Element) return Boolean is
        (B in 65 .. 90 | 97 .. 122);

      --  What the chunks say.
      Width, Height   : Natural := 0;
      Depth           : Natural := 0;
      Color           : Natural := 0;
      Interlaced      : Boolean := False;
      Palette         : Byte_Array (0 .. 767) := [others => 0];
      Alpha           : Byte_Array (0 .. 255) := [others => 255];
      Palette_Entries : Natural := 0;
      Has_Transparency : Boolean := False;
      First_IDAT      : Offset := 0;
      --  The index of the first IDAT chunk's length field; 0 if none.
      IDAT_Total      : Offset := 0;
      --  The compressed bytes in all IDAT chunks.

      P         : Offset := Data'First + 8;
      Length    : Offset;
      Seen_IHDR : Boolean := False;
      Last_Kind : String (1 .. 4) := "    ";
   begin
      if Data'Length < 8 or else Data (Data'First .. Data'First + 7)
                                  /= Signature
      then
         Fail (Data'First, "not a PNG file (bad signature)");
      end if;

      --  Walk the chunks: check each one's length and CRC, note what the
      --  critical ones say and where the image data is.
      loop
         if P > Data'Last then
            Fail (P, "the file ends before the IEND chunk (truncated)");
         elsif Data'Last - P + 1 < 12 then
            Fail (P, "truncated chunk header (file truncated)");
         end if;
         declare
            L : constant Unsigned_32 := Get_32 (Data, P);
         begin
            if L > Max_Chunk_Length then
               Fail (P, "chunk length" & L'Image & " is over 2^31 - 1");
            end if;
            Length := Offset (L);
         end;
         if not (for all I in P + 4 .. P + 7 => Is_Letter (Data (I))) then
            Fail (P + 4, "bad chunk type (not four ASCII letters)");
         end if;
         declare
            Kind : constant String := To_String (Data (P + 4 .. P + 7));
         begin
            if Length > Data'Last - (P + 12) + 1 then
               Fail (P, "chunk '" & Kind & "' of" & Length'Image
                     & " bytes runs past the end of the file (truncated)");
            end if;
            declare
               Stored   : constant Unsigned_32 :=
                 Get_32 (Data, P + 8 + Length);
               Computed : constant Unsigned_32 :=
                 CRC (Data (P + 4 .. P + 7 + Length));
            begin
               if Stored /= Computed then
                  Fail (P + 8 + Length, "chunk '" & Kind
                        & "' CRC mismatch (the file is corrupt)");
               end if;
            end;
            if not Seen_IHDR and then Kind /= "IHDR" then
               Fail (P, "the first chunk is '" & Kind
                     & "', not IHDR (missing IHDR)");
            end if;
            if Kind = "IDAT" and then First_IDAT /= 0
              and then Last_Kind /= "IDAT"
            then
               Fail (P, "the IDAT chunks are not consecutive");
            end if;

            if Kind = "IHDR" then
               if Seen_IHDR then
                  Fail (P, "a second IHDR chunk");
               elsif Length /= 13 then
                  Fail (P, "IHDR chunk of" & Length'Image
                        & " bytes, not 13");
               end if;
               Seen_IHDR := True;
               declare
                  W : constant Unsigned_32 := Get_32 (Data, P + 8);
                  H : constant Unsigned_32 := Get_32 (Data, P + 12);
                  Q : constant Offset := P + 16;
                  Depth_Ok : Boolean;
               begin
                  if W = 0 or else H = 0 then
                     Fail (P + 8, "zero image size" & W'Image & " x"
                           & H'Image);
                  elsif W > Max_Chunk_Length or else H > Max_Chunk_Length
                    or else Long_Long_Integer (W) * Long_Long_Integer (H)
                            > Max_Pixels
                  then
                     Fail (P + 8, "image size" & W'Image & " x" & H'Image
                           & " is too large (the limit is 2^28 pixels)");
                  elsif Memory_Refusal
                    (Long_Long_Integer (W), Long_Long_Integer (H), 4) /= ""
                  then
                     Fail (P + 8, Memory_Refusal
                       (Long_Long_Integer (W), Long_Long_Integer (H), 4));
                  end if;
                  Width := Natural (W);
                  Height := Natural (H);
                  Depth := Natural (Data (Q));
                  Color := Natural (Data (Q + 1));
                  case Color is
                     when 0 => Depth_Ok := Depth in 1 | 2 | 4 | 8 | 16;
                     when 3 => Depth_Ok := Depth in 1 | 2 | 4 | 8;
                     when 2 | 4 | 6 => Depth_Ok := Depth in 8 | 16;
                     when others =>
                        Fail (Q + 1, "unknown color type" & Color'Image);
                  end case;
                  if not Depth_Ok then
                     Fail (Q, "bit depth" & Depth'Image
                           & " is not allowed for color type"
                           & Color'Image);
                  elsif Data (Q + 2) /= 0 then
                     Fail (Q + 2, "unknown compression method"
                           & Data (Q + 2)'Image);
                  elsif Data (Q + 3) /= 0 then
                     Fail (Q + 3, "unknown filter method"
                           & Data (Q + 3)'Image);
                  elsif Data (Q + 4) > 1 then
                     Fail (Q + 4, "unknown interlace method"
                           & Data (Q + 4)'Image);
                  end if;
                  Interlaced := Data (Q + 4) = 1;
               end;

            elsif Kind = "PLTE" then
               if First_IDAT /= 0 then
                  Fail (P, "PLTE chunk after the image data");
               elsif Palette_Entries /= 0 then
                  Fail (P, "a second PLTE chunk");
               elsif Length = 0 or else Length > 768 or else Length mod 3 /= 0
               then
                  Fail (P, "PLTE chunk of" & Length'Image
                        & " bytes (a palette has 1 to 256 entries of 3"
                        & " bytes)");
               end if;
               Palette_Entries := Natural (Length / 3);
               Palette (0 .. Length - 1) := Data (P + 8 .. P + 7 + Length);

            elsif Kind = "tRNS" then
               if Color = 3 then
                  if Palette_Entries = 0 then
                     Fail (P, "tRNS chunk before the PLTE chunk");
                  elsif First_IDAT /= 0 then
                     Fail (P, "tRNS chunk after the image data");
                  elsif Length > Offset (Palette_Entries) then
                     Fail (P, "tRNS chunk with" & Length'Image
                           & " entries for a palette of"
                           & Palette_Entries'Image);
                  end if;
                  Has_Transparency := True;
                  Alpha (0 .. Length - 1) := Data (P + 8 .. P + 7 + Length);
               end if;
               --  The transparent color of a gray or RGB image is ignored:
               --  the raster gets no alpha channel.

            elsif Kind = "IDAT" then
               if First_IDAT = 0 then
                  First_IDAT := P;
               end if;
               IDAT_Total := IDAT_Total + Length;

            elsif Kind = "IEND" then
               exit;

            elsif Kind (Kind'First) in 'A' .. 'Z' then
               Fail (P + 4, "unknown critical chunk '" & Kind & "'");
            end if;
            Last_Kind := Kind;
         end;
         P := P + 12 + Length;
      end loop;

      if First_IDAT = 0 then
         Fail (P, "no IDAT chunk (no image data)");
      elsif Color = 3 and then Palette_Entries = 0 then
         Fail (First_IDAT, "palette image without a PLTE chunk");
      end if;

      declare
         File_Channels : constant Offset :=
           (case Color is when 0 | 3 => 1, when 4 => 2, when 2 => 3,
                          when others => 4);
         Bits          : constant Offset := File_Channels * Offset (Depth);
         --  Bits per pixel in the file.
         Step          : constant Offset := Offset'Max (1, Bits / 8);
         --  The filters' distance to the "left" byte.
         Out_Channels  : constant Channel_Count :=
           (case Color is when 0 => 1, when 4 => 2, when 2 => 3,
                          when 3 => (if Has_Transparency then 4 else 3),
                          when others => 4);
         Max_Row       : constant Offset :=
           (Offset (Width) * Bits + 7) / 8;

         function Row_Bytes (Pixels : Natural) return Offset is
           ((Offset (Pixels) * Bits + 7) / 8);

         Passes : constant Natural := (if Interlaced then 7 else 1);

         function Geometry (Pass : Positive) return Pass_Geometry is
           (if Interlaced then Adam7 (Pass) else Whole);

         function Raw_Size return Offset is
            Sum : Offset := 0;
         begin
            for Pass in 1 .. Passes loop
               declare
                  G  : constant Pass_Geometry := Geometry (Pass);
                  PW : constant Natural := Pass_Size (Width, G.X0, G.DX);
                  PH : constant Natural := Pass_Size (Height, G.Y0, G.DY);
               begin
                  if PW > 0 then
                     Sum := Sum + Offset (PH) * (1 + Row_Bytes (PW));
                  end if;
               end;
            end loop;
            return Sum;
         end Raw_Size;
         --  The decompressed size of the image data.

         Expected : constant Offset := Raw_Size;
      begin
         --  Deflate cannot compress more than 1032 to 1: refuse a claimed
         --  size the data cannot hold before allocating anything.
         if Expected > 1032 * IDAT_Total + 1024 then
            Fail (First_IDAT, Decimal (Long_Long_Integer (IDAT_Total))
                  & " bytes of compressed data cannot hold a" & Width'Image
                  & " x" & Height'Image & " image (truncated?)");
         end if;

         return R : constant Byte_Raster :=
           Create (Width, Height, Out_Channels)
         do
            declare
               Rows  : Buffer;
               --  Two rows: the previous at 0 .., the current at Max_Row
               --  + 1 ..; each starts with its filter type byte.
               Prev  : Offset := 0;
               Cur   : Offset := Max_Row + 1;

               --  The zlib stream, fed from the IDAT chunks in turn.
               Coder : ZLib.Coder_Type;
               Chunk : Offset := First_IDAT;
               --  The IDAT chunk being read.
               In_Next : Offset := First_IDAT + 8;
               In_Last : Offset :=
                 First_IDAT + 7 + Offset (Get_32 (Data, First_IDAT));
               Ended   : Boolean := False;

               procedure Next_Chunk is
                  N : Offset;
               begin
                  while In_Next > In_Last loop
                     N := Chunk + 12 + Offset (Get_32 (Data, Chunk));
                     exit when To_String (Data (N + 4 .. N + 7)) /= "IDAT";
                     Chunk := N;
                     In_Next := N + 8;
                     In_Last := N + 7 + Offset (Get_32 (Data, N));
                  end loop;
               end Next_Chunk;
               --  Move to the next IDAT chunk when this one is used up.
               --  The walk above has checked every chunk up to IEND.

               function Inflate (Into : in out Byte_Array) return Offset is
                  Used, Last : Offset;
               begin
                  ZLib.Transcode (Coder, Data (In_Next .. In_Last), Used,
                                  Into, Last, GNATCOLL.Coders.No_Flush);
                  In_Next := Used + 1;
                  Ended := ZLib.Finished (Coder);
                  return Last;
               exception
                  when E : ZLib.ZLib_Error =>
                     if In_Next > In_Last then
                        Fail (Chunk, "the compressed image data is"
                              & " truncated");
                     else
                        Fail (Chunk, "corrupt compressed image data (zlib: "
                              & Ada.Exceptions.Exception_Message (E) & ")");
                     end if;
               end Inflate;
               --  Decompress what fits into Into from the current IDAT
               --  chunk; the index of the last byte written (Into'First - 1
               --  if none).

               procedure Fill (From, To : Offset) is
                  Done : Offset := From - 1;
                  Last, Before : Offset;
               begin
                  while Done < To loop
                     if Ended then
                        Fail (Chunk, "too little image data: the compressed"
                              & " stream ends early");
                     end if;
                     Next_Chunk;
                     Before := In_Next;
                     Last := Inflate (Rows.Data (Done + 1 .. To));
                     if Last = Done and then In_Next = Before
                       and then not Ended
                     then
                        Fail (Chunk, "the compressed image data is"
                              & " truncated");
                     end if;
                     Done := Last;
                  end loop;
               end Fill;
               --  Rows.Data (From .. To) decompressed, in full.

               procedure Check_End is
                  Extra : Byte_Array (1 .. 1);
                  Last, Before : Offset;
               begin
                  while not Ended loop
                     Next_Chunk;
                     Before := In_Next;
                     Last := Inflate (Extra);
                     if Last = 1 then
                        Fail (Chunk, "too much image data for a"
                              & Width'Image & " x" & Height'Image
                              & " image");
                     elsif In_Next = Before and then not Ended then
                        Fail (Chunk, "the compressed image data is"
                              & " truncated (no end of stream)");
                     end if;
                  end loop;
               end Check_End;
               --  The stream must end right after the last row.

               procedure Unfilter (Row, Count : Offset; Y : Natural) is
                  Buf : Byte_Array renames Rows.Data.all;
                  Up, Left, Corner : Stream_Element;
               begin
                  case Buf (Cur) is
                     when 0 =>
                        null;
                     when 1 =>
                        for I in Step + 1 .. Count loop
                           Buf (Cur + I) :=
                             Buf (Cur + I) + Buf (Cur + I - Step);
                        end loop;
                     when 2 =>
                        if Row > 0 then
                           for I in 1 .. Count loop
                              Buf (Cur + I) := Buf (Cur + I) + Buf (Prev + I);
                           end loop;
                        end if;
                     when 3 =>
                        for I in 1 .. Count loop
                           Up := (if Row > 0 then Buf (Prev + I) else 0);
                           Left :=
                             (if I > Step then Buf (Cur + I - Step) else 0);
                           Buf (Cur + I) := Buf (Cur + I)
                             + Stream_Element
                                 ((Natural (Up) + Natural (Left)) / 2);
                        end loop;
                     when 4 =>
                        for I in 1 .. Count loop
                           Up := (if Row > 0 then Buf (Prev + I) else 0);
                           if I > Step then
                              Left := Buf (Cur + I - Step);
                              Corner :=
                                (if Row > 0 then Buf (Prev + I - Step)
                                 else 0);
                           else
                              Left := 0;
                              Corner := 0;
                           end if;
                           Buf (Cur + I) := Buf (Cur + I)
                             + Paeth_Predictor (Left, Up, Corner);
                        end loop;
                     when others =>
                        Fail (Chunk, "row" & Y'Image & ": unknown filter"
                              & " type" & Buf (Cur)'Image);
                  end case;
               end Unfilter;
               --  Undo the filter of the current row, the Row-th of its
               --  pass (image row Y), Count bytes after its type byte.

               procedure Store (G : Pass_Geometry; PW : Natural; Y : Natural)
               is
                  Buf  : Byte_Array renames Rows.Data.all;
                  Base : Natural;
                  Mask : constant Natural := 2 ** Natural'Min (Depth, 8) - 1;
                  Bit  : Natural;
                  V    : Natural;
               begin
                  for I in 0 .. PW - 1 loop
                     Base := Out_Channels * (Y * Width + G.X0 + I * G.DX);
                     if Depth = 8 then
                        for S in 0 .. Natural (File_Channels) - 1 loop
                           R.Samples (Base + S) :=
                             Byte (Buf (Cur + 1 + Offset (I)
                                                  * File_Channels
                                                  + Offset (S)));
                        end loop;
                     elsif Depth = 16 then
                        for S in 0 .. Natural (File_Channels) - 1 loop
                           R.Samples (Base + S) :=
                             Byte (Buf (Cur + 1
                                        + 2 * (Offset (I) * File_Channels
                                               + Offset (S))));
                        end loop;
                     end if;
                     if Depth < 8 then
                        Bit := I * Depth;
                        V := Natural
                          (Interfaces.Shift_Right
                             (Interfaces.Unsigned_8
                                (Buf (Cur + 1 + Offset (Bit / 8))),
                              8 - Depth - Bit mod 8))
                          mod (Mask + 1);
                        if Color = 0 then
                           R.Samples (Base) := Byte (V * 255 / Mask);
                        end if;
                     elsif Color = 3 then
                        V := Natural (R.Samples (Base));
                     end if;
                     if Color = 3 then
                        if V >= Palette_Entries then
                           Fail (Chunk, "row" & Y'Image & ": palette index"
                                 & V'Image & " is out of range (the"
                                 & " palette has" & Palette_Entries'Image
                                 & " entries)");
                        end if;
                        for S in 0 .. 2 loop
                           R.Samples (Base + S) :=
                             Byte (Palette (Offset (3 * V + S)));
                        end loop;
                        if Has_Transparency then
                           R.Samples (Base + 3) := Byte (Alpha (Offset (V)));
                        end if;
                     end if;
                  end loop;
               end Store;
               --  The current row's PW pixels into R, image row Y.

            begin
               begin
                  Rows.Data := new Byte_Array (0 .. 2 * Max_Row + 1);
               exception
                  when Storage_Error =>
                     Fail (First_IDAT, "image too large for memory");
               end;
               ZLib.Inflate_Init (Coder);
               for Pass in 1 .. Passes loop
                  declare
                     G  : constant Pass_Geometry := Geometry (Pass);
                     PW : constant Natural := Pass_Size (Width, G.X0, G.DX);
                     PH : constant Natural := Pass_Size (Height, G.Y0, G.DY);
                     Count : constant Offset := Row_Bytes (PW);
                     Swap  : Offset;
                  begin
                     if PW > 0 then
                        for Row in 0 .. PH - 1 loop
                           Fill (Cur, Cur + Count);
                           Unfilter (Offset (Row), Count, G.Y0 + Row * G.DY);
                           Store (G, PW, G.Y0 + Row * G.DY);
                           Swap := Prev;
                           Prev := Cur;
                           Cur := Swap;
                        end loop;
                     end if;
                  end;
               end loop;
               Check_End;
            end;
         end return;
      end;
   exception
      when Storage_Error =>
         raise Format_Error with Name & ": image too large for memory";
   end Decode;

   function Read (Path : String) return Byte_Raster is
     (Decode (Read_File (Path), Path));

end M_Dart.Images.PNG;
