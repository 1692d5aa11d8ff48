with M_Dart.Transformations; use M_Dart.Transformations;

--  What the shapes of chapter 8 share: frames around an axis, the bounds of
--  a disk, the longitude used by every shape of revolution, and the unit
--  frustum that is both the cylinder (Ratio 1) and the cone.
--
--  Conventions common to the shapes of revolution (sphere, cylinder, cone,
--  torus, disk): around an axis whose local frame is (U, Axis, V) — the
--  rotation of (x, y, z) that takes y to the axis — a point of local
--  coordinates (x, y, z) has the longitude u = ½ + atan2 (x, z) / 2 pi,
--  0 at -V and growing counter-clockwise seen from the tip of the axis, as
--  for the sphere; dP/du = 2 pi (z, 0, -x) in the local frame.

private package M_Dart.Objects.Shape_Support is

   procedure Perpendicular_Axes (Axis : Vector3D; U, V : out Vector3D)
     with Pre => abs (Length_Squared (Axis) - 1.0) < 1.0E-9;
   --  Unit vectors U, V such that (U, Axis, V) is a right-handed orthonormal
   --  frame like (x, y, z): the images of x and z under the smallest
   --  rotation taking y to Axis (through x when Axis is close to -y).  For
   --  Axis = y, U = x and V = z exactly.

   function Axis_Frame (Base, Top : Point3D; Radius : LARGE_FLOAT)
      return Transformation
     with Pre => Radius > 0.0 and then Distance (Base, Top) > 0.0;
   --  The map from the unit frustum's space (y from 0 to 1, radius 1 at
   --  y = 0) to the shape's: (x, y, z) -> Base + Radius·(x U + z V) + y
   --  (Top - Base), with (U, V) the Perpendicular_Axes of the axis.  Made
   --  as translation · rotation · scaling, so that its inverse is exact up
   --  to rounding whatever the proportions.

   function Disk_Bounds
     (Center : Point3D; Axis : Vector3D; Radius : LARGE_FLOAT)
      return Bounding_Box
     with Pre => abs (Length_Squared (Axis) - 1.0) < 1.0E-9
                 and then Radius >= 0.0;
   --  The exact box of the disk of Radius about Center perpendicular to the
   --  unit Axis: Center ± Radius · sqrt (1 − Axis_i²) on each axis i.

   function Longitude (X, Z : LARGE_FLOAT) return LARGE_FLOAT with Inline;
   --  ½ + atan2 (X, Z) / 2 pi in [0, 1]; ½ on the axis (X = Z = 0).

   function Clamp_Unit (Value : LARGE_FLOAT) return LARGE_FLOAT is
     (LARGE_FLOAT'Max (0.0, LARGE_FLOAT'Min (1.0, Value))) with Inline;
   --  Value limited to [0, 1] (surface coordinates off by rounding).

   --------------------------------------------
   -- The unit frustum (cylinder and cone)   --
   --------------------------------------------
   --
   --  The surface x² + z² = s (y)², s (y) = 1 − (1 − Ratio)·y, for
   --  0 <= y <= 1: radius 1 at the base y = 0 and Ratio at the top y = 1
   --  (Ratio 1: the cylinder; 0: a cone with its apex at the top; above 1:
   --  widening upwards), closed by the caps y = 0 and y = 1 unless open.
   --  The solid is the intersection of the slab 0 < y < 1 with the inside of
   --  the quadric, which is convex within the slab: a line meets it in one
   --  interval, so a capped frustum always has an entering and a leaving
   --  crossing, whatever the rounding at the rims.

   type Frustum_Part is (Side, Base_Cap, Top_Cap);
   --  The piece of the surface a hit lies on.

   type Frustum_Hit is record
      T     : LARGE_FLOAT;
      Part  : Frustum_Part;
      Point : Point3D;
      --  In the unit frustum's space.
   end record;

   type Frustum_Hit_Array is array (1 .. 2) of Frustum_Hit;

   procedure Frustum_Intersections
     (R         : Ray;
      Ratio     : LARGE_FLOAT;
      Open      : Boolean;
      T_Min     : LARGE_FLOAT;
      T_Max     : LARGE_FLOAT;
      Hits      : out Frustum_Hit_Array;
      Count     : out Natural;
      Touching  : out Boolean)
     with Pre => Ratio >= 0.0;
   --  The points of the ray R (in the unit frustum's space) on the surface
   --  for t in (T_Min, T_Max), by increasing t, in Hits (1 .. Count).
   --  Capped: the entering and the leaving point of the solid, those of
   --  them in the interval; Touching when the line only touches the solid
   --  (the two are one point: a tangent ray, no crossing).  Open: the
   --  points where the line meets the side with 0 <= y <= 1 (Touching for
   --  a tangent line).  The ray origin is first moved to the entry of the
   --  frustum's bounding box, so that distant rays keep their accuracy.

   function Frustum_Surface
     (Frame : Transformation; Ratio : LARGE_FLOAT; H : Frustum_Hit)
      return Hit_Record;
   --  The complete record of the hit H, in the space Frame maps to (the
   --  point, the unit outward normal, (u, v) and dP/du as the cylinder and
   --  cone specs give them), without material.

   function Frustum_Contains (Ratio : LARGE_FLOAT; P : Point3D)
      return Boolean;
   --  P (in the unit frustum's space) is strictly inside the capped solid.

end M_Dart.Objects.Shape_Support;
