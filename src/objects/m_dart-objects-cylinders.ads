--  Book chapter 8.4: the cylinder, open (a tube) or capped (a solid).
--
--  Internally the unit cylinder x² + z² = 1, 0 <= y <= 1, placed by a frame
--  that maps y to the axis from Base to Top and scales x, z by the radius.
--  (u, v) on the side: u the angle around the axis / 2 pi, v the height
--  (0 at Base, 1 at Top); on a cap: u, v the planar position on the cap
--  scaled to [0, 1]².  Only a capped cylinder is closed.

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

private
   type Cylinder is new Object with record
      Frame  : Transformations.Transformation;
      --  From the unit cylinder to the cylinder's space.
      Open   : Boolean;
      Box    : Bounding_Box;
   end record;
end M_Dart.Objects.Cylinders;
