with M_Dart.Objects.Boxes.Tests;

package body Shape_Suites is

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (M_Dart.Objects.Boxes.Tests.Suite);
      return Result;
   end Suite;

end Shape_Suites;
