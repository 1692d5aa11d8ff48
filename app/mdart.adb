with Ada.Command_Line;
with Ada.Text_IO;
with M_Dart;
with Mdart_Cluster;
with Mdart_Commands;
with Mdart_Demo;

--  mdart: the M-DART command-line renderer.
--
--     mdart render [SCENE] [options]   render a picture (`mdart render --help`)
--     mdart check SCENE           validate a scene and summarize it
--     mdart demo sampling [-o DIR]  the pictures of book chapter 9
--     mdart --help                what mdart does and how to call it
--     mdart --version             the version
--
--  Exit status: 0 success, 1 bad input or failed output, 2 bad use of the
--  command line, 130 a render interrupted (SIGINT, SIGTERM, the preview
--  window closed).

procedure Mdart is
   use Ada.Command_Line;
   use Ada.Text_IO;

   Usage : constant String :=
     "usage: mdart render [SCENE.mdart] [-o FILE] [--resolution WxH]"
     & " [options]" & ASCII.LF
     & "       mdart check SCENE.mdart" & ASCII.LF
     & "       mdart merge -o PICTURE PART.mdpart..." & ASCII.LF
     & "       mdart submit SCENE.mdart --engine slurm --tasks N [options]"
     & ASCII.LF
     & "       mdart demo sampling [-o DIR] [--size N]" & ASCII.LF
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
         Put_Line ("  render    render a scene file (or the built-in scene) to"
                   & " a picture (.png .ppm .pfm .hdr)");
         Put_Line ("  check     parse and validate a scene file and print a"
                   & " summary, without rendering");
         Put_Line ("  merge     put partial renders (render --tile,"
                   & " --region) together into the picture");
         Put_Line ("  submit    render on a Slurm cluster: a job array of"
                   & " tiles and a merge job");
         Put_Line ("  demo      write the pictures of a chapter of the book"
                   & " (sampling: chapter 9)");
         New_Line;
         Put_Line ("`mdart render --help` lists the options of render.");
         Put_Line ("The scene language: docs/scene-format.md.");
      elsif Command = "--version" or else Command = "-V" then
         Put_Line ("mdart " & M_Dart.Version);
      elsif Command = "render" then
         Set_Exit_Status (Exit_Status (Mdart_Commands.Render));
      elsif Command = "merge" then
         Set_Exit_Status (Exit_Status (Mdart_Cluster.Merge));
      elsif Command = "submit" then
         Set_Exit_Status (Exit_Status (Mdart_Cluster.Submit));
      elsif Command = "check" then
         Set_Exit_Status (Exit_Status (Mdart_Commands.Check));
      elsif Command = "demo" then
         Set_Exit_Status (Exit_Status (Mdart_Demo.Run));
      else
         Put_Line (Standard_Error,
                   "mdart: unknown command '" & Command
                   & "' (try `mdart --help`)");
         Set_Exit_Status (2);
      end if;
   end;
end Mdart;
