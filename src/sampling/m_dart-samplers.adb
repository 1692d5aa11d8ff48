package body M_Dart.Samplers is

   use Interfaces;

   Below_One : constant LARGE_FLOAT := LARGE_FLOAT'Pred (1.0);
   --  The largest value a sample may take.

   function Clamp (X : LARGE_FLOAT) return LARGE_FLOAT is
     (LARGE_FLOAT'Min (X, Below_One)) with Inline;
   --  (k + jitter) / n rounds to 1.0 only for jitters within 2^-53 of 1;
   --  this keeps the promise U < 1 then too.

   ------------------------
   -- The building blocks --
   ------------------------

   function Reverse_Bits (X : Bits_32) return Bits_32 is
      Y : Bits_32 := X;
   begin
      Y := Shift_Right (Y and 16#AAAA_AAAA#, 1)
           or Shift_Left (Y and 16#5555_5555#, 1);
      Y := Shift_Right (Y and 16#CCCC_CCCC#, 2)
           or Shift_Left (Y and 16#3333_3333#, 2);
      Y := Shift_Right (Y and 16#F0F0_F0F0#, 4)
           or Shift_Left (Y and 16#0F0F_0F0F#, 4);
      Y := Shift_Right (Y and 16#FF00_FF00#, 8)
           or Shift_Left (Y and 16#00FF_00FF#, 8);
      return Rotate_Left (Y, 16);
   end Reverse_Bits;

   type Direction_Numbers is array (0 .. 31) of Bits_32;

   function Second_Dimension return Direction_Numbers is
      V : Direction_Numbers;
   begin
      V (0) := 16#8000_0000#;
      for K in 1 .. 31 loop
         V (K) := V (K - 1) xor Shift_Right (V (K - 1), 1);
      end loop;
      return V;
   end Second_Dimension;

   Sobol_1 : constant Direction_Numbers := Second_Dimension;
   --  Column k of the generator matrix of Sobol dimension 1: the matrix of
   --  the polynomial x + 1 (binomial coefficients mod 2).

   type Byte_Columns is array (0 .. 3, 0 .. 255) of Bits_32;

   function Byte_Table return Byte_Columns is
      T : Byte_Columns := [others => [others => 0]];
   begin
      for B in 0 .. 3 loop
         for V in 0 .. 255 loop
            for K in 0 .. 7 loop
               if (V / 2 ** K) mod 2 = 1 then
                  T (B, V) := T (B, V) xor Sobol_1 (8 * B + K);
               end if;
            end loop;
         end loop;
      end loop;
      return T;
   end Byte_Table;

   Sobol_1_Bytes : constant Byte_Columns := Byte_Table;
   --  The matrix times each byte of the index: four look-ups instead of a
   --  loop over 32 bits (shuffled indices have high bits set).

   function Sobol_Bits (I : Bits_32; Dimension : Natural) return Bits_32 is
   begin
      if Dimension = 0 then
         return Reverse_Bits (I);
      end if;
      return Sobol_1_Bytes (0, Natural (I and 16#FF#))
        xor Sobol_1_Bytes (1, Natural (Shift_Right (I, 8) and 16#FF#))
        xor Sobol_1_Bytes (2, Natural (Shift_Right (I, 16) and 16#FF#))
        xor Sobol_1_Bytes (3, Natural (Shift_Right (I, 24)));
   end Sobol_Bits;

   function Laine_Karras (X, Seed : Bits_32) return Bits_32 is
      Y : Bits_32 := X + Seed;
   begin
      --  Multiplying by an even constant lets bit k depend only on the bits
      --  below k: in the bit-reversed value, on the bits above it.
      Y := Y xor (Y * 16#6C50_B47C#);
      Y := Y xor (Y * 16#B82F_1E52#);
      Y := Y xor (Y * 16#C7AF_E638#);
      Y := Y xor (Y * 16#8D22_F6E6#);
      return Y;
   end Laine_Karras;

   function Owen_Scramble (X, Seed : Bits_32) return Bits_32 is
     (Reverse_Bits (Laine_Karras (Reverse_Bits (X), Seed)));

   function Permute (I, Length : Natural; Key : Bits_32) return Natural is
      L : constant Bits_32 := Bits_32 (Length);
      P : constant Bits_32 := Key;
      W : Bits_32 := L - 1;
      X : Bits_32 := Bits_32 (I);
   begin
      --  W: the mask of the smallest power of two holding Length values.
      W := W or Shift_Right (W, 1);
      W := W or Shift_Right (W, 2);
      W := W or Shift_Right (W, 4);
      W := W or Shift_Right (W, 8);
      W := W or Shift_Right (W, 16);
      --  Every step is invertible on the bits of W, so the loop walks the
      --  cycle of a bijection of 0 .. W until it falls inside 0 .. L - 1.
      loop
         X := X xor P;
         X := X * 16#E170_893D#;
         X := X xor Shift_Right (P, 16);
         X := X xor Shift_Right (X and W, 4);
         X := X xor Shift_Right (P, 8);
         X := X * 16#0929_EB3F#;
         X := X xor Shift_Right (P, 23);
         X := X xor Shift_Right (X and W, 1);
         X := X * (1 or Shift_Right (P, 27));
         X := X * 16#6935_FA69#;
         X := X xor Shift_Right (X and W, 11);
         X := X * 16#74DC_B303#;
         X := X xor Shift_Right (X and W, 2);
         X := X * 16#9E50_1CC3#;
         X := X xor Shift_Right (X and W, 2);
         X := X * 16#C860_A3DF#;
         X := X and W;
         X := X xor Shift_Right (X, 5);
         exit when X < L;
      end loop;
      if L = W + 1 then
         --  A power of two: the same value as mod, without a division.
         return Natural ((X + P) and W);
      end if;
      return Natural ((X + P) mod L);
   end Permute;

   procedure Grid (Samples : Positive; Columns, Rows : out Positive) is
   begin
      Columns := 1;
      for D in 2 .. Samples loop
         exit when D * D > Samples;
         if Samples mod D = 0 then
            Columns := D;
         end if;
      end loop;
      Rows := Samples / Columns;
   end Grid;

   -------------
   -- Hashing --
   -------------

   Golden : constant Unsigned_64 := 16#9E37_79B9_7F4A_7C15#;

   function Low (K : Unsigned_64) return Bits_32 is
     (Bits_32 (K and 16#FFFF_FFFF#)) with Inline;
   function High (K : Unsigned_64) return Bits_32 is
     (Bits_32 (Shift_Right (K, 32))) with Inline;

   function Unit_Hash (Key : Unsigned_64; I : Unsigned_64)
     return LARGE_FLOAT is
     (To_Unit (High (Random.Mix (Key xor I * Golden)))) with Inline;
   --  A uniform value in [0, 1) hashed from Key and I.

   function Keys_Of (S : in out Pixel_Sampler; Dimension : Natural)
     return Keys
     with Pre => Dimension < Stratified_Dimensions;
   --  The keys of Dimension of the current pixel, from the cache or
   --  computed into it.

   function Keys_Of (S : in out Pixel_Sampler; Dimension : Natural)
     return Keys
   is
      Bit : constant Unsigned_32 := Shift_Left (1, Dimension);
   begin
      if (S.Known and Bit) = 0 then
         declare
            K1 : constant Unsigned_64 := Random.Mix
              (S.Pixel_Key xor Unsigned_64 (Dimension + 1) * Golden);
            K2 : constant Unsigned_64 := Random.Mix (K1);
         begin
            S.Cached (Dimension) :=
              (A => Low (K1), B => High (K1), C => Low (K2), D => High (K2),
               Wide => Random.Mix (K2));
            S.Known := S.Known or Bit;
         end;
      end if;
      return S.Cached (Dimension);
   end Keys_Of;

   function Jitter (K : Keys; J : Natural; Axis : Unsigned_64)
     return LARGE_FLOAT is
     (Unit_Hash (K.Wide, 2 * Unsigned_64 (J) + Axis)) with Inline;
   --  The jitter of point J along Axis (0 or 1) within its stratum.

   ---------------
   -- Operations --
   ---------------

   function Create
     (Kind              : Sampler_Kind;
      Samples_Per_Pixel : Positive;
      Seed              : Random.Unsigned_64) return Pixel_Sampler
   is
      Columns, Rows : Positive;
   begin
      Grid (Samples_Per_Pixel, Columns, Rows);
      return (Kind    => Kind, Count => Samples_Per_Pixel,
              Columns => Columns, Rows => Rows, Seed => Seed,
              others  => <>);
   end Create;

   procedure Start_Pixel_Sample
     (S : in out Pixel_Sampler; X, Y : Natural; Index : Natural) is
   begin
      if X /= S.X or else Y /= S.Y or else S.Pixel_Key = 0 then
         S.X := X;
         S.Y := Y;
         S.Pixel_Key := Random.Mix
           (Random.Mix (S.Seed xor Golden)
            xor (Unsigned_64 (X) or Shift_Left (Unsigned_64 (Y), 32)));
         if S.Pixel_Key = 0 then
            S.Pixel_Key := Golden;
            --  0 marks "not computed".
         end if;
         S.Known := 0;
      end if;
      S.Index := Index;
      S.Dimension := 0;
      S.Has_Fallback := False;
   end Start_Pixel_Sample;

   procedure Uniform (S : in out Pixel_Sampler; Value : out LARGE_FLOAT)
     with Inline
   is
   begin
      if not S.Has_Fallback then
         S.Fallback := Random.Sample_Stream (S.Seed, S.X, S.Y, S.Index);
         S.Has_Fallback := True;
      end if;
      Random.Next_Float (S.Fallback, Value);
   end Uniform;
   --  The next number of the sample's own uniform stream.

   subtype Stratified_Kind is Sampler_Kind range Regular .. Sobol;
   --  Every kind but Random_Sampler, which the Gets hand to the uniform
   --  stream before they look at the kind.

   procedure Get_1D (S : in out Pixel_Sampler; Value : out LARGE_FLOAT) is
      N : constant Natural := S.Count;
      I : constant Natural := S.Index;
   begin
      if S.Kind = Random_Sampler or else S.Dimension >= Stratified_Dimensions
      then
         Uniform (S, Value);
      else
         declare
            K : constant Keys := Keys_Of (S, S.Dimension);
         begin
            case Stratified_Kind'(S.Kind) is
               when Regular =>
                  Value := (LARGE_FLOAT (Permute (I, N, K.A)) + 0.5)
                    / LARGE_FLOAT (N);
               when Jittered | N_Rooks | Multi_Jittered =>
                  declare
                     J : constant Natural := Permute (I, N, K.A);
                  begin
                     Value := (LARGE_FLOAT (J) + Jitter (K, J, 0))
                       / LARGE_FLOAT (N);
                  end;
               when Hammersley =>
                  Value := (LARGE_FLOAT (Permute (I, N, K.A))
                            + To_Unit (K.B)) / LARGE_FLOAT (N);
               when Sobol =>
                  Value := To_Unit
                    (Owen_Scramble
                       (Reverse_Bits (Owen_Scramble (Bits_32 (I), K.A)),
                        K.B));
            end case;
            Value := Clamp (Value);
         end;
      end if;
      S.Dimension := S.Dimension + 1;
   end Get_1D;

   procedure Get_2D (S : in out Pixel_Sampler; U, V : out LARGE_FLOAT) is
      N : constant Natural := S.Count;
      I : constant Natural := S.Index;
   begin
      if S.Kind = Random_Sampler
        or else S.Dimension + 1 >= Stratified_Dimensions
      then
         Uniform (S, U);
         Uniform (S, V);
      else
         declare
            K       : constant Keys := Keys_Of (S, S.Dimension);
            Columns : constant Positive := S.Columns;
            Rows    : constant Positive := S.Rows;
         begin
            case Stratified_Kind'(S.Kind) is
               when Regular =>
                  declare
                     J : constant Natural := Permute (I, N, K.A);
                  begin
                     U := (LARGE_FLOAT (J mod Columns) + 0.5)
                       / LARGE_FLOAT (Columns);
                     V := (LARGE_FLOAT (J / Columns) + 0.5)
                       / LARGE_FLOAT (Rows);
                  end;
               when Jittered =>
                  declare
                     J : constant Natural := Permute (I, N, K.A);
                  begin
                     U := (LARGE_FLOAT (J mod Columns)
                           + Jitter (K, J, 0))
                       / LARGE_FLOAT (Columns);
                     V := (LARGE_FLOAT (J / Columns)
                           + Jitter (K, J, 1))
                       / LARGE_FLOAT (Rows);
                  end;
               when N_Rooks =>
                  declare
                     J : constant Natural := Permute (I, N, K.A);
                  begin
                     U := (LARGE_FLOAT (J) + Jitter (K, J, 0))
                       / LARGE_FLOAT (N);
                     V := (LARGE_FLOAT (Permute (J, N, K.B))
                           + Jitter (K, J, 1))
                       / LARGE_FLOAT (N);
                  end;
               when Multi_Jittered =>
                  --  Kensler's correlated multi-jittering: the sub-column
                  --  of a point is a permutation of its cell's row, the
                  --  same for every cell of the row (and likewise for the
                  --  sub-rows), so the set is jittered and n-rooks at once.
                  declare
                     J  : constant Natural := Permute (I, N, K.A);
                     C  : constant Natural := J mod Columns;
                     R  : constant Natural := J / Columns;
                     SX : constant Natural := Permute (C, Columns, K.B);
                     SY : constant Natural := Permute (R, Rows, K.C);
                  begin
                     U := (LARGE_FLOAT (C)
                           + (LARGE_FLOAT (SY) + Jitter (K, J, 0))
                             / LARGE_FLOAT (Rows))
                       / LARGE_FLOAT (Columns);
                     V := (LARGE_FLOAT (R)
                           + (LARGE_FLOAT (SX)
                              + Jitter (K, J, 1))
                             / LARGE_FLOAT (Columns))
                       / LARGE_FLOAT (Rows);
                  end;
               when Hammersley =>
                  declare
                     J : constant Natural := Permute (I, N, K.A);
                  begin
                     U := (LARGE_FLOAT (J) + To_Unit (K.B))
                       / LARGE_FLOAT (N);
                     V := To_Unit
                       (Owen_Scramble (Reverse_Bits (Bits_32 (J)), K.C));
                  end;
               when Sobol =>
                  --  Burley's shuffle: Owen-scrambling the index keeps
                  --  every aligned block of 2^m indices an aligned block,
                  --  so the first 2^m points stay a (0, m, 2)-net.
                  declare
                     J : constant Bits_32 := Owen_Scramble (Bits_32 (I), K.A);
                  begin
                     U := To_Unit (Owen_Scramble (Sobol_Bits (J, 0), K.B));
                     V := To_Unit (Owen_Scramble (Sobol_Bits (J, 1), K.C));
                  end;
            end case;
            U := Clamp (U);
            V := Clamp (V);
         end;
      end if;
      S.Dimension := S.Dimension + 2;
   end Get_2D;

   procedure Skip (S : in out Pixel_Sampler; Count : Natural) is
      U, V : LARGE_FLOAT;
   begin
      if S.Kind = Random_Sampler
        or else S.Dimension + Count > Stratified_Dimensions
      then
         --  Some of them come from the sample's own stream, which has a
         --  state: draw them as the Gets would, and drop them.
         for Pair in 1 .. Count / 2 loop
            Get_2D (S, U, V);
         end loop;
         if Count mod 2 = 1 then
            Get_1D (S, U);
         end if;
      else
         --  Stratified values are pure functions of their dimension.
         S.Dimension := S.Dimension + Count;
      end if;
   end Skip;

   procedure Get_Pixel_2D (S : in out Pixel_Sampler; U, V : out LARGE_FLOAT)
   is
   begin
      Get_2D (S, U, V);
   end Get_Pixel_2D;

end M_Dart.Samplers;
