with Interfaces;
with M_Dart.StdTypes; use M_Dart.StdTypes;

--  Book chapter 5, "Light and Colors".
--
--  A color is a linear RGB triple of radiometric quantities (radiance,
--  irradiance, reflectance): (1, 1, 1) is white, components may exceed 1 and
--  light adds linearly.  Only at the very end is a color tone-mapped to the
--  displayable range [0, 1] and encoded with the sRGB transfer curve into an
--  8-bit value.  The primaries and white point are those of sRGB/Rec. 709.

package M_Dart.Colors is

   type RGB_Color is record
      R, G, B : LARGE_FLOAT := 0.0;
   end record;
   --  Linear RGB.  A plain record: colors are values, passed by copy.

   Black : constant RGB_Color := (0.0, 0.0, 0.0);
   White : constant RGB_Color := (1.0, 1.0, 1.0);

   function Gray (Level : LARGE_FLOAT) return RGB_Color is
     (Level, Level, Level) with Inline;
   --  (Level, Level, Level).

   function "+" (Left, Right : RGB_Color) return RGB_Color is
     (Left.R + Right.R, Left.G + Right.G, Left.B + Right.B) with Inline;
   function "-" (Left, Right : RGB_Color) return RGB_Color is
     (Left.R - Right.R, Left.G - Right.G, Left.B - Right.B) with Inline;
   function "*" (Left, Right : RGB_Color) return RGB_Color is
     (Left.R * Right.R, Left.G * Right.G, Left.B * Right.B) with Inline;
   --  Component-wise product: light filtered by a reflectance.
   function "*" (Left : RGB_Color; Right : LARGE_FLOAT) return RGB_Color is
     (Left.R * Right, Left.G * Right, Left.B * Right) with Inline;
   function "*" (Left : LARGE_FLOAT; Right : RGB_Color) return RGB_Color is
     (Left * Right.R, Left * Right.G, Left * Right.B) with Inline;
   function "/" (Left : RGB_Color; Right : LARGE_FLOAT) return RGB_Color is
     (Left.R / Right, Left.G / Right, Left.B / Right)
     with Inline, Pre => Right /= 0.0;

   function Luminance (C : RGB_Color) return LARGE_FLOAT is
     (0.2126 * C.R + 0.7152 * C.G + 0.0722 * C.B) with Inline;
   --  The photometric luminance Y of a linear Rec. 709 color.

   function Max_Component (C : RGB_Color) return LARGE_FLOAT is
     (LARGE_FLOAT'Max (C.R, LARGE_FLOAT'Max (C.G, C.B))) with Inline;
   function Average (C : RGB_Color) return LARGE_FLOAT is
     ((C.R + C.G + C.B) / 3.0) with Inline;

   function Is_Black (C : RGB_Color) return Boolean is
     (C.R = 0.0 and then C.G = 0.0 and then C.B = 0.0) with Inline;

   function Is_Finite (C : RGB_Color) return Boolean with Inline;
   --  No component is NaN or infinite.

   function Clamp
     (C : RGB_Color; Low : LARGE_FLOAT := 0.0; High : LARGE_FLOAT := 1.0)
      return RGB_Color with Inline, Pre => Low <= High;
   --  Each component limited to [Low, High]; a NaN component becomes Low.

   function Nearly_Equal
     (Left, Right : RGB_Color; Tolerance : LARGE_FLOAT := 1.0E-9)
      return Boolean is
     (abs (Left.R - Right.R) <= Tolerance
      and then abs (Left.G - Right.G) <= Tolerance
      and then abs (Left.B - Right.B) <= Tolerance);

   function Image (C : RGB_Color) return String;
   --  "(r, g, b)" for messages and debugging.

   ----------
   -- sRGB --
   ----------

   function Linear_To_SRGB (V : LARGE_FLOAT) return LARGE_FLOAT;
   --  The exact sRGB transfer function (IEC 61966-2-1): 12.92·V below
   --  0.0031308, 1.055·V^(1/2.4) − 0.055 above.  V is clamped to [0, 1]
   --  first; the result is in [0, 1].
   function SRGB_To_Linear (V : LARGE_FLOAT) return LARGE_FLOAT;
   --  The exact inverse: V/12.92 below 0.04045, ((V+0.055)/1.055)^2.4
   --  above; V is clamped to [0, 1].

   subtype Byte is Interfaces.Unsigned_8;

   function To_Byte (V : LARGE_FLOAT) return Byte with Inline;
   --  An encoded value in [0, 1] quantized to 0 .. 255: round (255·V), with
   --  V clamped first and NaN giving 0.
   function Encode_SRGB (V : LARGE_FLOAT) return Byte with Inline;
   --  To_Byte (Linear_To_SRGB (V)): a linear value as an 8-bit sRGB code.
   function Decode_SRGB (Code : Byte) return LARGE_FLOAT with Inline;
   --  SRGB_To_Linear (Code / 255), from a table: Encode_SRGB inverts it
   --  exactly for every code.

   ------------------
   -- Tone mapping --
   ------------------

   type Tone_Mapper is (Clamp_Tone, Reinhard, ACES);
   --  How radiance beyond 1 is brought into [0, 1] for display:
   --  Clamp_Tone: min (c, 1) per component (the scene format's `clamp`);
   --  Reinhard:   c / (1 + c) per component;
   --  ACES:       Narkowicz's fit of the ACES filmic curve,
   --              (c(2.51c + 0.03)) / (c(2.43c + 0.59) + 0.14), clamped.

   function Tone_Map (C : RGB_Color; Mapper : Tone_Mapper) return RGB_Color;
   --  C mapped per component into [0, 1]; negative and NaN components
   --  become 0.

   function Expose (C : RGB_Color; Stops : LARGE_FLOAT) return RGB_Color
     with Inline;
   --  C · 2^Stops: exposure in photographic stops (+1 doubles).

   type Display_Transform is record
      Exposure : LARGE_FLOAT := 0.0;
      --  Stops, applied first.
      Mapper   : Tone_Mapper := ACES;
      --  Then this tone mapper; then sRGB encoding.
   end record;
   --  How a linear frame buffer becomes a displayable 8-bit picture.

   Default_Display : constant Display_Transform := (0.0, ACES);
   --  The scene format's defaults: exposure 0, tone_map aces.

   type Byte_RGB is record
      R, G, B : Byte;
   end record;
   --  An 8-bit sRGB-encoded pixel.

   function To_Display (C : RGB_Color; T : Display_Transform) return Byte_RGB;
   --  Expose, tone map, encode: the 8-bit value a PNG or PPM holds.

end M_Dart.Colors;
