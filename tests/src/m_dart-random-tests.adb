with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;

package body M_Dart.Random.Tests is

   use AUnit.Test_Cases.Registration;
   use type Interfaces.Unsigned_32;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Random"));

   procedure Test_Reference_Sequence (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  pcg32-demo.c: pcg32_srandom_r (&rng, 42, 54), then six outputs.
      Expected : constant array (1 .. 6) of Unsigned_32 :=
        [16#A15C_02B7#, 16#7B47_F409#, 16#BA1D_3330#, 16#83D2_F293#,
         16#BFA4_784B#, 16#CBED_606E#];
      G     : Generator := Create (Seed => 42, Stream => 54);
      Value : Unsigned_32;
   begin
      for I in Expected'Range loop
         Next (G, Value);
         Assert (Value = Expected (I),
                 "PCG32 output" & I'Image & " differs from the reference");
      end loop;
   end Test_Reference_Sequence;

   procedure Test_Uniformity (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Bins   : constant := 16;
      Draws  : constant := 160_000;
      Counts : array (0 .. Bins - 1) of Natural := [others => 0];
      G      : Generator := Create (7);
      V      : Natural;
      X      : LARGE_FLOAT;
      Chi2   : LARGE_FLOAT := 0.0;
      Mean   : constant LARGE_FLOAT := LARGE_FLOAT (Draws / Bins);
   begin
      for I in 1 .. Draws loop
         Next_Below (G, Bins, V);
         Counts (V) := Counts (V) + 1;
         Next_Float (G, X);
         Assert (X >= 0.0 and then X < 1.0, "Next_Float in [0, 1)");
      end loop;
      for C of Counts loop
         Chi2 := Chi2 + (LARGE_FLOAT (C) - Mean) ** 2 / Mean;
      end loop;
      --  15 degrees of freedom: P (chi² > 37.7) = 0.001.
      Assert (Chi2 < 37.7, "chi-square of Next_Below too large:"
              & LARGE_FLOAT'Image (Chi2));
   end Test_Uniformity;

   procedure Test_Sample_Streams (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      function First (Seed : Unsigned_64; X, Y, S : Natural)
        return Unsigned_32
      is
         G : Generator := Sample_Stream (Seed, X, Y, S);
         V : Unsigned_32;
      begin
         Next (G, V);
         return V;
      end First;
      Base : constant Unsigned_32 := First (1, 10, 20, 3);
   begin
      Assert (First (1, 10, 20, 3) = Base, "the same sample replays");
      Assert (First (2, 10, 20, 3) /= Base, "seed matters");
      Assert (First (1, 11, 20, 3) /= Base, "x matters");
      Assert (First (1, 10, 21, 3) /= Base, "y matters");
      Assert (First (1, 10, 20, 4) /= Base, "sample index matters");
      Assert (First (1, 20, 10, 3) /= Base, "x and y are not symmetric");
   end Test_Sample_Streams;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Reference_Sequence'Access,
                        "PCG32 reference sequence");
      Register_Routine (T, Test_Uniformity'Access, "uniformity");
      Register_Routine (T, Test_Sample_Streams'Access,
                        "per-sample streams");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Random.Tests;
