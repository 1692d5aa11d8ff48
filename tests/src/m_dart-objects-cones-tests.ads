with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Cones: the cone, the frustum narrowing and
--  widening upwards, open and capped; side and cap hits, the apex, rays
--  along the axis, tangents, surface starts and bounds worked by hand;
--  the property checks over random rays.

package M_Dart.Objects.Cones.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Cones.Tests;
