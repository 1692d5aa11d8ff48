with Interfaces;
with M_Dart.StdTypes; use M_Dart.StdTypes;

--  Random numbers for sampling (book chapter 9): PCG32 (O'Neill, 2014), a
--  small and fast generator with 2^63 independent streams.
--
--  M-DART never shares a generator between tasks.  Each pixel sample draws
--  from its own stream, derived from (seed, pixel, sample index) by
--  Sample_Stream, so a render is the same whatever the number of threads or
--  the order in which tiles are done, and any one sample can be replayed.

package M_Dart.Random is

   subtype Unsigned_32 is Interfaces.Unsigned_32;
   subtype Unsigned_64 is Interfaces.Unsigned_64;

   type Generator is private;
   --  The state of one PCG32 stream.  The default value is a valid stream
   --  (seed 0, stream 0).

   function Create (Seed : Unsigned_64; Stream : Unsigned_64 := 0)
     return Generator;
   --  The generator of the given stream, started from Seed (PCG32's
   --  pcg32_srandom).

   function Sample_Stream
     (Seed : Unsigned_64; X, Y : Natural; Sample_Index : Natural)
      return Generator;
   --  The stream of one pixel sample: Seed, pixel (X, Y) and Sample_Index
   --  hashed into a seed and a stream selector.  Different arguments give
   --  statistically independent streams.

   procedure Next (G : in out Generator; Value : out Unsigned_32)
     with Inline;
   --  The next 32 random bits.

   procedure Next_Float (G : in out Generator; Value : out LARGE_FLOAT)
     with Inline, Post => Value >= 0.0 and then Value < 1.0;
   --  A uniform value in [0, 1): 32 random bits scaled by 2^-32.

   procedure Next_Below
     (G : in out Generator; Bound : Positive; Value : out Natural)
     with Post => Value < Bound;
   --  A uniform integer in 0 .. Bound - 1, without modulo bias.

   function Mix (Key : Unsigned_64) return Unsigned_64 with Inline;
   --  A 64-bit finalizing hash (SplitMix64's mixer): every input bit
   --  affects every output bit.

private

   type Generator is record
      State : Unsigned_64 := 16#853C_49E6_748F_EA9B#;
      Inc   : Unsigned_64 := 16#DA3E_39CB_94B9_5BDB#;
   end record;
   --  PCG32's defaults (pcg32_random_t's initializer).

end M_Dart.Random;
