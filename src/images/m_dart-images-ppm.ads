--  Book chapter 3: Netpbm files (PPM, PGM, PBM), the simplest picture
--  format: a short text header and the samples, row by row from the top.
--
--  The encoder writes binary P6 (RGB) or P5 (gray) with maxval 255.  The
--  decoder reads P1 .. P6, binary and ASCII, with any maxval 1 .. 65535
--  (two bytes big-endian per sample above 255), scaling the samples to
--  0 .. 255, and `#` comments anywhere in the header.  It raises no
--  exception but Format_Error, whose message names the file, the byte
--  offset and the fault.

package M_Dart.Images.PPM is

   Max_Pixels : constant := 2 ** 28;
   --  The largest Width × Height the decoder accepts.

   function Encode
     (R : Byte_Raster'Class; Keep_Gray : Boolean := True) return Byte_Array
     with Pre => R.Width > 0 and then R.Height > 0;
   --  The file content: "P6\nW H\n255\n" and RGB samples for a 3- or
   --  4-channel raster; for a 1- or 2-channel one, P5 (one gray sample a
   --  pixel) when Keep_Gray, else P6 with the gray copied to R, G and B.
   --  Alpha is dropped.

   procedure Write
     (R : Byte_Raster'Class; Path : String; Keep_Gray : Boolean := True);
   --  Encode R and write it to Path with Write_File_Atomically.
   --  Output_Error when R is empty or the file cannot be written.

   function Decode (Data : Byte_Array; Name : String) return Byte_Raster;
   --  The picture in Data: 3 channels for P3 and P6, 1 for P1, P2, P4 and P5
   --  (P1 and P4 bitmaps give 0 for black, 255 for white).  Samples are
   --  scaled to round (255 · v / maxval).  Data after the raster is ignored.
   --  Name heads every error message.

   function Read (Path : String) return Byte_Raster;
   --  Decode (Read_File (Path), Path).

end M_Dart.Images.PPM;
