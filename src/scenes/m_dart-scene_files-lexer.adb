with Ada.Characters.Handling; use Ada.Characters.Handling;
with Ada.Directories;
with Ada.Exceptions;
with Ada.Streams.Stream_IO;
with Ada.Strings.Fixed;
with M_Dart.Limits;

package body M_Dart.Scene_Files.Lexer is

   function Image (N : Integer) return String is
     (Ada.Strings.Fixed.Trim (Integer'Image (N), Ada.Strings.Left));

   function Position (Stream : Token_Stream; T : Token) return String is
     (To_String (Stream.Files (T.File).Name) & ":" & Image (T.Line) & ":"
      & Image (T.Column));

   procedure Fail (Stream : Token_Stream; T : Token; Message : String) is
   begin
      raise Scene_Error with Position (Stream, T) & ": error: " & Message;
   end Fail;

   function Resolve (Folder, Path : String) return String is
   begin
      if Path'Length > 0 and then Path (Path'First) = '/' then
         return Path;
      elsif Folder = "" or else Folder = "." then
         return Path;
      elsif Folder (Folder'Last) = '/' then
         return Folder & Path;
      else
         return Folder & "/" & Path;
      end if;
   end Resolve;

   function Folder_Of (Path : String) return String is
   begin
      for I in reverse Path'Range loop
         if Path (I) = '/' then
            return (if I = Path'First then "/"
                    else Path (Path'First .. I - 1));
         end if;
      end loop;
      return ".";
   end Folder_Of;

   procedure Read_File (Path : String; Text : out Unbounded_String;
                        Error : out Unbounded_String)
   is
      use Ada.Streams.Stream_IO;
      use type Ada.Directories.File_Kind;
      F : File_Type;
   begin
      Text := Null_Unbounded_String;
      Error := Null_Unbounded_String;
      if not Ada.Directories.Exists (Path) then
         Error := To_Unbounded_String ("not found");
         return;
      elsif Ada.Directories.Kind (Path) /= Ada.Directories.Ordinary_File then
         Error := To_Unbounded_String ("not a file");
         return;
      end if;
      Open (F, In_File, Path);
      declare
         Size   : constant Natural := Natural (Ada.Streams.Stream_IO.Size (F));
         Buffer : String (1 .. Size);
      begin
         String'Read (Stream (F), Buffer);
         Text := To_Unbounded_String (Buffer);
      end;
      Close (F);
   exception
      when E : others =>
         if Is_Open (F) then
            Close (F);
         end if;
         Text := Null_Unbounded_String;
         Error := To_Unbounded_String
           ("cannot be read (" & Ada.Exceptions.Exception_Name (E) & ")");
   end Read_File;

   type Chain_Entry is record
      Full    : Unbounded_String;
      Display : Unbounded_String;
   end record;

   package Chain_Vectors is new Ada.Containers.Vectors (Positive, Chain_Entry);

   function Is_Identifier_Start (C : Character) return Boolean is
     (Is_Letter (C) and then C < Character'Val (128));
   function Is_Identifier_Char (C : Character) return Boolean is
     (Is_Identifier_Start (C) or else Is_Digit (C) or else C = '_');

   procedure Lex
     (Stream : in out Token_Stream;
      Text   : String;
      File   : Positive;
      Chain  : in out Chain_Vectors.Vector)
   is
      I      : Natural := Text'First;
      Line   : Positive := 1;
      Line_Start : Natural := Text'First;
      --  Index of the first byte of the current line.
      Pending_Include : Boolean := False;
      Include_Token   : Token;

      function Here (At_Index : Natural) return Token is
        ((Kind => End_Of_Input, Value => 0.0, First => 1, Last => 0,
          File => File, Line => Line,
          Column => Positive'Max (1, At_Index - Line_Start + 1)));

      procedure Error (At_Index : Natural; Message : String)
        with No_Return is
      begin
         Fail (Stream, Here (At_Index), Message);
      end Error;

      procedure Include (Name_Token : Token);
      --  Expand `include "..."`.

      function Text_Of (T : Token) return String is
        (Slice (Stream.Pool, T.First, T.Last));

      procedure Emit (T : Token) is
      begin
         if Pending_Include then
            Pending_Include := False;
            if T.Kind /= String_Literal then
               Fail (Stream, T, "include needs a file name in quotes: "
                     & "include ""file.mdart""");
            end if;
            Include (T);
            return;
         end if;
         if T.Kind = Identifier and then Text_Of (T) = "include" then
            Pending_Include := True;
            Include_Token := T;
            return;
         end if;
         if Natural (Stream.Tokens.Length) >= Max_Tokens then
            Fail (Stream, T, "the scene is too large (more than"
                  & Integer'Image (Max_Tokens) & " tokens)");
         end if;
         Stream.Tokens.Append (T);
      end Emit;

      procedure Include (Name_Token : Token) is
         Written : constant String := Text_Of (Name_Token);
         Folder  : constant String :=
           To_String (Stream.Files (File).Folder);
         Path    : constant String := Resolve (Folder, Written);
         Full    : Unbounded_String;
         Content, Problem : Unbounded_String;
      begin
         if Written = "" then
            Fail (Stream, Name_Token, "include needs a file name");
         end if;
         if Limits.Exceeds (Limits.Include_Count,
                            Long_Long_Integer (Stream.Files.Length))
         then
            --  Files holds the scene and every include so far.
            Fail (Stream, Name_Token, "too many includes (more than"
                  & Limits.Value (Limits.Include_Count)'Image & " in the"
                  & " scene, all files together; "
                  & Limits.Hint (Limits.Include_Count) & ")");
         end if;
         Read_File (Path, Content, Problem);
         if Problem /= Null_Unbounded_String then
            Fail (Stream, Name_Token, "include file '" & Path & "' "
                  & To_String (Problem));
         end if;
         begin
            Full := To_Unbounded_String (Ada.Directories.Full_Name (Path));
         exception
            when others =>
               Full := To_Unbounded_String (Path);
         end;
         for C of Chain loop
            if C.Full = Full then
               declare
                  Message : Unbounded_String :=
                    To_Unbounded_String ("include cycle: ");
                  Started : Boolean := False;
               begin
                  for D of Chain loop
                     if D.Full = Full then
                        Started := True;
                     end if;
                     if Started then
                        Append (Message, D.Display & " -> ");
                     end if;
                  end loop;
                  Append (Message, Path);
                  Fail (Stream, Name_Token, To_String (Message));
               end;
            end if;
         end loop;
         if Limits.Exceeds (Limits.Include_Depth,
                            Long_Long_Integer (Chain.Length) + 1)
         then
            --  Chain holds the scene and the includes being read.
            Fail (Stream, Name_Token, "includes are nested too deeply (more"
                  & " than" & Limits.Value (Limits.Include_Depth)'Image
                  & " levels; " & Limits.Hint (Limits.Include_Depth) & ")");
         end if;
         Stream.Files.Append
           (Source_File'(Name => To_Unbounded_String (Path),
             Folder => To_Unbounded_String (Folder_Of (Path))));
         Chain.Append (Chain_Entry'(Full    => Full,
                                    Display => To_Unbounded_String (Path)));
         Lex (Stream, To_String (Content), Natural (Stream.Files.Length),
              Chain);
         Chain.Delete_Last;
      end Include;

      procedure Emit_Text
        (T : Token; Kind : Token_Kind; First : Positive; Last : Natural) is
         U : Token := T;
      begin
         U.Kind := Kind;
         U.First := Length (Stream.Pool) + 1;
         Append (Stream.Pool, Text (First .. Last));
         U.Last := Length (Stream.Pool);
         Emit (U);
      end Emit_Text;
      --  Emit T as an identifier or string (Kind) whose text is Text (First
      --  .. Last), kept in the pool.

      procedure Simple (Kind : Token_Kind; Start : Natural) is
         T : Token := Here (Start);
      begin
         T.Kind := Kind;
         Emit (T);
      end Simple;

      procedure Lex_Number is
         Start : constant Natural := I;
         Int_First, Int_Last, Frac_First, Frac_Last : Natural := 0;
         Exp_First, Exp_Last : Natural := 0;
         T : Token := Here (Start);
      begin
         Int_First := I;
         while I <= Text'Last and then Is_Digit (Text (I)) loop
            I := I + 1;
         end loop;
         Int_Last := I - 1;
         if I < Text'Last and then Text (I) = '.'
           and then Is_Digit (Text (I + 1))
         then
            I := I + 1;
            Frac_First := I;
            while I <= Text'Last and then Is_Digit (Text (I)) loop
               I := I + 1;
            end loop;
            Frac_Last := I - 1;
         end if;
         if I <= Text'Last and then Text (I) in 'e' | 'E' then
            declare
               J : Natural := I + 1;
            begin
               if J <= Text'Last and then Text (J) in '+' | '-' then
                  J := J + 1;
               end if;
               if J > Text'Last or else not Is_Digit (Text (J)) then
                  Error (Start, "malformed number: an exponent needs digits");
               end if;
               Exp_First := I + 1;
               while J <= Text'Last and then Is_Digit (Text (J)) loop
                  J := J + 1;
               end loop;
               Exp_Last := J - 1;
               I := J;
            end;
         end if;
         if I <= Text'Last and then Is_Identifier_Char (Text (I)) then
            while I <= Text'Last and then Is_Identifier_Char (Text (I)) loop
               I := I + 1;
            end loop;
            Error (Start, "malformed number '" & Text (Start .. I - 1) & "'");
         end if;
         if I <= Text'Last and then Text (I) = '.'
           and then not (I < Text'Last and then Text (I + 1) = '.')
         then
            Error (Start, "malformed number '" & Text (Start .. I)
                   & "': a number never ends in '.'");
         end if;
         declare
            Int_Part  : constant String :=
              (if Int_Last >= Int_First then Text (Int_First .. Int_Last)
               else "0");
            Frac_Part : constant String :=
              (if Frac_First > 0 then Text (Frac_First .. Frac_Last)
               else "0");
            Exp_Part  : constant String :=
              (if Exp_First > 0 then "E" & Text (Exp_First .. Exp_Last)
               else "");
         begin
            --  Exponents beyond any float are cut short so that 'Value
            --  reports the overflow instead of working on a huge integer.
            if Exp_Part'Length > 8 then
               Error (Start, "number out of range: "
                      & Text (Start .. I - 1));
            end if;
            T.Value := LARGE_FLOAT'Value (Int_Part & "." & Frac_Part
                                          & Exp_Part);
         exception
            when Constraint_Error =>
               Error (Start, "number out of range: " & Text (Start .. I - 1));
         end;
         if not (abs T.Value <= LARGE_FLOAT'Last) then
            Error (Start, "number out of range: " & Text (Start .. I - 1));
         end if;
         T.Kind := Number;
         Emit (T);
      end Lex_Number;

   begin
      while I <= Text'Last loop
         declare
            C : constant Character := Text (I);
         begin
            case C is
               when ASCII.LF =>
                  I := I + 1;
                  Line := Line + 1;
                  Line_Start := I;
               when ' ' | ASCII.HT | ASCII.CR | ASCII.FF | ASCII.VT =>
                  I := I + 1;
               when ASCII.NUL =>
                  Error (I, "not a text file (a NUL byte)");
               when '/' =>
                  if I < Text'Last and then Text (I + 1) = '/' then
                     while I <= Text'Last and then Text (I) /= ASCII.LF loop
                        if Text (I) = ASCII.NUL then
                           Error (I, "not a text file (a NUL byte)");
                        end if;
                        I := I + 1;
                     end loop;
                  elsif I < Text'Last and then Text (I + 1) = '*' then
                     declare
                        Start      : constant Natural := I;
                        Start_Line : constant Positive := Line;
                        Start_Col  : constant Natural := Line_Start;
                        Closed     : Boolean := False;
                     begin
                        I := I + 2;
                        while I <= Text'Last loop
                           if Text (I) = '*' and then I < Text'Last
                             and then Text (I + 1) = '/'
                           then
                              I := I + 2;
                              Closed := True;
                              exit;
                           elsif Text (I) = ASCII.LF then
                              Line := Line + 1;
                              Line_Start := I + 1;
                           elsif Text (I) = ASCII.NUL then
                              Error (I, "not a text file (a NUL byte)");
                           end if;
                           I := I + 1;
                        end loop;
                        if not Closed then
                           Line := Start_Line;
                           Line_Start := Start_Col;
                           Error (Start, "unterminated comment: '/*' without"
                                  & " '*/'");
                        end if;
                     end;
                  else
                     Simple (Slash, I);
                     I := I + 1;
                  end if;
               when '"' =>
                  declare
                     Start : constant Natural := I;
                     T     : constant Token := Here (I);
                  begin
                     I := I + 1;
                     while I <= Text'Last and then Text (I) /= '"' loop
                        if Text (I) = ASCII.LF then
                           Error (Start, "unterminated string: a string"
                                  & " ends on its line");
                        elsif Text (I) = ASCII.NUL then
                           Error (I, "not a text file (a NUL byte)");
                        end if;
                        I := I + 1;
                     end loop;
                     if I > Text'Last then
                        Error (Start, "unterminated string");
                     end if;
                     I := I + 1;
                     Emit_Text (T, String_Literal, Start + 1, I - 2);
                  end;
               when '0' .. '9' =>
                  Lex_Number;
               when '.' =>
                  if I < Text'Last and then Is_Digit (Text (I + 1)) then
                     Lex_Number;
                  elsif I < Text'Last and then Text (I + 1) = '.' then
                     Simple (Dot_Dot, I);
                     I := I + 2;
                  else
                     Error (I, "unexpected '.' (a number never ends in '.';"
                            & " a range is written '..')");
                  end if;
               when '(' => Simple (Left_Paren, I);    I := I + 1;
               when ')' => Simple (Right_Paren, I);   I := I + 1;
               when '[' => Simple (Left_Bracket, I);  I := I + 1;
               when ']' => Simple (Right_Bracket, I); I := I + 1;
               when '{' => Simple (Left_Brace, I);    I := I + 1;
               when '}' => Simple (Right_Brace, I);   I := I + 1;
               when ',' => Simple (Comma, I);         I := I + 1;
               when '+' => Simple (Plus, I);          I := I + 1;
               when '-' => Simple (Minus, I);         I := I + 1;
               when '*' => Simple (Star, I);          I := I + 1;
               when '=' => Simple (Equals, I);        I := I + 1;
               when others =>
                  if Is_Identifier_Start (C) then
                     declare
                        Start : constant Natural := I;
                        T     : constant Token := Here (I);
                     begin
                        while I <= Text'Last
                          and then Is_Identifier_Char (Text (I))
                        loop
                           I := I + 1;
                        end loop;
                        Emit_Text (T, Identifier, Start, I - 1);
                     end;
                  elsif C in ' ' .. '~' then
                     Error (I, "unexpected character '" & C & "'");
                  else
                     Error (I, "unexpected character (byte"
                            & Integer'Image (Character'Pos (C)) & ")");
                  end if;
            end case;
         end;
      end loop;
      if Pending_Include then
         Fail (Stream, Include_Token, "include needs a file name in quotes: "
               & "include ""file.mdart""");
      end if;
      --  The end of a file is the position after its last byte.
      if File = 1 then
         Stream.Tokens.Append (Here (I));
      end if;
   end Lex;

   procedure Tokenize
     (Stream    : out Token_Stream;
      Text      : String;
      Name      : String;
      Folder    : String;
      Full_Name : String)
   is
      Chain : Chain_Vectors.Vector;
   begin
      Stream.Tokens.Clear;
      Stream.Files.Clear;
      Stream.Pool := Null_Unbounded_String;
      Stream.Files.Append (Source_File'(Name   => To_Unbounded_String (Name),
                            Folder => To_Unbounded_String (Folder)));
      Chain.Append (Chain_Entry'(Full    => To_Unbounded_String (Full_Name),
                     Display => To_Unbounded_String (Name)));
      if Full_Name = "" then
         --  Not a file: nothing can include it.
         Chain (1).Full := To_Unbounded_String (ASCII.NUL & "");
      end if;
      Lex (Stream, Text, 1, Chain);
   end Tokenize;

end M_Dart.Scene_Files.Lexer;
