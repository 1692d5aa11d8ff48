with Ada.Directories;
with Ada.Exceptions;
with Ada.Strings.Unbounded;
with M_Dart.Scene_Files.Lexer;
with M_Dart.Scene_Files.Parsing;
with M_Dart.Scene_Files.Parsing.Statements;

package body M_Dart.Scene_Files is

   procedure Parse
     (Text, Name, Folder, Full_Name : String; Into : out Scenes.World;
      Time : Animation_Time)
   is
      P : Parsing.Parser;
   begin
      P.Time := Time;
      begin
         Lexer.Tokenize (P.Stream, Text, Name, Folder, Full_Name);
         --  The files read so far: the scene (when it is a file) and its
         --  includes; the parser adds meshes and pictures.
         for I in 1 .. Natural (P.Stream.Files.Length) loop
            if I > 1 or else Full_Name /= "" then
               Scenes.Add_Input
                 (P.World,
                  Ada.Strings.Unbounded.To_String
                    (P.Stream.Files.Element (I).Name),
                  (if I = 1 then Scenes.Scene_File
                   else Scenes.Included_File));
            end if;
         end loop;
         Parsing.Statements.Scene (P);
      exception
         when Scene_Error =>
            raise;
         when E : others =>
            --  A failure below the parser (a contract of a constructor, a
            --  numeric overflow, the stack) is reported where it happened.
            declare
               Where : constant String :=
                 (if P.Stream.Tokens.Is_Empty or else P.Stream.Files.Is_Empty
                  then Name & ":1:1"
                  else Lexer.Position
                    (P.Stream,
                     P.Stream.Tokens
                       (Positive'Min (P.Pos, P.Stream.Tokens.Last_Index))));
            begin
               raise Scene_Error with Where & ": error: internal error ("
                 & Ada.Exceptions.Exception_Name (E) & ": "
                 & Ada.Exceptions.Exception_Message (E) & ")";
            end;
      end;
      Into := P.World;
   end Parse;

   procedure Load
     (Path : String; Into : out Scenes.World;
      Time : Animation_Time := Still)
   is
      Text, Problem : Ada.Strings.Unbounded.Unbounded_String;
      use type Ada.Strings.Unbounded.Unbounded_String;
   begin
      Lexer.Read_File (Path, Text, Problem);
      if Problem /= Ada.Strings.Unbounded.Null_Unbounded_String then
         raise Scene_Error with Path & ": error: "
           & Ada.Strings.Unbounded.To_String (Problem);
      end if;
      Parse (Ada.Strings.Unbounded.To_String (Text), Path,
             Lexer.Folder_Of (Path),
             Ada.Directories.Full_Name (Path), Into, Time);
   end Load;

   procedure Load_String
     (Text : String; Name : String; Into : out Scenes.World;
      Folder : String := "."; Time : Animation_Time := Still) is
   begin
      Parse (Text, Name, Folder, "", Into, Time);
   end Load_String;

end M_Dart.Scene_Files;
