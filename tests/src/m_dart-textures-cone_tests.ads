with AUnit.Test_Suites;

--  Tests of issue 8's second half: ray cones (the footprint of reflected
--  and refracted rays), bump mapping of textures read by (u, v), MTL
--  map_Bump, textured emission in light sampling, and a textured OBJ
--  rendered with its MTL's picture.

package M_Dart.Textures.Cone_Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Textures.Cone_Tests;
