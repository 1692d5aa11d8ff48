with Ada.Command_Line;
with Ada.Strings.Fixed;
with Ada.Text_IO;

package body Cli_Values is

   use GNATCOLL.Strings;

   -----------------------------
   -- Arguments_After_Command --
   -----------------------------

   function Arguments_After_Command
     (Preview_Shorthand : Boolean := False) return XString_Array
   is
      use Ada.Command_Line;
      Result : XString_Array (1 .. Argument_Count - 1);
      Last   : Natural := 0;
      I      : Positive := 2;
   begin
      while I <= Argument_Count loop
         Last := Last + 1;
         Result (Last) := To_XString (Argument (I));
         if Preview_Shorthand and then Argument (I) = "--preview" then
            --  `--preview` alone is `--preview window`.
            if I < Argument_Count
              and then Argument (I + 1) in "window" | "terminal"
            then
               Result (Last) := To_XString ("--preview=" & Argument (I + 1));
               I := I + 1;
            else
               Result (Last) := To_XString ("--preview=window");
            end if;
         end if;
         I := I + 1;
      end loop;
      return Result (1 .. Last);
   end Arguments_After_Command;

   -----------
   -- Parse --
   -----------

   function Parse
     (Parser            : in out Argument_Parser;
      Parsed            : out Parsed_Arguments;
      Preview_Shorthand : Boolean := False)
      return Boolean
   is (Parse (Parser, Arguments_After_Command (Preview_Shorthand), Parsed));

   function Parse
     (Parser    : in out Argument_Parser;
      Arguments : XString_Array;
      Parsed    : out Parsed_Arguments)
      return Boolean
   is
      use Ada.Text_IO;
      Wants_Help : Boolean := False;
      OK         : Boolean;
   begin
      for A of Arguments loop
         Wants_Help := Wants_Help or else A = "--help" or else A = "-h";
      end loop;
      --  Opt_Parse prints its one-line complaint on the current output:
      --  send it to standard error, but leave --help on standard output.
      if not Wants_Help then
         Set_Output (Standard_Error);
      end if;
      OK := Parser.Parse (Arguments, Parsed);
      Set_Output (Standard_Output);
      return OK;
   end Parse;

   ---------------
   -- To_Frames --
   ---------------

   function To_Frames (Text : String) return Frame_Range is
      Dots : constant Natural := Ada.Strings.Fixed.Index (Text, "..");
   begin
      if Dots = 0 then
         raise Constraint_Error;
      end if;
      declare
         A : constant Natural := Natural'Value (Text (Text'First .. Dots - 1));
         B : constant Natural := Natural'Value (Text (Dots + 2 .. Text'Last));
      begin
         if B < A or else B - A >= 1_000_000 then
            raise Constraint_Error;
         end if;
         return (True, A, B);
      end;
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a frame range A..B (whole"
           & " numbers, A <= B), e.g. 0..47, got '" & Text & "'";
   end To_Frames;

end Cli_Values;
