--  What rectangles and triangles share: both are the patch
--  Corner + a·Edge1 + b·Edge2 of a plane, bounded by a, b in [0, 1] (a
--  parallelogram) or by a, b >= 0, a + b <= 1 (a triangle), and are hit by
--  the same ray test.

private package M_Dart.Objects.Flat_Patches is

   type Patch_Shape is (Parallelogram, Triangle);
   --  The bounds of (a, b): the unit square or the unit triangle.

   function Intersect_Patch
     (Obj           : Object'Class;
      Shape         : Patch_Shape;
      Corner        : Point3D;
      Edge1, Edge2  : Vector3D;
      Normal        : Normal3D;
      R             : Ray;
      T_Min, T_Max  : LARGE_FLOAT;
      Hit           : in out Hit_Record) return Boolean
     with Inline;
   --  Möller–Trumbore (1997), in double precision: Origin + t·D = Corner +
   --  a·Edge1 + b·Edge2 solved by Cramer's rule with triple products.
   --  True when the ray meets the patch for t in (T_Min, T_Max); then Hit
   --  is t, the point, Normal (the unit Edge1 × Edge2) as both normals,
   --  (u, v) = (a, b), dP/du = Edge1, and the properties of Obj (the
   --  rectangle or triangle: Set_Object_Properties).  Otherwise Hit is
   --  unchanged.  A ray parallel to the plane misses.

end M_Dart.Objects.Flat_Patches;
