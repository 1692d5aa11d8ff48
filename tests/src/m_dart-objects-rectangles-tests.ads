with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Rectangles: parallelograms: hits, edges and
--  corners, (u, v) = (a, b), bounds, worked by hand; the property checks
--  over random rays (bounds, the surface, an instance, rays starting on the
--  surface).

package M_Dart.Objects.Rectangles.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Rectangles.Tests;
