with M_Dart.Transformations; use M_Dart.Transformations;

--  Objects (docs/scene-format.md, section 4): every shape, CSG, group and
--  instance, with the parameters all objects share.

package M_Dart.Scene_Files.Parsing.Shapes is

   Object_Kinds : constant String :=
     "sphere box cylinder cone torus plane disk rectangle triangle mesh"
     & " blob isosurface union merge intersection difference group"
     & " instance";

   function Is_Object_Kind (Name : String) return Boolean;
   --  Whether Name is one of Object_Kinds.

   function Object (P : in out Parser) return Objects.Object_Access
     with Pre => Kind (P) = Identifier;
   --  The object whose kind is the current token, through its closing
   --  '}'.

   procedure Define_Statement (P : in out Parser);
   --  `define NAME OBJECT`, at `define`.

   Transform_Parameters : constant String :=
     "translate scale rotate skew matrix";

   function Transform_Parameter
     (P : in out Parser; Name : String; Name_At : Positive;
      Placement : in out Transformation) return Boolean;
   --  When Name (already consumed, at Name_At) is one of
   --  Transform_Parameters, read its value, apply it after Placement and
   --  return True; otherwise return False and read nothing.

end M_Dart.Scene_Files.Parsing.Shapes;
