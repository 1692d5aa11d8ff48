with AUnit.Test_Suites;

--  Tests of M_Dart.Transformations: every constructor on points, vectors
--  and normals against hand-worked values, the order of "*", and round
--  trips and perpendicularity of normals over seeded random compositions.

package M_Dart.Transformations.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Transformations.Tests;
