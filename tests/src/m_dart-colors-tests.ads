with AUnit.Test_Suites;

--  Tests of M_Dart.Colors: sRGB against published values and exact 8-bit
--  round trips, tone mappers against their formulas worked by hand.

package M_Dart.Colors.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Colors.Tests;
