with M_Dart.StdTypes; use M_Dart.StdTypes;
private with Ada.Numerics.Generic_Elementary_Functions;

--  Book chapter 4.2, "Basic Mathematics in 3D": points, vectors and normals as
--  distinct private types, with operators that read like the formulas.
--
--  Points are positions, vectors are displacements, normals are directions
--  perpendicular to a surface; the types keep them apart so that, for
--  instance, adding two points or transforming a normal like a vector does
--  not compile.  All components are LARGE_FLOAT.  Every operation is an
--  inlined expression function: at -O3 the private types cost nothing.
--
--  The coordinate system is right-handed: x to the right, y up, z towards
--  the viewer.

package M_Dart.Math3D is

   type Point2D  is private;
   --  A point in a 2-D space: texture (u, v), image-plane and sample
   --  positions.
   type Point3D  is private;
   --  A fixed location in 3-D space.
   type Vector3D is private;
   --  A displacement in 3-D space: a direction and a length, no location.
   type Normal3D is private;
   --  A direction perpendicular to a surface.  Normals transform by the
   --  inverse transpose (see M_Dart.Transformations), not like vectors.

   type Axis is (X_Axis, Y_Axis, Z_Axis);
   --  Names for the three coordinate axes, for component access by index.

   Origin    : constant Point3D;
   Zero_Vector : constant Vector3D;
   Origin_2D : constant Point2D;

   ------------------
   -- Construction --
   ------------------

   function ConstructPoint2D (x, y : LARGE_FLOAT) return Point2D
     with Inline;
   function ConstructPoint3D (x, y, z : LARGE_FLOAT) return Point3D
     with Inline;
   function ConstructVector3D (x, y, z : LARGE_FLOAT) return Vector3D
     with Inline;
   function ConstructNormal3D (x, y, z : LARGE_FLOAT) return Normal3D
     with Inline;
   --  The given coordinates, unchanged (a normal is not normalized here).

   function GetX (Pnt : Point2D) return LARGE_FLOAT with Inline;
   function GetY (Pnt : Point2D) return LARGE_FLOAT with Inline;

   function GetX (Pnt : Point3D) return LARGE_FLOAT with Inline;
   function GetY (Pnt : Point3D) return LARGE_FLOAT with Inline;
   function GetZ (Pnt : Point3D) return LARGE_FLOAT with Inline;

   function GetX (Vec : Vector3D) return LARGE_FLOAT with Inline;
   function GetY (Vec : Vector3D) return LARGE_FLOAT with Inline;
   function GetZ (Vec : Vector3D) return LARGE_FLOAT with Inline;

   function GetX (Nrm : Normal3D) return LARGE_FLOAT with Inline;
   function GetY (Nrm : Normal3D) return LARGE_FLOAT with Inline;
   function GetZ (Nrm : Normal3D) return LARGE_FLOAT with Inline;

   function Get (Pnt : Point3D; A : Axis) return LARGE_FLOAT with Inline;
   function Get (Vec : Vector3D; A : Axis) return LARGE_FLOAT with Inline;
   --  The coordinate along axis A (GetX for X_Axis, ...).

   --------------------------------------------
   -- Operations on points (the book's table) --
   --------------------------------------------

   function "+" (Left : Point3D; Right : Vector3D) return Point3D
     with Inline;
   --  Displace a point by a vector.
   function "-" (Left : Point3D; Right : Vector3D) return Point3D
     with Inline;
   --  Displace a point by the opposite of a vector.
   function "-" (Left, Right : Point3D) return Vector3D with Inline;
   --  The vector from Right to Left.
   function "*" (Left : Point3D; Right : LARGE_FLOAT) return Point3D
     with Inline;
   function "*" (Left : LARGE_FLOAT; Right : Point3D) return Point3D
     with Inline;
   --  Scale a point's coordinates about the origin by t.

   function Distance (P1, P2 : Point3D) return LARGE_FLOAT with Inline;
   --  The Euclidean distance |P1 - P2|.
   function Distance_Squared (P1, P2 : Point3D) return LARGE_FLOAT
     with Inline;
   --  |P1 - P2|², cheaper than Distance when only comparisons are needed.
   function Distance_Org (P : Point3D) return LARGE_FLOAT with Inline;
   --  The distance from P to the origin.
   function Distance_Squared_Org (P : Point3D) return LARGE_FLOAT
     with Inline;
   --  The squared distance from P to the origin.

   ---------------------------------------------
   -- Operations on vectors (the book's table) --
   ---------------------------------------------

   function "+" (Left, Right : Vector3D) return Vector3D with Inline;
   function "-" (Left, Right : Vector3D) return Vector3D with Inline;
   --  Left - Right: the vector from the tip of Right to the tip of Left.
   function "-" (Vec : Vector3D) return Vector3D with Inline;
   --  The inverted vector.
   function "*" (Left : Vector3D; Right : LARGE_FLOAT) return Vector3D
     with Inline;
   function "*" (Left : LARGE_FLOAT; Right : Vector3D) return Vector3D
     with Inline;
   function "/" (Left : Vector3D; Right : LARGE_FLOAT) return Vector3D
     with Inline, Pre => Right /= 0.0;
   --  Scale a vector by t, or by 1/t.

   function "*" (Left, Right : Vector3D) return LARGE_FLOAT with Inline;
   --  The dot product.
   function "**" (Left, Right : Vector3D) return Vector3D with Inline;
   --  The cross product Left × Right (right-handed: X ** Y = Z).

   function Length (Vec : Vector3D) return LARGE_FLOAT with Inline;
   function Length_Squared (Vec : Vector3D) return LARGE_FLOAT with Inline;

   function Normalize (Vec : Vector3D) return Vector3D
     with Inline, Pre => Length_Squared (Vec) > 0.0;
   --  The unit vector in the direction of Vec.  A zero vector has no
   --  direction: normalizing one violates the precondition.

   function Component_Product (Left, Right : Vector3D) return Vector3D
     with Inline;
   --  (Lx·Rx, Ly·Ry, Lz·Rz), as the scene language's vector * vector.

   ----------------------------
   -- Operations on normals  --
   ----------------------------

   function To_Vector (Nrm : Normal3D) return Vector3D with Inline;
   function To_Normal (Vec : Vector3D) return Normal3D with Inline;
   --  The same coordinates seen as the other type (no normalization).

   function To_Vector (Pnt : Point3D) return Vector3D with Inline;
   --  The position vector of a point: Pnt - Origin.
   function To_Point (Vec : Vector3D) return Point3D with Inline;
   --  The point Origin + Vec.

   function "-" (Nrm : Normal3D) return Normal3D with Inline;
   --  The opposite normal (the other side of the surface).
   function "+" (Left, Right : Normal3D) return Normal3D with Inline;
   function "*" (Left : Normal3D; Right : LARGE_FLOAT) return Normal3D
     with Inline;
   function "*" (Left : LARGE_FLOAT; Right : Normal3D) return Normal3D
     with Inline;
   --  Sums and multiples, as used to interpolate shading normals.

   function "*" (Left : Normal3D; Right : Vector3D) return LARGE_FLOAT
     with Inline;
   function "*" (Left : Vector3D; Right : Normal3D) return LARGE_FLOAT
     with Inline;
   function "*" (Left, Right : Normal3D) return LARGE_FLOAT with Inline;
   --  Dot products involving a normal (the cosine terms of shading).

   function Length (Nrm : Normal3D) return LARGE_FLOAT with Inline;
   function Length_Squared (Nrm : Normal3D) return LARGE_FLOAT with Inline;

   function Normalize (Nrm : Normal3D) return Normal3D
     with Inline, Pre => Length_Squared (Nrm) > 0.0;
   --  The unit normal in the direction of Nrm.

   function Face_Forward (Nrm : Normal3D; Vec : Vector3D) return Normal3D
     with Inline;
   --  Nrm, flipped if needed so that it lies in the hemisphere of Vec
   --  (Nrm * Vec >= 0).

   function "+" (Left : Point3D; Right : Normal3D) return Point3D
     with Inline;
   --  Displace a point along a normal (ray origins offset off a surface).

   --------------------------
   -- Operations on 2-D points --
   --------------------------

   function "+" (Left, Right : Point2D) return Point2D with Inline;
   function "-" (Left, Right : Point2D) return Point2D with Inline;
   function "*" (Left : LARGE_FLOAT; Right : Point2D) return Point2D
     with Inline;

   -----------------
   -- Comparisons --
   -----------------

   function Nearly_Equal
     (Left, Right : Point3D; Tolerance : LARGE_FLOAT := 1.0E-9)
      return Boolean with Inline;
   function Nearly_Equal
     (Left, Right : Vector3D; Tolerance : LARGE_FLOAT := 1.0E-9)
      return Boolean with Inline;
   --  Every coordinate differs by at most Tolerance (absolute).

   function Is_Finite (Vec : Vector3D) return Boolean with Inline;
   function Is_Finite (Pnt : Point3D) return Boolean with Inline;
   --  No coordinate is NaN or infinite.

   function Image (Pnt : Point3D) return String;
   function Image (Vec : Vector3D) return String;
   function Image (Nrm : Normal3D) return String;
   function Image (Pnt : Point2D) return String;
   --  "(x, y, z)" with each coordinate as StdTypes.Image gives it.

   procedure Put (Pnt : Point3D);
   procedure Put (Vec : Vector3D);
   procedure Put (Nrm : Normal3D);
   procedure Put (Pnt : Point2D);
   --  Print Image on standard output, for debugging (the book's Put).

private

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   type Point2D is record
      x, y : LARGE_FLOAT := 0.0;
   end record;

   type Point3D is record
      x, y, z : LARGE_FLOAT := 0.0;
   end record;

   type Vector3D is record
      x, y, z : LARGE_FLOAT := 0.0;
   end record;

   type Normal3D is record
      x, y, z : LARGE_FLOAT := 0.0;
   end record;

   Origin      : constant Point3D  := (0.0, 0.0, 0.0);
   Zero_Vector : constant Vector3D := (0.0, 0.0, 0.0);
   Origin_2D   : constant Point2D  := (0.0, 0.0);

   function ConstructPoint2D (x, y : LARGE_FLOAT) return Point2D is (x, y);
   function ConstructPoint3D (x, y, z : LARGE_FLOAT) return Point3D is
     (x, y, z);
   function ConstructVector3D (x, y, z : LARGE_FLOAT) return Vector3D is
     (x, y, z);
   function ConstructNormal3D (x, y, z : LARGE_FLOAT) return Normal3D is
     (x, y, z);

   function GetX (Pnt : Point2D) return LARGE_FLOAT is (Pnt.x);
   function GetY (Pnt : Point2D) return LARGE_FLOAT is (Pnt.y);
   function GetX (Pnt : Point3D) return LARGE_FLOAT is (Pnt.x);
   function GetY (Pnt : Point3D) return LARGE_FLOAT is (Pnt.y);
   function GetZ (Pnt : Point3D) return LARGE_FLOAT is (Pnt.z);
   function GetX (Vec : Vector3D) return LARGE_FLOAT is (Vec.x);
   function GetY (Vec : Vector3D) return LARGE_FLOAT is (Vec.y);
   function GetZ (Vec : Vector3D) return LARGE_FLOAT is (Vec.z);
   function GetX (Nrm : Normal3D) return LARGE_FLOAT is (Nrm.x);
   function GetY (Nrm : Normal3D) return LARGE_FLOAT is (Nrm.y);
   function GetZ (Nrm : Normal3D) return LARGE_FLOAT is (Nrm.z);

   function Get (Pnt : Point3D; A : Axis) return LARGE_FLOAT is
     (case A is when X_Axis => Pnt.x, when Y_Axis => Pnt.y,
                when Z_Axis => Pnt.z);
   function Get (Vec : Vector3D; A : Axis) return LARGE_FLOAT is
     (case A is when X_Axis => Vec.x, when Y_Axis => Vec.y,
                when Z_Axis => Vec.z);

   function "+" (Left : Point3D; Right : Vector3D) return Point3D is
     (Left.x + Right.x, Left.y + Right.y, Left.z + Right.z);
   function "-" (Left : Point3D; Right : Vector3D) return Point3D is
     (Left.x - Right.x, Left.y - Right.y, Left.z - Right.z);
   function "-" (Left, Right : Point3D) return Vector3D is
     (Left.x - Right.x, Left.y - Right.y, Left.z - Right.z);
   function "*" (Left : Point3D; Right : LARGE_FLOAT) return Point3D is
     (Left.x * Right, Left.y * Right, Left.z * Right);
   function "*" (Left : LARGE_FLOAT; Right : Point3D) return Point3D is
     (Left * Right.x, Left * Right.y, Left * Right.z);

   function Distance_Squared (P1, P2 : Point3D) return LARGE_FLOAT is
     ((P1.x - P2.x) ** 2 + (P1.y - P2.y) ** 2 + (P1.z - P2.z) ** 2);
   function Distance_Squared_Org (P : Point3D) return LARGE_FLOAT is
     (P.x * P.x + P.y * P.y + P.z * P.z);
   function Distance (P1, P2 : Point3D) return LARGE_FLOAT is
     (Elementary.Sqrt (Distance_Squared (P1, P2)));
   function Distance_Org (P : Point3D) return LARGE_FLOAT is
     (Elementary.Sqrt (Distance_Squared_Org (P)));

   function "+" (Left, Right : Vector3D) return Vector3D is
     (Left.x + Right.x, Left.y + Right.y, Left.z + Right.z);
   function "-" (Left, Right : Vector3D) return Vector3D is
     (Left.x - Right.x, Left.y - Right.y, Left.z - Right.z);
   function "-" (Vec : Vector3D) return Vector3D is (-Vec.x, -Vec.y, -Vec.z);
   function "*" (Left : Vector3D; Right : LARGE_FLOAT) return Vector3D is
     (Left.x * Right, Left.y * Right, Left.z * Right);
   function "*" (Left : LARGE_FLOAT; Right : Vector3D) return Vector3D is
     (Left * Right.x, Left * Right.y, Left * Right.z);
   function "/" (Left : Vector3D; Right : LARGE_FLOAT) return Vector3D is
     (Left.x / Right, Left.y / Right, Left.z / Right);

   function "*" (Left, Right : Vector3D) return LARGE_FLOAT is
     (Left.x * Right.x + Left.y * Right.y + Left.z * Right.z);
   function "**" (Left, Right : Vector3D) return Vector3D is
     (Left.y * Right.z - Left.z * Right.y,
      Left.z * Right.x - Left.x * Right.z,
      Left.x * Right.y - Left.y * Right.x);

   function Length_Squared (Vec : Vector3D) return LARGE_FLOAT is
     (Vec.x * Vec.x + Vec.y * Vec.y + Vec.z * Vec.z);
   function Length (Vec : Vector3D) return LARGE_FLOAT is
     (Elementary.Sqrt (Length_Squared (Vec)));
   function Normalize (Vec : Vector3D) return Vector3D is
     (Vec * (1.0 / Length (Vec)));

   function Component_Product (Left, Right : Vector3D) return Vector3D is
     (Left.x * Right.x, Left.y * Right.y, Left.z * Right.z);

   function To_Vector (Nrm : Normal3D) return Vector3D is
     (Nrm.x, Nrm.y, Nrm.z);
   function To_Normal (Vec : Vector3D) return Normal3D is
     (Vec.x, Vec.y, Vec.z);
   function To_Vector (Pnt : Point3D) return Vector3D is
     (Pnt.x, Pnt.y, Pnt.z);
   function To_Point (Vec : Vector3D) return Point3D is
     (Vec.x, Vec.y, Vec.z);

   function "-" (Nrm : Normal3D) return Normal3D is (-Nrm.x, -Nrm.y, -Nrm.z);
   function "+" (Left, Right : Normal3D) return Normal3D is
     (Left.x + Right.x, Left.y + Right.y, Left.z + Right.z);
   function "*" (Left : Normal3D; Right : LARGE_FLOAT) return Normal3D is
     (Left.x * Right, Left.y * Right, Left.z * Right);
   function "*" (Left : LARGE_FLOAT; Right : Normal3D) return Normal3D is
     (Left * Right.x, Left * Right.y, Left * Right.z);

   function "*" (Left : Normal3D; Right : Vector3D) return LARGE_FLOAT is
     (Left.x * Right.x + Left.y * Right.y + Left.z * Right.z);
   function "*" (Left : Vector3D; Right : Normal3D) return LARGE_FLOAT is
     (Left.x * Right.x + Left.y * Right.y + Left.z * Right.z);
   function "*" (Left, Right : Normal3D) return LARGE_FLOAT is
     (Left.x * Right.x + Left.y * Right.y + Left.z * Right.z);

   function Length_Squared (Nrm : Normal3D) return LARGE_FLOAT is
     (Nrm.x * Nrm.x + Nrm.y * Nrm.y + Nrm.z * Nrm.z);
   function Length (Nrm : Normal3D) return LARGE_FLOAT is
     (Elementary.Sqrt (Length_Squared (Nrm)));
   function Normalize (Nrm : Normal3D) return Normal3D is
     (Nrm * (1.0 / Length (Nrm)));

   function Face_Forward (Nrm : Normal3D; Vec : Vector3D) return Normal3D is
     (if Nrm * Vec < 0.0 then -Nrm else Nrm);

   function "+" (Left : Point3D; Right : Normal3D) return Point3D is
     (Left.x + Right.x, Left.y + Right.y, Left.z + Right.z);

   function "+" (Left, Right : Point2D) return Point2D is
     (Left.x + Right.x, Left.y + Right.y);
   function "-" (Left, Right : Point2D) return Point2D is
     (Left.x - Right.x, Left.y - Right.y);
   function "*" (Left : LARGE_FLOAT; Right : Point2D) return Point2D is
     (Left * Right.x, Left * Right.y);

   function Nearly_Equal
     (Left, Right : Point3D; Tolerance : LARGE_FLOAT := 1.0E-9)
      return Boolean is
     (abs (Left.x - Right.x) <= Tolerance
      and then abs (Left.y - Right.y) <= Tolerance
      and then abs (Left.z - Right.z) <= Tolerance);
   function Nearly_Equal
     (Left, Right : Vector3D; Tolerance : LARGE_FLOAT := 1.0E-9)
      return Boolean is
     (abs (Left.x - Right.x) <= Tolerance
      and then abs (Left.y - Right.y) <= Tolerance
      and then abs (Left.z - Right.z) <= Tolerance);

   function Finite (V : LARGE_FLOAT) return Boolean is
     (V = V and then abs V <= LARGE_FLOAT'Last);
   --  False for NaN (which is unequal to itself) and for the infinities.

   function Is_Finite (Vec : Vector3D) return Boolean is
     (Finite (Vec.x) and then Finite (Vec.y) and then Finite (Vec.z));
   function Is_Finite (Pnt : Point3D) return Boolean is
     (Finite (Pnt.x) and then Finite (Pnt.y) and then Finite (Pnt.z));

end M_Dart.Math3D;
