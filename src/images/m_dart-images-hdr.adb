with M_Dart.Images.Codecs; use M_Dart.Images.Codecs;

package body M_Dart.Images.HDR is

   use Ada.Streams;

   Largest  : constant := 1.0E38;
   --  Components are limited to this: its exponent byte is 255.
   Smallest : constant := 1.0E-32;
   --  A pixel whose largest component is no more is black.

   Min_RLE_Width : constant := 8;
   Max_RLE_Width : constant := 32_767;
   --  New-style run-length encoding is defined for these scanline widths.

   Max_Pixels_Per_Byte : constant := 1024;
   --  More than this many pixels for each byte of pixel data is refused as
   --  corrupt before allocating: the encodings reach at most about 16
   --  (new-style runs) or 64 (old-style runs without chained counts).

   type Exponent_Table is array (Stream_Element) of SMALL_FLOAT;

   function Make_Scales return Exponent_Table is
   begin
      return T : Exponent_Table do
         T (0) := 0.0;
         for E in Stream_Element range 1 .. 255 loop
            T (E) := SMALL_FLOAT'Scaling (1.0, Integer (E) - 136);
         end loop;
      end return;
   end Make_Scales;

   Scales : constant Exponent_Table := Make_Scales;
   --  2^(e − 136): a mantissa byte times this is its component, exactly.

   ----------
   -- RGBE --
   ----------

   type RGBE is array (0 .. 3) of Stream_Element;

   function To_RGBE (R, G, B : SMALL_FLOAT) return RGBE is
      function Limited_Value (V : SMALL_FLOAT) return LARGE_FLOAT is
        (if not (V > 0.0) then 0.0
         elsif V > Largest then Largest
         else LARGE_FLOAT (V));
      --  NaN and negatives become 0.
      C : constant array (0 .. 2) of LARGE_FLOAT :=
        [Limited_Value (R), Limited_Value (G), Limited_Value (B)];
      M : constant LARGE_FLOAT :=
        LARGE_FLOAT'Max (C (0), LARGE_FLOAT'Max (C (1), C (2)));
      E : Integer;
      Scale : LARGE_FLOAT;
   begin
      if M <= Smallest then
         return [0, 0, 0, 0];
      end if;
      E := LARGE_FLOAT'Exponent (M);
      --  M = f · 2^E with f in [0.5, 1): M · 2^(8 − E) is in [128, 256).
      Scale := LARGE_FLOAT'Scaling (1.0, 8 - E);
      if LARGE_FLOAT'Rounding (M * Scale) >= 256.0 then
         E := E + 1;
         Scale := Scale / 2.0;
      end if;
      return [Stream_Element (LARGE_FLOAT'Rounding (C (0) * Scale)),
              Stream_Element (LARGE_FLOAT'Rounding (C (1) * Scale)),
              Stream_Element (LARGE_FLOAT'Rounding (C (2) * Scale)),
              Stream_Element (E + 128)];
   end To_RGBE;

   ------------
   -- Encode --
   ------------

   procedure Encode_Runs
     (Line : Byte_Array; Result : in out Byte_Array; Next : in out Offset)
   is
      I, J, K : Offset := Line'First;
   begin
      while I <= Line'Last loop
         J := I + 1;
         while J <= Line'Last and then J - I < 127
           and then Line (J) = Line (I)
         loop
            J := J + 1;
         end loop;
         if J - I >= 3 then
            Result (Next) := Stream_Element (128 + (J - I));
            Result (Next + 1) := Line (I);
            Next := Next + 2;
            I := J;
         else
            --  Literals up to the next run of three or more.
            K := I;
            while K <= Line'Last and then K - I < 128
              and then not (K + 2 <= Line'Last
                            and then Line (K) = Line (K + 1)
                            and then Line (K) = Line (K + 2))
            loop
               K := K + 1;
            end loop;
            Result (Next) := Stream_Element (K - I);
            Result (Next + 1 .. Next + (K - I)) := Line (I .. K - 1);
            Next := Next + 1 + (K - I);
            I := K;
         end if;
      end loop;
   end Encode_Runs;
   --  One component of a scanline, as runs (128 + n, value) and literal
   --  groups (n, n values), appended to Result at Next.

   function Encode (Img : Image'Class) return Byte_Array is
      W      : constant Offset := Offset (Img.W);
      Header : constant Byte_Array :=
        To_Bytes ("#?RADIANCE" & ASCII.LF
                  & "# Made by M-DART " & M_Dart.Version & ASCII.LF
                  & "FORMAT=32-bit_rle_rgbe" & ASCII.LF & ASCII.LF
                  & "-Y" & Img.H'Image & " +X" & Img.W'Image & ASCII.LF);
      RLE    : constant Boolean := W in Min_RLE_Width .. Max_RLE_Width;
      Worst  : constant Offset :=
        (if RLE then 4 + 4 * (W + W / 128 + 1) else 4 * W);
      --  The longest a scanline can be.
      Output : Buffer;
      Line   : Buffer;
      --  RLE: the scanline's R mantissas, then G, B and the exponents.
      Next   : Offset := Header'Length + 1;
      Pixel  : RGBE;
   begin
      Output.Data := new Byte_Array (1 .. Header'Length
                                          + Worst * Offset (Img.H));
      Output.Data (1 .. Header'Length) := Header;
      Line.Data := new Byte_Array (0 .. 4 * W - 1);
      for Y in 0 .. Img.H - 1 loop
         for X in 0 .. Img.W - 1 loop
            declare
               I : constant Natural := 3 * (Y * Img.W + X);
            begin
               Pixel := To_RGBE (Img.Pixels (I), Img.Pixels (I + 1),
                                 Img.Pixels (I + 2));
            end;
            for K in Pixel'Range loop
               if RLE then
                  Line.Data (Offset (K) * W + Offset (X)) := Pixel (K);
               else
                  Output.Data (Next) := Pixel (K);
                  Next := Next + 1;
               end if;
            end loop;
         end loop;
         if RLE then
            Output.Data (Next .. Next + 3) :=
              [2, 2, Stream_Element (W / 256), Stream_Element (W mod 256)];
            Next := Next + 4;
            for K in Offset range 0 .. 3 loop
               Encode_Runs (Line.Data (K * W .. (K + 1) * W - 1),
                            Output.Data.all, Next);
            end loop;
         end if;
      end loop;
      return Output.Data (1 .. Next - 1);
   end Encode;

   procedure Write (Img : Image'Class; Path : String) is
   begin
      Check_Not_Empty (Img, Path);
      Write_File_Atomically (Path, Encode (Img));
   end Write;

   ------------
   -- Decode --
   ------------

   function Decode (Data : Byte_Array; Name : String) return Image is

      procedure Fail is new Failure (Name, Data'First);
      --  Format_Error naming Name and the byte offset of At_Index in Data.

      P : Offset := Data'First;
      --  The next byte to read.

      function Line_End return Offset is
         E : Offset := P;
      begin
         while E <= Data'Last and then Data (E) /= 10 loop
            E := E + 1;
         end loop;
         if E > Data'Last then
            Fail (P, "the header is truncated (a line without its end)");
         end if;
         return E;
      end Line_End;
      --  The index of the LF ending the line at P.

      function Text (From, To : Offset) return String is
         Last : Offset := To;
      begin
         if Last >= From and then Data (Last) = 13 then
            Last := Last - 1;  --  A CR LF line end.
         end if;
         return To_String (Data (From .. Last));
      end Text;
      --  Data (From .. To) as text, without a trailing CR.

      Width, Height : Natural := 0;
      Flip_X, Flip_Y : Boolean := False;
      --  Whether the file's columns run right to left, its rows bottom to
      --  top.

      procedure Parse_Resolution (Line : String; At_Index : Offset) is
         I : Natural := Line'First;

         procedure Bad (What : String) with No_Return;
         procedure Bad (What : String) is
         begin
            Fail (At_Index, "bad resolution line """ & Line & """: " & What
                  & " (expected ""-Y height +X width"")");
         end Bad;

         procedure Skip_Blanks is
         begin
            while I <= Line'Last and then Line (I) in ' ' | ASCII.HT loop
               I := I + 1;
            end loop;
         end Skip_Blanks;

         procedure Axis (Letter : Character; Negative : out Boolean) is
         begin
            Skip_Blanks;
            if I + 1 > Line'Last or else Line (I) not in '-' | '+' then
               Bad ("expected +" & Letter & " or -" & Letter);
            elsif Line (I + 1) /= Letter then
               if Line (I + 1) in 'X' | 'Y' then
                  Bad ("column-major orientations are not supported");
               end if;
               Bad ("expected +" & Letter & " or -" & Letter);
            end if;
            Negative := Line (I) = '-';
            I := I + 2;
         end Axis;

         function Number return Natural is
            Value : Long_Long_Integer := 0;
         begin
            Skip_Blanks;
            if I > Line'Last or else Line (I) not in '0' .. '9' then
               Bad ("expected a number");
            end if;
            while I <= Line'Last and then Line (I) in '0' .. '9' loop
               Value := 10 * Value + Character'Pos (Line (I)) - 48;
               if Value > Long_Long_Integer (Integer'Last) then
                  Bad ("the size is too large");
               end if;
               I := I + 1;
            end loop;
            return Natural (Value);
         end Number;

         Negative_Y, Negative_X : Boolean;
      begin
         Axis ('Y', Negative_Y);
         Height := Number;
         Axis ('X', Negative_X);
         Width := Number;
         Skip_Blanks;
         if I <= Line'Last then
            Bad ("unexpected text after the width");
         end if;
         Flip_Y := not Negative_Y;
         Flip_X := Negative_X;
      end Parse_Resolution;

   begin
      if Data'Length < 2 or else Data (Data'First) /= 35
        or else Data (Data'First + 1) /= 63
      then
         Fail (Data'First, "not a Radiance HDR file (it does not start with"
               & " ""#?"")");
      end if;

      --  The header: lines up to an empty one.
      loop
         declare
            E    : constant Offset := Line_End;
            Line : constant String := Text (P, E - 1);
            Key  : constant String := "FORMAT=";
         begin
            exit when Line'Length = 0;
            if Line'Length >= Key'Length
              and then Line (1 .. Key'Length) = Key
              and then Line (Key'Length + 1 .. Line'Last) /= "32-bit_rle_rgbe"
            then
               Fail (P, "unsupported " & Line
                     & " (only 32-bit_rle_rgbe is read)");
            end if;
            P := E + 1;
         end;
      end loop;
      P := Line_End + 1;
      declare
         E : constant Offset := Line_End;
      begin
         Parse_Resolution (Text (P, E - 1), P);
         P := E + 1;
      end;

      if Width = 0 or else Height = 0 then
         Fail (P, "zero image size" & Width'Image & " x" & Height'Image);
      elsif Long_Long_Integer (Width) * Long_Long_Integer (Height)
              > Max_Pixels
      then
         Fail (P, "image size" & Width'Image & " x" & Height'Image
               & " is too large (the limit is 2^28 pixels)");
      elsif Memory_Refusal (Long_Long_Integer (Width),
                            Long_Long_Integer (Height), 12) /= ""
      then
         Fail (P, Memory_Refusal (Long_Long_Integer (Width),
                                  Long_Long_Integer (Height), 12));
      elsif Long_Long_Integer (Width) * Long_Long_Integer (Height)
              > Max_Pixels_Per_Byte
                * Long_Long_Integer (Offset'Max (0, Data'Last - P + 1))
      then
         Fail (P, "the pixel data is truncated:"
               & Offset'Image (Offset'Max (0, Data'Last - P + 1))
               & " bytes cannot hold a" & Width'Image & " x"
               & Height'Image & " image");
      end if;

      return Img : constant Image := Create (Width, Height) do
         declare
            W    : constant Offset := Offset (Width);
            Line : Buffer;
            --  A scanline: W pixels of 4 bytes, interleaved.

            procedure Need (Count : Offset; Y : Natural) is
            begin
               if Data'Last - P + 1 < Count then
                  Fail (P, "the pixel data is truncated (in scanline"
                        & Y'Image & " of" & Height'Image & ")");
               end if;
            end Need;
            --  Fail unless Count more bytes are there.

            procedure Read_Runs (Y : Natural) is
               Buf : Byte_Array renames Line.Data.all;
               X, Count : Offset;
            begin
               for K in Offset range 0 .. 3 loop
                  X := 0;
                  while X < W loop
                     Need (1, Y);
                     Count := Offset (Data (P));
                     if Count = 0 or else Count = 128 then
                        Fail (P, "scanline" & Y'Image & ": a run of length"
                              & " 0");
                     elsif Count > 128 then
                        Count := Count - 128;
                        if X + Count > W then
                           Fail (P, "scanline" & Y'Image & ": a run goes"
                                 & " past the end of the scanline");
                        end if;
                        Need (2, Y);
                        for J in X .. X + Count - 1 loop
                           Buf (4 * J + K) := Data (P + 1);
                        end loop;
                        P := P + 2;
                     else
                        if X + Count > W then
                           Fail (P, "scanline" & Y'Image & ": literal bytes"
                                 & " go past the end of the scanline");
                        end if;
                        Need (1 + Count, Y);
                        for J in 0 .. Count - 1 loop
                           Buf (4 * (X + J) + K) := Data (P + 1 + J);
                        end loop;
                        P := P + 1 + Count;
                     end if;
                     X := X + Count;
                  end loop;
               end loop;
            end Read_Runs;
            --  A new-style scanline after its 4-byte start: each component
            --  in turn, as runs and literal groups.

            procedure Read_Old (Y : Natural) is
               Buf   : Byte_Array renames Line.Data.all;
               X     : Offset := 0;
               Shift : Natural := 0;
               Count : Offset;
            begin
               while X < W loop
                  Need (4, Y);
                  if Data (P) = 1 and then Data (P + 1) = 1
                    and then Data (P + 2) = 1
                  then
                     if X = 0 then
                        Fail (P, "scanline" & Y'Image & ": a repeat code"
                              & " before any pixel");
                     elsif Shift > 16 then
                        Fail (P, "scanline" & Y'Image & ": a repeat count"
                              & " too large");
                     end if;
                     Count := Offset (Data (P + 3)) * 2 ** Shift;
                     if X + Count > W then
                        Fail (P, "scanline" & Y'Image & ": a run goes"
                              & " past the end of the scanline");
                     end if;
                     for J in X .. X + Count - 1 loop
                        Buf (4 * J .. 4 * J + 3) :=
                          Buf (4 * (X - 1) .. 4 * (X - 1) + 3);
                     end loop;
                     X := X + Count;
                     Shift := Shift + 8;
                  else
                     Buf (4 * X .. 4 * X + 3) := Data (P .. P + 3);
                     X := X + 1;
                     Shift := 0;
                  end if;
                  P := P + 4;
               end loop;
            end Read_Old;
            --  A flat or old-style run-length encoded scanline: pixels,
            --  and (1, 1, 1, n) repeating the previous pixel n times (n
            --  shifted left by 8 for each repeat code just before).

            Row, Column, I : Natural;
            E : Stream_Element;
         begin
            Line.Data := new Byte_Array (0 .. 4 * W - 1);
            for Y in 0 .. Height - 1 loop
               if W in Min_RLE_Width .. Max_RLE_Width
                 and then Data'Last - P + 1 >= 4
                 and then Data (P) = 2 and then Data (P + 1) = 2
                 and then Data (P + 2) < 128
               then
                  if Offset (Data (P + 2)) * 256 + Offset (Data (P + 3)) /= W
                  then
                     Fail (P, "scanline" & Y'Image & " says its width is"
                           & Offset'Image (Offset (Data (P + 2)) * 256
                                           + Offset (Data (P + 3)))
                           & ", the image's is" & Width'Image);
                  end if;
                  P := P + 4;
                  Read_Runs (Y);
               else
                  Read_Old (Y);
               end if;
               Row := (if Flip_Y then Height - 1 - Y else Y);
               for X in 0 .. Width - 1 loop
                  Column := (if Flip_X then Width - 1 - X else X);
                  I := 3 * (Row * Width + Column);
                  E := Line.Data (4 * Offset (X) + 3);
                  for K in 0 .. 2 loop
                     Img.Pixels (I + K) :=
                       SMALL_FLOAT (Line.Data (4 * Offset (X) + Offset (K)))
                       * Scales (E);
                  end loop;
               end loop;
            end loop;
         end;
      end return;
   end Decode;

   function Read (Path : String) return Image is
     (Decode (Read_File (Path), Path));

end M_Dart.Images.HDR;
