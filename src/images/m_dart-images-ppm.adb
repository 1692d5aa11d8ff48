with M_Dart.Images.Codecs; use M_Dart.Images.Codecs;

package body M_Dart.Images.PPM is

   use Ada.Streams;

   ------------
   -- Encode --
   ------------

   function Encode
     (R : Byte_Raster'Class; Keep_Gray : Boolean := True) return Byte_Array
   is
      Gray   : constant Boolean := R.C <= 2;
      Out_C  : constant Natural := (if Gray and Keep_Gray then 1 else 3);
      Header : constant Byte_Array :=
        To_Bytes ((if Out_C = 1 then "P5" else "P6") & ASCII.LF
                  & Decimal (Long_Long_Integer (R.W)) & " "
                  & Decimal (Long_Long_Integer (R.H)) & ASCII.LF & "255"
                  & ASCII.LF);
      Pixels : constant Offset := Offset (R.W) * Offset (R.H);
   begin
      return Result : Byte_Array
                        (1 .. Header'Length + Pixels * Offset (Out_C))
      do
         Result (1 .. Header'Length) := Header;
         declare
            Next : Offset := Header'Length + 1;
            Base : Natural;
         begin
            for P in 0 .. Natural (Pixels) - 1 loop
               Base := P * R.C;
               for K in 0 .. Out_C - 1 loop
                  Result (Next) :=
                    Stream_Element (R.Samples (if Gray then Base
                                               else Base + K));
                  Next := Next + 1;
               end loop;
            end loop;
         end;
      end return;
   end Encode;

   procedure Write
     (R : Byte_Raster'Class; Path : String; Keep_Gray : Boolean := True) is
   begin
      Check_Not_Empty (R, Path);
      Write_File_Atomically (Path, Encode (R, Keep_Gray));
   end Write;

   ------------
   -- Decode --
   ------------

   function Decode (Data : Byte_Array; Name : String) return Byte_Raster is

      procedure Fail is new Failure (Name, Data'First);
      --  Format_Error naming Name and the byte offset of At_Index in Data.

      P : Offset := Data'First;
      --  The next byte to read.

      function Named (What : String; Index : Integer) return String is
        (if Index < 0 then What else What & Index'Image);
      --  "sample 5" for ("sample", 5); What alone for Index -1.

      procedure Skip_Space_And_Comments (What : String; Index : Integer) is
      begin
         loop
            if P > Data'Last then
               Fail (P, "the file ends before the " & Named (What, Index)
                     & " (truncated)");
            elsif Data (P) = Character'Pos ('#') then
               while P <= Data'Last
                 and then Data (P) not in 10 | 13
               loop
                  P := P + 1;
               end loop;
            elsif Is_Space (Data (P)) then
               P := P + 1;
            else
               exit;
            end if;
         end loop;
      end Skip_Space_And_Comments;
      --  Move P to the next token of the header.

      function Number
        (What : String; Limit : Natural; Index : Integer := -1)
         return Natural
      is
         Value : Long_Long_Integer := 0;
         Start : Offset;
      begin
         if P <= Data'Last
           and then not Is_Space (Data (P)) and then Data (P) /= 35
         then
            Fail (P, "expected whitespace before the " & Named (What, Index)
                  & ", found " & Shown (Data (P)));
         end if;
         Skip_Space_And_Comments (What, Index);
         Start := P;
         if not Is_Digit (Data (P)) then
            Fail (P, "expected the " & Named (What, Index)
                  & " (a decimal number), found " & Shown (Data (P)));
         end if;
         while P <= Data'Last and then Is_Digit (Data (P)) loop
            Value := 10 * Value + Long_Long_Integer (Data (P)) - 48;
            if Value > Long_Long_Integer (Limit) then
               Fail (Start, "the " & Named (What, Index) & " is over"
                     & Limit'Image);
            end if;
            P := P + 1;
         end loop;
         return Natural (Value);
      end Number;
      --  The next number of the file, at most Limit, preceded by
      --  whitespace or comments; What and Index name it in messages.

      Kind : Natural;
   begin
      if Data'Length < 2 or else Data (Data'First) /= Character'Pos ('P')
        or else Data (Data'First + 1) not in 49 .. 54
      then
         Fail (Data'First, "not a Netpbm file (expected ""P1"" .. ""P6"")");
      end if;
      Kind := Natural (Data (Data'First + 1)) - 48;
      P := Data'First + 2;

      declare
         Width    : constant Natural := Number ("width", Integer'Last);
         Height   : constant Natural := Number ("height", Integer'Last);
         Max_Val  : constant Natural :=
           (if Kind in 1 | 4 then 1 else Number ("maxval", 65_535));
         Channels : constant Channel_Count := (if Kind in 3 | 6 then 3 else 1);
         Samples  : constant Long_Long_Integer :=
           Long_Long_Integer (Width) * Long_Long_Integer (Height)
           * Long_Long_Integer (Channels);
         Binary   : constant Boolean := Kind >= 4;
         Wide     : constant Boolean := Max_Val > 255;
         Row_Bits : constant Long_Long_Integer :=
           (Long_Long_Integer (Width) + 7) / 8;
         --  The bytes of a P4 row.
         Needed   : constant Long_Long_Integer :=
           (if Kind = 4 then Row_Bits * Long_Long_Integer (Height)
            elsif Binary and Wide then 2 * Samples
            else Samples);
         --  The bytes of a binary raster; for ASCII, a lower bound (one
         --  digit a sample).

         function Scaled (V : Natural; At_Index : Offset) return Byte is
         begin
            if V > Max_Val then
               Fail (At_Index, "sample" & V'Image & " is over the maxval"
                     & Max_Val'Image);
            end if;
            return Byte ((V * 255 + Max_Val / 2) / Max_Val);
         end Scaled;
         --  A sample on the scale 0 .. 255.
      begin
         if Width = 0 or else Height = 0 then
            Fail (P, "zero image size" & Width'Image & " x" & Height'Image);
         elsif Long_Long_Integer (Width) * Long_Long_Integer (Height)
                 > Max_Pixels
         then
            Fail (P, "image size" & Width'Image & " x" & Height'Image
                  & " is too large (the limit is 2^28 pixels)");
         elsif Memory_Refusal (Long_Long_Integer (Width),
                               Long_Long_Integer (Height), 3) /= ""
         then
            Fail (P, Memory_Refusal (Long_Long_Integer (Width),
                                     Long_Long_Integer (Height), 3));
         elsif Max_Val = 0 then
            Fail (P, "maxval 0 (it must be 1 .. 65535)");
         end if;

         if Binary then
            --  Exactly one whitespace character ends the header.
            if P > Data'Last then
               Fail (P, "the file ends after the header (no pixel data:"
                     & " truncated)");
            elsif not Is_Space (Data (P)) then
               Fail (P, "expected one whitespace character after the"
                     & " header, found " & Shown (Data (P)));
            end if;
            P := P + 1;
         end if;
         if Long_Long_Integer (Data'Last - P + 1) < Needed then
            Fail (P, "the pixel data is truncated: a" & Width'Image & " x"
                  & Height'Image & " image needs"
                  & (if Binary then "" else " at least")
                  & Needed'Image & " bytes, the file has"
                  & Offset'Image (Offset'Max (0, Data'Last - P + 1))
                  & " after the header");
         end if;

         return R : constant Byte_Raster := Create (Width, Height, Channels)
         do
            case Kind is
               when 5 | 6 =>
                  if Wide then
                     for I in 0 .. Natural (Samples) - 1 loop
                        R.Samples (I) :=
                          Scaled (256 * Natural (Data (P))
                                  + Natural (Data (P + 1)), P);
                        P := P + 2;
                     end loop;
                  elsif Max_Val = 255 then
                     for I in 0 .. Natural (Samples) - 1 loop
                        R.Samples (I) := Byte (Data (P + Offset (I)));
                     end loop;
                  else
                     for I in 0 .. Natural (Samples) - 1 loop
                        R.Samples (I) :=
                          Scaled (Natural (Data (P + Offset (I))),
                                  P + Offset (I));
                     end loop;
                  end if;

               when 4 =>
                  for Y in 0 .. Height - 1 loop
                     for X in 0 .. Width - 1 loop
                        R.Samples (Y * Width + X) :=
                          (if (Natural (Data (P + Offset (X / 8)))
                               / 2 ** (7 - X mod 8)) mod 2 = 1
                           then 0 else 255);
                     end loop;
                     P := P + Offset (Row_Bits);
                  end loop;

               when 1 =>
                  --  The digits need no whitespace between them.
                  for I in 0 .. Natural (Samples) - 1 loop
                     Skip_Space_And_Comments ("pixel", I);
                     if Data (P) not in 48 | 49 then
                        Fail (P, "expected a pixel (0 or 1), found "
                              & Shown (Data (P)));
                     end if;
                     R.Samples (I) := (if Data (P) = 49 then 0 else 255);
                     P := P + 1;
                  end loop;

               when others =>
                  for I in 0 .. Natural (Samples) - 1 loop
                     declare
                        Start : constant Offset := P;
                        V     : constant Natural :=
                          Number ("sample", 65_535, I);
                     begin
                        R.Samples (I) := Scaled (V, Start);
                     end;
                  end loop;
            end case;
         end return;
      end;
   end Decode;

   function Read (Path : String) return Byte_Raster is
     (Decode (Read_File (Path), Path));

end M_Dart.Images.PPM;
