with AUnit.Test_Suites;

--  Tests of animation and of partial renders through the mdart tool, run
--  as a separate process (M_DART_BIN): `clock` and `frame` in the scene
--  language; render --frames / --clock / --frame (frame k of a sequence is
--  the single render at clock k/(n-1), byte for byte; the clock moves
--  something); render --tile / --region and merge (tiles and regions
--  merged are the whole render's PFM and PNG bytes, raycast and path;
--  refusals of another scene, a missing tile, an overlap); submit
--  --dry-run and submit through a stand-in sbatch (the real Slurm test is
--  tests/slurm/run.sh).

package Mdart_Cluster_Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end Mdart_Cluster_Tests;
