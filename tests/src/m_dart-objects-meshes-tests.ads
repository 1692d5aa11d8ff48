with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Meshes: hits on a cube and a tetrahedron
--  against hand-worked values, closedness, Contains against the analytic
--  solids, the BVH against a brute-force test of every triangle by another
--  method, rays through edges and vertices, and normal, uv and dP/du
--  interpolation.

package M_Dart.Objects.Meshes.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Meshes.Tests;
