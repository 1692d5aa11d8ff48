--  The infinite plane of the points p with Normal · p = Distance.  For CSG
--  it is the half-space behind it (the side its normal points away from),
--  as in POV-Ray.  (u, v): the coordinates of the hit along two fixed unit
--  tangents U, V of the plane, taken modulo 1 (so textures repeat every
--  unit): the images of x and z under the smallest rotation taking y to
--  the normal, so a floor (normal +y) has (u, v) = (x, z) mod 1.
--  dP/du = U.  The normal is the plane's from either side (outward of the
--  half-space).

package M_Dart.Objects.Planes is

   type Plane is new Object with private;

   function Create (Normal : Vector3D; Distance : LARGE_FLOAT)
     return Object_Access
     with Pre => Length_Squared (Normal) > 0.0;
   --  Normal need not be of unit length: it is normalized and Distance
   --  divided by its length, so that the plane is the one written.  Scene
   --  defaults: (0, 1, 0) and 0.

   overriding function Intersect
     (Obj : Plane; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   overriding function Bounds (Obj : Plane) return Bounding_Box;
   --  Everything (except for planes perpendicular to an axis, where the
   --  box is flat along that axis).
   overriding function Is_Closed (Obj : Plane) return Boolean is (True);
   overriding procedure Crossings
     (Obj : Plane; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List);
   overriding function Contains (Obj : Plane; P : Point3D) return Boolean;
   --  Normal · P < Distance: behind the plane.
   overriding function Kind_Name (Obj : Plane) return String is ("plane");

   function Plane_Normal (Obj : Plane) return Normal3D;
   function Plane_Distance (Obj : Plane) return LARGE_FLOAT;
   --  The plane as created, normalized (for radiosity's meshing).

private
   type Plane is new Object with record
      Normal   : Normal3D;
      Distance : LARGE_FLOAT;
      U_Axis, V_Axis : Vector3D;
   end record;
   function Plane_Normal (Obj : Plane) return Normal3D is (Obj.Normal);
   function Plane_Distance (Obj : Plane) return LARGE_FLOAT is
     (Obj.Distance);
end M_Dart.Objects.Planes;
