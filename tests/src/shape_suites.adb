with M_Dart.Objects.Boxes.Tests;
with M_Dart.Objects.Cylinders.Tests;
with M_Dart.Objects.Cones.Tests;
with M_Dart.Objects.Tori.Tests;
with M_Dart.Objects.Planes.Tests;
with M_Dart.Objects.Disks.Tests;
with M_Dart.Objects.Rectangles.Tests;
with M_Dart.Objects.Triangles.Tests;

package body Shape_Suites is

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (M_Dart.Objects.Boxes.Tests.Suite);
      Result.Add_Test (M_Dart.Objects.Cylinders.Tests.Suite);
      Result.Add_Test (M_Dart.Objects.Cones.Tests.Suite);
      Result.Add_Test (M_Dart.Objects.Tori.Tests.Suite);
      Result.Add_Test (M_Dart.Objects.Planes.Tests.Suite);
      Result.Add_Test (M_Dart.Objects.Disks.Tests.Suite);
      Result.Add_Test (M_Dart.Objects.Rectangles.Tests.Suite);
      Result.Add_Test (M_Dart.Objects.Triangles.Tests.Suite);
      return Result;
   end Suite;

end Shape_Suites;
