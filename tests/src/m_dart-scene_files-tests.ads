with AUnit.Test_Suites;

--  Tests of M_Dart.Scene_Files: every statement and parameter checked in
--  the World it builds (rays cast at the objects, hit points worked out by
--  hand), expressions against hand values, scoping, loops, includes,
--  sharing, every error message with its position, and a seeded fuzz test
--  of mutated scenes.

package M_Dart.Scene_Files.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Scene_Files.Tests;
