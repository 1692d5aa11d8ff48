with Ada.Streams;
with Ada.Strings.Fixed;
with Ada.Text_IO;
with M_Dart.Images;
with Test_Support;

package body Tool_Runs is

   function Run_Program
     (Program : String; Arguments : GNAT.OS_Lib.Argument_List; Log : String)
      return Run_Result
   is
      Success : Boolean;
      Code    : Integer;
   begin
      GNAT.OS_Lib.Spawn (Program, Arguments, Log, Success, Code,
                         Err_To_Out => True);
      Test_Support.Assert (Success, "could not run " & Program);
      return (Status => Code,
              Output => To_Unbounded_String (Read_Lines (Log)));
   end Run_Program;

   function Run (Arguments : String; Log : String) return Run_Result is
      Args : GNAT.OS_Lib.Argument_List_Access :=
        GNAT.OS_Lib.Argument_String_To_List (Arguments);
   begin
      return Result : constant Run_Result :=
        Run_Program (Test_Support.Tool_Path, Args.all, Log)
      do
         GNAT.OS_Lib.Free (Args);
      end return;
   end Run;

   function Contains (Where, Part : String) return Boolean is
     (Ada.Strings.Fixed.Index (Where, Part) > 0);

   function Read_Lines (Path : String) return String is
      File   : Ada.Text_IO.File_Type;
      Result : Unbounded_String;
   begin
      Ada.Text_IO.Open (File, Ada.Text_IO.In_File, Path);
      while not Ada.Text_IO.End_Of_File (File) loop
         Append (Result, Ada.Text_IO.Get_Line (File) & ASCII.LF);
      end loop;
      Ada.Text_IO.Close (File);
      return To_String (Result);
   end Read_Lines;

   function Read_Bytes (Path : String) return String is
      Data : constant M_Dart.Images.Byte_Array :=
        M_Dart.Images.Read_File (Path);
      use type Ada.Streams.Stream_Element_Offset;
   begin
      return S : String (1 .. Data'Length) do
         for I in S'Range loop
            S (I) := Character'Val
              (Data (Data'First + Ada.Streams.Stream_Element_Offset (I - 1)));
         end loop;
      end return;
   end Read_Bytes;

   procedure Write_Text (Path, Text : String) is
      File : Ada.Text_IO.File_Type;
   begin
      Ada.Text_IO.Create (File, Ada.Text_IO.Out_File, Path);
      Ada.Text_IO.Put (File, Text);
      Ada.Text_IO.Close (File);
   end Write_Text;

end Tool_Runs;
