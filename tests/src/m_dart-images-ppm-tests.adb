with Interfaces;         use Interfaces;
with AUnit.Test_Cases;   use AUnit.Test_Cases;
with Image_Test_Support; use Image_Test_Support;
with Test_Support;       use Test_Support;

package body M_Dart.Images.PPM.Tests is

   use AUnit.Test_Cases.Registration;
   use Ada.Streams;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Images.PPM"));

   subtype Offset is Stream_Element_Offset;

   LF : constant Character := ASCII.LF;

   procedure Expect_Error is new Expect_Format_Error
     (Byte_Raster, Decode, File_Name => "test.ppm");
   --  Decoding Data must raise Format_Error naming the file and a byte
   --  offset, its message holding Words.

   -----------
   -- Tests --
   -----------

   procedure Test_Hand_Written (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Assert_Pixels
        (Decode (To_Bytes ("P6" & LF & "# made by hand" & LF & "3 1" & LF
                           & "# maxval next" & LF & "255" & LF)
                 & Bytes ([1, 2, 3, 4, 5, 6, 255, 0, 128]), "a.ppm"),
         3, 1, 3, [1, 2, 3, 4, 5, 6, 255, 0, 128], "P6 with comments");
      --  maxval 15: v · 255 / 15 = 17 v.
      Assert_Pixels
        (Decode (To_Bytes ("P5 2 2 15" & LF) & Bytes ([0, 15, 7, 8]), "b"),
         2, 2, 1, [0, 255, 119, 136], "P5, maxval 15");
      Assert_Pixels
        (Decode (To_Bytes ("P3" & LF & "2 1" & LF & "255" & LF
                           & "255 0 0 # red" & LF & "  0 0 255" & LF), "c"),
         2, 1, 3, [255, 0, 0, 0, 0, 255], "P3");
      --  maxval 100: 50 → (50 · 255 + 50) / 100 = 128 (rounded).
      Assert_Pixels
        (Decode (To_Bytes ("P2 3 1 100" & LF & "0 50" & ASCII.HT & "100"),
                 "d"),
         3, 1, 1, [0, 128, 255], "P2, maxval 100, no final newline");
      --  Two bytes a sample, most significant first: FFFF, 8000 → 128
      --  (32768 · 255 / 65535 = 127.5 rounds up), 0000.
      Assert_Pixels
        (Decode (To_Bytes ("P6 1 1 65535" & LF)
                 & Bytes ([16#FF#, 16#FF#, 16#80#, 16#00#, 0, 0]), "e"),
         1, 1, 3, [255, 128, 0], "P6, 16 bits");
      Assert_Pixels
        (Decode (To_Bytes ("P5 2 1 1000" & LF)
                 & Bytes ([16#03#, 16#E8#, 16#01#, 16#F4#]), "f"),
         2, 1, 1, [255, 128], "P5, maxval 1000 (16 bits)");
      --  Bitmaps: 1 is black.  P1 digits need no space between them.
      Assert_Pixels
        (Decode (To_Bytes ("P1" & LF & "# bits" & LF & "3 2" & LF & "1 0 1"
                           & LF & "010" & LF), "g"),
         3, 2, 1, [0, 255, 0, 255, 0, 255], "P1");
      --  P4: 10 pixels a row, padded to 2 bytes: 10101010 11000000 and
      --  00000000 01000000.
      Assert_Pixels
        (Decode (To_Bytes ("P4" & LF & "10 2" & LF)
                 & Bytes ([16#AA#, 16#C0#, 0, 16#40#]), "h"),
         10, 2, 1,
         [0, 255, 0, 255, 0, 255, 0, 255, 0, 0,
          255, 255, 255, 255, 255, 255, 255, 255, 255, 0], "P4");
      --  Data after the raster (the next image of a stream) is ignored.
      Assert_Pixels
        (Decode (To_Bytes ("P5 1 1 255" & LF) & Bytes ([9, 1, 2, 3]), "i"),
         1, 1, 1, [9], "P5 and more bytes");
   end Test_Hand_Written;

   procedure Test_Encode_Bytes (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      RGBA : Byte_Raster := Create (2, 1, 4);
      GA   : Byte_Raster := Create (2, 1, 2);
   begin
      for K in 1 .. 4 loop
         RGBA.Set_Sample (0, 0, K, Byte (K));
         RGBA.Set_Sample (1, 0, K, Byte (10 * K));
      end loop;
      GA.Set_Sample (0, 0, 1, 7);
      GA.Set_Sample (0, 0, 2, 99);
      GA.Set_Sample (1, 0, 1, 200);
      Assert (Encode (RGBA) = To_Bytes ("P6" & LF & "2 1" & LF & "255" & LF)
                              & Bytes ([1, 2, 3, 10, 20, 30]),
              "RGBA: P6, alpha dropped");
      Assert (Encode (GA) = To_Bytes ("P5" & LF & "2 1" & LF & "255" & LF)
                            & Bytes ([7, 200]),
              "gray + alpha: P5, alpha dropped");
      Assert (Encode (GA, Keep_Gray => False)
              = To_Bytes ("P6" & LF & "2 1" & LF & "255" & LF)
                & Bytes ([7, 7, 7, 200, 200, 200]),
              "gray + alpha as P6: gray copied to R, G, B");
   end Test_Encode_Bytes;

   procedure Test_Round_Trip (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (606);
   begin
      for C in Channel_Count loop
         declare
            R    : Byte_Raster := Create (13, 7, C);
            Path : constant String :=
              Scratch ("ppm-round-trip" & C'Image (2 .. 2) & ".ppm");
         begin
            for Y in 0 .. 6 loop
               for X in 0 .. 12 loop
                  for K in 1 .. C loop
                     R.Set_Sample (X, Y, K,
                                   Byte (Random_Below (Source, 256)));
                  end loop;
               end loop;
            end loop;
            Write (R, Path);
            declare
               Back : constant Byte_Raster := Read (Path);
               Kept : constant Channel_Count := (if C <= 2 then 1 else 3);
            begin
               Assert (Back.Width = 13 and then Back.Height = 7
                       and then Back.Channels = Kept,
                       "round trip of" & C'Image & " channels: shape");
               for Y in 0 .. 6 loop
                  for X in 0 .. 12 loop
                     for K in 1 .. Kept loop
                        Assert (Back.Sample (X, Y, K) = R.Sample (X, Y, K),
                                "round trip of" & C'Image & " channels:"
                                & " pixel" & X'Image & Y'Image);
                     end loop;
                  end loop;
               end loop;
            end;
         end;
      end loop;
   end Test_Round_Trip;

   procedure Test_Bad_Headers (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Pixels : constant Byte_Array := Bytes ([1 .. 12 => 5]);
   begin
      Expect_Error (To_Bytes ("GIF89a"), "not a Netpbm file", "GIF");
      Expect_Error (To_Bytes ("P7 2 2 255" & LF) & Pixels,
                    "not a Netpbm file", "P7");
      Expect_Error (To_Bytes ("P"), "not a Netpbm file", "P alone");
      Expect_Error (To_Bytes ("P6"), "ends before the width (truncated)",
                    "P6 alone");
      Expect_Error (To_Bytes ("P6 x 2 255" & LF) & Pixels,
                    "expected the width (a decimal number), found 'x'",
                    "letter for width");
      Expect_Error (To_Bytes ("P6 -2 2 255" & LF) & Pixels,
                    "expected the width", "negative width");
      Expect_Error (To_Bytes ("P62 2 255" & LF) & Pixels,
                    "expected whitespace before the width", "P62");
      Expect_Error (To_Bytes ("P6 2 2 0" & LF) & Pixels, "maxval 0",
                    "maxval 0");
      Expect_Error (To_Bytes ("P6 2 2 65536" & LF) & Pixels,
                    "the maxval is over 65535", "maxval 65536");
      Expect_Error (To_Bytes ("P6 0 2 255" & LF) & Pixels,
                    "zero image size", "width 0");
      Expect_Error (To_Bytes ("P6 99999 99999 255" & LF) & Pixels,
                    "too large", "10^10 pixels");
      Expect_Error (To_Bytes ("P6 2 2 99999999999999999999" & LF),
                    "the maxval is over", "a 20-digit maxval");
      Expect_Error (To_Bytes ("P6 2 2 255"), "ends after the header",
                    "no byte after maxval");
      Expect_Error (To_Bytes ("P6 2 2 255x") & Pixels,
                    "expected one whitespace character after the header",
                    "no whitespace after maxval");
      Expect_Error (To_Bytes ("P6 # comment without end"),
                    "ends before the width", "endless comment");
      Expect_Error (To_Bytes ("P2 2 1 10 5 11"),
                    "sample 11 is over the maxval 10", "P2 sample > maxval");
      Expect_Error (To_Bytes ("P5 2 1 10" & LF) & Bytes ([5, 11]),
                    "sample 11 is over the maxval 10", "P5 sample > maxval");
      Expect_Error (To_Bytes ("P3 1 1 255 1 2 x"),
                    "expected the sample 2 (a decimal number), found 'x'",
                    "P3 letter");
      Expect_Error (To_Bytes ("P1 2 1 1 2"),
                    "expected a pixel (0 or 1), found '2'", "P1 digit 2");
   end Test_Bad_Headers;

   procedure Test_Truncated (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      type Bytes_Access is access constant Byte_Array;
      Files : constant array (1 .. 4) of Bytes_Access :=
        [new Byte_Array'(To_Bytes ("P6" & LF & "# c" & LF & "2 2" & LF
                                   & "255" & LF)
                         & Bytes ([1 .. 12 => 200])),
         new Byte_Array'(To_Bytes ("P5 3 1 65535" & LF)
                         & Bytes ([1 .. 6 => 1])),
         new Byte_Array'(To_Bytes ("P3 2 1 255 1 2 3 4 5 6")),
         new Byte_Array'(To_Bytes ("P4 9 2" & LF) & Bytes ([1, 2, 3, 4]))];
   begin
      for F of Files loop
         for Cut in Offset range 2 .. F'Length - 1 loop
            declare
               Part : constant Byte_Array (1 .. Cut) := F (1 .. Cut);
               Text : String (1 .. Natural (Cut));
            begin
               for I in Text'Range loop
                  Text (I) := Character'Val (Part (Offset (I)));
               end loop;
               Expect_Error (Part, "truncated",
                             "cut at byte" & Cut'Image & " of "
                             & Text (1 .. 2));
            end;
         end loop;
      end loop;
      Expect_Error (To_Bytes ("P6 2 2 255" & LF) & Bytes ([1 .. 11 => 0]),
                    "the pixel data is truncated: a 2 x 2 image needs 12"
                    & " bytes, the file has 11 after the header",
                    "one byte short");
   end Test_Truncated;

   procedure Check_Mutation is
     new Expect_Decoded_Or_Refused (Byte_Raster, Decode);

   procedure Test_Fuzz (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (1234);
      type Bytes_Access is access constant Byte_Array;
      Seeds  : constant array (1 .. 6) of Bytes_Access :=
        [new Byte_Array'(To_Bytes ("P6 2 2 255" & LF)
                         & Bytes ([1 .. 12 => 9])),
         new Byte_Array'(To_Bytes ("P5 3 1 300" & LF)
                         & Bytes ([0, 1, 0, 2, 1, 44])),
         new Byte_Array'(To_Bytes ("P3 # x" & LF & "1 2 9 1 2 3 4 5 6")),
         new Byte_Array'(To_Bytes ("P2 2 2 7 1 2 3 4" & LF)),
         new Byte_Array'(To_Bytes ("P1 3 1 101")),
         new Byte_Array'(To_Bytes ("P4 3 3" & LF) & Bytes ([1, 2, 3]))];
      Alphabet : constant String := "0123456789 #P" & LF & "x-9";
   begin
      for Iteration in 1 .. 5_000 loop
         declare
            Seed : constant Byte_Array :=
              Seeds (1 + Random_Below (Source, Seeds'Length)).all;
            Data : Byte_Array := Seed;
            Last : Offset := Data'Last;
            I    : Offset;
         begin
            for K in 1 .. 1 + Random_Below (Source, 3) loop
               I := 1 + Offset (Random_Below (Source, Data'Length));
               case Random_Below (Source, 3) is
                  when 0 =>
                     Data (I) := Character'Pos
                       (Alphabet (1 + Random_Below (Source, Alphabet'Length)));
                  when 1 =>
                     Data (I) := Stream_Element (Random_Below (Source, 256));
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
         Write (Create (1, 1, 3), Scratch ("no-such-folder/x.ppm"));
      exception
         when Output_Error =>
            Raised := True;
      end;
      Assert (Raised, "Write into a missing folder: Output_Error expected");
   end Test_Write_Errors;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Hand_Written'Access,
                        "hand-written P1 .. P6, maxvals, comments");
      Register_Routine (T, Test_Encode_Bytes'Access,
                        "encoder output, byte for byte");
      Register_Routine (T, Test_Round_Trip'Access,
                        "Write then Read, 1 .. 4 channels");
      Register_Routine (T, Test_Bad_Headers'Access, "malformed headers");
      Register_Routine (T, Test_Truncated'Access,
                        "truncated at every byte");
      Register_Routine (T, Test_Fuzz'Access,
                        "5000 mutated files: only Format_Error");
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

end M_Dart.Images.PPM.Tests;
