with Ada.Unchecked_Conversion;
with Interfaces;         use Interfaces;
with AUnit.Test_Cases;   use AUnit.Test_Cases;
with M_Dart.Colors;
with Image_Test_Support; use Image_Test_Support;
with Test_Support;       use Test_Support;

package body M_Dart.Images.PFM.Tests is

   use AUnit.Test_Cases.Registration;
   use Ada.Streams;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Images.PFM"));

   subtype Offset is Stream_Element_Offset;
   subtype F32 is M_Dart.StdTypes.SMALL_FLOAT;
   subtype F64 is M_Dart.StdTypes.LARGE_FLOAT;

   LF : constant Character := ASCII.LF;

   function Bits_Of is new Ada.Unchecked_Conversion (F32, Unsigned_32);
   function Float_Of is new Ada.Unchecked_Conversion (Unsigned_32, F32);

   function Stored (C : M_Dart.Colors.RGB_Color) return M_Dart.Colors.RGB_Color
   is
     (F64 (F32 (C.R)), F64 (F32 (C.G)), F64 (F32 (C.B)));
   --  C as an Image stores it.

   procedure Assert_Bits (Actual, Expected : F64; What : String) is
   begin
      Assert (Bits_Of (F32 (Actual)) = Bits_Of (F32 (Expected)),
              What & ": got" & F32'Image (F32 (Actual)) & ", expected"
              & F32'Image (F32 (Expected)));
   end Assert_Bits;
   --  Actual and Expected are the same 32-bit float, bit for bit.

   procedure Assert_Pixel
     (Img : Image; X, Y : Natural; R, G, B : F64; What : String) is
   begin
      Assert_Bits (Img.Get (X, Y).R, R, What & ", red");
      Assert_Bits (Img.Get (X, Y).G, G, What & ", green");
      Assert_Bits (Img.Get (X, Y).B, B, What & ", blue");
   end Assert_Pixel;

   procedure Expect_Error is new Expect_Format_Error
     (Image, Decode, File_Name => "test.pfm");
   --  Decoding Data must raise Format_Error naming the file and a byte
   --  offset, its message holding Words.

   -----------
   -- Tests --
   -----------

   procedure Test_Hand_Written (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Inf : constant F32 := Float_Of (16#7F80_0000#);
      --  Little-endian: 1.0 = 3F800000, 0.5 = 3F000000, -2.0 = C0000000,
      --  the smallest subnormal 2^-149 = 00000001, +infinity 7F800000.
      Color : constant Byte_Array :=
        To_Bytes ("PF" & LF & "2 1" & LF & "-1.0" & LF)
        & Bytes ([0, 0, 16#80#, 16#3F#,  0, 0, 0, 16#3F#,  0, 0, 0, 16#C0#,
                  0, 0, 0, 0,  1, 0, 0, 0,  0, 0, 16#80#, 16#7F#]);
      --  Big-endian gray, two rows: the file's first row is the bottom.
      Gray  : constant Byte_Array :=
        To_Bytes ("Pf" & LF & "1 2" & LF & "1.0" & LF)
        & Bytes ([16#3F#, 16#80#, 0, 0,  16#40#, 0, 0, 0]);
   begin
      declare
         Img : constant Image := Decode (Color, "c.pfm");
      begin
         Assert (Img.Width = 2 and then Img.Height = 1, "PF size");
         Assert_Pixel (Img, 0, 0, 1.0, 0.5, -2.0, "PF pixel 0");
         Assert_Pixel (Img, 1, 0, 0.0, 2.0 ** (-149), F64 (Inf),
                       "PF pixel 1");
      end;
      declare
         Img : constant Image := Decode (Gray, "g.pfm");
      begin
         Assert (Img.Width = 1 and then Img.Height = 2, "Pf size");
         Assert_Pixel (Img, 0, 1, 1.0, 1.0, 1.0, "Pf bottom row");
         Assert_Pixel (Img, 0, 0, 2.0, 2.0, 2.0, "Pf top row");
      end;
      --  Other spellings of the header: blanks, a big-endian scale of 2.5
      --  (its magnitude is ignored), an exponent.
      Assert_Pixel
        (Decode (To_Bytes ("PF 1 1  +2.5e0" & LF)
                 & Bytes ([16#3F#, 16#80#, 0, 0,  16#40#, 0, 0, 0,
                           16#C0#, 0, 0, 0]), "s.pfm"),
         0, 0, 1.0, 2.0, -2.0, "PF, scale +2.5e0");
   end Test_Hand_Written;

   procedure Test_Encode_Layout (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Img : Image := Create (1, 2);
   begin
      Img.Set (0, 0, (1.0, 2.0, 3.0));
      Img.Set (0, 1, (4.0, 5.0, -0.5));
      --  Bottom row first, little-endian: 4.0 = 40800000, 5.0 = 40A00000,
      --  -0.5 = BF000000; then 1.0 = 3F800000, 2.0 = 40000000, 3.0 =
      --  40400000.
      Assert (Encode (Img)
              = To_Bytes ("PF" & LF & "1 2" & LF & "-1.0" & LF)
                & Bytes ([0, 0, 16#80#, 16#40#,  0, 0, 16#A0#, 16#40#,
                          0, 0, 0, 16#BF#,
                          0, 0, 16#80#, 16#3F#,  0, 0, 0, 16#40#,
                          0, 0, 16#40#, 16#40#]),
              "PF file of a 1 x 2 image, byte for byte");
   end Test_Encode_Layout;

   procedure Test_Round_Trip (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (8080);
      W      : constant := 19;
      H      : constant := 11;
      Img    : Image := Create (W, H);
      Path   : constant String := Scratch ("pfm-round-trip.pfm");
      NaN    : constant F32 := Float_Of (16#7FC0_0000#);

      function Any (Source : in out Random_Source) return F64 is
         U, E : F64;
      begin
         Uniform (Source, -1.0, 1.0, U);
         Uniform (Source, -40.0, 40.0, E);
         return U * 2.0 ** Integer (E);
      end Any;
      --  A value of any sign and a wide range of magnitudes.

      C : M_Dart.Colors.RGB_Color;
   begin
      for Y in 0 .. H - 1 loop
         for X in 0 .. W - 1 loop
            C.R := Any (Source);
            C.G := Any (Source);
            C.B := Any (Source);
            Img.Set (X, Y, C);
         end loop;
      end loop;
      Img.Set (0, 0, (F64 (F32'Last), F64 (-F32'Last), 2.0 ** (-140)));
      Img.Set (1, 0, (F64 (Float_Of (16#7F80_0000#)), 0.0, F64 (NaN)));
      Write (Img, Path);
      declare
         Back : constant Image := Read (Path);
      begin
         Assert (Back.Width = W and then Back.Height = H, "size");
         for Y in 0 .. H - 1 loop
            for X in 0 .. W - 1 loop
               if X = 1 and then Y = 0 then
                  Assert (Back.Get (X, Y).B /= Back.Get (X, Y).B,
                          "NaN stays NaN");
                  Assert_Bits (Back.Get (X, Y).R, Img.Get (X, Y).R,
                               "infinity");
               else
                  declare
                     E : constant M_Dart.Colors.RGB_Color :=
                       Stored (Img.Get (X, Y));
                  begin
                     Assert_Pixel (Back, X, Y, E.R, E.G, E.B,
                                   "pixel" & X'Image & Y'Image);
                  end;
               end if;
            end loop;
         end loop;
      end;
   end Test_Round_Trip;

   procedure Test_Bad_Files (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Good : constant Byte_Array :=
        To_Bytes ("PF" & LF & "2 2" & LF & "-1.0" & LF)
        & Bytes ([1 .. 48 => 16#3F#]);
   begin
      Expect_Error (To_Bytes ("P6 2 2 255" & LF), "not a PFM file", "P6");
      Expect_Error (To_Bytes ("pf 2 2 -1" & LF), "not a PFM file",
                    "lower-case pf");
      Expect_Error (To_Bytes ("PF"), "ends before the width (truncated)",
                    "PF alone");
      Expect_Error (To_Bytes ("PFx 2 2"), "expected whitespace before the"
                    & " width", "PFx");
      Expect_Error (To_Bytes ("PF 2 x -1" & LF), "expected the height",
                    "letter for height");
      Expect_Error (To_Bytes ("PF 2 2 abc" & LF), "bad scale factor",
                    "scale abc");
      Expect_Error (To_Bytes ("PF 2 2 1.0.0" & LF), "bad scale factor",
                    "scale 1.0.0");
      Expect_Error (To_Bytes ("PF 2 2 -0.0" & LF) & Bytes ([1 .. 48 => 0]),
                    "the scale factor is zero", "scale 0");
      Expect_Error (To_Bytes ("PF 0 2 -1" & LF), "zero image size", "W 0");
      Expect_Error (To_Bytes ("PF 100000 100000 -1" & LF), "too large",
                    "10^10 pixels");
      --  Too little data, whole message.
      Expect_Error (Good (1 .. Good'Last - 1),
                    "byte 12: the pixel data is truncated: a 2 x 2 color"
                    & " image needs 48 bytes, the file has 47 after the"
                    & " header", "one byte short");
      Expect_Error (To_Bytes ("Pf 2 2 -1" & LF) & Bytes ([1 .. 15 => 0]),
                    "gray image needs 16 bytes", "gray, one byte short");
      for Cut in Offset range 2 .. Good'Length - 1 loop
         Expect_Error (Good (1 .. Cut), "truncated",
                       "cut at byte" & Cut'Image);
      end loop;
   end Test_Bad_Files;

   procedure Check_Mutation is
     new Expect_Decoded_Or_Refused (Image, Decode);

   procedure Test_Fuzz (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (4711);
      Seed   : constant Byte_Array :=
        To_Bytes ("PF" & LF & "2 2" & LF & "-1.0" & LF)
        & Bytes ([1 .. 48 => 16#41#]);
      Alphabet : constant String := "0123456789 -+.eP" & LF & "fF";
      U : F64;
   begin
      for Iteration in 1 .. 3_000 loop
         declare
            Data : Byte_Array := Seed;
            Last : Offset := Data'Last;
            I    : Offset;
         begin
            for K in 1 .. 1 + Iteration mod 3 loop
               Uniform (Source, 1.0, 16.0, U);
               I := Offset (F64'Floor (U));
               Uniform (Source, 0.0, F64 (Alphabet'Length), U);
               Data (I) := Character'Pos
                 (Alphabet (1 + Natural (F64'Floor (U))));
            end loop;
            if Iteration mod 4 = 0 then
               Uniform (Source, 1.0, F64 (Last), U);
               Last := Offset (F64'Floor (U));
            end if;
            Check_Mutation (Data (1 .. Last), Iteration);
         end;
      end loop;
   end Test_Fuzz;

   procedure Test_Write_Errors (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Raised : Boolean := False;
   begin
      begin
         Write (Create (1, 1), Scratch ("no-such-folder/x.pfm"));
      exception
         when Output_Error =>
            Raised := True;
      end;
      Assert (Raised, "Write into a missing folder: Output_Error expected");
   end Test_Write_Errors;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Hand_Written'Access,
                        "hand-written PF and Pf, both byte orders");
      Register_Routine (T, Test_Encode_Layout'Access,
                        "encoder output: bottom row first, little-endian");
      Register_Routine (T, Test_Round_Trip'Access,
                        "Write then Read: exact floats");
      Register_Routine (T, Test_Bad_Files'Access,
                        "malformed headers, too little data");
      Register_Routine (T, Test_Fuzz'Access,
                        "3000 mutated files: only Format_Error");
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

end M_Dart.Images.PFM.Tests;
