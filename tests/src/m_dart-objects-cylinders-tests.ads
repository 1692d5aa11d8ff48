with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Cylinders, capped and open: side and cap hits,
--  rays along the axis, tangent rays, rays starting on the surface, placed
--  cylinders and their (u, v) worked by hand; bounds, the surface, an
--  instance, crossings and surface starts over random rays.

package M_Dart.Objects.Cylinders.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Cylinders.Tests;
