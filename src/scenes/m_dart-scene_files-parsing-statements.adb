with M_Dart.Limits;
with M_Dart.Scene_Files.Parsing.Looks;
with M_Dart.Scene_Files.Parsing.Setup;
with M_Dart.Scene_Files.Parsing.Shapes;

package body M_Dart.Scene_Files.Parsing.Statements is

   Top_Level_Statements : constant String :=
     "settings camera material texture define light environment";
   All_Statements       : constant String :=
     "let for include " & Top_Level_Statements;

   procedure Let_Statement (P : in out Parser) is
      Name_At : constant Positive := New_Name (P, For_Value => True);
   begin
      Expect (P, Equals, "after 'let " & Text (P, Name_At) & "'");
      declare
         V : constant Value := Expression (P);
      begin
         Define (P, Name_At, (Kind => Value_Symbol, Val => V, others => <>));
      end;
   end Let_Statement;

   procedure For_Statement
     (P : in out Parser; Where : Context; Sink : in out Object_Lists.Vector)
   is
      For_At   : constant Positive := P.Pos;
      Var_At   : Positive;
      First, Last : LARGE_FLOAT;
      Step     : LARGE_FLOAT := 1.0;
      Body_First, Body_Last : Positive;
      Count    : LARGE_FLOAT;
      Limit    : constant LARGE_FLOAT := 1.0E15;
   begin
      Enter (P);
      Var_At := New_Name (P, For_Value => True);
      if not Is_Word (P, "in") then
         Fail_Here (P, "expected 'in' after 'for " & Text (P, Var_At)
                    & "', got " & Describe (P, P.Pos));
      end if;
      Advance (P);
      First := Whole_Number (P, "for", -Limit, Limit);
      Expect (P, Dot_Dot, "between the first and last values of the loop");
      Last := Whole_Number (P, "for", -Limit, Limit);
      if Is_Word (P, "step") then
         Advance (P);
         declare
            Start : constant Positive := P.Pos;
         begin
            Step := Whole_Number (P, "step", -Limit, Limit);
            if Step = 0.0 then
               Fail (P, Start, "the 'step' of a loop must not be 0");
            end if;
         end;
      end if;
      if Kind (P) /= Left_Brace then
         Fail_Here (P, "expected '{' to open the body of the loop, got "
                    & Describe (P, P.Pos));
      end if;
      --  The body is the token range up to the matching brace.
      declare
         Depth : Natural := 0;
         I     : Positive := P.Pos;
      begin
         loop
            case P.Stream.Tokens.Element (I).Kind is
               when Left_Brace =>
                  Depth := Depth + 1;
               when Right_Brace =>
                  Depth := Depth - 1;
                  exit when Depth = 0;
               when End_Of_Input =>
                  Fail (P, P.Pos, "missing '}': the body of the loop at "
                        & Line_Of (P, For_At, P.Pos) & " is not closed");
               when others =>
                  null;
            end case;
            I := I + 1;
         end loop;
         Body_First := P.Pos + 1;
         Body_Last := I;
      end;
      Count := (if (Step > 0.0 and then First > Last)
                  or else (Step < 0.0 and then First < Last)
                then 0.0
                else LARGE_FLOAT'Floor ((Last - First) / Step) + 1.0);
      if LARGE_FLOAT (P.Passes) + Count
        > LARGE_FLOAT'Min (LARGE_FLOAT (Limits.Value (Limits.Loop_Passes)),
                           LARGE_FLOAT (Natural'Last))
      then
         Fail (P, For_At, "this loop would make " & Image (Count)
               & " passes, more than a scene may make (" & Image
                 (LARGE_FLOAT (Limits.Value (Limits.Loop_Passes)))
               & " passes of all loops together; "
               & Limits.Hint (Limits.Loop_Passes) & ")");
      end if;
      P.Passes := P.Passes + Natural (Count);
      for K in 0 .. Natural (Count) - 1 loop
         declare
            Names : constant Natural := Mark (P);
         begin
            Define (P, Var_At, (Kind => Value_Symbol,
                                Val  => Number_Value
                                  (First + LARGE_FLOAT (K) * Step),
                                others => <>));
            P.Pos := Body_First;
            Items (P, Where, Sink);
            if P.Pos /= Body_Last then
               Fail_Here (P, "expected '}' to close the loop at "
                          & Line_Of (P, For_At, P.Pos) & ", got "
                          & Describe (P, P.Pos));
            end if;
            Release (P, Names);
         end;
      end loop;
      P.Pos := Body_Last;
      Advance (P);
      Leave (P);
   end For_Statement;

   procedure Items
     (P : in out Parser; Where : Context; Sink : in out Object_Lists.Vector)
   is
   begin
      loop
         case Kind (P) is
            when End_Of_Input | Right_Brace =>
               return;
            when Identifier =>
               declare
                  Name : constant String := Current_Text (P);
                  At_Token : constant Positive := P.Pos;
               begin
                  if Name = "let" then
                     Let_Statement (P);
                  elsif Name = "for" then
                     For_Statement (P, Where, Sink);
                  elsif Shapes.Is_Object_Kind (Name) then
                     Sink.Append (Placed_Object'(Shapes.Object (P), At_Token));
                  elsif Where = Inside_Object
                    and then Contains_Word (Top_Level_Statements, Name)
                  then
                     Fail_Here (P, "'" & Name & "' cannot appear inside an "
                                & "object: only objects, let and for can");
                  elsif Name = "settings" then
                     Setup.Settings_Statement (P);
                  elsif Name = "camera" then
                     Setup.Camera_Statement (P);
                  elsif Name = "material" then
                     Looks.Material_Statement (P);
                  elsif Name = "texture" then
                     Looks.Texture_Statement (P);
                  elsif Name = "define" then
                     Shapes.Define_Statement (P);
                  elsif Name = "light" then
                     Looks.Light_Statement (P);
                  elsif Name = "environment" then
                     Looks.Environment_Statement (P);
                  elsif P.Symbols.Contains (Name)
                    and then P.Symbols.Element (Name).Kind = Object_Symbol
                  then
                     Fail_Here (P, "'" & Name & "' is a defined object: "
                                & "write instance { of " & Name
                                & " } to render it");
                  elsif Peek_Kind (P) = Left_Brace then
                     Fail_Here (P, "unknown object kind '" & Name & "'"
                                & Suggestion (Name, Shapes.Object_Kinds
                                              & " " & All_Statements));
                  else
                     Fail_Here (P, "unknown statement '" & Name & "'"
                                & Suggestion (Name, All_Statements & " "
                                              & Shapes.Object_Kinds));
                  end if;
               end;
            when others =>
               Fail_Here (P, "expected a statement or an object, got "
                          & Describe (P, P.Pos));
         end case;
      end loop;
   end Items;

   procedure Scene (P : in out Parser) is
      Sink : Object_Lists.Vector;
   begin
      Items (P, Top_Level, Sink);
      if Kind (P) = Right_Brace then
         Fail_Here (P, "unexpected '}': no block is open");
      end if;
      for O of Sink loop
         P.World.Root.Add (O.Object);
      end loop;
   end Scene;

end M_Dart.Scene_Files.Parsing.Statements;
