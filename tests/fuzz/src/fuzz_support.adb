with Ada.Command_Line;
with Ada.Environment_Variables;
with Ada.Exceptions;
with Ada.Text_IO;
with GNAT.OS_Lib;

package body Fuzz_Support is

   procedure Run is
   begin
      if Ada.Command_Line.Argument_Count not in 1 .. 2 then
         Ada.Text_IO.Put_Line (Ada.Text_IO.Standard_Error,
                               "usage: " & Ada.Command_Line.Command_Name
                               & " FILE [COPY_AS]");
         Ada.Command_Line.Set_Exit_Status (2);
         return;
      end if;
      if Ada.Command_Line.Argument_Count = 1 then
         Load (Ada.Command_Line.Argument (1));
      else
         declare
            Copied : Boolean;
         begin
            GNAT.OS_Lib.Copy_File
              (Ada.Command_Line.Argument (1), Ada.Command_Line.Argument (2),
               Copied, Mode => GNAT.OS_Lib.Overwrite);
            if Copied then
               Load (Ada.Command_Line.Argument (2));
            end if;
         end;
      end if;
   exception
      when E : others =>
         if not Is_Clean_Rejection (Ada.Exceptions.Exception_Name (E)) then
            Ada.Text_IO.Put_Line (Ada.Text_IO.Standard_Error,
                                  "crash: "
                                  & Ada.Exceptions.Exception_Information (E));
            GNAT.OS_Lib.OS_Abort;
         elsif Ada.Environment_Variables.Exists ("FUZZ_VERBOSE") then
            Ada.Text_IO.Put_Line (Ada.Text_IO.Standard_Error,
                                  "rejected: "
                                  & Ada.Exceptions.Exception_Message (E));
         end if;
   end Run;

end Fuzz_Support;
