with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.CSG: crossings, first hits and normals of every
--  operation worked out by hand on two spheres along the x axis (also from
--  inside, over open and huge ray intervals, nested and transformed);
--  bounds, counts, material and shadow inheritance; and, over seeded random
--  ellipsoids and rays, Contains against the set formula, crossings on the
--  operands' surfaces with alternating inside/outside, outward normals,
--  and the first hit against a dense march of the inside test.

package M_Dart.Objects.CSG.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
   --  The CSG test case.
end M_Dart.Objects.CSG.Tests;
