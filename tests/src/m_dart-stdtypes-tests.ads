with AUnit.Test_Suites;

--  Tests of M_Dart.StdTypes: the sizes and precision the book relies on,
--  the constants, and that Image prints enough digits to read back.

package M_Dart.StdTypes.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.StdTypes.Tests;
