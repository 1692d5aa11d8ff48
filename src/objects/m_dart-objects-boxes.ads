--  Book chapter 8.3: the axis-aligned box, intersected by the slab method.
--
--  (u, v) on each face: the two coordinates of the face's plane, each
--  scaled to [0, 1] over the face, in the order x, y, z with the face's own
--  axis left out (the +x face: u from y, v from z).  dP/du along the axis
--  that gives u, of the length of the box along it.  The normal of a hit
--  is that of the face hit, outwards.  A line that only touches an edge or
--  a corner is a hit for Intersect but no crossing.

package M_Dart.Objects.Boxes is

   type Box is new Object with private;

   function Create (Min, Max : Point3D) return Object_Access
     with Pre => GetX (Min) < GetX (Max) and then GetY (Min) < GetY (Max)
                 and then GetZ (Min) < GetZ (Max);
   --  The box of the points Min <= p <= Max (scene defaults: (-1, -1, -1)
   --  and (1, 1, 1)).

   overriding function Intersect
     (Obj : Box; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   overriding function Bounds (Obj : Box) return Bounding_Box;
   overriding function Is_Closed (Obj : Box) return Boolean is (True);
   overriding procedure Crossings
     (Obj : Box; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List);
   overriding function Contains (Obj : Box; P : Point3D) return Boolean;
   overriding function Kind_Name (Obj : Box) return String is ("box");

   procedure Faces
     (Obj  : Box;
      Face : not null access procedure
               (Corner : Point3D; Edge1, Edge2, Outward : Vector3D));
   --  Call Face for each of the six faces of the box, in the order -x, +x,
   --  -y, +y, -z, +z: the face is the parallelogram Corner + s Edge1 +
   --  t Edge2 (s, t in [0, 1]), Outward its outward direction (along an
   --  axis, as long as the box along it).  For the light set and the
   --  radiosity meshing, which both cut a box into its faces.

private
   type Box is new Object with record
      Extent : Bounding_Box;
   end record;
end M_Dart.Objects.Boxes;
