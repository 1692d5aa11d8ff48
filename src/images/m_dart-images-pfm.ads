--  Book chapter 3: Portable Float Map files, the floating-point sibling of
--  PPM: a text header "PF" (RGB) or "Pf" (gray), "W H", a scale whose sign
--  gives the byte order (negative: little-endian), then 32-bit IEEE floats,
--  rows from the BOTTOM of the picture to the top.
--
--  Values round-trip exactly: an Image stores 32-bit floats, as PFM does.

package M_Dart.Images.PFM is

   Max_Pixels : constant := 2 ** 28;
   --  The largest Width × Height the decoder accepts.

   function Encode (Img : Image'Class) return Byte_Array
     with Pre => Img.Width > 0 and then Img.Height > 0;
   --  "PF\nW H\n-1.0\n" and the RGB floats, little-endian, bottom row first.

   procedure Write (Img : Image'Class; Path : String);
   --  Encode Img and write it to Path with Write_File_Atomically.
   --  Output_Error when Img is empty or the file cannot be written.

   function Decode (Data : Byte_Array; Name : String) return Image;
   --  The picture in Data, "PF" or "Pf" (gray copied to R, G and B), either
   --  byte order.  The magnitude of the scale is ignored; the values are
   --  taken as stored, infinities and NaNs included.  Data after the
   --  raster is ignored.  Format_Error, naming Name, the byte offset and the
   --  fault, for a malformed header or too little data.

   function Read (Path : String) return Image;
   --  Decode (Read_File (Path), Path).

end M_Dart.Images.PFM;
