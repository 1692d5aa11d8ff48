with AUnit.Test_Suites;

--  M_Dart.Images.Files: the format chosen by the extension, the display
--  transform for 8-bit formats and exposure only for float formats, unknown
--  extensions and unwritable paths.

package M_Dart.Images.Files.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
   --  Every test of the package, as one suite.
end M_Dart.Images.Files.Tests;
