with AUnit.Assertions;
with Ada.Directories;
with Ada.Environment_Variables;

package body Test_Support is

   use type Interfaces.Unsigned_64;

   procedure Assert_Near
     (Actual, Expected : LARGE_FLOAT; Tolerance : LARGE_FLOAT;
      Message : String) is
   begin
      AUnit.Assertions.Assert
        (abs (Actual - Expected) <= Tolerance,
         Message & ": expected " & Image (Expected) & ", got "
         & Image (Actual) & " (tolerance " & Image (Tolerance) & ")");
   end Assert_Near;

   procedure Assert_Near
     (Actual, Expected : Point3D; Tolerance : LARGE_FLOAT; Message : String)
   is
   begin
      AUnit.Assertions.Assert
        (Nearly_Equal (Actual, Expected, Tolerance),
         Message & ": expected " & Image (Expected) & ", got "
         & Image (Actual));
   end Assert_Near;

   procedure Assert_Near
     (Actual, Expected : Vector3D; Tolerance : LARGE_FLOAT; Message : String)
   is
   begin
      AUnit.Assertions.Assert
        (Nearly_Equal (Actual, Expected, Tolerance),
         Message & ": expected " & Image (Expected) & ", got "
         & Image (Actual));
   end Assert_Near;

   procedure Assert_Near
     (Actual, Expected : Normal3D; Tolerance : LARGE_FLOAT; Message : String)
   is
   begin
      Assert_Near (To_Vector (Actual), To_Vector (Expected), Tolerance,
                   Message);
   end Assert_Near;

   procedure Assert (Condition : Boolean; Message : String) is
   begin
      AUnit.Assertions.Assert (Condition, Message);
   end Assert;

   Big : LARGE_FLOAT := LARGE_FLOAT'Last with Volatile, Export;

   function Positive_Infinity return LARGE_FLOAT is (Big * 2.0);
   function Quiet_NaN return LARGE_FLOAT is (Positive_Infinity - Positive_Infinity);

   function Make (Seed : Interfaces.Unsigned_64) return Random_Source is
     (State => Seed);

   procedure Uniform
     (Source : in out Random_Source; Low, High : LARGE_FLOAT;
      Value : out LARGE_FLOAT)
   is
      Z : Interfaces.Unsigned_64;
   begin
      Source.State := Source.State + 16#9E37_79B9_7F4A_7C15#;
      Z := Source.State;
      Z := (Z xor Interfaces.Shift_Right (Z, 30)) * 16#BF58_476D_1CE4_E5B9#;
      Z := (Z xor Interfaces.Shift_Right (Z, 27)) * 16#94D0_49BB_1331_11EB#;
      Z := Z xor Interfaces.Shift_Right (Z, 31);
      Value := Low + (High - Low)
        * LARGE_FLOAT (Interfaces.Shift_Right (Z, 11)) / 2.0 ** 53;
   end Uniform;

   function Tool_Path return String is
     (if Ada.Environment_Variables.Exists ("M_DART_BIN")
      then Ada.Environment_Variables.Value ("M_DART_BIN")
      else "build/bin/checked/mdart");

   function Shared_Assets return String is
   begin
      if Ada.Directories.Exists ("../shared/assets") then
         return "../shared/assets";
      elsif Ada.Directories.Exists ("../../shared/assets") then
         return "../../shared/assets";
      else
         return "";
      end if;
   end Shared_Assets;

   function Scratch (Name : String) return String is
      Folder : constant String := "build/test-output";
   begin
      if not Ada.Directories.Exists (Folder) then
         Ada.Directories.Create_Path (Folder);
      end if;
      return Folder & "/" & Name;
   end Scratch;

end Test_Support;
