with Ada.Characters.Handling;
with Ada.Directories;
with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded;
with Ada.Text_IO;
with M_Dart.Limits;

package body M_Dart.Scene_Files.Parsing is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   package Float_Text is new Ada.Text_IO.Float_IO (LARGE_FLOAT);

   Functions : constant String :=
     "sin cos tan asin acos atan atan2 sqrt abs min max pow exp log floor"
     & " ceil radians degrees";
   Reserved  : constant String :=
     "true false pi clock frame inf let for in step include";

   procedure For_Each_Word
     (List : String; Action : not null access procedure (Word : String)) is
      Start : Natural := List'First;
   begin
      for I in List'First .. List'Last + 1 loop
         if I > List'Last or else List (I) = ' ' then
            if I > Start then
               Action (List (Start .. I - 1));
            end if;
            Start := I + 1;
         end if;
      end loop;
   end For_Each_Word;

   function Word_Number (List, Word : String) return Natural is
      Count, Found : Natural := 0;

      procedure Check (Candidate : String) is
      begin
         Count := Count + 1;
         if Found = 0 and then Candidate = Word then
            Found := Count;
         end if;
      end Check;
   begin
      For_Each_Word (List, Check'Access);
      return Found;
   end Word_Number;

   function Contains_Word (List, Word : String) return Boolean is
     (Word_Number (List, Word) /= 0);

   ------------
   -- Values --
   ------------

   function Strip_Zeros (S : String) return String is
      Last : Natural := S'Last;
   begin
      if Ada.Strings.Fixed.Index (S, ".") = 0 then
         return S;
      end if;
      while Last > S'First and then S (Last) = '0' loop
         Last := Last - 1;
      end loop;
      if S (Last) = '.' then
         Last := Last - 1;
      end if;
      return S (S'First .. Last);
   end Strip_Zeros;

   function Image (N : LARGE_FLOAT) return String is
      Buffer : String (1 .. 40);
   begin
      if N /= N then
         return "nan";
      elsif not Finite (N) then
         return (if N > 0.0 then "inf" else "-inf");
      elsif N = LARGE_FLOAT'Floor (N) and then abs N < 1.0E15 then
         return Ada.Strings.Fixed.Trim
           (Long_Long_Integer'Image (Long_Long_Integer (N)),
            Ada.Strings.Left);
      elsif abs N >= 1.0E-4 and then abs N < 1.0E7 then
         Float_Text.Put (Buffer, N, Aft => 6, Exp => 0);
         return Strip_Zeros (Ada.Strings.Fixed.Trim (Buffer,
                                                     Ada.Strings.Both));
      else
         Float_Text.Put (Buffer, N, Aft => 6, Exp => 3);
         declare
            S : constant String :=
              Ada.Strings.Fixed.Trim (Buffer, Ada.Strings.Both);
            E : constant Natural := Ada.Strings.Fixed.Index (S, "E");
         begin
            return Strip_Zeros (S (S'First .. E - 1)) & "e"
              & S (E + 1 .. S'Last);
         end;
      end if;
   end Image;

   function Image (V : Value) return String is
     (case V.Size is
        when 1 => Image (V.X),
        when 2 => "(" & Image (V.X) & ", " & Image (V.Y) & ")",
        when 3 => "(" & Image (V.X) & ", " & Image (V.Y) & ", "
                  & Image (V.Z) & ")");

   function Size_Name (V : Value) return String is
     (case V.Size is
        when 1 => "the number " & Image (V),
        when 2 => "the pair " & Image (V),
        when 3 => "the vector " & Image (V));

   ------------
   -- Tokens --
   ------------

   function Peek_Kind (P : Parser; Ahead : Positive := 1) return Token_Kind
   is (if P.Pos + Ahead <= P.Stream.Tokens.Last_Index
       then P.Stream.Tokens.Element (P.Pos + Ahead).Kind else End_Of_Input);

   procedure Advance (P : in out Parser) is
   begin
      if P.Pos < P.Stream.Tokens.Last_Index then
         P.Pos := P.Pos + 1;
      end if;
   end Advance;

   function Text (P : Parser; Index : Positive) return String is
     (if P.Stream.Tokens.Element (Index).Kind in Identifier | String_Literal
      then Lexer.Text (P.Stream, P.Stream.Tokens.Element (Index)) else "");

   function Is_Word_At (P : Parser; Index : Positive; Word : String)
     return Boolean is
     (P.Stream.Tokens.Element (Index).Kind = Identifier
      and then Text (P, Index) = Word);

   function Is_Word (P : Parser; Word : String) return Boolean is
     (Is_Word_At (P, P.Pos, Word));

   function Describe (P : Parser; Index : Positive) return String is
      T : constant Token := P.Stream.Tokens.Element (Index);
   begin
      case T.Kind is
         when Identifier     => return "'" & Text (P, Index) & "'";
         when Number         => return "the number " & Image (T.Value);
         when String_Literal => return "the string """ & Text (P, Index)
                                  & """";
         when Left_Paren     => return "'('";
         when Right_Paren    => return "')'";
         when Left_Bracket   => return "'['";
         when Right_Bracket  => return "']'";
         when Left_Brace     => return "'{'";
         when Right_Brace    => return "'}'";
         when Comma          => return "','";
         when Plus           => return "'+'";
         when Minus          => return "'-'";
         when Star           => return "'*'";
         when Slash          => return "'/'";
         when Dot_Dot        => return "'..'";
         when Equals         => return "'='";
         when End_Of_Input   => return "the end of the file";
      end case;
   end Describe;

   function Symbol_Of (K : Token_Kind) return String is
     (case K is
        when Left_Paren    => "(",
        when Right_Paren   => ")",
        when Left_Bracket  => "[",
        when Right_Bracket => "]",
        when Left_Brace    => "{",
        when Right_Brace   => "}",
        when Comma         => ",",
        when Plus          => "+",
        when Minus         => "-",
        when Star          => "*",
        when Slash         => "/",
        when Dot_Dot       => "..",
        when Equals        => "=",
        when Identifier    => "a name",
        when Number        => "a number",
        when String_Literal => "a string",
        when End_Of_Input  => "the end of the file");

   procedure Expect (P : in out Parser; K : Token_Kind; Context : String) is
   begin
      if Kind (P) /= K then
         Fail_Here (P, "expected '" & Symbol_Of (K) & "'"
                    & (if Context = "" then "" else " " & Context)
                    & ", got " & Describe (P, P.Pos));
      end if;
      Advance (P);
   end Expect;

   function Expect_Identifier (P : in out Parser; What : String)
     return String is
   begin
      if Kind (P) /= Identifier then
         Fail_Here (P, "expected " & What & ", got " & Describe (P, P.Pos));
      end if;
      return Name : constant String := Current_Text (P) do
         Advance (P);
      end return;
   end Expect_Identifier;

   --------------
   -- Messages --
   --------------

   procedure Fail (P : Parser; Index : Positive; Message : String) is
   begin
      Lexer.Fail (P.Stream, P.Stream.Tokens.Element (Index), Message);
   end Fail;

   procedure Fail_Here (P : Parser; Message : String) is
   begin
      Fail (P, P.Pos, Message);
   end Fail_Here;

   procedure Warn (P : in out Parser; Index : Positive; Message : String) is
      Line : constant String :=
        Position (P.Stream, P.Stream.Tokens.Element (Index)) & ": warning: "
        & Message;
   begin
      if not P.Warned.Contains (Line) then
         P.Warned.Insert (Line);
         P.World.Warnings.Append
           (Ada.Strings.Unbounded.To_Unbounded_String (Line));
      end if;
   end Warn;

   function Line_Of (P : Parser; Index : Positive; From : Positive)
     return String
   is
      T : constant Token := P.Stream.Tokens.Element (Index);
   begin
      if T.File = P.Stream.Tokens.Element (From).File then
         return "line " & Lexer.Image (T.Line);
      else
         return Ada.Strings.Unbounded.To_String
           (P.Stream.Files (T.File).Name) & ":" & Lexer.Image (T.Line);
      end if;
   end Line_Of;

   function Edit_Distance (A, B : String) return Natural is
      --  Optimal string alignment: insertions, deletions, substitutions
      --  and transpositions of neighbours each cost 1.
      D : array (0 .. A'Length, 0 .. B'Length) of Natural;
   begin
      for I in D'Range (1) loop
         D (I, 0) := I;
      end loop;
      for J in D'Range (2) loop
         D (0, J) := J;
      end loop;
      for I in 1 .. A'Length loop
         for J in 1 .. B'Length loop
            declare
               CA   : constant Character := A (A'First + I - 1);
               CB   : constant Character := B (B'First + J - 1);
               Cost : constant Natural := (if CA = CB then 0 else 1);
            begin
               D (I, J) := Natural'Min (Natural'Min (D (I - 1, J) + 1,
                                                     D (I, J - 1) + 1),
                                        D (I - 1, J - 1) + Cost);
               if I > 1 and then J > 1
                 and then CA = B (B'First + J - 2)
                 and then A (A'First + I - 2) = CB
               then
                  D (I, J) := Natural'Min (D (I, J), D (I - 2, J - 2) + 1);
               end if;
            end;
         end loop;
      end loop;
      return D (A'Length, B'Length);
   end Edit_Distance;

   type Best_Match is record
      Name     : Ada.Strings.Unbounded.Unbounded_String;
      Distance : Natural := Natural'Last;
   end record;

   procedure Consider (Best : in out Best_Match; Word, Candidate : String) is
      use Ada.Characters.Handling;
   begin
      if Candidate = Word or else Candidate = ""
        or else Word'Length > 64 or else Candidate'Length > 64
      then
         return;
      end if;
      declare
         D : constant Natural :=
           Edit_Distance (To_Lower (Word), To_Lower (Candidate));
      begin
         if D < Best.Distance then
            Best := (Ada.Strings.Unbounded.To_Unbounded_String (Candidate),
                     D);
         end if;
      end;
   end Consider;

   function Finish (Best : Best_Match; Word : String) return String is
      Limit : constant Natural :=
        (if Word'Length <= 3 then 1 elsif Word'Length <= 6 then 2 else 3);
   begin
      if Best.Distance <= Limit then
         return " (did you mean '"
           & Ada.Strings.Unbounded.To_String (Best.Name) & "'?)";
      end if;
      return "";
   end Finish;

   function Closest_Match (Word : String; Candidates : String)
     return Best_Match
   is
      Best : Best_Match;

      procedure Consider_One (Candidate : String) is
      begin
         Consider (Best, Word, Candidate);
      end Consider_One;
   begin
      For_Each_Word (Candidates, Consider_One'Access);
      return Best;
   end Closest_Match;

   function Suggestion (Word : String; Candidates : String) return String is
     (Finish (Closest_Match (Word, Candidates), Word));

   function Closest (Word : String; Candidates : String) return String is
     (if Finish (Closest_Match (Word, Candidates), Word) = "" then ""
      else Ada.Strings.Unbounded.To_String
        (Closest_Match (Word, Candidates).Name));

   function Suggestion
     (Word : String; Candidates : Name_Vectors.Vector) return String
   is
      Best : Best_Match;
   begin
      for C of Candidates loop
         Consider (Best, Word, C);
      end loop;
      return Finish (Best, Word);
   end Suggestion;

   procedure Once
     (P : Parser; Seen : in out Seen_Maps.Map; Name : String;
      Index : Positive) is
   begin
      if Seen.Contains (Name) then
         Fail (P, Index, "'" & Name & "' is given twice (first at "
               & Line_Of (P, Seen (Name), Index) & ")");
      end if;
      Seen.Insert (Name, Index);
   end Once;

   function Block_Open (P : in out Parser; What : String) return Positive is
      Opened : constant Positive := P.Pos;
   begin
      Advance (P);
      if Kind (P) /= Left_Brace then
         Expect (P, Left_Brace, "after '" & What & "'");
      end if;
      Advance (P);
      return Opened;
   end Block_Open;

   function Block_Continues (P : Parser; Opened : Positive; What : String)
     return Boolean is
   begin
      case Kind (P) is
         when Right_Brace =>
            return False;
         when End_Of_Input =>
            Fail_Here (P, "missing '}': the " & What & " at "
                       & Line_Of (P, Opened, P.Pos) & " is not closed");
         when others =>
            return True;
      end case;
   end Block_Continues;

   function Parameter_Name (P : in out Parser; What : String) return String
   is
   begin
      if Kind (P) /= Identifier then
         Fail_Here (P, "expected a parameter of the " & What & " or '}', got "
                    & Describe (P, P.Pos));
      end if;
      return Name : constant String := Current_Text (P) do
         Advance (P);
      end return;
   end Parameter_Name;

   procedure Unknown_Parameter
     (P : Parser; Index : Positive; What : String; Valid : String)
   is
      Name : constant String := Text (P, Index);
   begin
      Fail (P, Index, "unknown parameter '" & Name & "' for " & What
            & Suggestion (Name, Valid));
   end Unknown_Parameter;

   function No_Other_Parameter
     (P : in out Parser; Name : String; Name_At : Positive) return Boolean
   is
      pragma Unreferenced (P, Name, Name_At);
   begin
      return False;
   end No_Other_Parameter;

   procedure Parameters
     (P      : in out Parser;
      Opened : Positive;
      What   : String;
      A_What : String;
      Valid  : String;
      Seen   : in out Seen_Maps.Map;
      Listed : String := "") is
   begin
      while Block_Continues (P, Opened, What) loop
         declare
            Name_At : constant Positive := P.Pos;
            Name    : constant String := Parameter_Name (P, What);
         begin
            if Contains_Word (Valid, Name) then
               Once (P, Seen, Name, Name_At);
               Own (P, Name, Name_At);
            elsif not Other (P, Name, Name_At) then
               Unknown_Parameter (P, Name_At, A_What,
                                  (if Listed = "" then Valid else Listed));
            end if;
         end;
      end loop;
      Advance (P);
   end Parameters;

   procedure Check_Only_One
     (P : Parser; First_At : Natural; This_Is, One, Has : String) is
   begin
      if First_At = P.Pos then
         Fail_Here (P, This_Is & " in a loop that makes more than one pass: "
                    & "a scene has at most one " & One);
      elsif First_At /= 0 then
         Fail_Here (P, "the scene has " & Has & " already (at "
                    & Line_Of (P, First_At, P.Pos) & ")");
      end if;
   end Check_Only_One;

   procedure List (P : in out Parser; Name : String) is
      Opened : constant Positive := P.Pos;
      Count  : Natural := 0;
   begin
      Expect (P, Left_Bracket, "to open the list of '" & Name & "'");
      while Kind (P) /= Right_Bracket loop
         if Kind (P) = End_Of_Input then
            Fail_Here (P, "missing ']': the list of '" & Name & "' at "
                       & Line_Of (P, Opened, P.Pos) & " is not closed");
         end if;
         Count := Count + 1;
         Item (P, Count);
         case Kind (P) is
            when Comma =>
               Advance (P);
            when Right_Bracket =>
               null;
            when others =>
               if not Starts_Value (P) then
                  Fail_Here (P, "expected ',' or ']' in the list of '" & Name
                             & "', got " & Describe (P, P.Pos));
               end if;
               --  Items separated by white space only, as in
               --  `matrix [1 0 0 0  0 1 0 0 ...]`.
         end case;
      end loop;
      Advance (P);
   end List;

   function File_Exists (Path : String) return Boolean is
      use type Ada.Directories.File_Kind;
   begin
      return Path /= "" and then Ada.Directories.Exists (Path)
        and then Ada.Directories.Kind (Path) = Ada.Directories.Ordinary_File;
   exception
      when others =>
         return False;
   end File_Exists;

   function Path_Of (P : Parser; Index : Positive; Written : String)
     return String is
     (Resolve (Ada.Strings.Unbounded.To_String
                 (P.Stream.Files
                    (P.Stream.Tokens.Element (Index).File).Folder),
               Written));

   -----------------
   -- Expressions --
   -----------------

   procedure Enter (P : in out Parser) is
   begin
      P.Depth := P.Depth + 1;
      if Limits.Exceeds (Limits.Nesting_Depth, Long_Long_Integer (P.Depth))
      then
         Fail_Here (P, "nested too deeply (more than"
                    & Limits.Value (Limits.Nesting_Depth)'Image & " levels; "
                    & Limits.Hint (Limits.Nesting_Depth) & ")");
      end if;
   end Enter;

   function Enter_Level (P : in out Parser) return Boolean is
   begin
      Enter (P);
      return True;
   end Enter_Level;

   procedure Leave (P : in out Parser) is
   begin
      P.Depth := P.Depth - 1;
   end Leave;

   function Starts_Value (P : Parser) return Boolean is
   begin
      case Kind (P) is
         when Number | Left_Paren | Minus =>
            return True;
         when Identifier =>
            declare
               Name : constant String := Current_Text (P);
            begin
               return Name = "pi" or else Name = "clock"
                 or else Name = "frame"
                 or else Contains_Word (Functions, Name)
                 or else (P.Symbols.Contains (Name)
                          and then P.Symbols.Element (Name).Kind
                                   = Value_Symbol);
            end;
         when others =>
            return False;
      end case;
   end Starts_Value;

   function Component (V : Value; I : Value_Size) return LARGE_FLOAT is
     (if V.Size = 1 then V.X
      else (case I is when 1 => V.X, when 2 => V.Y, when 3 => V.Z));
   --  Component I, a number standing for all of them.

   procedure Set (V : in out Value; I : Value_Size; X : LARGE_FLOAT) is
   begin
      case I is
         when 1 => V.X := X;
         when 2 => V.Y := X;
         when 3 => V.Z := X;
      end case;
   end Set;

   function Common_Size
     (P : Parser; At_Token : Positive; A, B : Value) return Value_Size is
   begin
      if A.Size = B.Size or else B.Size = 1 then
         return A.Size;
      elsif A.Size = 1 then
         return B.Size;
      end if;
      Fail (P, At_Token, "cannot combine " & Size_Name (A) & " with "
            & Size_Name (B));
   end Common_Size;

   procedure Check_Finite (P : Parser; At_Token : Positive; V : Value;
                           What : String) is
   begin
      for I in 1 .. V.Size loop
         if not Finite (Component (V, I)) then
            Fail (P, At_Token, What & " is not a finite number");
         end if;
      end loop;
   end Check_Finite;

   function Combine
     (P : Parser; Op : Positive; Left, Right : Value) return Value
   is
      --  Left Op Right, component by component (a number standing for every
      --  component of the other side), for the operator token Op: '+', '-',
      --  '*' or '/'.  Expression and Product share it.
      K : constant Token_Kind := P.Stream.Tokens.Element (Op).Kind;
      R : Value;
   begin
      R.Size := Common_Size (P, Op, Left, Right);
      for I in 1 .. R.Size loop
         declare
            A : constant LARGE_FLOAT := Component (Left, I);
            B : constant LARGE_FLOAT := Component (Right, I);
         begin
            if K = Slash and then B = 0.0 then
               Fail (P, Op, "division by zero");
            end if;
            Set (R, I, (case K is
                           when Plus  => A + B,
                           when Minus => A - B,
                           when Star  => A * B,
                           when others => A / B));
         end;
      end loop;
      Check_Finite (P, Op, R, "the result of '" & Symbol_Of (K) & "'");
      return R;
   end Combine;

   generic
      with function Operand (P : in out Parser) return Value;
      First_Operator, Second_Operator : Token_Kind;
   function Operations (P : in out Parser) return Value;
   --  One level of binary operators, left-associative: operands joined by
   --  First_Operator or Second_Operator, combined as they are read.

   function Operations (P : in out Parser) return Value is
      Left : Value := Operand (P);
   begin
      while Kind (P) = First_Operator or else Kind (P) = Second_Operator loop
         declare
            Op    : constant Positive := P.Pos;
            Right : Value;
         begin
            Advance (P);
            Right := Operand (P);
            Left := Combine (P, Op, Left, Right);
         end;
      end loop;
      return Left;
   end Operations;

   function Product is new Operations (Term, Star, Slash);
   --  Terms joined by '*' and '/'.
   function Sum is new Operations (Product, Plus, Minus);
   --  Products joined by '+' and '-'.

   function Expression (P : in out Parser) return Value renames Sum;

   type Value_Array is array (Positive range <>) of Value;

   Max_Arguments : constant := 16;

   function Scalar_Function
     (P : Parser; At_Token : Positive; Name : String;
      X : Value_Array; I : Value_Size) return LARGE_FLOAT
   is
      use Elementary;
      A : constant LARGE_FLOAT := Component (X (X'First), I);
      B : constant LARGE_FLOAT :=
        (if X'Length > 1 then Component (X (X'First + 1), I) else 0.0);
   begin
      if Name = "sin" then
         return Sin (A);
      elsif Name = "cos" then
         return Cos (A);
      elsif Name = "tan" then
         return Tan (A);
      elsif Name = "asin" or else Name = "acos" then
         if abs A > 1.0 then
            Fail (P, At_Token, Name & " needs a number from -1 to 1, not "
                  & Image (A));
         end if;
         return (if Name = "asin" then Arcsin (A) else Arccos (A));
      elsif Name = "atan" then
         return Arctan (A);
      elsif Name = "atan2" then
         if A = 0.0 and then B = 0.0 then
            Fail (P, At_Token, "atan2 (0, 0) is undefined");
         end if;
         return Arctan (A, B);
      elsif Name = "sqrt" then
         if A < 0.0 then
            Fail (P, At_Token, "sqrt of a negative number (" & Image (A)
                  & ")");
         end if;
         return Sqrt (A);
      elsif Name = "abs" then
         return abs A;
      elsif Name = "min" or else Name = "max" then
         declare
            R : LARGE_FLOAT := A;
         begin
            for J in X'First + 1 .. X'Last loop
               R := (if Name = "min"
                     then LARGE_FLOAT'Min (R, Component (X (J), I))
                     else LARGE_FLOAT'Max (R, Component (X (J), I)));
            end loop;
            return R;
         end;
      elsif Name = "pow" then
         if B = LARGE_FLOAT'Floor (B) and then abs B <= 1.0E9 then
            if A = 0.0 and then B < 0.0 then
               Fail (P, At_Token, "pow (0, " & Image (B)
                     & ") divides by zero");
            end if;
            return A ** Integer (B);
         elsif A < 0.0 then
            Fail (P, At_Token, "pow of a negative number (" & Image (A)
                  & ") to a fractional power (" & Image (B) & ")");
         elsif A = 0.0 then
            if B < 0.0 then
               Fail (P, At_Token, "pow (0, " & Image (B)
                     & ") divides by zero");
            end if;
            return 0.0;
         end if;
         return A ** B;
      elsif Name = "exp" then
         if A > 709.0 then
            Fail (P, At_Token, "exp (" & Image (A)
                  & ") is not a finite number");
         end if;
         return Exp (A);
      elsif Name = "log" then
         if A = 0.0 then
            Fail (P, At_Token, "log of zero");
         elsif A < 0.0 then
            Fail (P, At_Token, "log of a negative number (" & Image (A)
                  & ")");
         end if;
         return Log (A);
      elsif Name = "floor" then
         return LARGE_FLOAT'Floor (A);
      elsif Name = "ceil" then
         return LARGE_FLOAT'Ceiling (A);
      elsif Name = "radians" then
         return A * (MyPI / 180.0);
      else
         pragma Assert (Name = "degrees");
         return A * (180.0 / MyPI);
      end if;
   end Scalar_Function;

   function Call (P : in out Parser; Name_Token : Positive; Name : String)
     return Value
   is
      Args  : Value_Array (1 .. Max_Arguments);
      Count : Natural := 0;
      Size  : Value_Size := 1;
      R     : Value;
   begin
      if Kind (P) /= Left_Paren then
         Fail (P, Name_Token, "'" & Name & "' is a function: write "
               & Name & " (...)");
      end if;
      Advance (P);
      loop
         if Count = Max_Arguments then
            Fail_Here (P, "too many arguments for " & Name);
         end if;
         Count := Count + 1;
         Args (Count) := Expression (P);
         exit when Kind (P) /= Comma;
         Advance (P);
      end loop;
      Expect (P, Right_Paren, "after the arguments of " & Name);
      declare
         Wanted : constant Natural :=
           (if Name = "atan2" or else Name = "pow" then 2
            elsif Name = "min" or else Name = "max" then 0 else 1);
      begin
         if Wanted = 0 and then Count < 2 then
            Fail (P, Name_Token, Name & " needs at least two arguments");
         elsif Wanted > 0 and then Count /= Wanted then
            Fail (P, Name_Token, Name & " takes" & Integer'Image (Wanted)
                  & (if Wanted = 1 then " argument" else " arguments")
                  & ", not" & Integer'Image (Count));
         end if;
      end;
      for J in 1 .. Count loop
         Size := Common_Size (P, Name_Token, (Size => Size, others => 0.0),
                              Args (J));
      end loop;
      R.Size := Size;
      for I in 1 .. Size loop
         declare
            X : LARGE_FLOAT;
         begin
            X := Scalar_Function (P, Name_Token, Name, Args (1 .. Count), I);
            Set (R, I, X);
         exception
            when Scene_Error =>
               raise;
            when others =>
               Fail (P, Name_Token, "the result of " & Name
                     & " is not a finite number");
         end;
      end loop;
      Check_Finite (P, Name_Token, R, "the result of " & Name);
      return R;
   end Call;

   function Primary (P : in out Parser) return Value is
      Start : constant Positive := P.Pos;
   begin
      case Kind (P) is
         when Number =>
            Advance (P);
            return Number_Value (P.Stream.Tokens.Element (Start).Value);
         when Left_Paren =>
            Advance (P);
            declare
               First : constant Value := Expression (P);
               R     : Value := First;
            begin
               if Kind (P) = Comma then
                  if First.Size /= 1 then
                     Fail (P, Start + 1, "the components of a vector are "
                           & "numbers, not " & Size_Name (First));
                  end if;
                  while Kind (P) = Comma loop
                     Advance (P);
                     if R.Size = 3 then
                        Fail_Here (P, "a vector has at most three "
                                   & "components");
                     end if;
                     declare
                        Comp_Start : constant Positive := P.Pos;
                        C : constant Value := Expression (P);
                     begin
                        if C.Size /= 1 then
                           Fail (P, Comp_Start, "the components of a vector"
                                 & " are numbers, not " & Size_Name (C));
                        end if;
                        R.Size := R.Size + 1;
                        Set (R, R.Size, C.X);
                     end;
                  end loop;
               end if;
               if Kind (P) /= Right_Paren then
                  Expect (P, Right_Paren, "to close the '(' at "
                          & Line_Of (P, Start, P.Pos) & " column"
                          & Integer'Image
                              (P.Stream.Tokens.Element (Start).Column));
               end if;
               Advance (P);
               return R;
            end;
         when Identifier =>
            declare
               Name : constant String := Current_Text (P);
            begin
               Advance (P);
               if Name = "pi" then
                  return Number_Value (MyPI);
               elsif Name = "clock" then
                  return Number_Value (P.Time.Clock);
               elsif Name = "frame" then
                  return Number_Value (LARGE_FLOAT (P.Time.Frame));
               elsif Contains_Word (Functions, Name) then
                  return Call (P, Start, Name);
               elsif P.Symbols.Contains (Name) then
                  declare
                     S : constant Symbol := P.Symbols.Element (Name);
                  begin
                     case S.Kind is
                        when Value_Symbol =>
                           return S.Val;
                        when Material_Symbol =>
                           Fail (P, Start, "'" & Name & "' is a material, "
                                 & "not a number or vector");
                        when Texture_Symbol =>
                           Fail (P, Start, "'" & Name & "' is a texture, "
                                 & "not a number or vector");
                        when Object_Symbol =>
                           Fail (P, Start, "'" & Name & "' is a defined "
                                 & "object, not a number or vector");
                     end case;
                  end;
               elsif Name = "true" or else Name = "false" then
                  Fail (P, Start, "expected a number or vector, got '"
                        & Name & "'");
               else
                  declare
                     Candidates : Name_Vectors.Vector :=
                       Names_Of (P, Value_Symbol);
                  begin
                     Candidates.Append ("pi");
                     Candidates.Append ("clock");
                     Candidates.Append ("frame");
                     Fail (P, Start, "unknown name '" & Name & "'"
                           & Suggestion (Name, Candidates));
                  end;
               end if;
            end;
         when others =>
            Fail_Here (P, "expected a number or vector, got "
                       & Describe (P, P.Pos));
      end case;
   end Primary;

   function Term (P : in out Parser) return Value is
      R : Value;
   begin
      Enter (P);
      if Kind (P) = Minus then
         Advance (P);
         R := Term (P);
         R := (R.Size, -R.X, -R.Y, -R.Z);
      else
         R := Primary (P);
      end if;
      Leave (P);
      return R;
   end Term;

   function Typed
     (P : in out Parser; As_Term : Boolean; Start : out Positive)
      return Value is
   begin
      Start := P.Pos;
      return (if As_Term then Term (P) else Expression (P));
   end Typed;

   function Get_Number
     (P : in out Parser; Name : String; As_Term : Boolean;
      Start : out Positive) return LARGE_FLOAT
   is
      V : constant Value := Typed (P, As_Term, Start);
   begin
      if V.Size /= 1 then
         Fail (P, Start, "expected a number for '" & Name & "', got "
               & Size_Name (V));
      end if;
      return V.X;
   end Get_Number;

   function Number (P : in out Parser; Name : String) return LARGE_FLOAT is
      Start : Positive;
   begin
      return Get_Number (P, Name, False, Start);
   end Number;

   function Number_Term (P : in out Parser; Name : String)
     return LARGE_FLOAT
   is
      Start : Positive;
   begin
      return Get_Number (P, Name, True, Start);
   end Number_Term;

   function Positive_Number (P : in out Parser; Name : String)
     return LARGE_FLOAT
   is
      Start : Positive;
      X     : constant LARGE_FLOAT := Get_Number (P, Name, False, Start);
   begin
      if X <= 0.0 then
         Fail (P, Start, "'" & Name & "' must be positive, not "
               & Image (X));
      end if;
      return X;
   end Positive_Number;

   function Non_Negative (P : in out Parser; Name : String)
     return LARGE_FLOAT
   is
      Start : Positive;
      X     : constant LARGE_FLOAT := Get_Number (P, Name, False, Start);
   begin
      if X < 0.0 then
         Fail (P, Start, "'" & Name & "' must not be negative, not "
               & Image (X));
      end if;
      return X;
   end Non_Negative;

   function Whole_Number
     (P : in out Parser; Name : String; Low, High : LARGE_FLOAT;
      As_Term : Boolean := False) return LARGE_FLOAT
   is
      Start : Positive;
      X     : constant LARGE_FLOAT := Get_Number (P, Name, As_Term, Start);
   begin
      if X /= LARGE_FLOAT'Floor (X) or else X < Low or else X > High then
         Fail (P, Start, "'" & Name & "' must be a whole number from "
               & Image (Low) & " to " & Image (High) & ", not "
               & Image (X));
      end if;
      return X;
   end Whole_Number;

   function Get_Vector
     (P : in out Parser; Name : String; As_Term : Boolean;
      Start : out Positive) return Vector3D
   is
      V : constant Value := Typed (P, As_Term, Start);
   begin
      case V.Size is
         when 1 => return ConstructVector3D (V.X, V.X, V.X);
         when 3 => return ConstructVector3D (V.X, V.Y, V.Z);
         when 2 =>
            Fail (P, Start, "expected a vector (x, y, z) for '" & Name
                  & "', got " & Size_Name (V));
      end case;
   end Get_Vector;

   function Vector (P : in out Parser; Name : String;
                    As_Term : Boolean := False) return Vector3D
   is
      Start : Positive;
   begin
      return Get_Vector (P, Name, As_Term, Start);
   end Vector;

   function Point (P : in out Parser; Name : String) return Point3D is
     (To_Point (Vector (P, Name)));

   function Nonzero_Vector (P : in out Parser; Name : String;
                            As_Term : Boolean := False) return Vector3D
   is
      Start : Positive;
      V     : constant Vector3D := Get_Vector (P, Name, As_Term, Start);
   begin
      if Length_Squared (V) = 0.0 then
         Fail (P, Start, "'" & Name & "' must not be the zero vector");
      elsif not Finite (Length_Squared (V)) then
         Fail (P, Start, "'" & Name & "' is too long to be used");
      end if;
      return V;
   end Nonzero_Vector;

   function Pair (P : in out Parser; Name : String) return Value is
      Start : constant Positive := P.Pos;
      V     : constant Value := Expression (P);
   begin
      case V.Size is
         when 1 => return (2, V.X, V.X, 0.0);
         when 2 => return V;
         when 3 =>
            Fail (P, Start, "expected a pair (u, v) for '" & Name
                  & "', got " & Size_Name (V));
      end case;
   end Pair;

   function Boolean_Value (P : in out Parser; Name : String) return Boolean
   is
   begin
      if Is_Word (P, "true") then
         Advance (P);
         return True;
      elsif Is_Word (P, "false") then
         Advance (P);
         return False;
      end if;
      Fail_Here (P, "expected true or false for '" & Name & "', got "
                 & Describe (P, P.Pos)
                 & (if Kind (P) = Identifier
                    then Suggestion (Current_Text (P), "true false")
                    else ""));
   end Boolean_Value;

   function String_Value (P : in out Parser; Name : String) return String is
   begin
      if Kind (P) /= String_Literal then
         Fail_Here (P, "expected a file name in quotes for '" & Name
                    & "', got " & Describe (P, P.Pos));
      end if;
      return S : constant String := Current_Text (P) do
         Advance (P);
      end return;
   end String_Value;

   function Choice (P : in out Parser; Name : String; Choices : String)
     return String
   is
      function Listing (From : Positive) return String is
        (if From > Choices'Last then ""
         elsif Choices (From) = ' ' then ", " & Listing (From + 1)
         else Choices (From) & Listing (From + 1));
   begin
      if Kind (P) /= Identifier then
         Fail_Here (P, "expected " & Name & " (one of "
                    & Listing (Choices'First) & "), got "
                    & Describe (P, P.Pos));
      end if;
      declare
         Word : constant String := Current_Text (P);
      begin
         if not Contains_Word (Choices, Word) then
            Fail_Here (P, "unknown " & Name & " '" & Word & "'"
                       & Suggestion (Word, Choices) & "; expected one of "
                       & Listing (Choices'First));
         end if;
         Advance (P);
         return Word;
      end;
   end Choice;

   ----------------
   -- Namespace  --
   ----------------

   procedure Check_New_Name
     (P : Parser; Index : Positive; For_Value : Boolean := False)
   is
      Name : constant String := Text (P, Index);
   begin
      if P.Stream.Tokens.Element (Index).Kind /= Identifier then
         Fail (P, Index, "expected a name, got " & Describe (P, Index));
      elsif Contains_Word (Reserved, Name)
        or else (For_Value and then Contains_Word (Functions, Name))
      then
         Fail (P, Index, "'" & Name & "' is a reserved word and cannot be "
               & "defined");
      elsif P.Symbols.Contains (Name) then
         Fail (P, Index, "redefinition of '" & Name & "': it is already "
               & "defined at "
               & Line_Of (P, P.Symbols.Element (Name).Where, Index));
      end if;
   end Check_New_Name;

   function New_Name (P : in out Parser; For_Value : Boolean := False)
     return Positive
   is
      Name_At : Positive;
   begin
      Advance (P);
      Name_At := P.Pos;
      Check_New_Name (P, Name_At, For_Value);
      Advance (P);
      return Name_At;
   end New_Name;

   procedure Expect_Kind
     (P : Parser; Kinds : String; Expected : String; Hint : String := "") is
   begin
      if Kind (P) /= Identifier
        or else not Contains_Word (Kinds, Current_Text (P))
      then
         Fail_Here (P, "expected " & Expected & ", got " & Describe (P, P.Pos)
                    & (if Kind (P) = Identifier
                       then Suggestion (Current_Text (P), Kinds)
                       else "")
                    & Hint);
      end if;
   end Expect_Kind;

   procedure Define (P : in out Parser; Index : Positive; S : Symbol) is
      Name : constant String := Text (P, Index);
   begin
      Check_New_Name (P, Index, For_Value => S.Kind = Value_Symbol);
      P.Symbols.Insert (Name, (S with delta Where => Index));
      P.Defined.Append (Name);
   end Define;

   function Mark (P : Parser) return Natural is
     (Natural (P.Defined.Length));

   procedure Release (P : in out Parser; To : Natural) is
   begin
      while Natural (P.Defined.Length) > To loop
         P.Symbols.Delete (P.Defined.Last_Element);
         P.Defined.Delete_Last;
      end loop;
   end Release;

   function Names_Of (P : Parser; K : Symbol_Kind) return Name_Vectors.Vector
   is
   begin
      return Result : Name_Vectors.Vector do
         for Name of P.Defined loop
            if P.Symbols.Element (Name).Kind = K then
               Result.Append (Name);
            end if;
         end loop;
      end return;
   end Names_Of;

end M_Dart.Scene_Files.Parsing;
