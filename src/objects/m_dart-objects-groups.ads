private with Ada.Containers.Vectors;

--  A group: any number of objects under one name, sharing a transformation
--  (through an instance) or a material (inherited by children that set
--  none).  No CSG: every child keeps all its surfaces.  The scene itself is
--  a group.  A ray visits only the children whose bounds it meets; the
--  acceleration structures of chapter 14 replace this linear search for
--  large scenes.

package M_Dart.Objects.Groups is

   type Group is new Object with private;
   type Group_Access is access all Group'Class;

   function Create return Group_Access;
   --  A new, empty group.

   procedure Add (Obj : in out Group; Child : not null Object_Access);
   --  Make Child a member (it is referred to, not copied).

   function Length (Obj : Group) return Natural;
   function Child (Obj : Group; Index : Positive) return Object_Access
     with Pre => Index <= Obj.Length;

   overriding function Intersect
     (Obj : Group; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   --  The nearest hit among the children.
   overriding function Occluded
     (Obj : Group; R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean;
   --  Any child that casts shadows blocks the ray (stops at the first).
   overriding function Bounds (Obj : Group) return Bounding_Box;
   overriding function Is_Closed (Obj : Group) return Boolean is (False);
   --  A group is no solid: use union for CSG.
   overriding procedure Crossings
     (Obj : Group; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List) is null;
   --  Never called (a group is not closed).
   overriding function Contains (Obj : Group; P : Point3D) return Boolean
   is (False);
   overriding function Kind_Name (Obj : Group) return String is ("group");
   overriding procedure Count_Primitives
     (Obj : Group; Objects : in out Natural; Triangles : in out Natural);
   --  The sum over the children (a group is not counted itself).

private

   type Member is record
      Child : Object_Access;
      Box   : Bounding_Box;
   end record;

   package Member_Vectors is new Ada.Containers.Vectors (Positive, Member);

   type Group is new Object with record
      Members : Member_Vectors.Vector;
      Box     : Bounding_Box := Empty;
   end record;

end M_Dart.Objects.Groups;
