with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Planes: the infinite plane: hits from both
--  sides, (u, v) modulo 1, flat and infinite bounds, the half-space's
--  crossings and Contains, worked by hand; the property checks over random
--  rays (bounds, the surface, an instance, rays starting on the surface).

package M_Dart.Objects.Planes.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Planes.Tests;
