with M_Dart.Scenes;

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
--  likely fix.  Errors in included files name the included file.

package M_Dart.Scene_Files is

   Scene_Error : exception;
   --  The message is the complete line to print.

   procedure Load (Path : String; Into : out Scenes.World);
   --  Read the scene file Path (relative file names inside it are relative
   --  to its folder).

   procedure Load_String
     (Text : String; Name : String; Into : out Scenes.World;
      Folder : String := ".");
   --  The same for a scene held in Text; Name is used in messages and
   --  Folder resolves relative file names.

end M_Dart.Scene_Files;
