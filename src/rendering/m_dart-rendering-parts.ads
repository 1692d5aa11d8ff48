with Ada.Strings.Unbounded;
with Interfaces;
with M_Dart.Colors;
with M_Dart.Images;
with M_Dart.Scenes;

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
--  Tiles (mdart render --tile K/N) are contiguous bands of whole rows of
--  near-equal estimated cost (Balanced_Tile_Region over Estimate_Costs),
--  computed by every task alone from the scene and the picture size, with
--  no clock: the same bands in every task on every machine.  Tile_Region
--  gives bands of equal numbers of rows instead (--tile-split rows).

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

   Max_Probes : constant := 65_536;
   --  The most probe pixels of a cost estimate.

   Max_Meshes : constant := 1_024;
   --  The most members of the scene's root whose depth the estimate
   --  weighs (the first with triangles).

   Pixel_Cost : constant := 1;
   Ray_Cost   : constant := 6;
   --  The costs of a probe pixel beyond its rays (sampling, filtering,
   --  storing a sample) and of a ray beyond its traversal of meshes
   --  (generating it, testing the scene's other shapes, shading), in
   --  levels of a mesh's hierarchy: measured on scenes/cluster_tiles.mdart
   --  (a sky pixel 15 µs, a lit floor pixel 28 µs, a pixel of the knot of
   --  10⁴ triangles 86 µs per 64 samples) and rounded.

   type Cost_Array is array (Natural range <>) of Long_Long_Integer;

   type Cost_Profile (Bands : Positive) is record
      Step   : Positive := 8;
      --  Each band is Step rows (the last one may be fewer).
      Height : Positive := 1;
      --  The picture's rows.
      Band   : Cost_Array (1 .. Bands);
      --  The estimated cost of one row of each band, in rays: Band (B + 1)
      --  for the rows B · Step .. B · Step + Step − 1.
   end record;
   --  The estimated render cost of the rows of a picture.

   function Estimate_Costs
     (W : Scenes.World; Width, Height : Positive) return Cost_Profile
     with Post => Estimate_Costs'Result.Height = Height;
   --  A deterministic estimate of what each row of W's picture of Width ×
   --  Height pixels costs to render: one probe pixel every Step pixels
   --  in each direction (Step = 8, doubled until there are at most
   --  Max_Probes), the centre of its Step × Step cell, is traced with one
   --  sample of W's integrator (ray casting for radiosity, whose solution
   --  is not made yet); its cost is Pixel_Cost plus, for each ray it
   --  traced (camera, shadow, secondary), Ray_Cost plus the traversal work
   --  of the ray: ⌈log₂ (1 + T)⌉ (the depth of its hierarchy) for each
   --  member of W.Root with T > 0 triangles (the first Max_Meshes) whose
   --  bounds it crosses — the camera ray's own for the camera and
   --  secondary rays, the mean over the point, spot and directional
   --  lights of the segments from the camera ray's hit to them for the
   --  shadow rays.  Counts, not times: every task finds the same.  A row costs the sum over its band's probes,
   --  each weighted by the columns of its cell.  W's acceleration
   --  structure should be built (it is traced); W's light set is
   --  prepared.

   function Row_Cost (Costs : Cost_Profile; Row : Natural)
     return Long_Long_Integer
   is (Long_Long_Integer'Max (1, Costs.Band (Row / Costs.Step + 1)))
     with Pre => Row < Costs.Height;
   --  The estimated cost of Row (at least 1).

   function Balanced_Tile_Region
     (Tile : Tile_Number; Width : Positive; Costs : Cost_Profile)
      return Pixel_Region
     with Pre  => Tile.Index < Tile.Count and then Tile.Count <= Costs.Height,
          Post => Balanced_Tile_Region'Result.X0 = 0
                  and then Balanced_Tile_Region'Result.X1 = Width
                  and then Balanced_Tile_Region'Result.Y0
                           < Balanced_Tile_Region'Result.Y1;
   --  The band of rows of Tile when the picture is cut into Tile.Count
   --  bands of near-equal cost: boundary k (between tiles k − 1 and k) is
   --  the row boundary nearest where the cost above reaches k/N of the
   --  total, at least one row below boundary k − 1 and leaving a row to
   --  each later tile; so each band's cost is within about one row's cost
   --  of the total / N (bands of a single row cost that row).  The bands
   --  of the N tiles cover the rows 0 .. Height − 1 once, in order.

   type Part_Header is record
      Version    : Ada.Strings.Unbounded.Unbounded_String;
      --  M_Dart.Version of the renderer that wrote it.
      Hash       : Hash_Value := 0;
      --  Of the scene's input digest (Scenes.Input_Digest: the scene file,
      --  its includes, meshes, pictures) and every setting that changes
      --  the picture (mdart render computes it: docs/partial-renders.md).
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
