--  Book chapter 8.4: the cylinder, open (a tube) or capped (a solid).
--
--  Internally the unit cylinder x² + z² = 1, 0 <= y <= 1, placed by a frame
--  that maps y to the axis from Base to Top and scales x, z by the radius;
--  the frame's x and z are the images of x and z under the smallest
--  rotation taking y to the axis (for the default axis, x and z
--  themselves).  In those local coordinates, (u, v) on the side: u =
--  ½ + atan2 (x, z) / 2 pi, the angle around the axis as for the sphere,
--  v the height (0 at Base, 1 at Top), dP/du = 2 pi (z, 0, -x) mapped by
--  the frame; on a cap: ((x + 1) / 2, (z + 1) / 2), dP/du = 2 · (frame x).
--  The normal is outward on every part, for an open cylinder too (seen
--  from inside, it points away from the viewer).  Only a capped cylinder
--  is closed; its solid is the slab between the caps intersected with the
--  infinite cylinder, so any line crosses it an even number of times.

with M_Dart.Transformations;

package M_Dart.Objects.Cylinders is

   type Cylinder is new Object with private;

   function Create
     (Base, Top : Point3D; Radius : LARGE_FLOAT; Open : Boolean)
      return Object_Access
     with Pre => Radius > 0.0 and then Distance (Base, Top) > 0.0;
   --  The cylinder of the given radius around the segment Base-Top (scene
   --  defaults: (0, 0, 0), (0, 1, 0), 1, capped).

   overriding function Intersect
     (Obj : Cylinder; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   overriding function Bounds (Obj : Cylinder) return Bounding_Box;
   --  Exact: the box of the two end disks.
   overriding function Is_Closed (Obj : Cylinder) return Boolean;
   --  True when capped.
   overriding procedure Crossings
     (Obj : Cylinder; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List);
   overriding function Contains (Obj : Cylinder; P : Point3D)
     return Boolean;
   overriding function Kind_Name (Obj : Cylinder) return String is
     ("cylinder");

   function Unit_Placement (Obj : Cylinder)
     return Transformations.Transformation;
   --  The frame from the unit cylinder (x² + z² = 1, 0 <= y <= 1) to the
   --  cylinder's space (what radiosity's meshing tessellates).

   function Is_Open (Obj : Cylinder) return Boolean;
   --  Whether it has no caps.

private
   type Cylinder is new Object with record
      Frame  : Transformations.Transformation;
      --  From the unit cylinder to the cylinder's space.
      Open   : Boolean;
      Box    : Bounding_Box;
   end record;

   function Unit_Placement (Obj : Cylinder)
     return Transformations.Transformation is (Obj.Frame);
   function Is_Open (Obj : Cylinder) return Boolean is (Obj.Open);
end M_Dart.Objects.Cylinders;
