with Ada.Unchecked_Conversion;
with M_Dart.Images.Codecs; use M_Dart.Images.Codecs;

package body M_Dart.Images.PFM is

   use Ada.Streams;
   use type Interfaces.Unsigned_32;

   subtype Unsigned_32 is Interfaces.Unsigned_32;

   function To_Bits is new Ada.Unchecked_Conversion
     (SMALL_FLOAT, Unsigned_32);
   function To_Float is new Ada.Unchecked_Conversion
     (Unsigned_32, SMALL_FLOAT);

   ------------
   -- Encode --
   ------------

   function Encode (Img : Image'Class) return Byte_Array is
      Header : constant Byte_Array :=
        To_Bytes ("PF" & ASCII.LF & Decimal (Long_Long_Integer (Img.W)) & " "
                  & Decimal (Long_Long_Integer (Img.H)) & ASCII.LF & "-1.0"
                  & ASCII.LF);
      Row    : constant Offset := 12 * Offset (Img.W);
   begin
      return Result : Byte_Array (1 .. Header'Length + Row * Offset (Img.H))
      do
         Result (1 .. Header'Length) := Header;
         for Y in 0 .. Img.H - 1 loop
            declare
               --  The file stores the bottom row first.
               Next : Offset :=
                 Header'Length + 1 + Offset (Img.H - 1 - Y) * Row;
               Bits : Unsigned_32;
            begin
               for I in 3 * Y * Img.W .. 3 * (Y + 1) * Img.W - 1 loop
                  Bits := To_Bits (Img.Pixels (I));
                  for K in 0 .. 3 loop
                     Result (Next + Offset (K)) :=
                       Stream_Element
                         (Interfaces.Shift_Right (Bits, 8 * K) and 255);
                  end loop;
                  Next := Next + 4;
               end loop;
            end;
         end loop;
      end return;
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

      P : Offset := Data'First + 2;
      --  The next byte to read.

      procedure Skip_Space (What : String) is
      begin
         if P <= Data'Last and then not Is_Space (Data (P)) then
            Fail (P, "expected whitespace before the " & What & ", found "
                  & Shown (Data (P)));
         end if;
         while P <= Data'Last and then Is_Space (Data (P)) loop
            P := P + 1;
         end loop;
         if P > Data'Last then
            Fail (P, "the file ends before the " & What & " (truncated)");
         end if;
      end Skip_Space;
      --  Move P over the whitespace before the next token.

      function Number (What : String) return Natural is
         Value : Long_Long_Integer := 0;
         Start : Offset;
      begin
         Skip_Space (What);
         Start := P;
         if not Is_Digit (Data (P)) then
            Fail (P, "expected the " & What & " (a decimal number), found "
                  & Shown (Data (P)));
         end if;
         while P <= Data'Last and then Is_Digit (Data (P)) loop
            Value := 10 * Value + Long_Long_Integer (Data (P)) - 48;
            if Value > Long_Long_Integer (Integer'Last) then
               Fail (Start, "the " & What & " is too large");
            end if;
            P := P + 1;
         end loop;
         return Natural (Value);
      end Number;

      function Little_Endian return Boolean is
         Start    : Offset;
         Negative : Boolean := False;
         Nonzero  : Boolean := False;
         Digits_Seen, Point_Seen, Exponent_Seen : Boolean := False;
      begin
         Skip_Space ("scale");
         Start := P;
         if Data (P) in 43 | 45 then  --  + -
            Negative := Data (P) = 45;
            P := P + 1;
         end if;
         while P <= Data'Last and then not Is_Space (Data (P)) loop
            if Is_Digit (Data (P)) then
               Digits_Seen := True;
               if not Exponent_Seen and then Data (P) /= 48 then
                  Nonzero := True;
               end if;
            elsif Data (P) = 46 and then not Point_Seen
              and then not Exponent_Seen
            then
               Point_Seen := True;
            elsif Data (P) in 69 | 101 and then Digits_Seen
              and then not Exponent_Seen
            then
               Exponent_Seen := True;
               if P < Data'Last and then Data (P + 1) in 43 | 45 then
                  P := P + 1;
               end if;
            else
               Fail (P, "bad scale factor: unexpected " & Shown (Data (P)));
            end if;
            P := P + 1;
         end loop;
         if P > Data'Last then
            Fail (P, "the file ends in the scale factor (truncated)");
         elsif not Digits_Seen then
            Fail (Start, "bad scale factor (expected a number such as"
                  & " -1.0)");
         elsif not Nonzero then
            Fail (Start, "the scale factor is zero (its sign gives the"
                  & " byte order)");
         end if;
         return Negative;
      end Little_Endian;
      --  Read the scale: negative means little-endian.

   begin
      if Data'Length < 2 or else Data (Data'First) /= Character'Pos ('P')
        or else Data (Data'First + 1) not in 70 | 102  --  F f
      then
         Fail (Data'First, "not a PFM file (expected ""PF"" or ""Pf"")");
      end if;

      declare
         Color  : constant Boolean := Data (Data'First + 1) = 70;
         Width  : constant Natural := Number ("width");
         Height : constant Natural := Number ("height");
         Little : constant Boolean := Little_Endian;
         C      : constant Offset := (if Color then 3 else 1);
         Needed : Long_Long_Integer;
      begin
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
         end if;
         P := P + 1;  --  The single whitespace character after the scale.
         Needed := 4 * Long_Long_Integer (C) * Long_Long_Integer (Width)
           * Long_Long_Integer (Height);
         if Long_Long_Integer (Data'Last - P + 1) < Needed then
            Fail (P, "the pixel data is truncated: a" & Width'Image & " x"
                  & Height'Image & (if Color then " color" else " gray")
                  & " image needs" & Needed'Image & " bytes, the file has"
                  & Offset'Image (Data'Last - P + 1) & " after the header");
         end if;

         return Img : constant Image := Create (Width, Height) do
            declare
               Bits : Unsigned_32;
               I    : Natural;
            begin
               for Row in 0 .. Height - 1 loop
                  I := 3 * (Height - 1 - Row) * Width;
                  for X in 0 .. Width - 1 loop
                     for K in 0 .. C - 1 loop
                        Bits := 0;
                        for J in Offset range 0 .. 3 loop
                           Bits := Interfaces.Shift_Left (Bits, 8)
                             or Unsigned_32
                                  (Data (P + (if Little then 3 - J else J)));
                        end loop;
                        P := P + 4;
                        Img.Pixels (I + Natural (K)) := To_Float (Bits);
                     end loop;
                     if not Color then
                        Img.Pixels (I + 1) := Img.Pixels (I);
                        Img.Pixels (I + 2) := Img.Pixels (I);
                     end if;
                     I := I + 3;
                  end loop;
               end loop;
            end;
         end return;
      end;
   end Decode;

   function Read (Path : String) return Image is
     (Decode (Read_File (Path), Path));

end M_Dart.Images.PFM;
