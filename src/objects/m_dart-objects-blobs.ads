private with M_Dart.Acceleration.Flat_BVH;

--  Book chapter 15, "Dripping Objects": blobs (metaballs), POV-Ray's blob.
--
--  A blob is a set of components, each a field around a point (a ball) or
--  around a segment (a capsule): at distance d from the centre (or from
--  the segment) a component of radius R and strength S adds
--
--     S · (1 − d²/R²)²   for d < R,   nothing beyond R,
--
--  and the surface is where the sum of the fields equals the blob's
--  threshold T; the solid (for CSG) is where the sum exceeds it.  A
--  negative strength carves a dent.  A single ball alone is the sphere of
--  radius R · sqrt (1 − sqrt (T / S)) (S > T).  The field and its
--  gradient are continuous everywhere (it meets zero with zero slope at
--  d = R), so neighbouring components flow into each other.
--
--  Intersection is exact, never by marching.  Along a ray P(s) = O + s·D
--  (D of unit length) the squared distance to a point, or to the line of a
--  capsule's axis, is a quadratic in s, so each component is a quartic in
--  s on the interval where the ray is inside its region of influence (a
--  capsule in up to three pieces: the ball about its base, the part beside
--  the segment, the ball about its top).  The pieces the ray passes are
--  collected through a bounding volume hierarchy over the components'
--  boxes (M_Dart.Acceleration.Flat_BVH), their ends sorted, and on each
--  sub-interval between consecutive ends the sum of the active quartics,
--  expanded about the sub-interval's start, is solved with
--  M_Dart.Polynomials.Roots_Between (with bounds on the coefficients'
--  rounding); the first crossing wins.  Nothing is allocated per ray: the
--  pieces go into a fixed array of Max_Pieces_Per_Ray entries.  When more
--  pieces than that lie along one ray, those that begin farthest are put
--  off and the ray is solved exactly up to where the first of them
--  begins, then again from there: slower, not wrong.
--
--  The normal is the normalized negative gradient of the field (outward).
--  (u, v) are the spherical coordinates of the normal, as the sphere
--  gives them for its point: u = ½ + atan2 (nx, nz) / 2 pi, v = acos (−ny)
--  / pi; dP/du = 2 pi (nz, 0, −nx) (2 pi (1, 0, 0) at the poles).

package M_Dart.Objects.Blobs is

   type Component_Kind is (Ball, Capsule);
   --  A field about a point, or about a segment.

   type Component is record
      Kind     : Component_Kind := Ball;
      Base     : Point3D := Origin;
      --  A ball: its centre.  A capsule: one end of its segment.
      Top      : Point3D := Origin;
      --  A capsule: the other end (different from Base).  A ball: unused.
      Radius   : LARGE_FLOAT := 1.0;
      --  R > 0: the distance at which the field falls to zero.
      Strength : LARGE_FLOAT := 1.0;
      --  S /= 0: the field at the centre (on the segment).
   end record;
   --  One component of a blob, in the blob's own space.

   function Make_Ball
     (Center : Point3D; Radius, Strength : LARGE_FLOAT) return Component is
     ((Kind => Ball, Base => Center, Top => Center, Radius => Radius,
       Strength => Strength));
   --  A ball of the given centre, radius and strength.

   function Make_Capsule
     (Base, Top : Point3D; Radius, Strength : LARGE_FLOAT) return Component
   is
     ((Kind => Capsule, Base => Base, Top => Top, Radius => Radius,
       Strength => Strength));
   --  A capsule about the segment Base–Top.

   function Valid (C : Component) return Boolean is
     (C.Radius > 0.0 and then C.Strength /= 0.0
      and then (C.Kind = Ball or else Distance (C.Base, C.Top) > 0.0));
   --  What Create asks of each component.

   type Component_Array is array (Positive range <>) of Component;

   function Component_Field (C : Component; P : Point3D) return LARGE_FLOAT;
   --  The field of C alone at P: S (1 − d²/R²)² for d < R, else 0.

   type Blob is new Object with private;

   function Create
     (Components : Component_Array;
      Threshold  : LARGE_FLOAT;
      Hierarchy  : Boolean := True) return Object_Access
     with Pre => Components'Length > 0 and then Threshold > 0.0
                 and then (for all C of Components => Valid (C));
   --  A blob of the components (copied) whose surface is where their field
   --  sums to Threshold.  Hierarchy False tests every component on every
   --  ray instead of walking the hierarchy (for measurements and tests:
   --  the same results, slower for many components).

   function Threshold (Obj : Blob) return LARGE_FLOAT;
   --  The blob's threshold.

   function Component_Count (Obj : Blob) return Positive;
   --  The number of its components.

   function Field (Obj : Blob; P : Point3D) return LARGE_FLOAT;
   --  The sum of the components' fields at P (in the blob's space).

   function Gradient (Obj : Blob; P : Point3D) return Vector3D;
   --  The gradient of Field at P; the normal is its negative, normalized.

   Max_Pieces_Per_Ray : constant := 256;
   --  The most component pieces (a ball is one, a capsule up to three)
   --  solved together along one ray; beyond, the ray is solved in
   --  successive stretches (see above), exactly as long as no more than
   --  that many overlap at one point.  Where more do, the surface there
   --  is found from Max_Pieces_Per_Ray of them only (an approximation, but
   --  never a hang or a crash).

   overriding function Intersect
     (Obj : Blob; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   overriding function Bounds (Obj : Blob) return Bounding_Box;
   --  The union of the boxes of the positive components' regions of
   --  influence (only they can make the field reach the threshold).
   overriding function Is_Closed (Obj : Blob) return Boolean is (True);
   overriding procedure Crossings
     (Obj : Blob; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List);
   overriding function Contains (Obj : Blob; P : Point3D) return Boolean;
   --  Field (P) > Threshold.
   overriding function Kind_Name (Obj : Blob) return String is ("blob");

private

   type Part is record
      Kind     : Component_Kind;
      Base     : Point3D;
      Top      : Point3D;
      Axis     : Vector3D;
      --  A capsule: the unit vector from Base to Top.
      Length   : LARGE_FLOAT;
      --  A capsule: the length of its segment; a ball: 0.
      Radius   : LARGE_FLOAT;
      Inv_R2   : LARGE_FLOAT;
      --  1 / R².
      Strength : LARGE_FLOAT;
   end record;
   --  A component as the intersection code reads it.

   type Part_Array is array (Natural range <>) of Part;
   type Part_Array_Access is access Part_Array;
   type Node_Array_Access is access Acceleration.Flat_BVH.Node_Array;

   type Blob is new Object with record
      Parts         : Part_Array_Access;
      --  The components, in the order of the hierarchy's leaves (0-based).
      Nodes         : Node_Array_Access;
      --  The hierarchy over their boxes.
      Threshold     : LARGE_FLOAT := 1.0;
      Use_Hierarchy : Boolean := True;
      Box           : Bounding_Box;
      --  Bounds.
      Positive_Sum  : LARGE_FLOAT := 0.0;
      --  The sum of the positive strengths: no surface when at most the
      --  threshold.
   end record;

end M_Dart.Objects.Blobs;
