with Ada.Command_Line;
with Ada.Text_IO;
with AUnit.Options;
with AUnit.Reporter.Text;
with AUnit.Run;
with AUnit.Test_Results;
with Ada_Containers; use type Ada_Containers.Count_Type;
with All_Suites;

--  Runs every suite, prints AUnit's report and then the closing line
--  "N passed, N failed" that CI reads; exits non-zero when anything failed.

procedure Test_Main is
   procedure Run is new AUnit.Run.Test_Runner_With_Results (All_Suites.Suite);
   Reporter : AUnit.Reporter.Text.Text_Reporter;
   Results  : AUnit.Test_Results.Result;
   Options  : constant AUnit.Options.AUnit_Options :=
     (Global_Timer => True, Test_Case_Timer => False,
      Report_Successes => False, others => <>);
   Passed, Failed : Natural;
begin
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
