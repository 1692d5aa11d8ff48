with Ada.Numerics;
with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;

package body M_Dart.StdTypes.Tests is

   use AUnit.Test_Cases.Registration;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("StdTypes"));

   procedure Test_Sizes (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Assert (Integer_16'Size = 16 and then Integer_32'Size = 32
              and then Integer_64'Size = 64, "integer sizes");
      Assert (Float_32'Digits >= 6 and then Float_64'Digits >= 15
              and then Float_96'Digits >= 18, "float precision");
      Assert (LARGE_FLOAT'Machine_Mantissa = 53, "LARGE_FLOAT is IEEE double");
      Assert (SMALL_FLOAT'Machine_Mantissa = 24, "SMALL_FLOAT is IEEE single");
   end Test_Sizes;

   procedure Test_Constants (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Pi : constant := Ada.Numerics.Pi;
   begin
      Assert_Near (MyPI, 3.141_592_653_589_793, 1.0E-15, "MyPI");
      Assert_Near (MyPI2, 2.0 * Pi, 1.0E-15, "MyPI2");
      Assert_Near (MyPI_Inv * MyPI, 1.0, 1.0E-15, "MyPI_Inv");
      Assert_Near (MyPI2_Inv * MyPI2, 1.0, 1.0E-15, "MyPI2_Inv");
      Assert_Near (MyPI_Half, 1.570_796_326_794_896_6, 1.0E-15, "MyPI_Half");
      Assert_Near (MyPI_Third * 3.0, Pi, 1.0E-15, "MyPI_Third");
      Assert_Near (MyPI_Quart, 0.785_398_163_397_448_3, 1.0E-15,
                   "MyPI_Quart");
   end Test_Constants;

   procedure Test_Image (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (5);
      X      : LARGE_FLOAT;
   begin
      Assert (Image (1.0) = " 1.0000000000000000E+00", "Image (1.0) = '"
              & Image (1.0) & "'");
      Assert (Image (-0.5) = "-5.0000000000000000E-01", "Image (-0.5) = '"
              & Image (-0.5) & "'");
      for I in 1 .. 1_000 loop
         Uniform (Source, -1.0E6, 1.0E6, X);
         Assert (LARGE_FLOAT'Value (Image (X)) = X,
                 "Image must read back exactly: " & Image (X));
      end loop;
   end Test_Image;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Sizes'Access, "sizes and precision");
      Register_Routine (T, Test_Constants'Access, "the MyPI constants");
      Register_Routine (T, Test_Image'Access, "Image reads back exactly");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.StdTypes.Tests;
