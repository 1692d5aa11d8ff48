with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with GNAT.OS_Lib;

--  Running the mdart tool (or another program) from the tests and reading
--  what it printed; small file helpers the command-line suites share.

package Tool_Runs is

   type Run_Result is record
      Status : Integer;
      Output : Unbounded_String;
   end record;
   --  The exit status of a run and everything it printed.

   function Run_Program
     (Program : String; Arguments : GNAT.OS_Lib.Argument_List; Log : String)
      return Run_Result;
   --  Run Program with Arguments, standard output and error both into the
   --  file Log; fail the test if it cannot be started.

   function Run (Arguments : String; Log : String) return Run_Result;
   --  Run the tool under test (Test_Support.Tool_Path) with Arguments,
   --  split at spaces as GNAT.OS_Lib.Argument_String_To_List does, its
   --  output into Log.

   function Text (R : Run_Result) return String is (To_String (R.Output));
   --  What the run printed.

   function Contains (Where, Part : String) return Boolean;
   --  Whether Part occurs in Where.

   function Contains (R : Run_Result; Part : String) return Boolean is
     (Contains (Text (R), Part));
   --  Whether the run printed Part.

   function Read_Lines (Path : String) return String;
   --  The text file Path, each line ended by LF.

   function Read_Bytes (Path : String) return String;
   --  The file Path byte for byte.

   procedure Write_Text (Path, Text : String);
   --  Create the text file Path holding Text (Ada.Text_IO ends the last
   --  line).

end Tool_Runs;
