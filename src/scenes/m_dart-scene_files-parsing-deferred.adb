with Ada.Containers.Vectors;

package body M_Dart.Scene_Files.Parsing.Deferred is

   use Objects.Isosurfaces;

   package Code_Vectors is new Ada.Containers.Vectors (Positive, Instruction);
   use type Ada.Containers.Count_Type;

   One_Argument : constant String :=
     "sin cos tan asin acos atan sqrt abs exp log floor ceil radians degrees";
   Two_Arguments : constant String := "atan2 pow";
   Many_Arguments : constant String := "min max";

   function Is_Function (Name : String) return Boolean is
     (Contains_Word (One_Argument, Name)
      or else Contains_Word (Two_Arguments, Name)
      or else Contains_Word (Many_Arguments, Name));

   function Code_Of (Name : String) return Opcode is
     (if Name = "sin" then Sin elsif Name = "cos" then Cos
      elsif Name = "tan" then Tan elsif Name = "asin" then Asin
      elsif Name = "acos" then Acos elsif Name = "atan" then Atan
      elsif Name = "atan2" then Atan2 elsif Name = "sqrt" then Sqrt
      elsif Name = "abs" then Abs_Value elsif Name = "min" then Min
      elsif Name = "max" then Max elsif Name = "pow" then Pow
      elsif Name = "exp" then Exp elsif Name = "log" then Log
      elsif Name = "floor" then Floor elsif Name = "ceil" then Ceil
      else Multiply);
   --  The instruction of a function (radians and degrees: a product).

   function Compile (P : in out Parser) return Program is
      Code : Code_Vectors.Vector;

      procedure Emit (Op : Opcode; X : LARGE_FLOAT := 0.0) is
      begin
         if Code.Length >= Max_Instructions then
            Fail_Here (P, "the isosurface's function is too long (more than"
                       & Integer'Image (Max_Instructions) & " operations)");
         end if;
         Code.Append (Instruction'(Op, X));
      end Emit;

      procedure Sum;

      procedure Primary is
         Start : constant Positive := P.Pos;
      begin
         case Kind (P) is
            when Number =>
               Emit (Push_Constant, P.Stream.Tokens.Element (Start).Value);
               Advance (P);
            when Left_Paren =>
               Advance (P);
               Sum;
               if Kind (P) = Comma then
                  Fail_Here (P, "the function of an isosurface is a number "
                             & "of x, y and z: it has no vectors");
               end if;
               if Kind (P) /= Right_Paren then
                  Expect (P, Right_Paren, "to close the '(' at "
                          & Line_Of (P, Start, P.Pos) & " column"
                          & Integer'Image
                              (P.Stream.Tokens.Element (Start).Column));
               end if;
               Advance (P);
            when Identifier =>
               declare
                  Name : constant String := Current_Text (P);
               begin
                  if Name = "x" or else Name = "y" or else Name = "z" then
                     Emit (if Name = "x" then Push_X
                           elsif Name = "y" then Push_Y else Push_Z);
                     Advance (P);
                  elsif Name = "pi" then
                     Emit (Push_Constant, MyPI);
                     Advance (P);
                  elsif Is_Function (Name) then
                     Advance (P);
                     if Kind (P) /= Left_Paren then
                        Fail (P, Start, "'" & Name & "' is a function: "
                              & "write " & Name & " (...)");
                     end if;
                     Advance (P);
                     declare
                        Count : Natural := 0;
                     begin
                        loop
                           Sum;
                           Count := Count + 1;
                           if Count >= 2
                             and then Contains_Word (Many_Arguments, Name)
                           then
                              Emit (Code_Of (Name));
                           end if;
                           exit when Kind (P) /= Comma;
                           Advance (P);
                        end loop;
                        Expect (P, Right_Paren,
                                "after the arguments of " & Name);
                        if Contains_Word (Many_Arguments, Name) then
                           if Count < 2 then
                              Fail (P, Start, Name
                                    & " needs at least two arguments");
                           end if;
                        else
                           declare
                              Wanted : constant Positive :=
                                (if Contains_Word (Two_Arguments, Name)
                                 then 2 else 1);
                           begin
                              if Count /= Wanted then
                                 Fail (P, Start, Name & " takes"
                                       & Wanted'Image
                                       & (if Wanted = 1 then " argument"
                                          else " arguments")
                                       & ", not" & Count'Image);
                              end if;
                           end;
                           if Name = "radians" then
                              Emit (Push_Constant, MyPI / 180.0);
                           elsif Name = "degrees" then
                              Emit (Push_Constant, 180.0 / MyPI);
                           end if;
                           Emit (Code_Of (Name));
                        end if;
                     end;
                  elsif Starts_Value (P) then
                     --  A `let` value, clock, frame: a number now.
                     declare
                        V : constant Value := Term (P);
                     begin
                        if V.Size /= 1 then
                           Fail (P, Start, "'" & Name & "' is a vector; the "
                                 & "function of an isosurface is a number of"
                                 & " x, y and z");
                        end if;
                        Emit (Push_Constant, V.X);
                     end;
                  else
                     Fail (P, Start, "unknown name '" & Name & "' in the "
                           & "isosurface's function (its variables are x, y"
                           & " and z)" & Suggestion (Name, "x y z pi"));
                  end if;
               end;
            when others =>
               Fail_Here (P, "expected a number, x, y, z or a function, got "
                          & Describe (P, P.Pos));
         end case;
      end Primary;

      procedure Unary is
      begin
         Enter (P);
         if Kind (P) = Minus then
            Advance (P);
            Unary;
            Emit (Negate);
         else
            Primary;
         end if;
         Leave (P);
      end Unary;

      procedure Product is
      begin
         Unary;
         while Kind (P) = Star or else Kind (P) = Slash loop
            declare
               Op : constant Opcode :=
                 (if Kind (P) = Star then Multiply else Divide);
            begin
               Advance (P);
               Unary;
               Emit (Op);
            end;
         end loop;
      end Product;

      procedure Sum is
      begin
         Product;
         while Kind (P) = Plus or else Kind (P) = Minus loop
            declare
               Op : constant Opcode :=
                 (if Kind (P) = Plus then Add else Subtract);
            begin
               Advance (P);
               Product;
               Emit (Op);
            end;
         end loop;
      end Sum;

      Start : constant Positive := P.Pos;
   begin
      Sum;
      declare
         Result : Program (1 .. Positive (Code.Length));
      begin
         for I in Result'Range loop
            Result (I) := Code.Element (I);
         end loop;
         if Stack_Need (Result) > Max_Stack then
            Fail (P, Start, "the isosurface's function is nested too deeply"
                  & " (it needs more than" & Integer'Image (Max_Stack)
                  & " values at once)");
         end if;
         return Result;
      end;
   end Compile;

end M_Dart.Scene_Files.Parsing.Deferred;
