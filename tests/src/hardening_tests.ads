with AUnit.Test_Suites;

--  Tests of issue 13 (hardening): the output-safety rules of `mdart render
--  -o` and of Images.Write_File_Atomically (a failed write leaves an
--  earlier file untouched, on a full disk too; `mdart render` into a full
--  and into a read-only tmpfs exits 1 and keeps the earlier picture; both
--  skipped with a message where mount is not permitted), the picture-size
--  limit, the parser's nesting limit, a PLY header announcing more than
--  its file holds, and the warning for degenerate triangles.  The mutation run
--  (tests/fuzz/mutate.py) is the other half, run by `make test`.

package Hardening_Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end Hardening_Tests;
