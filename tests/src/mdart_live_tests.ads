with AUnit.Test_Suites;

--  Tests of the live side of `mdart render` (issue 11), run on the tool as
--  a separate process driven by bash scripts: interruption by a signal and
--  --resume (bit-identical to an uninterrupted render, also when the signal
--  lands in the middle of a one-tile pass: the state is per pixel),
--  refusal of a foreign state file, the same picture with and without
--  --checkpoint (whatever the sampler, 1 sample per pixel too), checkpoints that are always valid PNG files while
--  the render runs, --preview without a display, the preview window under
--  Xvfb (its screenshot against the output picture), the terminal preview
--  under tmux (its colors, the terminal restored after Ctrl-C).  Tests
--  that need Xvfb, ImageMagick or tmux skip with a message when they are
--  missing (.ci/run installs them).  Its suite includes
--  M_Dart.Rendering.Control.Tests (the same features inside one process).

package Mdart_Live_Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end Mdart_Live_Tests;
