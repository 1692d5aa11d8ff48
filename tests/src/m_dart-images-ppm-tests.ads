with AUnit.Test_Suites;

--  M_Dart.Images.PPM: hand-written P1 .. P6 files against known pixels, round
--  trips, malformed headers and truncated data, random mutations.

package M_Dart.Images.PPM.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
   --  Every test of the package, as one suite.
end M_Dart.Images.PPM.Tests;
