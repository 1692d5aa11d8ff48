with Ada.Strings.Unbounded;
with Interfaces;
with M_Dart.Colors;
with M_Dart.Images;

--  Partial renders and their merge (issue 12): a part is the linear pixels
--  of a rectangle of a picture, in a small file format of M-DART's own,
--  MDPART (docs/partial-renders.md), with what is needed to check that
--  parts belong together: the scene-and-settings hash, the image size,
--  the region, the samples, the integrator, the seed, the version.
--
--  A file is a header of text lines, "MDPART 1" and then "key=value"
--  lines, ending with the line "end", followed by the region's pixels:
--  rows top to bottom, pixels left to right, R, G, B as IEEE 754 32-bit
--  floats, little-endian, exactly the values of the renderer's frame
--  buffer (Images.Image holds 32-bit floats), so a merge is bit-identical
--  to the render of the whole picture.
--
--  Tiles (mdart render --tile K/N) are contiguous bands of whole rows,
--  Tile_Region: tile K holds the rows ⌊K·H/N⌋ .. ⌊(K+1)·H/N⌋ − 1, so the
--  bands have equal numbers of rows (to one), not equal costs.

package M_Dart.Rendering.Parts is

   Format_Version : constant := 1;
   --  The MDPART version this package writes and reads.

   Part_Error : exception;
   --  A file that is no part, or parts that do not make a picture; the
   --  message is one complete line ("a.mdpart: error: ...").

   subtype Hash_Value is Interfaces.Unsigned_64;

   FNV_Offset : constant Hash_Value := 16#CBF2_9CE4_8422_2325#;

   function Hash (Data : String; Start : Hash_Value := FNV_Offset)
     return Hash_Value;
   --  64-bit FNV-1a of Data's bytes, continuing from Start (so
   --  Hash (B, Hash (A)) = Hash (A & B)).

   function Hex (H : Hash_Value) return String;
   --  16 lowercase hexadecimal digits.

   type Tile_Number is record
      Index, Count : Natural := 0;
   end record;
   --  Tile Index of Count (Index < Count); Count = 0: not a tile.

   function Tile_Region
     (Tile : Tile_Number; Width, Height : Positive) return Pixel_Region
     with Pre => Tile.Index < Tile.Count and then Tile.Count <= Height;
   --  The band of rows of Tile: ⌊K·H/N⌋ .. ⌊(K+1)·H/N⌋ − 1, every column.

   type Part_Header is record
      Version    : Ada.Strings.Unbounded.Unbounded_String;
      --  M_Dart.Version of the renderer that wrote it.
      Hash       : Hash_Value := 0;
      --  Of the scene file's bytes and every setting that changes the
      --  picture (mdart render computes it: docs/partial-renders.md).
      Width, Height : Positive := 1;
      --  The whole picture's size in pixels.
      Region     : Pixel_Region;
      --  The pixels held (never Whole_Image: explicit bounds).
      Tile       : Tile_Number;
      --  When the part is a tile (--tile), else Count = 0.
      Samples    : Positive := 1;
      --  Samples per pixel.
      Integrator : Ada.Strings.Unbounded.Unbounded_String;
      Sampler    : Ada.Strings.Unbounded.Unbounded_String;
      Seed       : Interfaces.Unsigned_64 := 0;
      Frame      : Natural := 0;
      --  The animation frame (0 for a still).
      Display    : Colors.Display_Transform;
      --  The exposure and tone mapping a merged picture is written with.
      Scene      : Ada.Strings.Unbounded.Unbounded_String;
      --  The scene file's name, for messages only.
   end record;
   --  What a part says about itself.

   procedure Write
     (Path : String; Header : Part_Header; Picture : Images.Image)
     with Pre => Header.Region.X1 <= Picture.Width
       and then Header.Region.Y1 <= Picture.Height
       and then Header.Region.X0 < Header.Region.X1
       and then Header.Region.Y0 < Header.Region.Y1;
   --  Write Header and the pixels of Header.Region of Picture (a picture of
   --  the whole size) to Path, atomically; Images.Output_Error if it
   --  cannot be written.

   procedure Read
     (Path : String; Header : out Part_Header; Pixels : out Images.Image);
   --  Read the part in Path: its header and its region's pixels (an image
   --  of the region's size).  Part_Error naming Path for a file that is
   --  not a part of this version, has a bad header or is truncated.

   type Path_List is array (Positive range <>)
     of Ada.Strings.Unbounded.Unbounded_String;

   procedure Merge
     (Paths : Path_List; Picture : out Images.Image;
      Header : out Part_Header)
     with Pre => Paths'Length > 0;
   --  Read every part of Paths and put them together into Picture (the
   --  whole size); Header is the first part's.  Part_Error, with a message
   --  naming the files, when a part cannot be read, when parts differ in
   --  version, hash (another scene or other settings), size, samples,
   --  integrator, sampler, seed, frame or display, when two parts overlap
   --  (naming both and the region they share) or when a region of the
   --  picture is in no part (naming it, and the missing tiles when the
   --  parts are tiles of one count).

end M_Dart.Rendering.Parts;
