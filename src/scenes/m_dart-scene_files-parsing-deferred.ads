with M_Dart.Objects.Isosurfaces;

--  The deferred expressions of the scene language: an isosurface's
--  `function` (docs/scene-format.md, "Isosurfaces"), an expression in the
--  coordinates x, y, z that is not evaluated when it is read but compiled
--  into a program of M_Dart.Objects.Isosurfaces, evaluated at render time
--  without allocation.  It has the operators and functions of the
--  language's expressions (numbers only: no vectors); every other name
--  (`let` values, `clock`, `frame`, pi) is a number fixed when the scene is
--  read.  Inside the function, x, y and z are always the coordinates,
--  whatever `let` names exist.

private package M_Dart.Scene_Files.Parsing.Deferred is

   Max_Instructions : constant := 4_096;
   --  The longest program a function may compile to.

   function Compile (P : in out Parser) return Objects.Isosurfaces.Program
     with Post => Objects.Isosurfaces.Well_Formed (Compile'Result);
   --  The expression at the current token, compiled; fails
   --  ("FILE:LINE:COL: error: ...") on an unknown name, a vector, a wrong
   --  number of arguments, a program too long or too deep.

end M_Dart.Scene_Files.Parsing.Deferred;
