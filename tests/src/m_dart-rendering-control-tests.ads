with AUnit.Test_Suites;

--  Tests of M_Dart.Rendering.Control inside one process: a render stopped
--  in the middle of a pass (by its canvas, from a worker task) and resumed
--  from its state file gives the uninterrupted render's pixels bit for bit,
--  whatever the sampler, threads and tiles of either part; a resumed
--  render's time limit counts the time of the earlier run; state files
--  with values that are no numbers or pixels with too many passes are
--  refused.

package M_Dart.Rendering.Control.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Rendering.Control.Tests;
