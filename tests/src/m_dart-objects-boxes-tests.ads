with AUnit.Test_Suites;

--  Tests of M_Dart.Objects.Boxes: hits, misses, touching and grazing rays,
--  the t interval and faces worked by hand; bounds, the surface, an
--  instance, crossings and rays leaving the surface over random rays.

package M_Dart.Objects.Boxes.Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end M_Dart.Objects.Boxes.Tests;
