with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Tori: crossings, normals and (u, v) at known
--  points, tangent and grazing rays, rays starting on the surface, the
--  spindle torus; thousands of random rays compared with a dense ray
--  marching of the implicit function (independent of the quartic solver),
--  rays grazing the silhouette, and the common property checks.

package M_Dart.Objects.Tori.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Tori.Tests;
