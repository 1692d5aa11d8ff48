with Interfaces;
with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Math3D;   use M_Dart.Math3D;

--  Helpers shared by the test packages: comparisons with a tolerance that
--  say what differed, a seeded random source for property tests, and where
--  to find the built tool and the shared assets.

package Test_Support is

   procedure Assert_Near
     (Actual, Expected : LARGE_FLOAT; Tolerance : LARGE_FLOAT;
      Message : String);
   --  Fail with "Message: expected E, got A (tolerance T)" unless
   --  |Actual - Expected| <= Tolerance.

   procedure Assert_Near
     (Actual, Expected : Point3D; Tolerance : LARGE_FLOAT; Message : String);
   procedure Assert_Near
     (Actual, Expected : Vector3D; Tolerance : LARGE_FLOAT; Message : String);
   procedure Assert_Near
     (Actual, Expected : Normal3D; Tolerance : LARGE_FLOAT; Message : String);
   --  Component-wise, absolute tolerance.

   procedure Assert (Condition : Boolean; Message : String);
   --  AUnit's Assert, under a short name.

   function Positive_Infinity return LARGE_FLOAT;
   function Quiet_NaN return LARGE_FLOAT;
   --  IEEE +infinity and a quiet Quiet_NaN, made at run time (a static expression
   --  that overflows is illegal Ada).

   type Random_Source is private;
   --  A deterministic generator for property tests (SplitMix64), so that a
   --  failure repeats.

   function Make (Seed : Interfaces.Unsigned_64) return Random_Source;
   procedure Uniform
     (Source : in out Random_Source; Low, High : LARGE_FLOAT;
      Value : out LARGE_FLOAT);
   --  A value uniformly distributed in [Low, High).

   function Tool_Path return String;
   --  The mdart executable under test: $M_DART_BIN, else
   --  build/bin/checked/mdart.

   function Shared_Assets return String;
   --  The folder of the shared meshes (../shared/assets), or "" when it is
   --  absent (tests that need it then skip with a message).

   function Scratch (Name : String) return String;
   --  A path for a test's temporary file: build/test-output/Name (the folder
   --  is created on first use).

private
   type Random_Source is record
      State : Interfaces.Unsigned_64 := 0;
   end record;
end Test_Support;
