with AUnit.Test_Suites;

--  Tests of M_Dart.Random: PCG32 against the reference sequence of its
--  author's demo program, uniformity, and reproducible per-sample streams.

package M_Dart.Random.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Random.Tests;
