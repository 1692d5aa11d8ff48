with AUnit.Test_Suites;

--  Tests of the chapter 7 sphere tracer: intersections, normals and shaded
--  pixels of a transformed unit sphere against the ellipsoid's equation
--  solved directly in world space, and the book's question whether t is
--  the same in object and world space.

package M_Dart.Sphere_Tracer.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Sphere_Tracer.Tests;
