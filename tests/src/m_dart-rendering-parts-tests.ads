with AUnit.Test_Suites;

--  Tests of partial renders (M_Dart.Rendering.Parts and the Region of
--  Rendering.Render): a region's pixels are exactly the whole render's
--  (raycast and path, several region shapes, other threads and tiles,
--  progressive passes), tiles are bands that cover the picture once, a
--  merge of parts written and read back is bit-identical to the whole
--  render (PFM bytes), and a merge refuses parts of another scene, a
--  missing tile, an overlap and broken files, naming them.

package M_Dart.Rendering.Parts.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Rendering.Parts.Tests;
