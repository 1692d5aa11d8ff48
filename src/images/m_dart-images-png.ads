--  Book chapter 3: PNG files (ISO/IEC 15948, W3C "Portable Network
--  Graphics Specification").
--
--  The encoder writes 8-bit gray, gray + alpha, RGB or RGBA (color types 0,
--  4, 2, 6) as the raster's channel count says, non-interlaced, compressed
--  with zlib, one filter chosen per row.
--
--  The decoder reads every standard PNG: color types 0, 2, 3, 4 and 6,
--  every legal bit depth (1, 2, 4, 8, 16: samples below 8 bits are scaled
--  to 0 .. 255, 16-bit samples keep their high byte), palette images
--  expanded to RGB (RGBA when a tRNS chunk gives transparency), all five
--  filter types, any number of IDAT chunks and Adam7 interlacing.
--  Ancillary chunks are checked (CRC) and skipped; tRNS of a gray or RGB
--  image is ignored.  Whatever the input, the decoder raises no exception
--  but Format_Error, whose message names the file, the byte offset and the
--  fault; images of more than Max_Pixels pixels are refused before any
--  allocation.

package M_Dart.Images.PNG is

   type Filter_Choice is (Adaptive, None, Sub, Up, Average, Paeth);
   --  How the encoder filters each row: Adaptive tries the five filter types
   --  and keeps the one with the smallest sum of absolute (signed) filtered
   --  bytes, the heuristic the PNG specification recommends; the others
   --  use that one filter type on every row.

   Max_Pixels : constant := 2 ** 28;
   --  The largest Width × Height the decoder accepts.

   function Encode
     (R : Byte_Raster'Class; Filter : Filter_Choice := Adaptive)
      return Byte_Array
     with Pre => R.Width > 0 and then R.Height > 0;
   --  The complete PNG file of R: color type 0, 4, 2 or 6 for 1 .. 4
   --  channels, bit depth 8, IDAT split into chunks of at most 64 KiB, a
   --  tEXt "Software" chunk naming M-DART.

   procedure Write
     (R : Byte_Raster'Class; Path : String;
      Filter : Filter_Choice := Adaptive);
   --  Encode R and write it to Path with Write_File_Atomically.
   --  Output_Error when R is empty or the file cannot be written.

   function Decode (Data : Byte_Array; Name : String) return Byte_Raster;
   --  The picture in the PNG file content Data; Name, usually the path,
   --  heads every error message.  The result has 1 (gray), 2 (gray +
   --  alpha), 3 (RGB, or palette without tRNS) or 4 (RGBA, or palette with
   --  tRNS) channels.  Format_Error for anything malformed, truncated or
   --  too large.

   function Read (Path : String) return Byte_Raster;
   --  Decode (Read_File (Path), Path).

end M_Dart.Images.PNG;
