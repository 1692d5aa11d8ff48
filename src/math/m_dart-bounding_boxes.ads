with M_Dart.StdTypes;        use M_Dart.StdTypes;
with M_Dart.Math3D;          use M_Dart.Math3D;
with M_Dart.Rays;            use M_Dart.Rays;
with M_Dart.Transformations; use M_Dart.Transformations;

--  Axis-aligned bounding boxes (book chapters 8 and 14): the world-space
--  extent of an object, and the slab test that lets a ray skip everything
--  inside a box it misses.

package M_Dart.Bounding_Boxes is

   type Bounding_Box is record
      Min, Max : Point3D;
   end record;
   --  The points p with Min <= p <= Max component-wise.  A box with some
   --  Min component above the Max one is empty.

   Empty : constant Bounding_Box;
   --  Contains nothing; the identity of Union.
   Everything : constant Bounding_Box;
   --  All of space: the bounds of an infinite object such as a plane.

   function Make (A, B : Point3D) return Bounding_Box with Inline;
   --  The smallest box holding A and B.

   function Is_Empty (Box : Bounding_Box) return Boolean with Inline;
   function Is_Finite (Box : Bounding_Box) return Boolean with Inline;
   --  Non-empty and every coordinate finite.

   function Union (A, B : Bounding_Box) return Bounding_Box with Inline;
   function Union (Box : Bounding_Box; P : Point3D) return Bounding_Box
     with Inline;
   function Intersection (A, B : Bounding_Box) return Bounding_Box
     with Inline;
   --  The overlap of A and B (possibly empty).

   function Contains
     (Box : Bounding_Box; P : Point3D; Tolerance : LARGE_FLOAT := 0.0)
      return Boolean with Inline;
   --  P lies in Box enlarged by Tolerance on every side.

   function Centroid (Box : Bounding_Box) return Point3D with Inline,
     Pre => not Is_Empty (Box);
   function Diagonal (Box : Bounding_Box) return Vector3D with Inline;
   function Surface_Area (Box : Bounding_Box) return LARGE_FLOAT
     with Inline;
   --  0 for an empty box.

   function Transform (T : Transformation; Box : Bounding_Box)
     return Bounding_Box;
   --  The bounds of the image of Box under T: the box of its eight
   --  transformed corners.  Empty stays empty; an infinite box stays
   --  Everything.

   function Hit
     (Box : Bounding_Box; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      T_Enter, T_Exit : out LARGE_FLOAT) return Boolean;
   --  The slab test: whether R meets Box for some t in [T_Min, T_Max], and
   --  the parameter interval [T_Enter, T_Exit] (clipped to [T_Min, T_Max])
   --  it spends inside.  Relies on IEEE infinities for directions parallel
   --  to a slab.

   function Image (Box : Bounding_Box) return String;

private

   Big : constant LARGE_FLOAT := LARGE_FLOAT'Last;

   Empty : constant Bounding_Box :=
     (Min => ConstructPoint3D (Big, Big, Big),
      Max => ConstructPoint3D (-Big, -Big, -Big));

   Everything : constant Bounding_Box :=
     (Min => ConstructPoint3D (-Big, -Big, -Big),
      Max => ConstructPoint3D (Big, Big, Big));

end M_Dart.Bounding_Boxes;
