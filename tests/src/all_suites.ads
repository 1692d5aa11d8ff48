with AUnit.Test_Suites;

--  The list of every test suite of M-DART.  Add a suite here when you add a
--  test package.

package All_Suites is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end All_Suites;
