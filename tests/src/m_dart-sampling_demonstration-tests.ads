with AUnit.Test_Suites;

--  Tests of the chapter 9 sampling demonstration: the signal, the mapping
--  to gray, and that jittered supersampling is closer to the true pixel
--  averages than one sample per pixel.

package M_Dart.Sampling_Demonstration.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Sampling_Demonstration.Tests;
