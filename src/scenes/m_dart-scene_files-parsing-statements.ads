--  The statements of the scene language (docs/scene-format.md, section 3):
--  the top level of a file, the bodies of `for` loops, `let`.

package M_Dart.Scene_Files.Parsing.Statements is

   type Context is (Top_Level, Inside_Object);
   --  Top_Level: every statement; Inside_Object: the body of a group or
   --  CSG (objects, `let` and `for` only).

   procedure Items
     (P : in out Parser; Where : Context; Sink : in out Object_Lists.Vector);
   --  The statements from the current token up to a '}' or the end of the
   --  input (not consumed); the objects they make are appended to Sink.

   procedure Let_Statement (P : in out Parser);
   --  `let NAME = EXPRESSION`, at `let`.

   procedure For_Statement
     (P : in out Parser; Where : Context; Sink : in out Object_Lists.Vector);
   --  `for NAME in A .. B [step N] { ... }`, at `for`: the body parsed
   --  once per value, each pass with its own names.

   procedure Scene (P : in out Parser);
   --  A whole scene: its statements up to the end of the input, its
   --  objects added to P.World.Root.

end M_Dart.Scene_Files.Parsing.Statements;
