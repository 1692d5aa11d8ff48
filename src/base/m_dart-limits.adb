with Ada.Characters.Handling;
with Ada.Environment_Variables;
with Ada.Strings.Unbounded;

package body M_Dart.Limits is

   Current : Amounts := Default;
   Trouble : Ada.Strings.Unbounded.Unbounded_String;

   function Variable (L : Limit) return String is
     ("M_DART_MAX_"
      & (case L is
           when Picture_Pixels => "PIXELS",
           when Nesting_Depth  => "NESTING",
           when Include_Depth  => "INCLUDE_DEPTH",
           when Include_Count  => "INCLUDES",
           when Loop_Passes    => "LOOP_PASSES",
           when Mesh_Elements  => "MESH_ELEMENTS",
           when Memory_Bytes   => "MEMORY"));

   function Value (L : Limit) return Amount is (Current (L));

   function Problem return String is
     (Ada.Strings.Unbounded.To_String (Trouble));

   procedure Reload is
      use Ada.Strings.Unbounded;
   begin
      Trouble := Null_Unbounded_String;
      for L in Limit loop
         Current (L) := Default (L);
         if Ada.Environment_Variables.Exists (Variable (L)) then
            declare
               Given : constant String :=
                 Ada.Environment_Variables.Value (Variable (L));
               V     : Long_Long_Integer := 0;
               Valid : Boolean := Given'Length in 1 .. 18;
            begin
               for C of Given loop
                  Valid := Valid and then Ada.Characters.Handling.Is_Digit (C);
               end loop;
               if Valid then
                  V := Long_Long_Integer'Value (Given);
                  Valid := V >= 1;
               end if;
               if Valid then
                  Current (L) := V;
               elsif Given /= "" and then Length (Trouble) = 0 then
                  Trouble := To_Unbounded_String
                    (Variable (L) & "=" & Given
                     & " is not a whole number from 1 up");
               end if;
            end;
         end if;
      end loop;
   end Reload;

begin
   Reload;
end M_Dart.Limits;
