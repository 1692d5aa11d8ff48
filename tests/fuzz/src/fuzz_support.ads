--  What the fuzzing harnesses (tests/fuzz/) share: an input that is
--  rejected cleanly (the loader's own error) returns normally; any other
--  exception aborts the process, which is what AFL++ counts as a crash.
package Fuzz_Support is

   generic
      with procedure Load (Path : String);
      --  Read and decode the file Path; raise the loader's error
      --  exception for a bad input.
      with function Is_Clean_Rejection (Name : String) return Boolean;
      --  Whether the exception named Name (Ada.Exceptions.Exception_Name)
      --  is the loader's documented error.
   procedure Run;
   --  Load the file named by the first argument of the command line (or,
   --  with a second argument, a copy of it under that name: the readers
   --  go by the extension, and AFL++'s own input file has none; its -f
   --  option gave no coverage here); abort (SIGABRT) on an unexpected
   --  exception.  With the environment variable FUZZ_VERBOSE set, a clean
   --  rejection prints its message ("rejected: ...") on standard error.

end Fuzz_Support;
