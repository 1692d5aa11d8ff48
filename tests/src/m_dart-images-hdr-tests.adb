with Ada.Unchecked_Conversion;
with Interfaces;
with AUnit.Test_Cases;   use AUnit.Test_Cases;
with M_Dart.Colors;
with Image_Test_Support; use Image_Test_Support;
with Test_Support;       use Test_Support;

package body M_Dart.Images.HDR.Tests is

   use AUnit.Test_Cases.Registration;
   use Ada.Streams;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Images.HDR"));

   subtype Offset is Stream_Element_Offset;
   subtype F64 is M_Dart.StdTypes.LARGE_FLOAT;
   subtype RGB_Color is M_Dart.Colors.RGB_Color;

   LF : constant Character := ASCII.LF;

   function To_F64 is new Ada.Unchecked_Conversion (Interfaces.Unsigned_64,
                                                    F64);

   function Header (Resolution : String) return Byte_Array is
     (To_Bytes ("#?RADIANCE" & LF & "FORMAT=32-bit_rle_rgbe" & LF
                & "EXPOSURE=1.0" & LF & LF & Resolution & LF));
   --  A typical header and the given resolution line.

   procedure Assert_Color
     (Actual, Expected : RGB_Color; Tolerance : F64; What : String) is
   begin
      Assert (M_Dart.Colors.Nearly_Equal (Actual, Expected, Tolerance),
              What & ": got " & M_Dart.Colors.Image (Actual) & ", expected "
              & M_Dart.Colors.Image (Expected) & " (tolerance"
              & Tolerance'Image & ")");
   end Assert_Color;

   procedure Expect_Error is new Expect_Format_Error
     (Image, Decode, File_Name => "test.hdr");
   --  Decoding Data must raise Format_Error naming the file and a byte
   --  offset, its message holding Words.

   -----------
   -- Tests --
   -----------

   --  The file of a 1 × 1 image (flat: W < 8) ends with its RGBE pixel.
   function Pixel_Bytes (C : RGB_Color) return Byte_Array is
      Img  : Image := Create (1, 1);
   begin
      Img.Set (0, 0, C);
      declare
         Data : constant Byte_Array := Encode (Img);
      begin
         return Bytes (Data (Data'Last - 3 .. Data'Last));
      end;
   end Pixel_Bytes;

   procedure Test_RGBE_Values (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      NaN : constant F64 := To_F64 (16#7FF8_0000_0000_0000#);
   begin
      --  1.0 = 0.5 · 2^1: the exponent byte is 1 + 128, the mantissas
      --  c · 2^(8 − 1).
      Assert (Pixel_Bytes ((1.0, 0.5, 0.25)) = Bytes ([128, 64, 32, 129]),
              "(1, 0.5, 0.25)");
      --  3.0 = 0.75 · 2^2: mantissas c · 64.
      Assert (Pixel_Bytes ((3.0, 0.0, 1.0)) = Bytes ([192, 0, 64, 130]),
              "(3, 0, 1)");
      --  Negative and NaN components become 0.
      Assert (Pixel_Bytes ((-1.0, 2.0, NaN)) = Bytes ([0, 128, 0, 130]),
              "(-1, 2, NaN)");
      Assert (Pixel_Bytes ((0.0, 0.0, 0.0)) = Bytes ([0, 0, 0, 0]), "black");
      Assert (Pixel_Bytes ((1.0E-33, 0.0, 5.0E-33)) = Bytes ([0, 0, 0, 0]),
              "at most 1e-32 is black");
      --  255.75 = 0.999 · 2^8 would round to mantissa 256: the exponent
      --  goes up one, 255.75 / 2 rounds to 128.
      Assert (Pixel_Bytes ((255.75, 1.0, 0.0)) = Bytes ([128, 1, 0, 137]),
              "(255.75, 1, 0): mantissa rounding up to 256");
      --  Mantissas round to nearest: 1.0 and 0.3 · 256/2 = 38.4 → 38.
      Assert (Pixel_Bytes ((0.3, 1.0, 0.0)) = Bytes ([38, 128, 0, 129]),
              "(0.3, 1, 0)");
   end Test_RGBE_Values;

   procedure Test_Hand_Written (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      --  Flat pixels: (m · 2^(e − 136)).
      declare
         Img : constant Image :=
           Decode (Header ("-Y 1 +X 2")
                   & Bytes ([128, 64, 32, 129,  0, 0, 0, 0]), "flat");
      begin
         Assert (Img.Width = 2 and then Img.Height = 1, "flat: size");
         Assert_Color (Img.Get (0, 0), (1.0, 0.5, 0.25), 0.0, "flat pixel 0");
         Assert_Color (Img.Get (1, 0), (0.0, 0.0, 0.0), 0.0, "flat pixel 1");
      end;

      --  New-style runs, 8 wide: R a run of 8 × 128; G 8 literals
      --  0, 16, .., 112; B a run of 2 × 5 then 6 literals 1 .. 6; E a run of
      --  8 × 129 (scale 2^-7).
      declare
         Img : constant Image :=
           Decode (Header ("-Y 1 +X 8")
                   & Bytes ([2, 2, 0, 8,
                             136, 128,
                             8, 0, 16, 32, 48, 64, 80, 96, 112,
                             130, 5,  6, 1, 2, 3, 4, 5, 6,
                             136, 129]), "rle");
      begin
         for X in 0 .. 7 loop
            Assert_Color (Img.Get (X, 0),
                          (1.0, F64 (X) / 8.0,
                           (if X < 2 then 5.0 else F64 (X - 1)) / 128.0),
                          0.0, "new-style RLE pixel" & X'Image);
         end loop;
      end;

      --  Old-style runs: (1, 1, 1, n) repeats the previous pixel n times;
      --  a second code just after counts in units of 256.
      declare
         Img : constant Image :=
           Decode (Header ("-Y 2 +X 260")
                   & Bytes ([64, 0, 0, 128,  1, 1, 1, 3,  1, 1, 1, 1,
                             0, 64, 0, 128,  1, 1, 1, 3,  1, 1, 1, 1]),
                   "old");
      begin
         for X in 0 .. 259 loop
            Assert_Color (Img.Get (X, 0), (0.25, 0.0, 0.0), 0.0,
                          "old-style RLE row 0, pixel" & X'Image);
            Assert_Color (Img.Get (X, 1), (0.0, 0.25, 0.0), 0.0,
                          "old-style RLE row 1, pixel" & X'Image);
         end loop;
      end;

      --  A repeat code copies the pixel just before it, not the first.
      declare
         Img : constant Image :=
           Decode (Header ("-Y 1 +X 4")
                   & Bytes ([128, 0, 0, 129,  0, 128, 0, 129,  1, 1, 1, 2]),
                   "old2");
      begin
         Assert_Color (Img.Get (0, 0), (1.0, 0.0, 0.0), 0.0, "old 2, pixel 0");
         for X in 1 .. 3 loop
            Assert_Color (Img.Get (X, 0), (0.0, 1.0, 0.0), 0.0,
                          "old-style RLE after two pixels, pixel" & X'Image);
         end loop;
      end;

      --  +Y: the first scanline is the bottom row; -X: right to left.
      declare
         Img : constant Image :=
           Decode (Header ("+Y 2 -X 2")
                   & Bytes ([128, 0, 0, 129,  0, 128, 0, 129,
                             0, 0, 128, 129,  64, 64, 64, 129]), "flip");
      begin
         Assert_Color (Img.Get (1, 1), (1.0, 0.0, 0.0), 0.0, "+Y -X: 1st");
         Assert_Color (Img.Get (0, 1), (0.0, 1.0, 0.0), 0.0, "+Y -X: 2nd");
         Assert_Color (Img.Get (1, 0), (0.0, 0.0, 1.0), 0.0, "+Y -X: 3rd");
         Assert_Color (Img.Get (0, 0), (0.5, 0.5, 0.5), 0.0, "+Y -X: 4th");
      end;

      --  "#?RGBE", CR LF line ends, no FORMAT line.
      declare
         Img : constant Image :=
           Decode (To_Bytes ("#?RGBE" & ASCII.CR & LF & "GAMMA=1" & ASCII.CR
                             & LF & ASCII.CR & LF & "-Y 1 +X 1" & ASCII.CR
                             & LF)
                   & Bytes ([128, 128, 128, 130]), "crlf");
      begin
         Assert_Color (Img.Get (0, 0), (2.0, 2.0, 2.0), 0.0, "CR LF");
      end;
   end Test_Hand_Written;

   procedure Test_Round_Trip (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (271828);
      Widths : constant array (1 .. 5) of Positive := [1, 7, 8, 61, 33_000];
   begin
      for W of Widths loop
         declare
            H    : constant Positive := (if W > 1000 then 1 else 5);
            Img  : Image := Create (W, H);
            Path : constant String := Scratch ("hdr-round-trip.hdr");
            C    : RGB_Color;
            E, U : F64;
         begin
            for Y in 0 .. H - 1 loop
               for X in 0 .. W - 1 loop
                  --  A magnitude from 2^-20 to 2^20, components of it with
                  --  runs of equal pixels now and then.
                  if X > 0 and then X mod 5 in 1 .. 3 then
                     C := Img.Get (X - 1, Y);
                  else
                     Uniform (Source, -20.0, 20.0, E);
                     Uniform (Source, 0.0, 1.0, U);
                     C.R := F64'Scaling (U, Integer (E));
                     Uniform (Source, 0.0, 1.0, U);
                     C.G := F64'Scaling (U, Integer (E));
                     Uniform (Source, 0.0, 1.0, U);
                     C.B := F64'Scaling (U, Integer (E));
                  end if;
                  Img.Set (X, Y, C);
               end loop;
            end loop;
            Write (Img, Path);
            declare
               Back : constant Image := Read (Path);
            begin
               Assert (Back.Width = W and then Back.Height = H,
                       "size, width" & W'Image);
               for Y in 0 .. H - 1 loop
                  for X in 0 .. W - 1 loop
                     --  Half a mantissa step of the largest component.
                     Assert_Color
                       (Back.Get (X, Y), Img.Get (X, Y),
                        M_Dart.Colors.Max_Component (Img.Get (X, Y)) / 255.0,
                        "width" & W'Image & ", pixel" & X'Image & Y'Image);
                  end loop;
               end loop;
            end;
         end;
      end loop;
   end Test_Round_Trip;

   procedure Test_Runs_Compress (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Img  : constant Image := Create (100, 10, (0.5, 0.25, 2.0));
      Data : constant Byte_Array := Encode (Img);
   begin
      --  Each scanline: 4 bytes of start, then a run of 100 per component
      --  (2 bytes each): 12 bytes; flat it would be 400.
      Assert (Data'Length < 100 + 10 * 12 + 1,
              "a uniform image should be run-length encoded:"
              & Data'Length'Image & " bytes");
      Assert_Color (Decode (Data, "u").Get (99, 9), (0.5, 0.25, 2.0), 0.0,
                    "uniform image");
   end Test_Runs_Compress;

   procedure Test_Bad_Files (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Good : constant Byte_Array :=
        Header ("-Y 1 +X 8")
        & Bytes ([2, 2, 0, 8,  136, 128,  136, 64,  132, 1, 4, 1, 2, 3, 4,
                  136, 129]);
   begin
      Expect_Error (To_Bytes ("P6 1 1 255" & LF), "not a Radiance HDR file",
                    "P6");
      Expect_Error (To_Bytes ("#?RADIANCE" & LF & "FORMAT=32-bit_rle_xyze"
                              & LF & LF & "-Y 1 +X 1" & LF)
                    & Bytes ([1, 2, 3, 4]),
                    "unsupported FORMAT=32-bit_rle_xyze", "XYZE");
      Expect_Error (To_Bytes ("#?RADIANCE" & LF & "FORMAT=32-bit_rle_rgbe"),
                    "header is truncated", "no end of header");
      Expect_Error (Header ("-Y 1 +X") & Bytes ([1, 2, 3, 4]),
                    "bad resolution line ""-Y 1 +X"": expected a number",
                    "no width");
      Expect_Error (Header ("+X 2 -Y 1") & Bytes ([1 .. 8 => 0]),
                    "column-major orientations are not supported", "+X first");
      Expect_Error (Header ("-Y 1 +X 1 2") & Bytes ([1, 2, 3, 4]),
                    "unexpected text after the width", "junk after width");
      Expect_Error (Header ("-Y 0 +X 1"), "zero image size", "height 0");
      Expect_Error (Header ("-Y 100000 +X 100000") & Bytes ([1, 2, 3, 4]),
                    "too large", "10^10 pixels");
      Expect_Error (Header ("-Y 4000 +X 4000") & Bytes ([1, 2, 3, 4]),
                    "4 bytes cannot hold a 4000 x 4000 image",
                    "16M pixels from 4 bytes");
      Expect_Error (Header ("-Y 1 +X 8") & Bytes ([2, 2, 0, 9]),
                    "scanline 0 says its width is 9", "width 9 in scanline");
      Expect_Error (Header ("-Y 1 +X 8") & Bytes ([2, 2, 0, 8,  137, 1]),
                    "a run goes past the end of the scanline", "run of 9");
      Expect_Error (Header ("-Y 1 +X 8") & Bytes ([2, 2, 0, 8,  9, 1]),
                    "literal bytes go past the end", "9 literals");
      Expect_Error (Header ("-Y 1 +X 8") & Bytes ([2, 2, 0, 8,  128, 1]),
                    "a run of length 0", "run of 0");
      Expect_Error (Header ("-Y 1 +X 8") & Bytes ([2, 2, 0, 8,  0, 1]),
                    "a run of length 0", "0 literals");
      Expect_Error (Header ("-Y 1 +X 2") & Bytes ([1, 1, 1, 5,  0, 0, 0, 0]),
                    "a repeat code before any pixel", "old-style run first");
      Expect_Error (Header ("-Y 1 +X 3")
                    & Bytes ([9, 9, 9, 9,  1, 1, 1, 3]),
                    "a run goes past the end", "old-style run of 3 after 1");
      for Cut in Offset range 2 .. Good'Length - 1 loop
         Expect_Error (Good (1 .. Cut), "truncated",
                       "cut at byte" & Cut'Image);
      end loop;
   end Test_Bad_Files;

   procedure Check_Mutation is
     new Expect_Decoded_Or_Refused (Image, Decode);

   procedure Test_Fuzz (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (161803);
      type Bytes_Access is access constant Byte_Array;
      Seeds  : constant array (1 .. 3) of Bytes_Access :=
        [new Byte_Array'(Header ("-Y 2 +X 8")
                         & Bytes ([2, 2, 0, 8,  136, 128,  136, 64,  132, 1,
                                   4, 1, 2, 3, 4,  136, 129,
                                   2, 2, 0, 8,  136, 128,  136, 64,  132, 1,
                                   4, 1, 2, 3, 4,  136, 129])),
         new Byte_Array'(Header ("+Y 1 -X 3")
                         & Bytes ([1, 2, 3, 130,  1, 1, 1, 2])),
         new Byte_Array'(Header ("-Y 1 +X 9")
                         & Bytes ([9, 9, 9, 128,  1, 1, 1, 4,
                                   3, 3, 3, 128,  1, 1, 1, 3]))];
      Interesting : constant Byte_Array (1 .. 12) :=
        [0, 1, 2, 3, 8, 9, 10, 35, 63, 127, 128, 255];
      U : F64;

      function Below (N : Positive) return Natural is
      begin
         Uniform (Source, 0.0, F64 (N), U);
         return Natural'Min (N - 1, Natural (F64'Floor (U)));
      end Below;
   begin
      for Iteration in 1 .. 4_000 loop
         declare
            Data : Byte_Array := Seeds (1 + Below (Seeds'Length)).all;
            Last : Offset := Data'Last;
            I    : Offset;
         begin
            for K in 1 .. 1 + Below (3) loop
               I := 1 + Offset (Below (Data'Length));
               case Below (3) is
                  when 0 =>
                     Data (I) := Interesting (1 + Offset (Below (12)));
                  when 1 =>
                     Data (I) := Stream_Element (Below (256));
                  when others =>
                     Last := I;
               end case;
            end loop;
            Check_Mutation (Data (1 .. Last), Iteration);
         end;
      end loop;
   end Test_Fuzz;

   procedure Test_Write_Errors (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Raised : Boolean := False;
   begin
      begin
         Write (Create (1, 1), Scratch ("no-such-folder/x.hdr"));
      exception
         when Output_Error =>
            Raised := True;
      end;
      Assert (Raised, "Write into a missing folder: Output_Error expected");
   end Test_Write_Errors;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_RGBE_Values'Access,
                        "RGBE conversion against worked values");
      Register_Routine (T, Test_Hand_Written'Access,
                        "hand-written flat, new- and old-style RLE files");
      Register_Routine (T, Test_Round_Trip'Access,
                        "Write then Read within the RGBE precision");
      Register_Routine (T, Test_Runs_Compress'Access,
                        "a uniform image is run-length encoded");
      Register_Routine (T, Test_Bad_Files'Access,
                        "malformed headers, scanlines, truncation");
      Register_Routine (T, Test_Fuzz'Access,
                        "4000 mutated files: only Format_Error");
      Register_Routine (T, Test_Write_Errors'Access,
                        "Write into a missing folder");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Images.HDR.Tests;
