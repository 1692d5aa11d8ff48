with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Blobs: a single ball and a single capsule are
--  the sphere and capsule of the radius the threshold predicts (worked by
--  hand), with their normals; random blobs of many balls and capsules,
--  positive and negative, hit on the surface (field = threshold to 1E-6
--  relative), never missed where dense marching of the field (an
--  independent method) finds a crossing, the first hit never beyond
--  marching's first crossing, normals equal to the numerical gradient,
--  the hierarchy and the brute-force path agree; more overlapping
--  components along a ray than the per-ray array holds; crossings and
--  Contains agree (closed, for CSG); a blob minus a box.

package M_Dart.Objects.Blobs.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Blobs.Tests;
