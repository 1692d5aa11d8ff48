with Ada.Command_Line;
with Ada.Text_IO;
with M_Dart;
with Mdart_Commands;

--  mdart: the M-DART command-line renderer.
--
--     mdart render [options]      render a picture (see `mdart render --help`)
--     mdart --help                what mdart does and how to call it
--     mdart --version             the version
--
--  Exit status: 0 success, 1 bad input or failed output, 2 bad use of the
--  command line.

procedure Mdart is
   use Ada.Command_Line;
   use Ada.Text_IO;

   Usage : constant String :=
     "usage: mdart render [-o FILE] [--resolution WxH] [options]" & ASCII.LF
     & "       mdart --help | --version";
begin
   if Argument_Count = 0 then
      Put_Line (Standard_Error, Usage);
      Set_Exit_Status (2);
      return;
   end if;

   declare
      Command : constant String := Argument (1);
   begin
      if Command = "--help" or else Command = "-h" or else Command = "help"
      then
         Put_Line ("mdart " & M_Dart.Version
                   & ": the M-DART ray tracer, written in Ada.");
         New_Line;
         Put_Line (Usage);
         New_Line;
         Put_Line ("commands:");
         Put_Line ("  render    render the built-in default scene to a"
                   & " picture (.png .ppm .pfm .hdr)");
         New_Line;
         Put_Line ("`mdart render --help` lists the options of render.");
      elsif Command = "--version" or else Command = "-V" then
         Put_Line ("mdart " & M_Dart.Version);
      elsif Command = "render" then
         Set_Exit_Status (Exit_Status (Mdart_Commands.Render));
      else
         Put_Line (Standard_Error,
                   "mdart: unknown command '" & Command
                   & "' (try `mdart --help`)");
         Set_Exit_Status (2);
      end if;
   end;
end Mdart;
