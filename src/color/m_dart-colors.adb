with Ada.Numerics.Generic_Elementary_Functions;

package body M_Dart.Colors is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   function Finite (V : LARGE_FLOAT) return Boolean is
     (V = V and then abs V <= LARGE_FLOAT'Last);

   function Is_Finite (C : RGB_Color) return Boolean is
     (Finite (C.R) and then Finite (C.G) and then Finite (C.B));

   function Clamp_01 (V, Low, High : LARGE_FLOAT) return LARGE_FLOAT is
     (if not (V >= Low) then Low elsif V > High then High else V);
   --  "not (V >= Low)" also catches NaN.

   function Clamp
     (C : RGB_Color; Low : LARGE_FLOAT := 0.0; High : LARGE_FLOAT := 1.0)
      return RGB_Color is
     (Clamp_01 (C.R, Low, High), Clamp_01 (C.G, Low, High),
      Clamp_01 (C.B, Low, High));

   function Image (C : RGB_Color) return String is
     ("(" & StdTypes.Image (C.R) & "," & StdTypes.Image (C.G) & ","
      & StdTypes.Image (C.B) & ")");

   function Linear_To_SRGB (V : LARGE_FLOAT) return LARGE_FLOAT is
      X : constant LARGE_FLOAT := Clamp_01 (V, 0.0, 1.0);
   begin
      if X <= 0.0031308 then
         return 12.92 * X;
      else
         return 1.055 * X ** (1.0 / 2.4) - 0.055;
      end if;
   end Linear_To_SRGB;

   function SRGB_To_Linear (V : LARGE_FLOAT) return LARGE_FLOAT is
      X : constant LARGE_FLOAT := Clamp_01 (V, 0.0, 1.0);
   begin
      if X <= 0.04045 then
         return X / 12.92;
      else
         return ((X + 0.055) / 1.055) ** 2.4;
      end if;
   end SRGB_To_Linear;

   function To_Byte (V : LARGE_FLOAT) return Byte is
     (Byte (LARGE_FLOAT'Floor (255.0 * Clamp_01 (V, 0.0, 1.0) + 0.5)));

   function Encode_SRGB (V : LARGE_FLOAT) return Byte is
     (To_Byte (Linear_To_SRGB (V)));

   type Decode_Table is array (Byte) of LARGE_FLOAT;

   function Make_Decode_Table return Decode_Table is
   begin
      return T : Decode_Table do
         for Code in T'Range loop
            T (Code) := SRGB_To_Linear (LARGE_FLOAT (Code) / 255.0);
         end loop;
      end return;
   end Make_Decode_Table;

   Decoded : constant Decode_Table := Make_Decode_Table;

   function Decode_SRGB (Code : Byte) return LARGE_FLOAT is (Decoded (Code));

   function Map_One (V : LARGE_FLOAT; Mapper : Tone_Mapper)
     return LARGE_FLOAT
   is
      X : constant LARGE_FLOAT :=
        (if V >= 0.0 and then V <= LARGE_FLOAT'Last then V
         elsif V > LARGE_FLOAT'Last then LARGE_FLOAT'Last else 0.0);
   begin
      case Mapper is
         when Clamp_Tone =>
            return LARGE_FLOAT'Min (X, 1.0);
         when Reinhard =>
            return X / (1.0 + X);
         when ACES =>
            if X > 1.0E100 then
               --  The fit tends to 2.51 / 2.43 > 1: clamp, as for any large
               --  value, without overflowing the products.
               return 1.0;
            end if;
            return Clamp_01
              ((X * (2.51 * X + 0.03)) / (X * (2.43 * X + 0.59) + 0.14),
               0.0, 1.0);
      end case;
   end Map_One;

   function Tone_Map (C : RGB_Color; Mapper : Tone_Mapper) return RGB_Color is
     (Map_One (C.R, Mapper), Map_One (C.G, Mapper), Map_One (C.B, Mapper));

   function Expose (C : RGB_Color; Stops : LARGE_FLOAT) return RGB_Color is
     (if Stops = 0.0 then C else C * 2.0 ** Stops);

   function To_Display (C : RGB_Color; T : Display_Transform) return Byte_RGB
   is
      M : constant RGB_Color := Tone_Map (Expose (C, T.Exposure), T.Mapper);
   begin
      return (Encode_SRGB (M.R), Encode_SRGB (M.G), Encode_SRGB (M.B));
   end To_Display;

end M_Dart.Colors;
