with AUnit.Test_Suites;

--  Tests of chapter 14 (M_Dart.Acceleration and its children, and their
--  use by M_Dart.Objects.Groups): the BVH, the grid and the linear search
--  against a brute-force loop over every object (each tested on its own,
--  without any box test) on random scenes of spheres, boxes, rotated
--  boxes, triangles, mesh instances, nested groups and a plane, for
--  thousands of random rays, rays from inside boxes, rays parallel to the
--  axes and rays lying in the planes of node and object boxes; any-hit
--  against nearest-hit on random segments; the BVH's structure and its
--  parallel build (the same tree); the grid's cell-count rule against
--  hand-worked resolutions; empty groups, one-object groups, nested
--  groups and Add after Accelerate.

package M_Dart.Acceleration.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Acceleration.Tests;
