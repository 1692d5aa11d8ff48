with AUnit.Test_Suites;

--  Tests of M_Dart.Mesh_Files: OBJ, MTL and PLY (ASCII and both binary
--  byte orders) written by the tests, every index and list form, and
--  malformed files with their exact messages; the shared Stanford bunny
--  when it is there.

package M_Dart.Mesh_Files.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Mesh_Files.Tests;
