--  Book chapter 8.6: the torus in the xz-plane around the y axis:
--  (sqrt (x² + z²) − Major)² + y² = Minor².
--
--  Along a ray this is a quartic in t, solved by M_Dart.Polynomials with
--  the ray origin first moved close to the torus (to the entry of its
--  bounding box) so that the coefficients stay well conditioned, and every
--  root polished by Newton steps on the original quartic: no speckles, no
--  holes at grazing angles, no acne.  (u, v): u the angle around the y
--  axis / 2 pi, v the angle around the tube / 2 pi.

package M_Dart.Objects.Tori is

   type Torus is new Object with private;

   function Create (Major, Minor : LARGE_FLOAT) return Object_Access
     with Pre => Major > 0.0 and then Minor > 0.0;
   --  Scene defaults: major 1, minor 0.25.  Minor >= Major (a spindle or
   --  horn torus) is allowed.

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

private
   type Torus is new Object with record
      Major, Minor : LARGE_FLOAT;
   end record;
end M_Dart.Objects.Tori;
