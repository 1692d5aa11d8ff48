--  Book chapter 8.2: the sphere, as the unit sphere |p| = 1 of object space.
--  A sphere of any centre and radius, or an ellipsoid, is the unit sphere
--  placed by an instance.
--
--  (u, v): u = ½ + atan2 (x, z) / 2 pi, the longitude, 0 at -z and growing
--  counter-clockwise seen from +y; v = acos (-y) / pi, 0 at the south pole
--  (0, -1, 0) and 1 at the north pole.  dP/du is the longitude tangent,
--  2 pi (z, 0, -x).

package M_Dart.Objects.Spheres is

   type Sphere is new Object with null record;
   --  The unit sphere centred at the origin.

   function Create return Object_Access;
   --  A new unit sphere.

   overriding function Intersect
     (Obj : Sphere; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   overriding function Bounds (Obj : Sphere) return Bounding_Box;
   overriding function Is_Closed (Obj : Sphere) return Boolean is (True);
   overriding procedure Crossings
     (Obj : Sphere; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List);
   overriding function Contains (Obj : Sphere; P : Point3D) return Boolean;
   overriding function Kind_Name (Obj : Sphere) return String is ("sphere");

   procedure Roots
     (R : Ray; Near, Far : out LARGE_FLOAT; Count : out Natural);
   --  The parameters where the line of R meets the unit sphere, Near <= Far
   --  (Count 0: a miss, Count 2: two, possibly equal, roots).  Accurate for
   --  distant origins: the discriminant as A (1 − |L|²) with L the point of
   --  the line nearest the centre (Ray Tracing Gems, ch. 7), the roots as
   --  q / A and C / q.

   function Surface_Hit (R : Ray; T : LARGE_FLOAT) return Hit_Record;
   --  The complete record of the hit of R at T on the unit sphere (without
   --  material: see Set_Object_Properties).

end M_Dart.Objects.Spheres;
