with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Isosurfaces and of the `isosurface` of scene
--  files: the stack machine against the same formulas written in Ada; the
--  sphere x² + y² + z² = 1 as an isosurface against the sphere object
--  (hits within 1E-6, normals, crossings); a solid clipped by its box
--  closed by the box's faces; a gyroid's hits on its surface; the scene
--  syntax (a function with `let` values, a twisted torus) and its errors
--  (no lipschitz, unknown names, vectors) with their positions.

package M_Dart.Objects.Isosurfaces.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Isosurfaces.Tests;
