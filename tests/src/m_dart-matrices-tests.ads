with AUnit.Test_Suites;

--  Tests of M_Dart.Matrices: sums, products, transposes, determinants and
--  inverses of integer matrices worked by hand, singular matrices, and
--  properties (det (A·B) = det A · det B, A·A⁻¹ = I) over seeded random
--  matrices.

package M_Dart.Matrices.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Matrices.Tests;
