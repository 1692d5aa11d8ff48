with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Disks: disks and annuli: hits, the hole, the
--  rims, (u, v) and dP\/du, exact bounds, worked by hand; the property
--  checks over random rays (bounds, the surface, an instance, rays starting
--  on the surface).

package M_Dart.Objects.Disks.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Disks.Tests;
