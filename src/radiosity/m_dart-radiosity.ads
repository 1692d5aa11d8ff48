with Ada.Containers.Vectors;
with M_Dart.StdTypes;       use M_Dart.StdTypes;
with M_Dart.Math3D;         use M_Dart.Math3D;
with M_Dart.Colors;         use M_Dart.Colors;
with M_Dart.Rays;           use M_Dart.Rays;
with M_Dart.Random;
with M_Dart.Scenes;
with M_Dart.Acceleration.Flat_BVH;

--  Book chapter 16: finite-element radiosity, the diffuse global
--  illumination of a scene solved once, independent of the viewpoint.
--
--  The scene is cut into planar patches (M_Dart.Radiosity.Meshing), each
--  of constant radiance L_i (radiosity B_i = pi L_i; everything here is in
--  radiance units, as the renderer's pictures are).  The patches exchange
--  light through form factors F_ij, the fraction of the light leaving i
--  that arrives at j (M_Dart.Radiosity.Form_Factors), and the system
--
--     L_i = E_i + rho_i · (S_i + sum_j F_ij L_j)
--
--  (E_i: the patch's emission plus the direct light of the point, spot and
--  directional lights; S_i: the environment seen from i) is solved by
--  M_Dart.Radiosity.Solvers; M_Dart.Integrators.Radiosity displays the
--  result, M_Dart.Radiosity.Files stores it.
--
--  This package holds the patches and what every child needs: a BVH over
--  their triangles (a quadrilateral patch is two), walked by Trace, the
--  ray query of the solver, and by Lookup, which finds the patch under a
--  point of the true surface for display.  Both see only the side of a
--  patch its normal points to: a two-sided surface (a rectangle, a disk)
--  has two patches, one per side, so that a ray finds the one facing it.

package M_Dart.Radiosity is

   type Corner_Index is range 1 .. 4;
   type Corner_Array is array (Corner_Index) of Point3D;

   type Patch is record
      Corners     : Corner_Array;
      --  World space, in order round the patch; a triangle uses 1 .. 3.
      Sides       : Positive range 3 .. 4 := 4;
      Normal      : Vector3D;
      --  Unit: the side of the surface the patch stands for.
      Centre      : Point3D;
      Area        : LARGE_FLOAT := 0.0;
      Size        : LARGE_FLOAT := 0.0;
      --  The longest edge.
      Reflectance : RGB_Color := Black;
      --  The diffuse reflectance rho (each component in [0, 1]).
      Emission    : RGB_Color := Black;
      --  The radiance the surface emits on this side.
      Surface     : Positive := 1;
      --  Which surface (one side of one face of one object) the patch was
      --  cut from: radiosity is averaged at the corners within a surface
      --  only, never across a crease.
      Depth       : Natural := 0;
      --  How many times it was subdivided.
      Sag         : LARGE_FLOAT := 0.0;
      --  The most the true (curved) surface lies off the patch's plane.
   end record;
   --  A planar patch of constant radiance.

   function Make_Patch
     (Corners     : Corner_Array;
      Sides       : Positive;
      Normal      : Vector3D;
      Reflectance : RGB_Color;
      Emission    : RGB_Color;
      Surface     : Positive;
      Depth       : Natural := 0;
      Sag         : LARGE_FLOAT := 0.0) return Patch
     with Pre => Sides in 3 .. 4 and then Length (Normal) > 0.0;
   --  A patch with its Centre (the mean of its corners), Area (the two
   --  triangles 1-2-3, 1-3-4 for a quadrilateral) and Size computed, and
   --  Normal normalized.

   function Point_On (P : Patch; U, V : LARGE_FLOAT) return Point3D
     with Pre => U in 0.0 .. 1.0 and then V in 0.0 .. 1.0;
   --  A point of P for (U, V) in the unit square: bilinear between the
   --  corners of a quadrilateral (uniform by area on a parallelogram), the
   --  uniform square-to-triangle map on a triangle.

   type Four_Patches is array (1 .. 4) of Patch;

   procedure Split (P : Patch; Children : out Four_Patches)
     with Pre => P.Area > 0.0;
   --  P cut into four by the midpoints of its edges (and its centre, for a
   --  quadrilateral), each child of Depth P.Depth + 1 and a quarter of
   --  P's Sag.

   package Patch_Vectors is new Ada.Containers.Vectors (Positive, Patch);

   type Patch_Array is array (Positive range <>) of Patch;
   type Patch_Array_Access is access Patch_Array;
   type Color_Array is array (Positive range <>) of RGB_Color;
   type Color_Array_Access is access Color_Array;
   type Corner_Colors is array (Corner_Index) of RGB_Color;
   type Corner_Color_Array is array (Positive range <>) of Corner_Colors;
   type Corner_Color_Array_Access is access Corner_Color_Array;

   type Patch_Triangle is record
      Patch   : Positive;
      A, B, C : Corner_Index;
   end record;
   --  One triangle of a patch, by its corners.
   type Triangle_Array is array (Natural range <>) of Patch_Triangle;
   type Triangle_Array_Access is access Triangle_Array;

   type Item_Array_Access is access Acceleration.Flat_BVH.Build_Item_Array;
   type Node_Array_Access is access Acceleration.Flat_BVH.Node_Array;

   type Row_Entry is record
      Target : Integer_32;
      --  The patch j.
      Factor : SMALL_FLOAT;
      --  F_ij.
   end record;
   type Row_Entry_Array is array (Positive range <>) of Row_Entry;
   type Row_Access is access Row_Entry_Array;
   type Row_Array is array (Positive range <>) of Row_Access;
   type Row_Array_Access is access Row_Array;
   --  The form factors of each patch i to the patches it sees (the others
   --  are 0): a sparse row of the matrix F.

   type Solution is new Scenes.Radiosity_Solution with record
      Patches   : Patch_Array_Access;
      Radiance  : Color_Array_Access;
      --  L_i of each patch.
      Corners   : Corner_Color_Array_Access;
      --  The radiance at each corner of each patch: the area-weighted mean
      --  of L over the patches of the same surface that share the corner
      --  (Average_Corners), which Lookup interpolates.
      Ambient   : RGB_Color := Black;
      --  The ambient correction of a partial solution (progressive
      --  refinement): the light not yet shot, spread evenly; Lookup adds
      --  rho_i times it.  Black for a converged solve.
      Rows      : Row_Array_Access;
      Sky       : Color_Array_Access;
      --  The form factors, and the environment's radiance seen from each
      --  patch (the mean over the rays that escape, times their share):
      --  kept while solving only (null in a loaded solution).
      Triangles : Triangle_Array_Access;
      Items     : Item_Array_Access;
      Nodes     : Node_Array_Access;
      Node_Count : Natural := 0;
      --  The BVH over the triangles (Build_Index).
      Lookup_Height : LARGE_FLOAT := 1.0E-4;
      --  How far above a surface point Lookup starts its search.
      Hash      : Random.Unsigned_64 := 0;
      --  Of the scene the solution belongs to (Files.Scene_Hash).
      Solve_Seconds : Duration := 0.0;
      --  Wall-clock time of the solve (meshing, form factors, solving).
      Initial_Patches : Natural := 0;
      --  The patches of the mesh before adaptive subdivision.
      Iterations : Natural := 0;
      --  Progressive: shots; Gauss–Seidel: sweeps (of the last solve).
      Rays_Traced : Long_Long_Integer := 0;
      --  By the form factors and the direct light.
      Residual   : LARGE_FLOAT := 0.0;
      --  Where the last solve stopped: the unshot power over the emitted
      --  one (progressive) or the largest change of the last sweep over
      --  the largest radiance (Gauss–Seidel).
   end record;
   type Solution_Access is access all Solution;

   function Patch_Count (S : Solution) return Natural is
     (if S.Patches = null then 0 else S.Patches'Length);

   procedure Set_Patches (S : in out Solution; Patches : Patch_Vectors.Vector);
   --  Make Patches S's patches (radiance black, corners black, no rows)
   --  and build the BVH over them (Build_Index).

   procedure Build_Index (S : in out Solution);
   --  The triangles of S.Patches and their BVH, and Lookup_Height.

   procedure Trace
     (S          : Solution;
      R          : Ray;
      T_Min      : LARGE_FLOAT;
      T_Max      : LARGE_FLOAT;
      Found      : out Boolean;
      Patch      : out Positive;
      T          : out LARGE_FLOAT;
      Triangle   : out Natural;
      B1, B2     : out LARGE_FLOAT);
   --  The nearest patch that faces R (its Normal · R.Direction < 0) met
   --  for t in (T_Min, T_Max), with the triangle of it and the
   --  barycentric coordinates (B1, B2) of its corners B and C.  Allocates
   --  nothing.

   function Occluded
     (S : Solution; R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean;
   --  Whether some patch facing R lies on it in (T_Min, T_Max).

   procedure Average_Corners (S : in out Solution);
   --  S.Corners from S.Radiance (see Solution.Corners).

   procedure Lookup
     (S      : Solution;
      P      : Point3D;
      N      : Vector3D;
      Found  : out Boolean;
      Patch  : out Positive;
      Value  : out RGB_Color)
     with Pre => abs (Length (N) - 1.0) < 1.0E-6;
   --  The radiance of the solution at the point P of a surface, seen from
   --  the side of the unit normal N: the patch facing N found by a ray
   --  from P + h N along -N (h = Lookup_Height, which covers the sag of
   --  curved surfaces), and the corner radiances interpolated across it
   --  (barycentric in its triangle), plus rho times Ambient.  Found is
   --  False when no patch lies there (an object radiosity does not mesh).

   function Total_Area (S : Solution) return LARGE_FLOAT;

end M_Dart.Radiosity;
