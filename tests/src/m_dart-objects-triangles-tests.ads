with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Triangles: single triangles (Möller–Trumbore):
--  hits from both sides, edges, winding, barycentric (u, v), precision far
--  from the origin, worked by hand; the property checks over random rays
--  (bounds, the surface, an instance, rays starting on the surface).

package M_Dart.Objects.Triangles.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Triangles.Tests;
