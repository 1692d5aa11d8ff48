with M_Dart.Scenes;
with M_Dart.StdTypes;

--  Reading scene files (.mdart), the language of docs/scene-format.md:
--  the lexer, the parser and the evaluator that builds a Scenes.World.
--
--  A scene with a mistake never half-loads: Load raises Scene_Error with
--  one message in the form
--
--     scenes/cornell.mdart:12:7: error: unknown material 'glas' (did you
--     mean 'glass'?)
--
--  naming the file, line and column (1-based), and where there is one the
--  likely fix.  Errors in included files name the included file.  Loading
--  stops at the first error and raises nothing but Scene_Error (a failure
--  deep in the library becomes a Scene_Error "internal error" at the token
--  being read).
--
--  Features that are read but not yet rendered as written (textures,
--  non-perspective cameras, samplers, filters and integrators other than
--  the defaults, environment images) add lines of the form
--  "FILE:LINE:COLUMN: warning: ..." to Into.Warnings.
--
--  The implementation is in private children: Lexer (tokens, includes),
--  Parsing (the parser's state, expressions, names) and its children
--  Statements, Shapes, Looks and Setup.

package M_Dart.Scene_Files is

   Scene_Error : exception;
   --  The message is the complete line to print.

   subtype Clock_Value is StdTypes.LARGE_FLOAT range 0.0 .. 1.0;

   type Animation_Time is record
      Clock : Clock_Value := 0.0;
      --  The predefined number `clock`: 0 at the first frame of an
      --  animation, 1 at the last ((k - A) / (B - A) for frame k of A..B).
      Frame : Natural := 0;
      --  The predefined number `frame`: the frame's number k.
   end record;
   --  Where in an animation a scene is read (docs/scene-format.md,
   --  "Animation"); a still is read at (0, 0).

   Still : constant Animation_Time := (others => <>);

   procedure Load
     (Path : String; Into : out Scenes.World;
      Time : Animation_Time := Still);
   --  Read the scene file Path (relative file names inside it are relative
   --  to its folder) at Time.  A file that cannot be read gives "Path:
   --  error: not found" (or "not a file", "cannot be read (...)").

   procedure Load_String
     (Text : String; Name : String; Into : out Scenes.World;
      Folder : String := "."; Time : Animation_Time := Still);
   --  The same for a scene held in Text; Name is used in messages and
   --  Folder resolves relative file names.

end M_Dart.Scene_Files;
