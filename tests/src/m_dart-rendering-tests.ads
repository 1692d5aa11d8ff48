with AUnit.Test_Suites;

--  Tests of M_Dart.Rendering and the ray-cast integrator: a scene whose
--  every pixel is worked out analytically (a sphere over a plane lit by a
--  directional light, with its shadow), the Phong highlight against its
--  formula, and the same picture whatever the number of threads.

package M_Dart.Rendering.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Rendering.Tests;
