--  Book chapter 3: Radiance RGBE files (.hdr, .pic), Greg Ward's format for
--  high-dynamic-range pictures: a text header ("#?RADIANCE", variables such
--  as "FORMAT=32-bit_rle_rgbe", an empty line), a resolution line
--  "-Y H +X W", then one scanline per row of 4-byte pixels: a mantissa byte
--  for each of R, G, B and a shared exponent byte.
--
--  RGBE holds about 8 significant bits per pixel: a component is stored to
--  within half a mantissa step, about 1/256 (at worst 1/255) of the pixel's
--  largest component.  Negative components and NaNs are written as 0;
--  components are limited to 1.0E38.

package M_Dart.Images.HDR is

   Max_Pixels : constant := 2 ** 28;
   --  The largest Width × Height the decoder accepts.

   function Encode (Img : Image'Class) return Byte_Array
     with Pre => Img.Width > 0 and then Img.Height > 0;
   --  The file: header, "-Y H +X W", then new-style run-length encoded
   --  scanlines (flat pixels when W < 8 or W > 32767, where that encoding
   --  is not defined).  The RGBE conversion is the frexp-based one with
   --  the mantissas rounded to nearest; a pixel whose largest component is
   --  at most 1.0E-32 is (0, 0, 0, 0).

   procedure Write (Img : Image'Class; Path : String);
   --  Encode Img and write it to Path with Write_File_Atomically.
   --  Output_Error when Img is empty or the file cannot be written.

   function Decode (Data : Byte_Array; Name : String) return Image;
   --  The picture in Data.  The header must start with "#?" and may hold a
   --  FORMAT line, which must say 32-bit_rle_rgbe; other variables
   --  (EXPOSURE included) are ignored.  Scanlines may be flat, new-style or
   --  old-style run-length encoded.  The orientations -Y/+Y H -X/+X W are
   --  read (the rows and columns flipped as they say); column-major ones
   --  (+X ... first) are refused.  A pixel (m_r, m_g, m_b, e) decodes to
   --  m · 2^(e − 136), e = 0 to black.  A size of more than 1024 pixels
   --  for each byte of pixel data is refused before allocating (the
   --  encodings reach about 16, or 64 for old-style runs; only chained
   --  old-style counts could go further).  Format_Error, naming Name, the
   --  byte offset and the fault, for anything malformed or truncated.

   function Read (Path : String) return Image;
   --  Decode (Read_File (Path), Path).

end M_Dart.Images.HDR;
