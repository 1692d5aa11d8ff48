with Ada.Containers.Vectors;
with M_Dart.StdTypes;        use M_Dart.StdTypes;
with M_Dart.Math3D;          use M_Dart.Math3D;
with M_Dart.Colors;          use M_Dart.Colors;
with M_Dart.Transformations; use M_Dart.Transformations;

--  Book chapter 13, textures (scene-format section 6): colors that vary
--  over a surface, evaluated at a hit from its object-space point or its
--  (u, v).
--
--  A scene's textures live in one table (Table), referred to by a
--  Texture_Id, as materials are; a texture whose color is itself a
--  texture (a checker of marbles) names its child by id.  Evaluation is a
--  case on a plain record: no heap, no dispatching, no controlled type.
--
--  Every texture maps the object-space point P through the inverse of its
--  own placement (Pattern: translate, scale, rotate of the scene file) to
--  its pattern space point Q = (x, y, z), then:
--
--    checker     even when floor (x/s) + floor (y/s) + floor (z/s) is
--                even (s = Size), odd otherwise;
--    checker2d   even when floor (u·Su) + floor (v·Sv) is even;
--    gradient    mix (from, to, t), t = Q·D / |D|² clamped to [0, 1]: the
--                color goes from `from` at the origin to `to` at D;
--    noise       mix (color1, color2, (1 + FBm (Q, octaves)) / 2);
--    turbulence  mix (color1, color2, Turbulence (Q, octaves));
--    marble      mix (color1, color2, (1 + sin (x + k·Turbulence (Q, o)))
--                / 2), k = the turbulence parameter, o the octaves;
--    wood        mix (color1, color2, frac (rings·r + k·Noise (Q))),
--                r = sqrt (x² + z²): rings about the y axis;
--    granite     mix (color1, color2, min (1, 2·Turbulence (4 Q, 6)));
--    image       the picture at the (s, t) of the mapping (Map), s
--                rightwards, t upwards (t = 0 is the bottom row), repeated
--                beyond [0, 1]; nearest texel or bilinear between the
--                four nearest texel centres, trilinear over the picture's
--                mip pyramid when the lookup has a Footprint (Evaluate).
--
--  where mix (a, b, t) = (1 - t) a + t b.  Noise, FBm and Turbulence are
--  those of M_Dart.Textures.Perlin.  A nested texture is evaluated at the
--  same object-space point and (u, v), through its own placement.

package M_Dart.Textures is

   subtype Texture_Id is Natural;
   --  A texture of the scene, by its index in the table; No_Texture: a
   --  plain color.
   No_Texture : constant Texture_Id := 0;

   type Texture_Kind is
     (Checker, Checker_2D, Image, Noise, Turbulence, Marble, Wood, Granite,
      Gradient);

   type Mapping_Kind is (UV_Map, Planar, Spherical, Cylindrical, Box);
   --  How an image texture finds its (s, t) from the hit (Map).
   type Filter_Kind is (Nearest, Bilinear);

   type Texel_Array is array (Natural range <>) of RGB_Color;
   --  A picture's linear colors, row by row from the top.
   type Texel_Access is access constant Texel_Array;

   type Level_Record is record
      Width, Height : Positive := 1;
      Offset        : Natural  := 0;
      --  Where the level's first texel is in Picture.Texels.
   end record;
   type Level_Array is array (Natural range <>) of Level_Record;
   type Level_Access is access constant Level_Array;

   type Picture is record
      Width, Height : Natural := 0;
      Texels        : Texel_Access;
      --  The mip pyramid, level after level, each row by row from the
      --  top: level 0 (the picture itself, Width · Height texels, from
      --  index 0) first; shared by every texture of the file (never
      --  freed: it lives as long as the program's scenes).
      Levels        : Level_Access;
      --  The levels' sizes and offsets, 0 .. Level_Count - 1.
   end record;
   --  A decoded picture and its mip pyramid.  Level L + 1 has
   --  ceil (W / 2) × ceil (H / 2) texels of level L (W × H), down to 1 × 1;
   --  its texel (x, y) is the mean of the texels (2x, 2y), (2x + 1, 2y),
   --  (2x, 2y + 1), (2x + 1, 2y + 1) of level L, a column or row beyond
   --  the last clamped to the last (an odd size counts its last column or
   --  row twice in that mean).  Linear colors, so the means are physical.

   function Make_Picture
     (Width, Height : Positive; Texels : Texel_Array) return Picture
     with Pre => Texels'Length = Width * Height,
          Post => Make_Picture'Result.Width = Width
                  and then Make_Picture'Result.Height = Height;
   --  A picture of those texels (row by row from the top) and its mip
   --  pyramid, copied once to the heap.

   function Level_Count (Pic : Picture) return Natural is
     (if Pic.Levels = null then 0 else Pic.Levels'Length);
   --  1 + floor (log2 (max (W, H))) for a W × H picture; 0 for none.

   function Level_Texel (Pic : Picture; Level : Natural; X, Y : Integer)
      return RGB_Color
     with Pre => Level < Level_Count (Pic);
   --  The texel of column X, row Y (from the top) of that pyramid level,
   --  both wrapped (repeat).

   function Lookup_Level
     (Pic : Picture; S, T : LARGE_FLOAT; Level : LARGE_FLOAT)
      return RGB_Color
     with Pre => Level_Count (Pic) > 0;
   --  Trilinear filtering: the bilinear value (as Lookup) at (S, T) on
   --  pyramid levels floor (Level) and floor (Level) + 1, blended by the
   --  fraction of Level: Level = 2.25 gives ¾ of level 2 and ¼ of level
   --  3.  Level is clamped to [0, Level_Count - 1]; NaN reads as 0.

   function Level_Of (Pic : Picture; Texels : LARGE_FLOAT)
      return LARGE_FLOAT
     with Pre => Level_Count (Pic) > 0;
   --  The pyramid level for a footprint Texels texels of level 0 wide:
   --  log2 (Texels), clamped to [0, Level_Count - 1] (0 for a footprint
   --  of one texel or less, or NaN).

   function Texel (Pic : Picture; X, Y : Integer) return RGB_Color
     with Pre => Pic.Width > 0 and then Pic.Height > 0;
   --  The texel of column X, row Y (from the top), both wrapped (repeat).

   function Lookup
     (Pic : Picture; S, T : LARGE_FLOAT; Filter : Filter_Kind)
      return RGB_Color
     with Pre => Pic.Width > 0 and then Pic.Height > 0;
   --  The picture at (S, T), T upwards: texel column floor (S·W), row
   --  floor ((1 - T)·H) (Nearest), or the bilinear blend of the four
   --  texels whose centres surround the point (S·W - ½, (1 - T)·H - ½) in
   --  texel units (Bilinear).  Both repeat beyond [0, 1]; NaN and
   --  coordinates beyond ±10⁹ read as 0.

   type Texture is record
      Kind          : Texture_Kind := Checker;
      Color_1       : RGB_Color := White;
      Color_2       : RGB_Color := Black;
      --  even/odd, color1/color2, from/to.
      Child_1       : Texture_Id := No_Texture;
      Child_2       : Texture_Id := No_Texture;
      --  Textures standing for Color_1 and Color_2 (No_Texture: none).
      Pattern       : Transformation := Identity;
      --  Pattern space to object space (Q = Pattern⁻¹ P).
      Size          : LARGE_FLOAT := 1.0;
      --  The checker's cell edge.
      Scale_U       : LARGE_FLOAT := 8.0;
      Scale_V       : LARGE_FLOAT := 8.0;
      --  The checker2d's cells per unit of u and v.
      Octaves       : Positive := 1;
      Strength      : LARGE_FLOAT := 5.0;
      --  The turbulence parameter of marble and wood.
      Rings         : LARGE_FLOAT := 10.0;
      Direction     : Vector3D := ConstructVector3D (0.0, 1.0, 0.0);
      --  The gradient's direction (nonzero).
      Mapping       : Mapping_Kind := UV_Map;
      Filter        : Filter_Kind := Bilinear;
      Pic           : Picture;
   end record;
   --  One texture of the table; the fields its kind does not use are
   --  ignored.

   function Default (Kind : Texture_Kind) return Texture;
   --  A texture of Kind with the defaults of scene-format section 6
   --  (octaves 1 for noise, 6 for turbulence and marble; turbulence 5 for
   --  marble, 1 for wood).

   package Texture_Vectors is new Ada.Containers.Vectors
     (Positive, Texture);
   subtype Table is Texture_Vectors.Vector;
   --  A scene's textures, indexed by Texture_Id.

   procedure Add
     (T : in out Table; Tex : Texture; Id : out Texture_Id)
     with Post => Id = Natural (T.Length);

   function Map
     (Mapping : Mapping_Kind; Q : Point3D; UV : Point2D) return Point2D;
   --  The (s, t) of a mapping at pattern-space point Q, or UV:
   --    uv           (u, v);
   --    planar       (x, y): the picture on the z = 0 plane, one copy per
   --                 unit square;
   --    spherical    (½ + atan2 (x, z) / 2π, acos (-y / |Q|) / π): the
   --                 sphere's own (u, v) for a point on the unit sphere;
   --    cylindrical  (½ + atan2 (x, z) / 2π, y): around the y axis, one
   --                 copy per unit of height;
   --    box          the face of the cube [-1, 1]³ that Q's largest
   --                 coordinate points to, its two other coordinates
   --                 mapped from [-1, 1] to [0, 1] (x face: (z, y), y
   --                 face: (x, z), z face: (x, y), each mirrored on the
   --                 negative face so the picture reads from outside).

   type Footprint is record
      Width    : LARGE_FLOAT := 0.0;
      --  The width, on the surface and in object space, of what the
      --  lookup stands for (one pixel seen at the hit); 0: none, a point.
      UV_Width : LARGE_FLOAT := 0.0;
      --  The same width in units of u (the width over |dP/du|), for the
      --  uv mapping; 0: unknown (then Width is taken).
   end record;
   --  How much surface one texture lookup covers, which picks the mip
   --  level of image textures.
   No_Footprint : constant Footprint := (others => 0.0);

   type Ray_Cone is record
      Width  : LARGE_FLOAT := 0.0;
      --  The cone's width at the ray's origin, in scene units.
      Spread : LARGE_FLOAT := 0.0;
      --  The growth of that width per unit of distance along the ray (the
      --  cone's full angle in radians, for small angles).
   end record;
   --  Ray cones (Akenine-Möller et al., "Texture Level of Detail
   --  Strategies for Real-Time Ray Tracing", Ray Tracing Gems, 2019): the
   --  beam of one pixel that a ray stands for, from the camera (Width =
   --  Cameras.Pixel_Base, Spread = Cameras.Pixel_Spread) along every
   --  bounce, so that a texture seen in a curved mirror or through glass
   --  is filtered over the footprint of the pixel there.
   No_Cone : constant Ray_Cone := (0.0, 0.0);

   function Width_At (C : Ray_Cone; Distance : LARGE_FLOAT)
      return LARGE_FLOAT is (C.Width + C.Spread * Distance);
   --  The cone's width Distance (scene units) along its ray.

   function Reflected_Cone
     (C : Ray_Cone; Distance, Curvature : LARGE_FLOAT) return Ray_Cone is
     ((Width  => Width_At (C, Distance),
       Spread => C.Spread + 2.0 * Curvature * Width_At (C, Distance)));
   --  The cone of the ray reflected where C's ray meets a surface of
   --  (absolute) Curvature Distance along: its width there w, its spread
   --  widened by 2 k w, the turn of the mirror direction across the
   --  footprint (the normal turns by k w, the reflection by twice that).
   --  Concave mirrors widen it too (conservative: blurs, never aliases).
   --  The path tracer's glossy and diffuse bounces take this cone as well
   --  (a lower bound of their true footprint).

   function Refracted_Cone
     (C : Ray_Cone; Distance, Curvature, Eta : LARGE_FLOAT) return Ray_Cone
     is ((Width  => Width_At (C, Distance),
          Spread => C.Spread
                    + (if Eta > 0.0 then abs (1.0 - 1.0 / Eta) else 0.0)
                      * Curvature * Width_At (C, Distance)));
   --  The same for the ray refracted with relative index Eta: the
   --  deviation of a refracted ray changes by (1 - 1 / Eta) times the turn
   --  of the normal (paraxial), so the spread widens by |1 - 1 / Eta| k w
   --  (an Eta <= 0, no refraction, widens nothing).

   function Has_Image (T : Table; Id : Texture_Id) return Boolean;
   --  Whether texture Id is or contains (as a child, at any depth) an image
   --  texture, whose lookup needs a footprint; False for No_Texture.

   function Footprint_Texels
     (Tex : Texture; Q : Point3D; F : Footprint) return LARGE_FLOAT;
   --  F.Width in texels of Tex's picture (level 0, W × H), at
   --  pattern-space point Q: F.Width · k · D, k = |Pattern⁻¹ v| for a
   --  unit vector v along (1, 1, 1) (the pattern's scale; exact for
   --  uniform scales), D the larger of W · |ds/dQ| and H · |dt/dQ| for
   --  the mapping:
   --    uv           max (W, H) · F.UV_Width / F.Width (u and v taken as
   --                 equally stretched: the hit has no dP/dv; k is not
   --                 applied);
   --    planar       max (W, H);
   --    spherical    max (W / (2π |Q|), H / (π |Q|)) (the equator's
   --                 stretch of s, larger towards the poles: not counted);
   --    cylindrical  max (W / (2π r), H), r = sqrt (x² + z²);
   --    box          max (W, H) / 2.
   --  An isotropic estimate (the larger axis), so a surface seen at a
   --  grazing angle blurs rather than shimmers.

   function Evaluate
     (T : Table; Id : Texture_Id; P : Point3D; UV : Point2D;
      F : Footprint := No_Footprint)
      return RGB_Color
     with Pre => Id in 1 .. Natural (T.Length);
   --  The color of texture Id at object-space point P and surface
   --  coordinates UV.  An image texture with the bilinear filter and a
   --  footprint F filters trilinearly (Lookup_Level at Level_Of
   --  (Footprint_Texels)); without a footprint, or with the nearest
   --  filter, it reads level 0 (Lookup).  Nested textures get the same F.

   function Mean (T : Table; Id : Texture_Id) return RGB_Color
     with Pre => Id in 1 .. Natural (T.Length);
   --  The texture's mean color over its surface, for the power of a
   --  textured light: an image's is the last (1 × 1) level of its pyramid
   --  (exact for power-of-two sizes); any other kind's is the mean of its
   --  two colors (or nested textures' means): exact for the checkers,
   --  approximate for the noise patterns and the gradient.

   function Value
     (T : Table; Id : Texture_Id; P : Point3D; UV : Point2D)
      return LARGE_FLOAT
     with Pre => Id in 1 .. Natural (T.Length);
   --  The texture as a scalar (the average of its color's components),
   --  for bump mapping.

end M_Dart.Textures;
