with M_Dart.Images; use M_Dart.Images;
with Test_Support;  use Test_Support;

--  Helpers shared by the tests of the picture formats (M_Dart.Images.PNG,
--  .PPM, .PFM, .HDR): file bytes written by hand, pixel comparisons, the
--  check that a malformed file is refused with a clear Format_Error.  They
--  share no code with the packages under test.

package Image_Test_Support is

   function To_Bytes (S : String) return Byte_Array;
   --  The characters of S as bytes, with bounds 1 .. S'Length.

   function Bytes (Values : Byte_Array) return Byte_Array;
   --  Values with bounds 1 .. N.

   function Random_Below
     (Source : in out Random_Source; N : Positive) return Natural;
   --  A random number in 0 .. N - 1.

   procedure Assert_Shape
     (R : Byte_Raster; W, H : Natural; C : Channel_Count; What : String);
   --  R is W × H × C, or fail with "What: got ..., expected ...".

   procedure Assert_Samples
     (R : Byte_Raster; W, H : Natural; C : Channel_Count;
      Expected : Byte_Array; What : String);
   --  The first W × H pixels and C channels of R hold Expected, row by row,
   --  channels interleaved; else fail naming the first pixel that differs.

   procedure Assert_Pixels
     (R : Byte_Raster; W, H : Natural; C : Channel_Count;
      Expected : Byte_Array; What : String);
   --  R is W × H × C and holds Expected, row by row, channels interleaved:
   --  Assert_Shape, then Assert_Samples.

   generic
      type Picture (<>) is private;
      with function Decode (Data : Byte_Array; Name : String) return Picture;
      with function Width (P : Picture) return Natural is <>;
      with function Height (P : Picture) return Natural is <>;
      File_Name : String;
      --  The name the decoder is given, "test.png" for example.
      Name_At_Start : Boolean := True;
      --  Whether the message must start with "File_Name: byte ", not only
      --  hold it somewhere.
   procedure Expect_Format_Error
     (Data : Byte_Array; Words : String; What : String);
   --  Decoding Data must raise Format_Error naming the file and a byte
   --  offset, its message holding Words.

   generic
      type Picture (<>) is private;
      with function Decode (Data : Byte_Array; Name : String) return Picture;
      with function Width (P : Picture) return Natural is <>;
   procedure Expect_Decoded_Or_Refused (Data : Byte_Array; Mutation : Positive);
   --  The fuzz rule: decoding Data (a mutated file) gives a non-empty
   --  picture or raises Format_Error; anything else fails the test, naming
   --  the mutation and the exception.

end Image_Test_Support;
