with Interfaces;
with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Random;

--  Samplers (book chapter 9): where in its pixel, on the lens, on a light
--  and in each bounce a pixel sample looks.
--
--  A pixel sample is a point of a high-dimensional unit cube: the first two
--  dimensions place it in the pixel (Get_Pixel_2D), the next two on the
--  lens, and the integrator asks for as many more as it needs, one or two
--  at a time (Get_1D, Get_2D), always in the same order for the same path.
--  Every value is a pure function of (kind, samples per pixel, seed, pixel,
--  sample index, dimension) and of the sequence of Get calls before it:
--  there is no generator shared between tasks, and any sample can be
--  replayed alone.
--
--  The sample sets of one pixel are stratified over its Samples_Per_Pixel
--  samples in each pair of dimensions that a Get_2D returns (and in each
--  dimension that a Get_1D returns), and decorrelated between pixels and
--  between dimensions: each pair of dimensions has its own permutation of
--  the sample indices and its own scrambling, both hashed from (seed,
--  pixel, dimension), so that no structure shows in the image and the
--  lens, the lights and the bounces do not repeat the pixel's pattern.
--  Dimensions from Stratified_Dimensions on come from the sample's own
--  uniform PCG32 stream (M_Dart.Random.Sample_Stream), whatever the kind.
--
--  A Pixel_Sampler is a small value with no heap storage: each rendering
--  task keeps its own.  A Get costs a few integer hashes (no table, no
--  allocation).

package M_Dart.Samplers is

   type Sampler_Kind is
     (Random_Sampler, Regular, Jittered, N_Rooks, Multi_Jittered,
      Hammersley, Sobol);
   --  The scene language's random, regular, jittered, nrooks,
   --  multijittered, hammersley, sobol.  For n samples per pixel, with the
   --  grid of Columns × Rows = n cells of Grid:
   --
   --  Random_Sampler  independent uniform points.
   --  Regular         the centres of the grid's cells (aliasing made
   --                  regular, as the book shows it): the same pattern in
   --                  every pixel; a 1-D dimension takes the centres of n
   --                  equal intervals.
   --  Jittered        one uniform point in each cell of the grid
   --                  (stratified); a 1-D dimension: one point in each of
   --                  n intervals.
   --  N_Rooks         one point in each of n columns and each of n rows
   --                  (Latin hypercube), the rows shuffled.
   --  Multi_Jittered  correlated multi-jittering (Kensler 2013): one point
   --                  in each cell of the grid and in each of the n columns
   --                  and n rows at once.
   --  Hammersley      the Hammersley set ((i + s) / n, radical inverse of
   --                  i), its radical inverse Owen-scrambled and s a shift
   --                  below 1 per pixel and dimension pair: every column
   --                  1/n wide holds one point and, for n = 2^m, every
   --                  dyadic box of area 1/n too (a (0, m, 2)-net).
   --  Sobol           the first two dimensions of the Sobol sequence with
   --                  Burley's (2020) hash-based Owen scrambling, the index
   --                  shuffled by the same scrambling: for n = 2^m each
   --                  pair of dimensions is a (0, m, 2)-net.

   type Pixel_Sampler is private;
   --  The sampler of one rendering task, positioned on one pixel sample.

   Stratified_Dimensions : constant := 16;
   --  Dimensions 0 .. 15 of a sample follow its kind; the later ones (and
   --  a pair that would straddle dimension 15) come from the sample's own
   --  uniform stream.  Sixteen cover the pixel, the lens and the first two
   --  bounces of a path (six per bounce), where stratification shows;
   --  deeper bounces gain little from it and a stratified value costs
   --  several times a uniform one.

   function Create
     (Kind              : Sampler_Kind;
      Samples_Per_Pixel : Positive;
      Seed              : Random.Unsigned_64) return Pixel_Sampler
     with Pre => Samples_Per_Pixel <= 2 ** 30;
   --  A sampler of Kind making sets of Samples_Per_Pixel samples per pixel;
   --  Seed is the scene's `seed`.  Start_Pixel_Sample must be called before
   --  the first Get.

   function Kind (S : Pixel_Sampler) return Sampler_Kind;
   function Samples_Per_Pixel (S : Pixel_Sampler) return Positive;

   function Dimension (S : Pixel_Sampler) return Natural;
   --  The next dimension a Get returns (0 after Start_Pixel_Sample).

   procedure Start_Pixel_Sample
     (S : in out Pixel_Sampler; X, Y : Natural; Index : Natural)
     with Pre => Index < Samples_Per_Pixel (S),
          Post => Dimension (S) = 0;
   --  Position S on sample Index of pixel (X, Y), at dimension 0.

   procedure Get_1D (S : in out Pixel_Sampler; Value : out LARGE_FLOAT)
     with Post => Dimension (S) = Dimension (S)'Old + 1
                  and then Value >= 0.0 and then Value < 1.0;
   --  The next dimension of the current sample.

   procedure Skip (S : in out Pixel_Sampler; Count : Natural)
     with Post => Dimension (S) = Dimension (S)'Old + Count;
   --  Pass over Count dimensions (a pinhole camera's lens pair) as Count / 2
   --  calls of Get_2D and, for an odd Count, one of Get_1D would, so the
   --  dimensions after them keep their values — without computing the
   --  stratified ones.

   procedure Get_2D (S : in out Pixel_Sampler; U, V : out LARGE_FLOAT)
     with Post => Dimension (S) = Dimension (S)'Old + 2
                  and then U >= 0.0 and then U < 1.0 and then V >= 0.0
                  and then V < 1.0;
   --  The next two dimensions of the current sample, stratified together.

   procedure Get_Pixel_2D (S : in out Pixel_Sampler; U, V : out LARGE_FLOAT)
     with Post => U >= 0.0 and then U < 1.0 and then V >= 0.0
                  and then V < 1.0;
   --  The position of the current sample in its pixel (the first two
   --  dimensions; call it first).  The same as Get_2D.

   procedure Grid (Samples : Positive; Columns, Rows : out Positive)
     with Post => Columns * Rows = Samples and then Columns <= Rows;
   --  The cells of the regular, jittered and multi-jittered kinds: Columns
   --  (along U) is the largest divisor of Samples not above its square
   --  root, so 16 gives 4 × 4, 8 gives 2 × 4 and a prime p gives 1 × p.

   ---------------------------------------------------------------------
   --  The building blocks, public for the tests and for the book.

   subtype Bits_32 is Interfaces.Unsigned_32;

   function To_Unit (Bits : Bits_32) return LARGE_FLOAT with Inline,
     Post => To_Unit'Result >= 0.0 and then To_Unit'Result < 1.0;
   --  Bits as the binary fraction 0.b31 b30 ... b0, i.e. Bits · 2^-32.

   function Reverse_Bits (X : Bits_32) return Bits_32 with Inline;
   --  Bit k of X becomes bit 31 - k.

   function Radical_Inverse_2 (I : Bits_32) return LARGE_FLOAT is
     (To_Unit (Reverse_Bits (I)));
   --  The van der Corput radical inverse in base 2: the binary digits of I
   --  mirrored about the binary point (1 -> 0.5, 2 -> 0.25, 3 -> 0.75).

   function Sobol_Bits (I : Bits_32; Dimension : Natural) return Bits_32
     with Pre => Dimension <= 1;
   --  Dimension 0 or 1 of point I of the (unscrambled) Sobol sequence in
   --  index order, as a 32-bit binary fraction: dimension 0 is the radical
   --  inverse, dimension 1 has the direction numbers of x + 1 (Joe and
   --  Kuo's second dimension, v_k = v_(k-1) xor v_(k-1) / 2).

   function Owen_Scramble (X, Seed : Bits_32) return Bits_32;
   --  A nested uniform (Owen) scrambling of the binary fraction X, drawn by
   --  Seed (Burley 2020, with Laine and Karras's hash): each bit is flipped
   --  according to the bits above it, so every dyadic interval of [0, 1)
   --  is mapped onto a dyadic interval of the same length; for each Seed a
   --  bijection of the 32-bit values.

   function Permute (I, Length : Natural; Key : Bits_32) return Natural
     with Pre => I < Length and then Length <= 2 ** 30,
          Post => Permute'Result < Length,
          Inline;
   --  Element I of a pseudo-random permutation of 0 .. Length - 1 drawn by
   --  Key (Kensler 2013: an invertible hash on the next power of two,
   --  cycle-walked into the range).

private

   type Keys is record
      A, B, C, D : Bits_32;
      Wide       : Random.Unsigned_64;
   end record;
   --  The independent hashes of one pixel and one dimension: the keys of
   --  its permutations (A .. D) and of its jitters (Wide).

   type Key_Cache is array (0 .. Stratified_Dimensions - 1) of Keys;

   type Pixel_Sampler is record
      Kind          : Sampler_Kind := Random_Sampler;
      Count         : Positive := 1;
      Columns, Rows : Positive := 1;
      --  Grid (Count, Columns, Rows).
      Seed          : Random.Unsigned_64 := 0;
      X, Y          : Natural := 0;
      Index         : Natural := 0;
      Dimension     : Natural := 0;
      Pixel_Key     : Random.Unsigned_64 := 0;
      --  A hash of (seed, X, Y): the root of every scrambling of the pixel.
      Known         : Interfaces.Unsigned_32 := 0;
      Cached        : Key_Cache;
      --  Bit D of Known: Cached (D) holds the keys of dimension D of the
      --  current pixel (they do not depend on the sample index, so the
      --  samples of a pixel compute them once).  Cleared with a new pixel.
      Has_Fallback  : Boolean := False;
      Fallback      : Random.Generator;
      --  The uniform stream of the current pixel sample, made on first
      --  use: the random sampler and the dimensions past
      --  Stratified_Dimensions.
   end record;

   function Kind (S : Pixel_Sampler) return Sampler_Kind is (S.Kind);
   function Samples_Per_Pixel (S : Pixel_Sampler) return Positive is
     (S.Count);
   function Dimension (S : Pixel_Sampler) return Natural is (S.Dimension);

   function To_Unit (Bits : Bits_32) return LARGE_FLOAT is
     (LARGE_FLOAT (Bits) * 2.0 ** (-32));

end M_Dart.Samplers;
