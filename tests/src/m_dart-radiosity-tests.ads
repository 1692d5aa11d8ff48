with AUnit.Test_Suites;

--  Radiosity (book chapter 16): form factors against Howell's closed
--  forms, reciprocity and closed rows, the geometric series of an
--  enclosure, agreement with the path tracer on the Cornell box, and the
--  save/load round trip.  Test names start with "Radiosity".

package M_Dart.Radiosity.Tests is

   function Suite return AUnit.Test_Suites.Access_Test_Suite;

end M_Dart.Radiosity.Tests;
