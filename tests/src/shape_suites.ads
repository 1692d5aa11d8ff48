with AUnit.Test_Suites;

--  The suites of the shapes of chapter 8 (one test package per shape),
--  gathered so that All_Suites registers them with one line.

package Shape_Suites is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end Shape_Suites;
