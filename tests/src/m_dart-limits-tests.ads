with AUnit.Test_Suites;

--  Tests of M_Dart.Limits (issue 13, item 3): for each limit, an input
--  over it is refused with a message naming the environment variable that
--  raises it, and the same input goes through once the variable raises it
--  (expression and CSG nesting, include depth and count, loop passes, PLY
--  and OBJ element counts, the memory estimate of a picture, a mesh and a
--  render); a PLY header declaring more elements than its file can hold
--  is refused before any allocation; `settings { output }` naming the
--  scene file or a folder is refused like `-o`.

package M_Dart.Limits.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Limits.Tests;
