with AUnit.Test_Suites;

--  Tests of M_Dart.Math3D: every operation against hand-worked values, and
--  properties over seeded random inputs.

package M_Dart.Math3D.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Math3D.Tests;
