--  What the mdart commands (Mdart_Commands and Mdart_Cluster) share of
--  their command-line handling: reading the arguments after the command
--  word, parsing them with GNATCOLL.Opt_Parse, and option values both use.

with GNATCOLL.Opt_Parse; use GNATCOLL.Opt_Parse;
with GNATCOLL.Strings;

package Cli_Values is

   function Arguments_After_Command
     (Preview_Shorthand : Boolean := False)
      return GNATCOLL.Strings.XString_Array;
   --  The program's arguments after the command word (mdart render ...).
   --  With Preview_Shorthand, `--preview` becomes `--preview=window`, and
   --  `--preview window` or `--preview terminal` becomes `--preview=...`.

   function Parse
     (Parser            : in out Argument_Parser;
      Parsed            : out Parsed_Arguments;
      Preview_Shorthand : Boolean := False)
      return Boolean;
   --  Parse Arguments_After_Command (Preview_Shorthand) with Parser; on a
   --  mistake, Opt_Parse's one line on standard error and False (--help
   --  stays on standard output).

   function Parse
     (Parser    : in out Argument_Parser;
      Arguments : GNATCOLL.Strings.XString_Array;
      Parsed    : out Parsed_Arguments)
      return Boolean;
   --  The same for the words Arguments (an empty array stands, as for
   --  Opt_Parse, for the whole command line).

   type Frame_Range is record
      Given       : Boolean := False;
      First, Last : Natural := 0;
   end record;
   --  --frames A..B; Given is False where the option was not given.

   function To_Frames (Text : String) return Frame_Range;
   --  "A..B" with A <= B and fewer than 1000000 frames; otherwise
   --  Opt_Parse_Error.

end Cli_Values;
