with M_Dart.Acceleration;

private with Ada.Containers.Vectors;
private with M_Dart.Acceleration.Hierarchies;
private with M_Dart.Acceleration.Grids;

--  A group: any number of objects under one name, sharing a transformation
--  (through an instance) or a material (inherited by children that set
--  none).  No CSG: every child keeps all its surfaces.  The scene itself is
--  a group.
--
--  How a ray finds the children it meets (book chapter 14): at first, and
--  with Accelerate (None), by testing each child's bounding box in turn
--  (the linear search); after Accelerate (BVH) through a bounding volume
--  hierarchy over the children (M_Dart.Acceleration.Hierarchies), after
--  Accelerate (Grid) through a uniform grid (M_Dart.Acceleration.Grids).
--  Either gives the same nearest hit as the linear search.
--
--  Call Accelerate after the last Add.  An Add after Accelerate drops the
--  structure (the group goes back to the linear search, so the result is
--  always right, only slower) until Accelerate is called again.
--  Accelerate is called once, before rendering starts, never while rays
--  are traced: the structures are then only read, by any number of tasks.

package M_Dart.Objects.Groups is

   type Group is new Object with private;
   type Group_Access is access all Group'Class;

   function Create return Group_Access;
   --  A new, empty group.

   procedure Add (Obj : in out Group; Child : not null Object_Access);
   --  Make Child a member (it is referred to, not copied).  Drops the
   --  acceleration structure, if any (see Accelerate).

   procedure Accelerate (Obj : in out Group; How : Acceleration.Method);
   --  Build the structure How over the members (None: keep the linear
   --  search, and free any structure built before), after which Intersect
   --  and Occluded go through it.  Nested groups are accelerated too,
   --  first and the same way: every member that is a group, or an
   --  instance (of an instance ...) of a group, so that a group defined
   --  once and placed many times is accelerated once, as shared as its
   --  geometry (each group is visited once per call, however many
   --  instances refer to it).  A structure already built by How, with no
   --  Add since, is kept (calling Accelerate again costs only the walk
   --  over the nested groups).  Not reached: groups inside CSG operands (a
   --  group is not closed, so it cannot be one).  Not to be called while
   --  rays are traced, nor from two tasks at once.

   function Acceleration_Method (Obj : Group) return Acceleration.Method;
   --  The structure Intersect and Occluded go through now: None before
   --  Accelerate and after an Add.

   function Length (Obj : Group) return Natural;
   --  The number of members.
   function Child (Obj : Group; Index : Positive) return Object_Access
     with Pre => Index <= Obj.Length;
   --  The member Index, in the order they were added.

   overriding function Intersect
     (Obj : Group; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   --  The nearest hit among the children (through the structure built by
   --  Accelerate, if any).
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
      Method  : Acceleration.Method := Acceleration.None;
      --  The structure in use (None: the linear search over Members).
      Tree    : Acceleration.Hierarchies.Hierarchy;
      --  Built when Method is BVH, else empty.
      Cells   : Acceleration.Grids.Grid;
      --  Built when Method is Grid, else empty.
      Visited : Natural := 0;
      --  The last call of Accelerate that reached this group (see the
      --  body).
   end record;

end M_Dart.Objects.Groups;
