with Ada.Containers.Vectors;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with M_Dart.StdTypes;       use M_Dart.StdTypes;

--  The lexical level of the scene language (docs/scene-format.md,
--  section 2): a scene file and the files it includes become one flat
--  list of tokens, each with its file, line and column.
--
--  `include "file"` is expanded here, textually: the two tokens are
--  replaced by the tokens of the named file (relative to the folder of the
--  file that names it), so the parser never sees them.  A file that
--  includes itself, directly or not, is an error that shows the chain.

private package M_Dart.Scene_Files.Lexer is

   type Token_Kind is
     (Identifier, Number, String_Literal,
      Left_Paren, Right_Paren, Left_Bracket, Right_Bracket,
      Left_Brace, Right_Brace, Comma, Plus, Minus, Star, Slash,
      Dot_Dot, Equals, End_Of_Input);
   --  `true` and `false` are identifiers; the parser gives them their
   --  meaning where a boolean is expected.

   type Token is record
      Kind   : Token_Kind := End_Of_Input;
      Value  : LARGE_FLOAT := 0.0;
      --  Number: its value (finite, not negative: `-` is an operator).
      First  : Positive := 1;
      Last   : Natural := 0;
      --  Identifier, String_Literal: the text (without the quotes) is
      --  Slice (Stream.Pool, First, Last).
      File   : Positive := 1;
      --  The index of the file in Stream.Files.
      Line   : Positive := 1;
      Column : Positive := 1;
      --  1-based; columns count bytes.
   end record;

   package Token_Vectors is new Ada.Containers.Vectors (Positive, Token);
   --  The tokens of a scene, in order.

   type Source_File is record
      Name   : Unbounded_String;
      --  As given (the root) or as resolved from an include: the name
      --  messages show.
      Folder : Unbounded_String;
      --  The folder relative file names in this file are resolved from.
   end record;

   package File_Vectors is new Ada.Containers.Vectors (Positive, Source_File);
   --  The scene file (first) and the files it includes.

   type Token_Stream is record
      Tokens : Token_Vectors.Vector;
      --  Ends with exactly one End_Of_Input token.
      Files  : File_Vectors.Vector;
      Pool   : Unbounded_String;
      --  The texts of identifiers and strings, one after the other.
   end record;

   Max_Tokens : constant := 20_000_000;
   --  A scene (with its includes) of more tokens is refused: it guards
   --  against includes that multiply without a cycle.

   --  The deepest nesting of includes and the most includes of a scene
   --  are M_Dart.Limits.Include_Depth and .Include_Count.

   procedure Tokenize
     (Stream    : out Token_Stream;
      Text      : String;
      Name      : String;
      Folder    : String;
      Full_Name : String);
   --  The tokens of Text, whose messages name Name, whose relative file
   --  names are resolved from Folder, and which is the file Full_Name on
   --  disk ("" when it is not a file) for the detection of include cycles.
   --  Scene_Error at the first lexical mistake.

   procedure Read_File (Path : String; Text : out Unbounded_String;
                        Error : out Unbounded_String);
   --  The whole content of the file Path; on failure Text is empty and
   --  Error says why ("" on success).

   function Resolve (Folder, Path : String) return String;
   --  Path as seen from Folder: unchanged when it is absolute or Folder is
   --  "" or "."; otherwise Folder & "/" & Path.

   function Folder_Of (Path : String) return String;
   --  The folder part of Path ("." when it has none).

   function Text (Stream : Token_Stream; T : Token) return String is
     (Slice (Stream.Pool, T.First, T.Last));
   --  The text of an identifier or string token.

   function Position (Stream : Token_Stream; T : Token) return String;
   --  "FILE:LINE:COLUMN" of T.

   procedure Fail (Stream : Token_Stream; T : Token; Message : String)
     with No_Return;
   --  Raise Scene_Error with "FILE:LINE:COLUMN: error: Message".

   function Image (N : Integer) return String;
   --  N in decimal without a leading space.

end M_Dart.Scene_Files.Lexer;
