with AUnit.Test_Suites;

--  Tests of M_Dart.Polynomials: quadratic roots worked by hand, including
--  the cancellation-prone case and every degenerate branch; cubics and
--  quartics built from known roots (double, triple and quadruple roots,
--  roots ten orders of magnitude apart, random ones) and the interval
--  solver's touching roots and uncertain coefficients.

package M_Dart.Polynomials.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Polynomials.Tests;
