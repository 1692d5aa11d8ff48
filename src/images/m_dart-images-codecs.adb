with M_Dart.Limits;

package body M_Dart.Images.Codecs is

   use type Ada.Streams.Stream_Element_Offset;

   overriding procedure Finalize (B : in out Buffer) is
   begin
      Free (B.Data);
   end Finalize;

   function Decimal (N : Long_Long_Integer) return String is
      S : constant String := N'Image;
   begin
      return (if S (S'First) = ' ' then S (S'First + 1 .. S'Last) else S);
   end Decimal;

   function Memory_Refusal
     (Width, Height, Bytes_Per_Pixel : Long_Long_Integer) return String
   is
      Needed : constant Long_Long_Integer :=
        Width * Height * Bytes_Per_Pixel;
      --  At most 2^32 x 2^32 x 16 / 2^4: the readers check the sizes
      --  (2^31 - 1 each, 2^28 pixels) first.
   begin
      if not Limits.Exceeds (Limits.Memory_Bytes, Needed) then
         return "";
      end if;
      return "a " & Decimal (Width) & " x " & Decimal (Height)
        & " image needs " & Decimal (Needed) & " bytes of memory, more"
        & " than the limit of " & Decimal (Limits.Value (Limits.Memory_Bytes))
        & "; " & Limits.Hint (Limits.Memory_Bytes);
   end Memory_Refusal;

   function To_Bytes (S : String) return Byte_Array is
   begin
      return B : Byte_Array (1 .. S'Length) do
         for I in S'Range loop
            B (Offset (I - S'First + 1)) := Character'Pos (S (I));
         end loop;
      end return;
   end To_Bytes;

   function To_String (B : Byte_Array) return String is
   begin
      return S : String (1 .. B'Length) do
         for I in B'Range loop
            S (Integer (I - B'First + 1)) := Character'Val (B (I));
         end loop;
      end return;
   end To_String;

   procedure Raise_Format_Error
     (Name : String; Position : Offset; What : String) is
   begin
      raise Format_Error with Name & ": byte "
        & Decimal (Long_Long_Integer (Position)) & ": " & What;
   end Raise_Format_Error;

   procedure Failure (At_Index : Offset; What : String) is
   begin
      Raise_Format_Error (Name, At_Index - First, What);
   end Failure;

   procedure Check_Size (Width, Height : Natural; Path : String);
   --  Output_Error unless a Width × Height picture has a pixel.

   procedure Check_Size (Width, Height : Natural; Path : String) is
   begin
      if Width = 0 or else Height = 0 then
         raise Output_Error with Path & ": cannot write an empty"
           & Natural'Image (Width) & " x" & Natural'Image (Height)
           & " picture";
      end if;
   end Check_Size;

   procedure Check_Not_Empty (Img : Image'Class; Path : String) is
   begin
      Check_Size (Img.Width, Img.Height, Path);
   end Check_Not_Empty;

   procedure Check_Not_Empty (R : Byte_Raster'Class; Path : String) is
   begin
      Check_Size (R.Width, R.Height, Path);
   end Check_Not_Empty;

end M_Dart.Images.Codecs;
