with AUnit.Test_Suites;

--  M_Dart.Images.PFM: exact round trips, hand-written files in both byte
--  orders, the bottom-to-top row order, malformed and truncated files, random
--  mutations.

package M_Dart.Images.PFM.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
   --  Every test of the package, as one suite.
end M_Dart.Images.PFM.Tests;
