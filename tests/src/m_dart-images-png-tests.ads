with AUnit.Test_Suites;

--  M_Dart.Images.PNG: hand-made files (every filter, color type, bit depth,
--  Adam7, chunk layout) against known pixels, round trips, an independent
--  decoder (tests/scripts/png_check.py, pngcheck), every kind of malformed
--  file, and random mutations.

package M_Dart.Images.PNG.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
   --  Every test of the package, as one suite.
end M_Dart.Images.PNG.Tests;
