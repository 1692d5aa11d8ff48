--  Book chapter 8.8: constructive solid geometry.
--
--  The operands are closed objects (Is_Closed).  Along a ray each operand
--  gives the ordered list of its surface crossings (Crossings), each
--  entering or leaving; walking the merged list while keeping each
--  operand's inside/outside state gives the crossings of the result:
--
--    union         all the operands' surfaces, inner ones kept (as POV-Ray)
--    merge         the boundary of the union: inner surfaces removed
--    intersection  inside all operands
--    difference    inside the first and outside all others; the surfaces
--                  taken from the others have their normals flipped, so
--                  every normal points out of the result
--
--  Results nest: a CSG object is closed and may be an operand itself.
--  Bounds: the union of the operands' bounds for union and merge, the
--  intersection of them for intersection, the first operand's for
--  difference.

package M_Dart.Objects.CSG is

   type Operation is (Union, Merge, Intersection, Difference);

   type Object_Array is array (Positive range <>) of Object_Access;

   type CSG_Object (<>) is new Object with private;

   function Create (Op : Operation; Operands : Object_Array)
     return Object_Access
     with Pre => Operands'Length >= 2
                 and then (for all O of Operands => O /= null
                             and then O.Is_Closed);

   function Op (Obj : CSG_Object) return Operation;

   overriding function Intersect
     (Obj : CSG_Object; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   overriding function Occluded
     (Obj : CSG_Object; R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean;
   overriding function Bounds (Obj : CSG_Object) return Bounding_Box;
   overriding function Is_Closed (Obj : CSG_Object) return Boolean is (True);
   overriding procedure Crossings
     (Obj : CSG_Object; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List);
   overriding function Contains (Obj : CSG_Object; P : Point3D)
     return Boolean;
   --  The set formula of the operation over the operands' Contains.
   overriding function Kind_Name (Obj : CSG_Object) return String;
   --  "union", "merge", "intersection" or "difference".
   overriding procedure Count_Primitives
     (Obj : CSG_Object; Objects : in out Natural;
      Triangles : in out Natural);

private
   type CSG_Object (Count : Positive) is new Object with record
      Op       : Operation;
      Operands : Object_Array (1 .. Count);
      Box      : Bounding_Box;
   end record;
end M_Dart.Objects.CSG;
