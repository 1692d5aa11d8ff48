with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;

package body M_Dart.Colors.Tests is

   use AUnit.Test_Cases.Registration;
   use type Interfaces.Unsigned_8;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Colors"));

   procedure Test_Arithmetic (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A : constant RGB_Color := (0.5, 0.25, 2.0);
      B : constant RGB_Color := (0.5, 4.0, 0.25);
   begin
      Assert (Nearly_Equal (A + B, (1.0, 4.25, 2.25), 0.0), "+");
      Assert (Nearly_Equal (A - B, (0.0, -3.75, 1.75), 0.0), "-");
      Assert (Nearly_Equal (A * B, (0.25, 1.0, 0.5), 0.0), "filter");
      Assert (Nearly_Equal (A * 2.0, (1.0, 0.5, 4.0), 0.0), "* scalar");
      Assert (Nearly_Equal (A / 2.0, (0.25, 0.125, 1.0), 0.0), "/");
      Assert_Near (Luminance (White), 1.0, 1.0E-15, "luminance of white");
      Assert_Near (Luminance ((1.0, 0.0, 0.0)), 0.2126, 0.0,
                   "Rec. 709 red weight");
      Assert_Near (Luminance ((0.0, 1.0, 0.0)), 0.7152, 0.0, "green");
      Assert_Near (Max_Component (A), 2.0, 0.0, "max component");
      Assert (Nearly_Equal (Clamp (A), (0.5, 0.25, 1.0), 0.0), "clamp");
      Assert (Is_Black (Black) and then not Is_Black (A), "Is_Black");
      Assert (not Is_Finite ((0.0, Positive_Infinity, 0.0)),
              "infinity is not finite");
   end Test_Arithmetic;

   procedure Test_SRGB_Values (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      --  Reference values of the IEC 61966-2-1 curve.
      Assert_Near (Linear_To_SRGB (0.5), 0.735_356_983_052_449_5, 1.0E-12,
                   "sRGB of linear 0.5");
      Assert_Near (Linear_To_SRGB (0.18), 0.461_356_129_500_441_6, 1.0E-12,
                   "sRGB of 18% gray");
      Assert_Near (SRGB_To_Linear (0.5), 0.214_041_140_482_232_55, 1.0E-12,
                   "linear of sRGB 0.5");
      Assert_Near (Linear_To_SRGB (0.001), 0.012_92, 1.0E-15,
                   "linear segment: 12.92 V");
      Assert_Near (Linear_To_SRGB (1.0), 1.0, 1.0E-15, "white");
      Assert_Near (Linear_To_SRGB (0.0), 0.0, 0.0, "black");
      Assert_Near (Linear_To_SRGB (-1.0), 0.0, 0.0, "negative clamps");
      Assert_Near (Linear_To_SRGB (5.0), 1.0, 1.0E-15, "above 1 clamps");
      Assert_Near (Decode_SRGB (128), 0.215_860_500_113_899_2, 1.0E-12,
                   "code 128");
      Assert (Encode_SRGB (0.5) = 188, "linear 0.5 is code 188");
      Assert (Encode_SRGB (0.18) = 118, "18% gray is code 118");
      Assert (Encode_SRGB (1.0) = 255 and then Encode_SRGB (0.0) = 0,
              "ends");
   end Test_SRGB_Values;

   procedure Test_SRGB_Round_Trip (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      for Code in Byte loop
         Assert (Encode_SRGB (Decode_SRGB (Code)) = Code,
                 "8-bit round trip of code" & Code'Image);
         Assert_Near (SRGB_To_Linear (Linear_To_SRGB (Decode_SRGB (Code))),
                      Decode_SRGB (Code), 1.0E-12, "float round trip");
         if Code > 0 then
            Assert (Decode_SRGB (Code) > Decode_SRGB (Code - 1),
                    "decoding is strictly increasing");
         end if;
      end loop;
   end Test_SRGB_Round_Trip;

   procedure Test_Quantization (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Assert (To_Byte (1.0) = 255 and then To_Byte (2.0) = 255, "top");
      Assert (To_Byte (-0.5) = 0, "bottom");
      Assert (To_Byte (Quiet_NaN) = 0, "Quiet_NaN is black");
      Assert (To_Byte (100.4 / 255.0) = 100, "rounds down below .5");
      Assert (To_Byte (100.6 / 255.0) = 101, "rounds up above .5");
      for Code in Byte loop
         Assert (To_Byte (LARGE_FLOAT (Code) / 255.0) = Code,
                 "code / 255 quantizes back to code");
      end loop;
   end Test_Quantization;

   procedure Test_Tone_Mapping (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C : constant RGB_Color := (1.0, 3.0, 0.0);
   begin
      Assert (Nearly_Equal (Tone_Map (C, Reinhard), (0.5, 0.75, 0.0),
                            1.0E-15),
              "Reinhard c / (1 + c)");
      Assert (Nearly_Equal (Tone_Map (C, Clamp_Tone), (1.0, 1.0, 0.0), 0.0),
              "clamp");
      --  ACES fit at 1: (2.51 + 0.03) / (2.43 + 0.59 + 0.14) = 2.54 / 3.16.
      Assert_Near (Tone_Map (C, ACES).R, 2.54 / 3.16, 1.0E-15, "ACES at 1");
      --  At 3: 3(7.53 + 0.03) / (3(7.29 + 0.59) + 0.14) = 22.68 / 23.78.
      Assert_Near (Tone_Map (C, ACES).G, 22.68 / 23.78, 1.0E-15,
                   "ACES at 3");
      Assert_Near (Tone_Map (C, ACES).B, 0.0, 0.0, "ACES at 0");
      Assert_Near (Tone_Map (Gray (1.0E6), ACES).R, 1.0, 0.0,
                   "ACES saturates at 1");
      Assert_Near (Tone_Map (Gray (Positive_Infinity), Reinhard).R, 1.0,
                   1.0E-15, "infinite radiance maps to white");
      Assert_Near (Tone_Map (Gray (-2.0), Reinhard).R, 0.0, 0.0,
                   "negative maps to 0");
      Assert (Nearly_Equal (Expose (White, 1.0), Gray (2.0), 1.0E-15),
              "+1 stop doubles");
      Assert (Nearly_Equal (Expose (White, -2.0), Gray (0.25), 1.0E-15),
              "-2 stops quarter");
      Assert (To_Display (Gray (0.25), (2.0, Clamp_Tone)) = (255, 255, 255),
              "exposure before tone mapping");
      Assert (To_Display (Gray (0.5), (0.0, Clamp_Tone)) = (188, 188, 188),
              "display of linear 0.5");
   end Test_Tone_Mapping;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Arithmetic'Access, "arithmetic, luminance");
      Register_Routine (T, Test_SRGB_Values'Access, "sRGB reference values");
      Register_Routine (T, Test_SRGB_Round_Trip'Access,
                        "sRGB exact for all 256 codes");
      Register_Routine (T, Test_Quantization'Access, "8-bit quantization");
      Register_Routine (T, Test_Tone_Mapping'Access, "tone mappers, exposure");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Colors.Tests;
