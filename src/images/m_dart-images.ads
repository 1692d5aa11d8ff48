with Ada.Streams;
with Interfaces;
with M_Dart.Colors; use M_Dart.Colors;
with M_Dart.StdTypes; use M_Dart.StdTypes;
private with Ada.Finalization;

--  Book chapter 3: the pictures a renderer makes.
--
--  An Image is a floating-point frame buffer of linear RGB radiance, the
--  renderer's output before any tone mapping; a Byte_Raster is an 8-bit
--  picture as PNG and PPM files hold it (1 to 4 channels: gray, gray+alpha,
--  RGB, RGBA).  Pixel (0, 0) is the top-left corner; x grows to the right
--  and y downwards.  Both types own their pixels on the heap and copy them
--  on assignment, so they can be declared, returned and assigned like any
--  value.
--
--  The children read and write files: .PNG, .PPM, .PFM, .HDR, and .Files,
--  which chooses the format by the file's extension.

package M_Dart.Images is

   subtype Byte is Interfaces.Unsigned_8;

   Format_Error : exception;
   --  A file that is malformed, truncated or of an unsupported kind.  The
   --  message names the file, what is wrong and, where it helps, the byte
   --  offset: "bad.png: byte 33: IHDR CRC mismatch".

   Output_Error : exception;
   --  A picture that cannot be written: unknown extension, unwritable
   --  folder, full disk.  The message names the file and the reason.

   -----------
   -- Image --
   -----------

   type Image is tagged private;
   --  Linear RGB, stored as SMALL_FLOAT (32-bit) per component.  The
   --  default value is the empty 0 × 0 image.

   function Create
     (Width, Height : Natural; Fill : RGB_Color := Black) return Image;
   --  A Width × Height image, every pixel Fill (rounded to 32-bit floats).

   function Width (Img : Image) return Natural with Inline;
   function Height (Img : Image) return Natural with Inline;

   function Get (Img : Image; X, Y : Natural) return RGB_Color
     with Inline, Pre => X < Img.Width and then Y < Img.Height;
   --  The pixel at column X, row Y.

   procedure Set (Img : in out Image; X, Y : Natural; C : RGB_Color)
     with Inline, Pre => X < Img.Width and then Y < Img.Height;
   --  Store C (rounded to 32-bit floats) at column X, row Y.

   -----------------
   -- Byte_Raster --
   -----------------

   subtype Channel_Count is Positive range 1 .. 4;
   --  1 gray, 2 gray + alpha, 3 RGB, 4 RGBA.

   type Byte_Raster is tagged private;
   --  8-bit samples; the default value is the empty 0 × 0 raster with one
   --  channel.

   function Create
     (Width, Height : Natural; Channels : Channel_Count) return Byte_Raster;
   --  A raster of the given size, every sample 0.

   function Width (R : Byte_Raster) return Natural with Inline;
   function Height (R : Byte_Raster) return Natural with Inline;
   function Channels (R : Byte_Raster) return Channel_Count with Inline;

   function Sample
     (R : Byte_Raster; X, Y : Natural; Channel : Channel_Count) return Byte
     with Inline,
          Pre => X < R.Width and then Y < R.Height
                 and then Channel <= R.Channels;
   procedure Set_Sample
     (R : in out Byte_Raster; X, Y : Natural; Channel : Channel_Count;
      Value : Byte)
     with Inline,
          Pre => X < R.Width and then Y < R.Height
                 and then Channel <= R.Channels;

   function To_Raster
     (Img : Image'Class; Transform : Display_Transform := Default_Display)
      return Byte_Raster
     with Post => To_Raster'Result.Channels = 3
                  and then To_Raster'Result.Width = Img.Width
                  and then To_Raster'Result.Height = Img.Height;
   --  The displayable picture: every pixel through Colors.To_Display.

   function To_Image
     (R : Byte_Raster'Class; Decode : Boolean := True) return Image
     with Post => To_Image'Result.Width = R.Width
                  and then To_Image'Result.Height = R.Height;
   --  The raster as linear colors: each sample sRGB-decoded when Decode,
   --  else divided by 255.  Gray is copied to R, G and B; alpha is dropped.

   --------------------
   -- Raw file bytes --
   --------------------

   subtype Byte_Array is Ada.Streams.Stream_Element_Array;
   --  The bytes of a file, as readers decode and writers encode them.

   function Read_File (Path : String) return Byte_Array;
   --  The whole content of a file; Format_Error ("PATH: cannot open: ...")
   --  when it cannot be read.

   procedure Write_File_Atomically (Path : String; Data : Byte_Array);
   --  Write Data to a temporary file beside Path (Path & ".partPID"),
   --  sync it to the disk (fsync), then rename it to Path and sync the
   --  folder: Path is written whole or not at all, and an earlier file of
   --  that name stays untouched when anything fails.  Output_Error on
   --  failure (Path a folder, folder missing or unwritable, disk full),
   --  with the temporary file removed.

private

   type Float_Array is array (Natural range <>) of StdTypes.SMALL_FLOAT;
   type Float_Array_Access is access Float_Array;
   type Sample_Array is array (Natural range <>) of Byte;
   type Sample_Array_Access is access Sample_Array;

   type Image is new Ada.Finalization.Controlled with record
      W, H   : Natural := 0;
      Pixels : Float_Array_Access;
      --  3·W·H components, row by row from the top, R G B per pixel.
   end record;
   overriding procedure Adjust (Img : in out Image);
   overriding procedure Finalize (Img : in out Image);

   type Byte_Raster is new Ada.Finalization.Controlled with record
      W, H    : Natural := 0;
      C       : Channel_Count := 1;
      Samples : Sample_Array_Access;
      --  C·W·H samples, row by row from the top, interleaved.
   end record;
   overriding procedure Adjust (R : in out Byte_Raster);
   overriding procedure Finalize (R : in out Byte_Raster);

   function Width (Img : Image) return Natural is (Img.W);
   function Height (Img : Image) return Natural is (Img.H);
   function Width (R : Byte_Raster) return Natural is (R.W);
   function Height (R : Byte_Raster) return Natural is (R.H);
   function Channels (R : Byte_Raster) return Channel_Count is (R.C);

   function Get (Img : Image; X, Y : Natural) return RGB_Color is
     (LARGE_FLOAT (Img.Pixels (3 * (Y * Img.W + X))),
      LARGE_FLOAT (Img.Pixels (3 * (Y * Img.W + X) + 1)),
      LARGE_FLOAT (Img.Pixels (3 * (Y * Img.W + X) + 2)));

   function Sample
     (R : Byte_Raster; X, Y : Natural; Channel : Channel_Count) return Byte
   is (R.Samples (R.C * (Y * R.W + X) + Channel - 1));

end M_Dart.Images;
