with AUnit.Test_Suites;

--  M_Dart.Images.HDR: the RGBE conversion against worked values, round trips
--  within the RGBE precision, hand-written flat, new-style and old-style run-
--  length scanlines, orientations, malformed files, random mutations.

package M_Dart.Images.HDR.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
   --  Every test of the package, as one suite.
end M_Dart.Images.HDR.Tests;
