with Ada.Command_Line;
with Ada.Text_IO;
with AUnit.Options;
with AUnit.Reporter.Text;
with AUnit.Run;
with AUnit.Test_Filters;
with AUnit.Test_Results;
with Ada_Containers; use type Ada_Containers.Count_Type;
with All_Suites;

--  Runs every suite, prints AUnit's report and then the closing line
--  "N passed, N failed" that CI reads; exits non-zero when anything failed.
--  With an argument, runs only the test cases whose name (as the suites
--  give it, e.g. "Objects.Tori") starts with that text: `test_main Objects.Tori`.

procedure Test_Main is
   procedure Run is new AUnit.Run.Test_Runner_With_Results (All_Suites.Suite);
   Reporter : AUnit.Reporter.Text.Text_Reporter;
   Results  : AUnit.Test_Results.Result;
   Filter   : aliased AUnit.Test_Filters.Name_Filter;
   Options  : AUnit.Options.AUnit_Options :=
     (Global_Timer => True, Test_Case_Timer => False,
      Report_Successes => False, others => <>);
   Passed, Failed : Natural;
begin
   if Ada.Command_Line.Argument_Count >= 1 then
      AUnit.Test_Filters.Set_Name (Filter, Ada.Command_Line.Argument (1));
      Options.Filter := Filter'Unchecked_Access;
   end if;
   AUnit.Reporter.Text.Set_Use_ANSI_Colors (Reporter, False);
   Run (Reporter, Results, Options);
   Passed := Natural (AUnit.Test_Results.Success_Count (Results));
   Failed := Natural (AUnit.Test_Results.Failure_Count (Results)
                      + AUnit.Test_Results.Error_Count (Results));
   Ada.Text_IO.Put_Line
     (Passed'Image (2 .. Passed'Image'Last) & " passed,"
      & Failed'Image & " failed");
   Ada.Command_Line.Set_Exit_Status
     (if Failed = 0 then Ada.Command_Line.Success
      else Ada.Command_Line.Failure);
end Test_Main;
