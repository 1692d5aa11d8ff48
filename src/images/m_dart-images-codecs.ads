with Ada.Finalization;
with Ada.Unchecked_Deallocation;

--  What the bodies of the codecs (.PNG, .PPM, .PFM, .HDR) and of .Files
--  share: a heap buffer that frees itself, text to bytes and back, the
--  Format_Error that names the file and the byte offset, and the refusal
--  to write an empty picture.

private package M_Dart.Images.Codecs is

   subtype Offset is Ada.Streams.Stream_Element_Offset;
   --  An index into a Byte_Array.

   type Byte_Array_Access is access Byte_Array;
   --  A heap array of bytes.

   procedure Free is new Ada.Unchecked_Deallocation
     (Byte_Array, Byte_Array_Access);
   --  Deallocate a heap array of bytes (the access becomes null).

   type Buffer is new Ada.Finalization.Limited_Controlled with record
      Data : Byte_Array_Access;
   end record;
   --  A heap buffer freed when it goes out of scope, normally or not.

   overriding procedure Finalize (B : in out Buffer);
   --  Free B.Data.

   function Decimal (N : Long_Long_Integer) return String;
   --  N in decimal, without the leading space of 'Image.

   function Memory_Refusal
     (Width, Height, Bytes_Per_Pixel : Long_Long_Integer) return String;
   --  "" when a decoded picture of Width x Height pixels of
   --  Bytes_Per_Pixel bytes is within the memory limit
   --  (Limits.Memory_Bytes); otherwise what a Format_Error says: "a W x H
   --  image needs N bytes of memory, more than the limit of L; set
   --  M_DART_MAX_MEMORY to raise it".

   function To_Bytes (S : String) return Byte_Array;
   --  The characters of S as bytes, with bounds 1 .. S'Length.

   function To_String (B : Byte_Array) return String;
   --  The bytes of B as characters, with bounds 1 .. B'Length.

   function Is_Space (B : Ada.Streams.Stream_Element) return Boolean is
     (B in 9 .. 13 | 32);
   --  Netpbm's whitespace: blank, TAB, CR, LF, VT, FF.

   function Is_Digit (B : Ada.Streams.Stream_Element) return Boolean is
     (B in Character'Pos ('0') .. Character'Pos ('9'));
   --  Whether B is an ASCII decimal digit.

   function Shown (B : Ada.Streams.Stream_Element) return String is
     (if B in 33 .. 126 then "'" & Character'Val (B) & "'"
      else "byte" & B'Image);
   --  A byte as an error message shows it.

   procedure Raise_Format_Error
     (Name : String; Position : Offset; What : String)
     with No_Return;
   --  Raise Format_Error with "NAME: byte POSITION: WHAT".

   generic
      Name  : String;
      First : Offset;
   procedure Failure (At_Index : Offset; What : String) with No_Return;
   --  Raise_Format_Error (Name, At_Index - First, What): First is byte 0.

   procedure Check_Not_Empty (Img : Image'Class; Path : String);
   --  Output_Error "PATH: cannot write an empty W x H picture" if Img is.

   procedure Check_Not_Empty (R : Byte_Raster'Class; Path : String);
   --  The same check for a raster.

end M_Dart.Images.Codecs;
