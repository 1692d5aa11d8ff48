--  Book chapter 8.6: the torus in the xz-plane around the y axis:
--  (sqrt (x² + z²) − Major)² + y² = Minor².
--
--  Along a ray this is the quartic (|p|² + R² − r²)² − 4 R² (x² + z²) in
--  the distance s from the ray's entry into the bounding box (so that the
--  coefficients have the size of the torus, however far the origin), over
--  the part of the ray inside the box only.  Its roots are isolated by
--  M_Dart.Polynomials.Roots_Between with bounds on the coefficients'
--  rounding, so that a root is missed only where the quartic is zero
--  within that rounding (reported then as a touching hit), and each
--  crossing is polished by Newton steps on the unexpanded quartic: no
--  speckles, no holes at grazing angles or at the silhouette, and a ray
--  starting on the surface finds its own origin at s = 0, the interval's
--  excluded end, not at a small positive t (no acne).  The roots on a
--  spindle torus's inner "lemon", where the quartic's other factor
--  (ρ + R)² + y² − r² vanishes, are dropped.
--
--  (u, v): u = ½ + atan2 (x, z) / 2 pi, the angle around the y axis as for
--  the sphere; v = φ / 2 pi with φ = atan2 (y, ρ − R) in [0, 2 pi), the
--  angle around the tube (0 on the outer equator, ¼ on top, ½ on the inner
--  equator), ρ = sqrt (x² + z²).  dP/du = 2 pi (z, 0, −x).  The normal is
--  outward, from the nearest point of the core circle.

package M_Dart.Objects.Tori is

   type Torus is new Object with private;

   function Create (Major, Minor : LARGE_FLOAT) return Object_Access
     with Pre => Major > 0.0 and then Minor > 0.0;
   --  Scene defaults: major 1, minor 0.25.  Minor >= Major (a spindle or
   --  horn torus) is allowed: its solid is every point within Minor of the
   --  core circle, the inner lemon included.

   overriding function Intersect
     (Obj : Torus; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   overriding function Bounds (Obj : Torus) return Bounding_Box;
   overriding function Is_Closed (Obj : Torus) return Boolean is (True);
   overriding procedure Crossings
     (Obj : Torus; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List);
   overriding function Contains (Obj : Torus; P : Point3D) return Boolean;
   overriding function Kind_Name (Obj : Torus) return String is ("torus");

   function Major_Radius (Obj : Torus) return LARGE_FLOAT;
   function Minor_Radius (Obj : Torus) return LARGE_FLOAT;
   --  The radius of the core circle, and of the tube.

private
   type Torus is new Object with record
      Major, Minor : LARGE_FLOAT;
   end record;

   function Major_Radius (Obj : Torus) return LARGE_FLOAT is (Obj.Major);
   function Minor_Radius (Obj : Torus) return LARGE_FLOAT is (Obj.Minor);
end M_Dart.Objects.Tori;
