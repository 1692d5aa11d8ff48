with Ada.Directories;
with Ada.Exceptions;
with Ada.Strings.Fixed;
with Ada.Text_IO;
with GNAT.OS_Lib;
with Interfaces;         use Interfaces;
with AUnit.Test_Cases;   use AUnit.Test_Cases;
with Image_Test_Support; use Image_Test_Support;
with Test_Support;       use Test_Support;

package body M_Dart.Images.PNG.Tests is

   use AUnit.Test_Cases.Registration;
   use Ada.Streams;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Images.PNG"));

   use type GNAT.OS_Lib.String_Access;

   subtype Offset is Stream_Element_Offset;

   type Number_List is array (Positive range <>) of Positive;

   type Bytes_Access is access constant Byte_Array;
   --  For tables of test files (never freed: the test program is short).

   Empty : constant Byte_Array (1 .. 0) := [others => 0];

   -------------------------------------------------------------------
   -- A PNG builder that shares no code with the package under test --
   -------------------------------------------------------------------

   function BE32 (V : Unsigned_32) return Byte_Array is
   begin
      return B : Byte_Array (1 .. 4) do
         for I in B'Range loop
            B (I) := Stream_Element (Shift_Right (V, Natural (32 - 8 * I))
                                     and 255);
         end loop;
      end return;
   end BE32;
   --  V as 4 bytes, most significant first.

   function CRC32 (Data : Byte_Array) return Unsigned_32 is
      C : Unsigned_32 := 16#FFFF_FFFF#;
   begin
      for B of Data loop
         C := C xor Unsigned_32 (B);
         for K in 1 .. 8 loop
            if (C and 1) /= 0 then
               C := Shift_Right (C, 1) xor 16#EDB8_8320#;
            else
               C := Shift_Right (C, 1);
            end if;
         end loop;
      end loop;
      return not C;
   end CRC32;
   --  The CRC of ISO 3309 / PNG, bit by bit as the specification's annex
   --  defines it.

   function Adler32 (Data : Byte_Array) return Unsigned_32 is
      A : Unsigned_32 := 1;
      B : Unsigned_32 := 0;
   begin
      for X of Data loop
         A := (A + Unsigned_32 (X)) mod 65_521;
         B := (B + A) mod 65_521;
      end loop;
      return B * 65_536 + A;
   end Adler32;
   --  The zlib checksum (RFC 1950).

   function Stored_Zlib (Raw : Byte_Array) return Byte_Array is
      Block : constant Offset := 65_535;
      Count : constant Offset := Offset'Max (1, (Raw'Length + Block - 1)
                                                 / Block);
   begin
      return Z : Byte_Array (1 .. 2 + 5 * Count + Raw'Length + 4) do
         Z (1 .. 2) := [16#78#, 16#01#];
         declare
            Next : Offset := 3;
            From : Offset := Raw'First;
            Size : Offset;
         begin
            for K in 1 .. Count loop
               Size := Offset'Min (Block, Raw'Last - From + 1);
               Z (Next) := (if K = Count then 1 else 0);
               Z (Next + 1) := Stream_Element (Size mod 256);
               Z (Next + 2) := Stream_Element (Size / 256);
               Z (Next + 3) := Stream_Element ((65_535 - Size) mod 256);
               Z (Next + 4) := Stream_Element ((65_535 - Size) / 256);
               Z (Next + 5 .. Next + 4 + Size) :=
                 Raw (From .. From + Size - 1);
               Next := Next + 5 + Size;
               From := From + Size;
            end loop;
            Z (Next .. Next + 3) := BE32 (Adler32 (Raw));
         end;
      end return;
   end Stored_Zlib;
   --  Raw as a zlib stream of stored (uncompressed) deflate blocks, RFC
   --  1950 and 1951 written out by hand.

   function Chunk (Kind : String; Content : Byte_Array) return Byte_Array is
     (BE32 (Content'Length) & To_Bytes (Kind) & Content
      & BE32 (CRC32 (To_Bytes (Kind) & Content)));

   PNG_Signature : constant Byte_Array (1 .. 8) :=
     [137, 80, 78, 71, 13, 10, 26, 10];

   function Header
     (W, H : Unsigned_32; Depth, Color : Stream_Element;
      Interlace : Stream_Element := 0) return Byte_Array is
     (Chunk ("IHDR", BE32 (W) & BE32 (H) & [Depth, Color, 0, 0, Interlace]));

   function Image_Data
     (Raw : Byte_Array; Pieces : Positive := 1) return Byte_Array
   is
      Z    : constant Byte_Array := Stored_Zlib (Raw);
      Size : constant Offset :=
        Offset'Max (1, (Z'Length + Offset (Pieces) - 1) / Offset (Pieces));

      function From (First : Offset) return Byte_Array is
        (if First > Z'Last then Empty
         else Chunk ("IDAT", Z (First .. Offset'Min (Z'Last, First + Size
                                                             - 1)))
              & From (First + Size));
   begin
      return From (Z'First);
   end Image_Data;
   --  The IDAT chunks of Raw, its zlib stream cut into Pieces parts.

   function PNG_File (Chunks : Byte_Array) return Byte_Array is
     (PNG_Signature & Chunks & Chunk ("IEND", Empty));

   function Simple
     (W, H : Unsigned_32; Depth, Color : Stream_Element; Raw : Byte_Array;
      Before : Byte_Array := Empty; Interlace : Stream_Element := 0)
      return Byte_Array is
     (PNG_File (Header (W, H, Depth, Color, Interlace) & Before
                & Image_Data (Raw)));
   --  A whole file: IHDR, the chunks Before, one IDAT, IEND.

   ------------------
   -- Test helpers --
   ------------------

   function Contains (Text, Words : String) return Boolean is
     (Ada.Strings.Fixed.Index (Text, Words) > 0);

   procedure Assert_Pixels
     (R : Byte_Raster; W, H : Natural; C : Channel_Count;
      Expected : Byte_Array; What : String) is
   begin
      Assert_Shape (R, W, H, C, What);
      Assert (Expected'Length = Offset (W * H * C),
              What & ": the test's expected pixels have the wrong size");
      Assert_Samples (R, W, H, C, Expected, What);
   end Assert_Pixels;
   --  R is W × H × C and holds Expected, row by row, channels interleaved;
   --  unlike Image_Test_Support.Assert_Pixels, Expected must also be of
   --  exactly that size.

   procedure Assert_Same (Got, Expected : Byte_Raster'Class; What : String)
   is
   begin
      Assert (Got.Width = Expected.Width
              and then Got.Height = Expected.Height
              and then Got.Channels = Expected.Channels,
              What & ": size or channel count differs");
      for Y in 0 .. Got.Height - 1 loop
         for X in 0 .. Got.Width - 1 loop
            for K in 1 .. Got.Channels loop
               if Got.Sample (X, Y, K) /= Expected.Sample (X, Y, K) then
                  Assert (False, What & ": pixel (" & X'Image & "," & Y'Image
                          & ") channel" & K'Image & " is"
                          & Got.Sample (X, Y, K)'Image & ", expected"
                          & Expected.Sample (X, Y, K)'Image);
               end if;
            end loop;
         end loop;
      end loop;
   end Assert_Same;

   procedure Expect_Error is new Expect_Format_Error
     (Byte_Raster, Decode, File_Name => "test.png", Name_At_Start => False);
   --  Decoding Data must raise Format_Error, its message naming the file,
   --  a byte offset, and holding Words.

   function Random_Raster
     (Source : in out Random_Source; W, H : Natural; C : Channel_Count;
      Smooth : Boolean) return Byte_Raster
   is
   begin
      return R : Byte_Raster := Create (W, H, C) do
         for Y in 0 .. H - 1 loop
            for X in 0 .. W - 1 loop
               for K in 1 .. C loop
                  R.Set_Sample
                    (X, Y, K,
                     (if Smooth
                      then Byte ((3 * X + 5 * Y + 40 * K
                                  + Random_Below (Source, 4)) mod 256)
                      else Byte (Random_Below (Source, 256))));
               end loop;
            end loop;
         end loop;
      end return;
   end Random_Raster;
   --  Noise, or a gradient with a little noise (which the filters like).

   procedure Save (Path : String; Data : Byte_Array) is
   begin
      Write_File_Atomically (Path, Data);
   end Save;

   function Raw_Expected (R : Byte_Raster'Class) return Byte_Array is
      Head : constant String :=
        Ada.Strings.Fixed.Trim (R.Width'Image, Ada.Strings.Left)
        & R.Height'Image & R.Channels'Image & ASCII.LF;
   begin
      return Result : Byte_Array (1 .. Head'Length
                                       + Offset (R.Width * R.Height
                                                 * R.Channels))
      do
         Result (1 .. Head'Length) := To_Bytes (Head);
         declare
            I : Offset := Head'Length + 1;
         begin
            for Y in 0 .. R.Height - 1 loop
               for X in 0 .. R.Width - 1 loop
                  for K in 1 .. R.Channels loop
                     Result (I) := Stream_Element (R.Sample (X, Y, K));
                     I := I + 1;
                  end loop;
               end loop;
            end loop;
         end;
      end return;
   end Raw_Expected;
   --  The "EXPECTED" file of png_check.py: "W H C\n" and the samples.

   function Run_Tool
     (Program : String; Arguments : GNAT.OS_Lib.Argument_List;
      Log : String) return Integer
   is
      Success : Boolean;
      Code    : Integer;
   begin
      GNAT.OS_Lib.Spawn (Program, Arguments, Log, Success, Code);
      return (if Success or else Code /= 0 then Code else -1);
   end Run_Tool;
   --  The exit status of Program, its output in the file Log.

   function Log_Text (Log : String) return String is
      Data : constant Byte_Array := Read_File (Log);
   begin
      return S : String (1 .. Natural'Min (400, Data'Length)) do
         for I in S'Range loop
            S (I) := Character'Val (Data (Data'First + Offset (I) - 1));
         end loop;
      end return;
   end Log_Text;

   Checker : constant String := "tests/scripts/png_check.py";

   function Check_With_Python
     (Python : String; PNG_Path : String; Expected : Byte_Raster'Class;
      Tag : String) return Integer
   is
      Expected_Path : constant String := Scratch ("png-check-" & Tag & ".raw");
      Args : GNAT.OS_Lib.Argument_List :=
        [new String'(Checker), new String'(PNG_Path),
         new String'(Expected_Path)];
      Code : Integer;
   begin
      Save (Expected_Path, Raw_Expected (Expected));
      Code := Run_Tool (Python, Args, Scratch ("png-check-" & Tag & ".log"));
      for A of Args loop
         GNAT.OS_Lib.Free (A);
      end loop;
      return Code;
   end Check_With_Python;
   --  png_check.py's verdict on PNG_Path against the pixels of Expected.

   -----------
   -- Tests --
   -----------

   --  Row 0: (10, 20, 30) (40, 60, 80) (200, 100, 50)
   --  Row 1: (15, 25, 35) (0, 255, 128) (90, 90, 90)
   Two_Rows : constant Byte_Array :=
     [10, 20, 30, 40, 60, 80, 200, 100, 50,
      15, 25, 35, 0, 255, 128, 90, 90, 90];

   --  The same rows filtered by hand with each type (PNG spec, 9.2); the
   --  bytes "left" are 3 back (RGB), those of the row above row 0 are 0.
   type Filtered_Rows is array (0 .. 4) of Byte_Array (1 .. 20);
   Filtered : constant Filtered_Rows :=
     [0 => [0, 10, 20, 30, 40, 60, 80, 200, 100, 50,
            0, 15, 25, 35, 0, 255, 128, 90, 90, 90],
      --  Sub: x - left: 40 - 10 = 30, 200 - 40 = 160, 50 - 80 = -30 = 226.
      1 => [1, 10, 20, 30, 30, 40, 50, 160, 40, 226,
            1, 15, 25, 35, 241, 230, 93, 90, 91, 218],
      --  Up: x - above: 15 - 10 = 5, 0 - 40 = 216, 90 - 200 = 146.
      2 => [2, 10, 20, 30, 40, 60, 80, 200, 100, 50,
            2, 5, 5, 5, 216, 195, 48, 146, 246, 40],
      --  Average: x - floor ((left + above) / 2): row 0, 40 - 10/2 = 35;
      --  row 1, 0 - (15 + 40)/2 = -27 = 229.
      3 => [3, 10, 20, 30, 35, 50, 65, 180, 70, 10,
            3, 10, 15, 20, 229, 213, 71, 246, 169, 1],
      --  Paeth: row 1, pixel 1, R: a = 15, b = 40, c = 10, p = 45,
      --  |p - b| = 5 is smallest, so 0 - 40 = 216.
      4 => [4, 10, 20, 30, 30, 40, 50, 160, 40, 226,
            4, 5, 5, 5, 216, 195, 48, 146, 91, 10]];

   procedure Test_Filter_Types (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Python : GNAT.OS_Lib.String_Access :=
        GNAT.OS_Lib.Locate_Exec_On_Path ("python3");
   begin
      for F in Filtered'Range loop
         declare
            File : constant Byte_Array :=
              Simple (3, 2, 8, 2, Filtered (F));
         begin
            Assert_Pixels (Decode (File, "filter.png"), 3, 2, 3, Two_Rows,
                           "filter type" & F'Image);
            --  The hand-made file is itself checked by the independent
            --  decoder, so that a mistake in the test cannot hide one in
            --  the code.
            if Python /= null then
               declare
                  Path : constant String :=
                    Scratch ("png-filter" & F'Image (2 .. 2) & ".png");
               begin
                  Save (Path, File);
                  Assert (Check_With_Python
                            (Python.all, Path,
                             Decode (File, "filter.png"),
                             "filter" & F'Image (2 .. 2)) = 0,
                          "png_check.py rejects the hand-made file of"
                          & " filter type" & F'Image);
               end;
            end if;
         end;
      end loop;
      GNAT.OS_Lib.Free (Python);
   end Test_Filter_Types;

   procedure Test_Color_Types (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Palette : constant Byte_Array :=
        Chunk ("PLTE", [255, 0, 0,  0, 255, 0,  0, 0, 255]);
   begin
      Assert_Pixels (Decode (Simple (3, 1, 8, 0, [0, 0, 128, 255]), "g"),
                     3, 1, 1, [0, 128, 255], "gray");
      Assert_Pixels (Decode (Simple (2, 1, 8, 4, [0, 10, 255, 200, 0]), "ga"),
                     2, 1, 2, [10, 255, 200, 0], "gray + alpha");
      Assert_Pixels
        (Decode (Simple (2, 1, 8, 6, [0, 1, 2, 3, 4, 250, 251, 252, 253]),
                 "rgba"),
         2, 1, 4, [1, 2, 3, 4, 250, 251, 252, 253], "RGBA");
      Assert_Pixels
        (Decode (Simple (4, 1, 8, 3, [0, 2, 0, 1, 2], Palette), "p"),
         4, 1, 3, [0, 0, 255,  255, 0, 0,  0, 255, 0,  0, 0, 255],
         "palette");
      --  tRNS gives alpha to the first two entries; the third stays
      --  opaque.
      Assert_Pixels
        (Decode (Simple (3, 1, 8, 3, [0, 0, 1, 2],
                         Palette & Chunk ("tRNS", [0, 128])), "pt"),
         3, 1, 4, [255, 0, 0, 0,  0, 255, 0, 128,  0, 0, 255, 255],
         "palette with tRNS");
      --  The transparent color of an RGB image gives no alpha channel.
      Assert_Pixels
        (Decode (Simple (1, 1, 8, 2, [0, 7, 8, 9],
                         Chunk ("tRNS", [0, 7, 0, 8, 0, 9])), "rt"),
         1, 1, 3, [7, 8, 9], "RGB with tRNS");
   end Test_Color_Types;

   procedure Test_Bit_Depths (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      --  1 bit, 10 pixels a row: 1010101011 and 0000000001, each row padded
      --  to two bytes: AA C0 and 00 40.
      Assert_Pixels
        (Decode (Simple (10, 2, 1, 0, [0, 16#AA#, 16#C0#, 0, 0, 16#40#]),
                 "g1"),
         10, 2, 1,
         [255, 0, 255, 0, 255, 0, 255, 0, 255, 255,
          0, 0, 0, 0, 0, 0, 0, 0, 0, 255], "1-bit gray");
      --  2 bits: 0 1 2 3 | 1 → 00011011 01000000, scaled by 85.
      Assert_Pixels
        (Decode (Simple (5, 1, 2, 0, [0, 16#1B#, 16#40#]), "g2"),
         5, 1, 1, [0, 85, 170, 255, 85], "2-bit gray");
      --  4 bits: 0 7 15 → 07 F0, scaled by 17; row 1 filtered Up by +1 in
      --  its first byte: 08 F0.
      Assert_Pixels
        (Decode (Simple (3, 2, 4, 0, [0, 16#07#, 16#F0#, 2, 16#01#, 0]),
                 "g4"),
         3, 2, 1, [0, 119, 255, 0, 136, 255], "4-bit gray, Up filter");
      --  2-bit palette: indices 0 1 2 1 0 → 00011001 00000000.
      Assert_Pixels
        (Decode (Simple (5, 1, 2, 3, [0, 16#19#, 0],
                         Chunk ("PLTE", [255, 0, 0, 0, 255, 0, 0, 0, 255])),
                 "p2"),
         5, 1, 3,
         [255, 0, 0,  0, 255, 0,  0, 0, 255,  0, 255, 0,  255, 0, 0],
         "2-bit palette");
      --  16 bits keep the high byte.  Two RGB pixels 1234 ABCD FFFF and
      --  0000 00FF FF00, the second filtered Sub (6 bytes back):
      --  00 - 12 = EE, 00 - 34 = CC, 00 - AB = 55, FF - CD = 32, 0, 01.
      Assert_Pixels
        (Decode (Simple (2, 1, 16, 2,
                         [1, 16#12#, 16#34#, 16#AB#, 16#CD#, 16#FF#, 16#FF#,
                          16#EE#, 16#CC#, 16#55#, 16#32#, 0, 1]), "c16"),
         2, 1, 3, [16#12#, 16#AB#, 16#FF#, 0, 0, 16#FF#], "16-bit RGB");
      Assert_Pixels
        (Decode (Simple (1, 2, 16, 4, [0, 16#80#, 0, 16#40#, 16#FF#,
                                       0, 16#81#, 16#FF#, 0, 0]), "ga16"),
         1, 2, 2, [16#80#, 16#40#, 16#81#, 0], "16-bit gray + alpha");
   end Test_Bit_Depths;

   --  Which Adam7 pass each pixel of an 8 × 8 block belongs to, as drawn in
   --  the PNG specification (section 8.2).
   Adam7_Pattern : constant array (0 .. 7, 0 .. 7) of Positive :=
     [[1, 6, 4, 6, 2, 6, 4, 6],
      [7, 7, 7, 7, 7, 7, 7, 7],
      [5, 6, 5, 6, 5, 6, 5, 6],
      [7, 7, 7, 7, 7, 7, 7, 7],
      [3, 6, 4, 6, 3, 6, 4, 6],
      [7, 7, 7, 7, 7, 7, 7, 7],
      [5, 6, 5, 6, 5, 6, 5, 6],
      [7, 7, 7, 7, 7, 7, 7, 7]];

   function Interlaced_Raw
     (W, H : Natural; Depth : Positive; Value : Byte_Array) return Byte_Array
   is
      --  Value: one sample a pixel (gray), row by row.
      Result : Byte_Array (1 .. Offset (2 * W * H + 8 * H + 64));
      Last   : Offset := 0;
   begin
      for Pass in 1 .. 7 loop
         for Y in 0 .. H - 1 loop
            declare
               Bits  : Natural := 0;
               Acc   : Natural := 0;
               Count : Natural := 0;
            begin
               for X in 0 .. W - 1 loop
                  if Adam7_Pattern (Y mod 8, X mod 8) = Pass then
                     if Count = 0 then
                        Last := Last + 1;
                        Result (Last) := 0;  --  filter type None
                     end if;
                     Count := Count + 1;
                     Acc := Acc * 2 ** Depth
                       + Natural (Value (Value'First + Offset (Y * W + X)));
                     Bits := Bits + Depth;
                     if Bits mod 8 = 0 then
                        Last := Last + 1;
                        Result (Last) := Stream_Element (Acc mod 256);
                        Acc := 0;
                     end if;
                  end if;
               end loop;
               if Bits mod 8 /= 0 then
                  Last := Last + 1;
                  Result (Last) :=
                    Stream_Element (Acc * 2 ** (8 - Bits mod 8) mod 256);
               end if;
            end;
         end loop;
      end loop;
      return Result (1 .. Last);
   end Interlaced_Raw;
   --  The image data of an interlaced gray image, every row unfiltered,
   --  each pass's pixels picked with the specification's drawing.

   procedure Test_Interlaced (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Gray_9 : Byte_Array (1 .. 81);
      Bits_2 : constant Byte_Array (1 .. 15) :=
        [0, 1, 2, 3, 0,  3, 3, 2, 1, 0,  1, 0, 1, 2, 3];
   begin
      for I in Gray_9'Range loop
         Gray_9 (I) := Stream_Element (3 * I);
      end loop;
      Assert_Pixels
        (Decode (Simple (9, 9, 8, 0, Interlaced_Raw (9, 9, 8, Gray_9),
                         Interlace => 1), "a8"),
         9, 9, 1, Gray_9, "Adam7, 9 x 9 gray");
      Assert_Pixels
        (Decode (Simple (5, 3, 2, 0, Interlaced_Raw (5, 3, 2, Bits_2),
                         Interlace => 1), "a2"),
         5, 3, 1,
         [0, 85, 170, 255, 0,  255, 255, 170, 85, 0,  85, 0, 85, 170, 255],
         "Adam7, 5 x 3, 2-bit gray");
      --  A 1 x 1 image has only pass 1.
      Assert_Pixels
        (Decode (Simple (1, 1, 8, 0, [0, 77], Interlace => 1), "a1"),
         1, 1, 1, [77], "Adam7, 1 x 1");
   end Test_Interlaced;

   procedure Test_Chunk_Layout (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Raw  : constant Byte_Array := Filtered (4);
      Text : constant Byte_Array :=
        Chunk ("tEXt", To_Bytes ("Comment") & 0 & To_Bytes ("hello"));
   begin
      --  The zlib stream cut into 1- and 2-byte IDAT chunks (its header
      --  split across two), and an empty IDAT at the start.
      for Pieces of Number_List'[2, 3, 10, 26, 40] loop
         Assert_Pixels
           (Decode (PNG_File (Header (3, 2, 8, 2) & Chunk ("IDAT", Empty)
                              & Image_Data (Raw, Pieces)), "split"),
            3, 2, 3, Two_Rows, "IDAT in" & Pieces'Image & " pieces");
      end loop;
      --  Ancillary chunks before and after the data, and bytes after IEND.
      Assert_Pixels
        (Decode (PNG_File (Header (3, 2, 8, 2) & Text
                           & Chunk ("gAMA", BE32 (45_455))
                           & Chunk ("prVt", [1, 2, 3]) & Image_Data (Raw)
                           & Chunk ("tIME", [7, 234, 1, 2, 3, 4, 5]))
                 & To_Bytes ("trailing junk"), "ancillary"),
         3, 2, 3, Two_Rows, "ancillary chunks are skipped");
   end Test_Chunk_Layout;

   procedure Test_Round_Trip (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (2024_0301);
      type Size is record
         W, H : Positive;
      end record;
      Sizes  : constant array (1 .. 4) of Size :=
        [(1, 1), (5, 3), (64, 33), (3, 70)];
   begin
      for C in Channel_Count loop
         for S of Sizes loop
            for Smooth in Boolean loop
               declare
                  R : constant Byte_Raster :=
                    Random_Raster (Source, S.W, S.H, C, Smooth);
               begin
                  for F in Filter_Choice loop
                     Assert_Same
                       (Decode (Encode (R, F), "rt.png"), R,
                        "round trip of" & S.W'Image & " x" & S.H'Image
                        & " x" & C'Image & ", " & F'Image
                        & (if Smooth then ", smooth" else ", noise"));
                  end loop;
               end;
            end loop;
         end loop;
      end loop;
      --  Through a file, with Write and Read.
      declare
         R    : constant Byte_Raster := Random_Raster (Source, 17, 9, 4, True);
         Path : constant String := Scratch ("png-round-trip.png");
      begin
         Write (R, Path);
         Assert_Same (Read (Path), R, "Write then Read");
      end;
   end Test_Round_Trip;

   --  The chunks of a file, checked with the test's own CRC: their types
   --  in order, separated by spaces.
   function Chunk_Types (Data : Byte_Array) return String is
      P      : Offset := Data'First + 8;
      Result : String (1 .. 5 * Natural (Data'Length / 12 + 1));
      Last   : Natural := 0;
      Length : Offset;
   begin
      while P + 11 <= Data'Last loop
         Length := Offset (Shift_Left (Unsigned_32 (Data (P)), 24)
                           or Shift_Left (Unsigned_32 (Data (P + 1)), 16)
                           or Shift_Left (Unsigned_32 (Data (P + 2)), 8)
                           or Unsigned_32 (Data (P + 3)));
         Assert (BE32 (CRC32 (Data (P + 4 .. P + 7 + Length)))
                 = Data (P + 8 + Length .. P + 11 + Length),
                 "bad CRC in the chunk at byte" & Offset'Image (P - 1));
         for I in P + 4 .. P + 7 loop
            Last := Last + 1;
            Result (Last) := Character'Val (Data (I));
         end loop;
         Last := Last + 1;
         Result (Last) := ' ';
         P := P + 12 + Length;
      end loop;
      Assert (P = Data'Last + 1, "the chunks do not fill the file");
      return Result (1 .. Last);
   end Chunk_Types;

   procedure Test_Encoder_Output (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (77);
      Color  : constant array (Channel_Count) of Stream_Element :=
        [0, 4, 2, 6];
   begin
      for C in Channel_Count loop
         declare
            Data : constant Byte_Array :=
              Encode (Random_Raster (Source, 300, 2, C, False));
         begin
            Assert (Data (1 .. 8) = PNG_Signature, "signature");
            Assert (Data (9 .. 16) = BE32 (13) & To_Bytes ("IHDR"),
                    "IHDR first");
            Assert (Data (17 .. 29) = BE32 (300) & BE32 (2)
                                      & [8, Color (C), 0, 0, 0],
                    "IHDR: 300 x 2, depth 8, color type" & Color (C)'Image);
            Assert (Chunk_Types (Data) = "IHDR tEXt IDAT IEND ",
                    "chunks: " & Chunk_Types (Data));
         end;
      end loop;
      --  200 x 200 RGBA noise is 160 000 bytes: more than one IDAT.
      declare
         Data  : constant Byte_Array :=
           Encode (Random_Raster (Source, 200, 200, 4, False));
         Types : constant String := Chunk_Types (Data);
      begin
         Assert (Types'Length > 25
                 and then Types (1 .. 15) = "IHDR tEXt IDAT "
                 and then Types (Types'Last - 9 .. Types'Last)
                          = "IDAT IEND ",
                 "several IDAT chunks expected: " & Types);
      end;
   end Test_Encoder_Output;

   procedure Test_Independent_Decoder (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Python : GNAT.OS_Lib.String_Access :=
        GNAT.OS_Lib.Locate_Exec_On_Path ("python3");
      Source : Random_Source := Make (31337);
   begin
      if Python = null then
         Ada.Text_IO.Put_Line
           ("SKIPPED: Images.PNG independent decoder: python3 not found");
         return;
      end if;
      Assert (Ada.Directories.Exists (Checker),
              Checker & " not found (the tests run from the repository"
              & " root)");
      for C in Channel_Count loop
         for F in Filter_Choice loop
            declare
               R    : constant Byte_Raster :=
                 Random_Raster (Source, 23 + C, 11, C, F /= None);
               Tag  : constant String :=
                 Ada.Strings.Fixed.Trim (C'Image, Ada.Strings.Left) & "-"
                 & F'Image;
               Path : constant String := Scratch ("png-mdart-" & Tag & ".png");
               Code : Integer;
            begin
               Write (R, Path, F);
               Code := Check_With_Python (Python.all, Path, R, Tag);
               Assert (Code = 0,
                       "png_check.py: exit" & Code'Image & " for " & Path
                       & ": " & Log_Text (Scratch ("png-check-" & Tag
                                                   & ".log")));
            end;
         end loop;
      end loop;

      --  The checker itself must be able to fail: wrong pixels, and a
      --  corrupt file.
      declare
         R     : constant Byte_Raster := Random_Raster (Source, 8, 8, 3, True);
         Other : Byte_Raster := R;
         Path  : constant String := Scratch ("png-mdart-control.png");
      begin
         Write (R, Path);
         Other.Set_Sample (5, 6, 2, R.Sample (5, 6, 2) + 1);
         Assert (Check_With_Python (Python.all, Path, Other, "control") = 1,
                 "png_check.py accepts a PNG with one sample different");
         declare
            Data : Byte_Array := Encode (R);
         begin
            Data (Data'Last - 20) := Data (Data'Last - 20) xor 16#40#;
            Save (Path, Data);
         end;
         Assert (Check_With_Python (Python.all, Path, R, "control") = 1,
                 "png_check.py accepts a PNG with a flipped bit");
      end;
      GNAT.OS_Lib.Free (Python);
   end Test_Independent_Decoder;

   procedure Test_Pngcheck (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Tool   : GNAT.OS_Lib.String_Access :=
        GNAT.OS_Lib.Locate_Exec_On_Path ("pngcheck");
      Source : Random_Source := Make (4242);
   begin
      if Tool = null then
         Ada.Text_IO.Put_Line ("SKIPPED: Images.PNG pngcheck: not installed");
         return;
      end if;
      for C in Channel_Count loop
         declare
            Path : constant String :=
              Scratch ("pngcheck-" & C'Image (2 .. 2) & ".png");
            Args : GNAT.OS_Lib.Argument_List :=
              [new String'("-v"), new String'(Path)];
            Log  : constant String := Scratch ("pngcheck.log");
            Code : Integer;
         begin
            Write (Random_Raster (Source, 40, 30, C, True), Path);
            Code := Run_Tool (Tool.all, Args, Log);
            Assert (Code = 0, "pngcheck: exit" & Code'Image & " for " & Path
                    & ": " & Log_Text (Log));
            --  And a corrupt copy must be refused.
            declare
               Data : Byte_Array := Read_File (Path);
            begin
               Data (30) := Data (30) xor 1;
               Save (Path, Data);
            end;
            Code := Run_Tool (Tool.all, Args, Log);
            Assert (Code /= 0, "pngcheck accepts a corrupt file");
            for A of Args loop
               GNAT.OS_Lib.Free (A);
            end loop;
         end;
      end loop;
      GNAT.OS_Lib.Free (Tool);
   end Test_Pngcheck;

   procedure Test_Truncated (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (5);
      Files  : constant array (1 .. 2) of Bytes_Access :=
        [new Byte_Array'(Encode (Random_Raster (Source, 6, 5, 3, True))),
         new Byte_Array'(Simple (3, 2, 8, 2, Filtered (3),
                                 Chunk ("tEXt", To_Bytes ("a") & 0)))];
   begin
      for F of Files loop
         for Cut in Offset range 0 .. F'Length - 1 loop
            Expect_Error (F (F'First .. F'First + Cut - 1),
                          (if Cut < 8 then "signature" else "truncated"),
                          "cut at byte" & Cut'Image);
         end loop;
      end loop;
   end Test_Truncated;

   procedure Test_Corrupt_Bytes (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Good : constant Byte_Array := Simple (3, 2, 8, 2, Filtered (1));
      --  IHDR at byte 8 (its data at 16 .. 28, CRC at 29), IDAT at 33 (its
      --  data from 41); IEND is the last 12 bytes.
      IDAT_Length : constant Offset := Offset (Good (37));
   begin
      for At_Byte of Number_List'[16, 20, 24, 28, 29, 32] loop
         declare
            Bad : Byte_Array := Good;
         begin
            Bad (Bad'First + Offset (At_Byte)) :=
              Bad (Bad'First + Offset (At_Byte)) xor 16#10#;
            Expect_Error (Bad, "'IHDR' CRC mismatch",
                          "IHDR byte" & At_Byte'Image & " flipped");
         end;
      end loop;
      for At_Byte in 41 .. 40 + IDAT_Length + 4 loop
         declare
            Bad : Byte_Array := Good;
         begin
            Bad (Bad'First + At_Byte) := Bad (Bad'First + At_Byte) xor 1;
            Expect_Error (Bad, "'IDAT' CRC mismatch",
                          "IDAT byte" & At_Byte'Image & " flipped");
         end;
      end loop;
      declare
         Bad : Byte_Array := Good;
      begin
         Bad (Bad'Last) := Bad (Bad'Last) xor 16#80#;
         Expect_Error (Bad, "'IEND' CRC mismatch", "IEND CRC flipped");
      end;
      --  The whole message, with the offset of the stored CRC.
      declare
         Bad : Byte_Array := Good;
      begin
         Bad (Bad'First + 45) := Bad (Bad'First + 45) xor 1;
         declare
            R : constant Byte_Raster := Decode (Bad, "bad.png");
         begin
            Assert (R.Width = 0, "a flipped byte in IDAT was not detected");
         end;
      exception
         when E : Format_Error =>
            Assert (Ada.Exceptions.Exception_Message (E)
                    = "bad.png: byte" & Offset'Image (41 + IDAT_Length)
                      & ": chunk 'IDAT' CRC mismatch (the file is corrupt)",
                    "message: " & Ada.Exceptions.Exception_Message (E));
      end;
   end Test_Corrupt_Bytes;

   procedure Test_Bad_Signature (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Good : constant Byte_Array := Simple (3, 2, 8, 2, Filtered (0));
   begin
      Expect_Error (Empty, "bad signature", "empty file");
      Expect_Error (To_Bytes ("GIF89a....."), "not a PNG file", "a GIF");
      for I in Offset range 0 .. 7 loop
         declare
            Bad : Byte_Array := Good;
         begin
            Bad (Bad'First + I) := Bad (Bad'First + I) xor 16#20#;
            Expect_Error (Bad, "bad signature",
                          "signature byte" & I'Image & " changed");
         end;
      end loop;
      --  A text-mode transfer turns CR LF into LF.
      Expect_Error ([137, 80, 78, 71, 10, 26, 10] & Good (9 .. Good'Last),
                    "byte 0: not a PNG file (bad signature)", "CR LF as LF");
   end Test_Bad_Signature;

   procedure Test_Bad_Structure (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      IHDR    : constant Byte_Array := Header (3, 2, 8, 2);
      Data    : constant Byte_Array := Image_Data (Filtered (2));
      Palette : constant Byte_Array := Chunk ("PLTE", [1, 2, 3, 4, 5, 6]);
      Index_1 : constant Byte_Array := [0, 1, 1, 1, 0,  0, 0, 0, 0, 0];
      Two     : constant Byte_Array := Image_Data (Filtered (2), 2);
   begin
      Assert (Two'Length = 28 + 27, "the test's IDAT split changed");
      Expect_Error (PNG_File (Data & IHDR), "not IHDR", "IDAT before IHDR");
      Expect_Error (PNG_File (IHDR), "no IDAT chunk", "no IDAT");
      Expect_Error (PNG_Signature & IHDR & Data, "before the IEND chunk",
                    "no IEND");
      Expect_Error (PNG_File (IHDR & IHDR & Data), "a second IHDR",
                    "two IHDR");
      --  Two IDAT chunks of 16 and 15 bytes with a tEXt between.
      Expect_Error (PNG_File (IHDR & Two (1 .. 28)
                              & Chunk ("tEXt", To_Bytes ("x") & 0)
                              & Two (29 .. Two'Last)),
                    "not consecutive", "IDAT, tEXt, IDAT");
      Expect_Error (PNG_File (IHDR & Chunk ("CgBI", [1, 2]) & Data),
                    "unknown critical chunk 'CgBI'", "unknown critical");
      Expect_Error (PNG_File (IHDR & Chunk ("I%AT", [1, 2]) & Data),
                    "bad chunk type", "a chunk type not in letters");
      Expect_Error (PNG_Signature & BE32 (16#8000_0000#) & To_Bytes ("IHDR")
                    & BE32 (0),
                    "over 2^31 - 1", "a chunk length over 2^31 - 1");
      Expect_Error (PNG_File (Header (4, 2, 8, 3) & Image_Data (Index_1)),
                    "without a PLTE chunk", "palette image, no PLTE");
      Expect_Error (PNG_File (Header (4, 2, 8, 3) & Palette
                              & Chunk ("tRNS", [1, 2, 3])
                              & Image_Data (Index_1)),
                    "tRNS chunk with 3 entries", "tRNS longer than PLTE");
      Expect_Error (PNG_File (Header (4, 2, 8, 3)
                              & Chunk ("PLTE", [1, 2, 3, 4])
                              & Image_Data (Index_1)),
                    "PLTE chunk of 4 bytes", "PLTE not a multiple of 3");
      Expect_Error (PNG_File (Header (4, 2, 8, 3) & Image_Data (Index_1)
                              & Palette),
                    "PLTE chunk after the image data", "PLTE after IDAT");
      Expect_Error (PNG_File (Chunk ("IHDR", BE32 (3) & BE32 (2) & [8, 2, 0])
                              & Data),
                    "IHDR chunk of 11 bytes", "short IHDR");
   end Test_Bad_Structure;

   procedure Test_Bad_Header (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Raw : constant Byte_Array := Filtered (0);
      function With_Header
        (W, H : Unsigned_32; Depth, Color : Stream_Element;
         Compression, Filter, Interlace : Stream_Element := 0)
         return Byte_Array is
        (PNG_File (Chunk ("IHDR", BE32 (W) & BE32 (H)
                                  & [Depth, Color, Compression, Filter,
                                     Interlace])
                   & Image_Data (Raw)));
   begin
      Expect_Error (With_Header (0, 2, 8, 2), "zero image size", "width 0");
      Expect_Error (With_Header (3, 0, 8, 2), "zero image size", "height 0");
      Expect_Error (With_Header (65_536, 65_536, 8, 2), "too large",
                    "2^32 pixels");
      Expect_Error (With_Header (16#8000_0000#, 1, 8, 2), "too large",
                    "width over 2^31 - 1");
      Expect_Error (With_Header (3, 2, 4, 2), "bit depth 4 is not allowed",
                    "RGB of 4 bits");
      Expect_Error (With_Header (3, 2, 16, 3), "bit depth 16 is not allowed",
                    "palette of 16 bits");
      Expect_Error (With_Header (3, 2, 3, 0), "bit depth 3 is not allowed",
                    "gray of 3 bits");
      Expect_Error (With_Header (3, 2, 8, 5), "unknown color type 5",
                    "color type 5");
      Expect_Error (With_Header (3, 2, 8, 2, Compression => 1),
                    "unknown compression method", "compression 1");
      Expect_Error (With_Header (3, 2, 8, 2, Filter => 1),
                    "unknown filter method", "filter method 1");
      Expect_Error (With_Header (3, 2, 8, 2, Interlace => 2),
                    "unknown interlace method", "interlace 2");
      --  A plausible size whose data is far too small, refused before the
      --  picture is allocated.
      Expect_Error (With_Header (16_000, 16_000, 8, 6), "cannot hold",
                    "16000 x 16000 RGBA from 31 bytes of data");
   end Test_Bad_Header;

   procedure Test_Bad_Data (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      IHDR : constant Byte_Array := Header (3, 2, 8, 2);
      Raw  : Byte_Array := Filtered (4);
   begin
      Raw (11) := 5;
      Expect_Error (Simple (3, 2, 8, 2, Raw), "row 1: unknown filter type 5",
                    "filter type 5");
      Expect_Error (Simple (3, 2, 8, 2, Filtered (4) (1 .. 19)),
                    "too little image data", "one byte short");
      Expect_Error (Simple (3, 2, 8, 2, Filtered (4) & [0]),
                    "too much image data", "one byte too many");
      Expect_Error (Simple (3, 2, 8, 2, Empty), "too little image data",
                    "no image data at all");
      declare
         Z : Byte_Array := Stored_Zlib (Filtered (4));
      begin
         Z (Z'Last) := Z (Z'Last) xor 1;
         Expect_Error (PNG_File (IHDR & Chunk ("IDAT", Z)),
                       "corrupt compressed image data", "Adler-32 mismatch");
         Z := Stored_Zlib (Filtered (4));
         Z (1) := 16#77#;
         Expect_Error (PNG_File (IHDR & Chunk ("IDAT", Z)),
                       "corrupt compressed image data", "bad zlib header");
         Z := Stored_Zlib (Filtered (4));
         Expect_Error (PNG_File (IHDR & Chunk ("IDAT", Z (1 .. Z'Last - 4))),
                       "truncated", "zlib stream without its checksum");
         Expect_Error (PNG_File (IHDR & Chunk ("IDAT", Z (1 .. 12))),
                       "the compressed image data is truncated",
                       "zlib stream cut short");
      end;
      Expect_Error
        (Simple (3, 1, 8, 3, [0, 0, 1, 2],
                 Chunk ("PLTE", [1, 2, 3, 4, 5, 6])),
         "palette index 2 is out of range (the palette has 2 entries)",
         "palette index 2 of 0 .. 1");
      Expect_Error
        (Simple (3, 1, 4, 3, [0, 16#01#, 16#F0#],
                 Chunk ("PLTE", [1, 2, 3, 4, 5, 6])),
         "palette index 15 is out of range", "4-bit palette index 15");
   end Test_Bad_Data;

   --  Recompute the CRC of every chunk whose bounds are in the file, so
   --  that mutations reach past the CRC check.
   procedure Fix_CRCs (Data : in out Byte_Array) is
      P      : Offset := Data'First + 8;
      Length : Unsigned_32;
   begin
      while P + 11 <= Data'Last loop
         Length := Shift_Left (Unsigned_32 (Data (P)), 24)
           or Shift_Left (Unsigned_32 (Data (P + 1)), 16)
           or Shift_Left (Unsigned_32 (Data (P + 2)), 8)
           or Unsigned_32 (Data (P + 3));
         exit when Length > Unsigned_32 (Data'Last - P - 11);
         Data (P + 8 + Offset (Length) .. P + 11 + Offset (Length)) :=
           BE32 (CRC32 (Data (P + 4 .. P + 7 + Offset (Length))));
         P := P + 12 + Offset (Length);
      end loop;
   end Fix_CRCs;

   procedure Try_Decode (Data : Byte_Array; What : String) is
   begin
      declare
         R : constant Byte_Raster := Decode (Data, "fuzz.png");
      begin
         Assert (R.Width > 0 and then R.Height > 0,
                 What & ": decoded an empty picture");
      end;
   exception
      when Format_Error =>
         null;
      when E : others =>
         Assert (False, What & ": " & Ada.Exceptions.Exception_Information
                                        (E));
   end Try_Decode;
   --  Decoding Data must succeed or raise Format_Error, nothing else.

   procedure Test_Fuzz (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (99);
      Interesting : constant Byte_Array (1 .. 11) :=
        [0, 1, 2, 3, 4, 6, 8, 16, 127, 128, 255];
      Seeds  : constant array (1 .. 6) of Bytes_Access :=
        [new Byte_Array'(Encode (Random_Raster (Source, 9, 7, 3, True))),
         new Byte_Array'(Encode (Random_Raster (Source, 4, 4, 2, False))),
         new Byte_Array'(Simple (3, 2, 8, 2, Filtered (4))),
         new Byte_Array'(Simple (5, 1, 2, 3, [0, 16#19#, 0],
                                 Chunk ("PLTE", [1, 2, 3, 4, 5, 6, 7, 8, 9])
                                 & Chunk ("tRNS", [0, 9]))),
         new Byte_Array'(Simple (9, 9, 8, 0,
                                 Interlaced_Raw (9, 9, 8, [1 .. 81 => 5]),
                                 Interlace => 1)),
         new Byte_Array'(Simple (1, 2, 16, 4, [0, 1, 2, 3, 4,
                                               1, 5, 6, 7, 8]))];
   begin
      --  Random mutations of valid files, with the CRCs mostly fixed up.
      for Iteration in 1 .. 4_000 loop
         declare
            Seed : constant Byte_Array :=
              Seeds (1 + Random_Below (Source, Seeds'Length)).all;
            Data : Byte_Array := Seed;
            Last : Offset := Data'Last;
         begin
            for K in 1 .. 1 + Random_Below (Source, 4) loop
               case Random_Below (Source, 4) is
                  when 0 =>
                     --  Any byte after the signature.
                     Data (9 + Offset (Random_Below (Source,
                                                     Data'Length - 8))) :=
                       Stream_Element (Random_Below (Source, 256));
                  when 1 =>
                     --  An IHDR field: size, depth, color type, interlace.
                     Data (17 + Offset (Random_Below (Source, 13))) :=
                       Interesting (1 + Offset (Random_Below
                                                  (Source,
                                                   Interesting'Length)));
                  when 2 =>
                     --  A bit of the image data region.
                     declare
                        I : constant Offset :=
                          Offset'Min (Data'Last,
                                      34 + Offset (Random_Below (Source, 40)));
                     begin
                        Data (I) :=
                          Data (I) xor Stream_Element
                                         (2 ** Random_Below (Source, 8));
                     end;
                  when others =>
                     Last := 1 + Offset (Random_Below (Source,
                                                       Natural (Last)));
               end case;
            end loop;
            if Random_Below (Source, 10) > 1 then
               Fix_CRCs (Data (1 .. Last));
            end if;
            Try_Decode (Data (1 .. Last), "mutation" & Iteration'Image);
         end;
      end loop;

      --  Random headers over hand-made image data of random length with
      --  random filter bytes: the zlib stream and CRCs are valid, so every
      --  check of the decoder's core is reached.
      for Iteration in 1 .. 3_000 loop
         declare
            Combos : constant array (1 .. 13, 1 .. 2) of Stream_Element :=
              [[0, 1], [0, 2], [0, 4], [0, 8], [0, 16], [2, 8], [2, 16],
               [3, 1], [3, 2], [3, 4], [3, 8], [4, 8], [6, 16]];
            K      : constant Positive := 1 + Random_Below (Source, 13);
            W      : constant Unsigned_32 :=
              Unsigned_32 (1 + Random_Below (Source, 12));
            H      : constant Unsigned_32 :=
              Unsigned_32 (1 + Random_Below (Source, 12));
            Raw    : Byte_Array (1 .. Offset (Random_Below (Source, 200)));
            Colors : constant Natural := Random_Below (Source, 4) * 3;
         begin
            for B of Raw loop
               B := Stream_Element
                 (if Random_Below (Source, 8) = 0
                  then Random_Below (Source, 6)
                  else Random_Below (Source, 256));
            end loop;
            Try_Decode
              (PNG_File (Header (W, H, Combos (K, 2), Combos (K, 1),
                                 Interlace => Stream_Element
                                                (Random_Below (Source, 2)))
                         & (if Colors > 0
                            then Chunk ("PLTE", [1 .. Offset (Colors) => 7])
                            else Empty)
                         & Image_Data (Raw,
                                       1 + Random_Below (Source, 3))),
               "structured" & Iteration'Image);
         end;
      end loop;
   end Test_Fuzz;

   procedure Test_Write_Errors (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path    : constant String := Scratch ("no-such-folder/x.png");
      Raised  : Boolean := False;
      Empty_R : Byte_Raster;
   begin
      begin
         Write (Create (2, 2, 3), Path);
      exception
         when E : Output_Error =>
            Raised := Contains (Ada.Exceptions.Exception_Message (E), Path);
      end;
      Assert (Raised, "Write into a missing folder: Output_Error naming the"
              & " file expected");
      Assert (not Ada.Directories.Exists (Path), "a file was left behind");
      Raised := False;
      begin
         Write (Empty_R, Scratch ("empty.png"));
      exception
         when Output_Error =>
            Raised := True;
      end;
      Assert (Raised, "an empty raster must be refused with Output_Error");
   end Test_Write_Errors;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Filter_Types'Access,
                        "hand-filtered rows, filter types 0 .. 4");
      Register_Routine (T, Test_Color_Types'Access,
                        "color types 0, 2, 3, 4, 6 and tRNS");
      Register_Routine (T, Test_Bit_Depths'Access, "bit depths 1, 2, 4, 16");
      Register_Routine (T, Test_Interlaced'Access, "Adam7 interlacing");
      Register_Routine (T, Test_Chunk_Layout'Access,
                        "split IDAT, ancillary chunks");
      Register_Routine (T, Test_Round_Trip'Access,
                        "Encode then Decode, 1 .. 4 channels, every filter");
      Register_Routine (T, Test_Encoder_Output'Access,
                        "encoder output: header, chunks, CRCs");
      Register_Routine (T, Test_Independent_Decoder'Access,
                        "M-DART's files through png_check.py");
      Register_Routine (T, Test_Pngcheck'Access,
                        "M-DART's files through pngcheck");
      Register_Routine (T, Test_Truncated'Access, "truncated at every byte");
      Register_Routine (T, Test_Corrupt_Bytes'Access,
                        "flipped bytes: CRC mismatch");
      Register_Routine (T, Test_Bad_Signature'Access, "bad signatures");
      Register_Routine (T, Test_Bad_Structure'Access,
                        "missing, misplaced and unknown chunks");
      Register_Routine (T, Test_Bad_Header'Access, "bad IHDR values");
      Register_Routine (T, Test_Bad_Data'Access,
                        "bad filters, zlib data, sizes, palette indices");
      Register_Routine (T, Test_Fuzz'Access,
                        "7000 mutated files: only Format_Error");
      Register_Routine (T, Test_Write_Errors'Access,
                        "Write into a missing folder, an empty raster");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Images.PNG.Tests;
