package body M_Dart.Random is

   use Interfaces;

   Multiplier : constant Unsigned_64 := 6_364_136_223_846_793_005;

   procedure Next (G : in out Generator; Value : out Unsigned_32) is
      Old        : constant Unsigned_64 := G.State;
      Xor_Shifted : Unsigned_32;
      Rotation   : Natural;
   begin
      G.State := Old * Multiplier + G.Inc;
      Xor_Shifted :=
        Unsigned_32 (Shift_Right (Shift_Right (Old, 18) xor Old, 27)
                     and 16#FFFF_FFFF#);
      Rotation := Natural (Shift_Right (Old, 59));
      Value := Rotate_Right (Xor_Shifted, Rotation);
   end Next;

   function Create (Seed : Unsigned_64; Stream : Unsigned_64 := 0)
     return Generator
   is
      G : Generator := (State => 0, Inc => Shift_Left (Stream, 1) or 1);
      Discard : Unsigned_32;
   begin
      Next (G, Discard);
      G.State := G.State + Seed;
      Next (G, Discard);
      return G;
   end Create;

   function Mix (Key : Unsigned_64) return Unsigned_64 is
      Z : Unsigned_64 := Key + 16#9E37_79B9_7F4A_7C15#;
   begin
      Z := (Z xor Shift_Right (Z, 30)) * 16#BF58_476D_1CE4_E5B9#;
      Z := (Z xor Shift_Right (Z, 27)) * 16#94D0_49BB_1331_11EB#;
      return Z xor Shift_Right (Z, 31);
   end Mix;

   function Sample_Stream
     (Seed : Unsigned_64; X, Y : Natural; Sample_Index : Natural)
      return Generator
   is
      Pixel_Key : constant Unsigned_64 :=
        Mix (Mix (Seed) xor Unsigned_64 (X)) xor
        Shift_Left (Unsigned_64 (Y), 32);
      Key       : constant Unsigned_64 := Mix (Pixel_Key);
   begin
      return Create (Seed   => Mix (Key xor Unsigned_64 (Sample_Index)),
                     Stream => Key);
   end Sample_Stream;

   procedure Next_Float (G : in out Generator; Value : out LARGE_FLOAT) is
      Bits : Unsigned_32;
   begin
      Next (G, Bits);
      Value := LARGE_FLOAT (Bits) * 2.0 ** (-32);
   end Next_Float;

   procedure Next_Below
     (G : in out Generator; Bound : Positive; Value : out Natural)
   is
      B         : constant Unsigned_32 := Unsigned_32 (Bound);
      Threshold : constant Unsigned_32 := (-B) mod B;
      --  Values below Threshold would make the low residues more likely.
      Bits      : Unsigned_32;
   begin
      loop
         Next (G, Bits);
         exit when Bits >= Threshold;
      end loop;
      Value := Natural (Bits mod B);
   end Next_Below;

end M_Dart.Random;
