with Ada.Strings.Fixed;
with Ada.Text_IO;

package body Process_Info is

   function Peak_Memory_Bytes return Long_Long_Integer is
      use Ada.Text_IO;
      File : File_Type;
   begin
      Open (File, In_File, "/proc/self/status");
      while not End_Of_File (File) loop
         declare
            Line : String := Get_Line (File);
         begin
            for C of Line loop
               if C = ASCII.HT then
                  C := ' ';
               end if;
            end loop;
            if Line'Length > 6 and then Line (Line'First .. Line'First + 5)
              = "VmHWM:"
            then
               Close (File);
               declare
                  Digits_Part : constant String := Ada.Strings.Fixed.Trim
                    (Line (Line'First + 6 .. Line'Last), Ada.Strings.Both);
                  Space : constant Natural :=
                    Ada.Strings.Fixed.Index (Digits_Part, " ");
               begin
                  return 1024 * Long_Long_Integer'Value
                    (Digits_Part (Digits_Part'First .. Space - 1));
               end;
            end if;
         end;
      end loop;
      Close (File);
      return 0;
   exception
      when others =>
         if Is_Open (File) then
            Close (File);
         end if;
         return 0;
   end Peak_Memory_Bytes;

end Process_Info;
