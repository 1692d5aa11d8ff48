with AUnit.Test_Suites;

--  Tests of the mdart command-line tool, run as a separate process: exit
--  statuses, messages, and that a failed render leaves no file.

package Mdart_Cli_Tests is
   function Suite return AUnit.Test_Suites.Access_Test_Suite;
end Mdart_Cli_Tests;
