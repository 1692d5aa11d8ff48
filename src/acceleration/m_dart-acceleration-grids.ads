with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Rays;     use M_Dart.Rays;

private with M_Dart.Bounding_Boxes;

--  Book chapter 14: the uniform grid.
--
--  The box of the objects is cut into Nx × Ny × Nz equal cells, and every
--  object is listed in each cell its bounds overlap (flat arrays: the
--  start of each cell's list, then all lists one after the other, as
--  object indices).
--
--  The cell count follows the usual rule (Cleary and Wyvill; Suffern,
--  Ray Tracing from the Ground Up, ch. 22; pbrt-v1's GridAccel): about
--  Density cells per object, as cubic as the box allows.  With W the
--  widths of the box along its non-flat axes (D of them) and N objects,
--  the cell side is s = (W1 ··· WD / (Density · N)) ** (1 / D) and each
--  axis gets ceil (W / s) cells, so Nx · Ny · Nz is about Density · N
--  (Density 8, the default, is Suffern's multiplier 2 on each axis;
--  pbrt-v1 takes 3 per axis, 27 cells an object).  Each axis is clamped
--  to 1 .. Max_Cells_Per_Axis, the total to Max_Cells, and the cells are
--  made coarser (s × 1.26, half the cells) until the lists hold at most
--  Max_References entries, so that large overlapping objects cannot make
--  the grid explode.
--
--  A ray walks the cells it crosses in order with the 3-D DDA of
--  Amanatides and Woo (1987): in the current cell, the parameters at
--  which it crosses the next cell boundary along x, y and z; the
--  smallest says which neighbour comes next.  (Each crossing parameter is
--  computed from the cell index, not accumulated, so that it does not
--  drift along long rays.)  The objects of each cell are tested; the walk
--  stops when the nearest hit found so far lies before the exit of the
--  current cell: an object that spans several cells may be hit beyond
--  the cell it was tested in, and then the walk goes on until it reaches
--  that hit, since a nearer one may still lie in the cells between.
--  An object met in several consecutive cells is tested once (a small
--  per-ray list of the last objects tested, on the stack: no shared
--  mailbox, so any number of tasks may walk the grid at once).
--
--  Boxes are widened by Box_Margin of their largest coordinate before the
--  cells they overlap are listed, so that a hit found by an object's own
--  test, rounded, is always in a cell that lists it.
--
--  Objects whose bounds are not a finite box (planes) are kept outside
--  the grid in a list tested linearly first.

package M_Dart.Acceleration.Grids is

   type Grid is limited private;
   --  A uniform grid over a set of objects; empty (nothing is ever hit)
   --  until Build.

   Default_Density : constant := 8.0;
   --  Cells per object.

   Max_Cells_Per_Axis : constant := 512;
   Max_Cells          : constant := 2 ** 23;
   Max_References     : constant := 2 ** 25;
   --  The limits of a grid: 32 MB of cell starts, 128 MB of lists.

   Box_Margin : constant := 1.0E-7;
   --  Each object's box is widened by this fraction of its largest
   --  coordinate magnitude.

   procedure Build
     (G       : in out Grid;
      Members : Object_Array;
      Density : LARGE_FLOAT := Default_Density)
     with Pre => Density >= 0.01 and then Density <= 1000.0;
   --  Make G the grid over Members (replacing what it held), with about
   --  Density cells per member.  Each member's Bounds is asked once, now.
   --  The members are referred to, not copied.

   procedure Clear (G : in out Grid);
   --  Free G's storage; G is then empty.

   function Intersect
     (G : Grid; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   --  The nearest hit in (T_Min, T_Max) among the members (the contract
   --  of Objects.Intersect; the caller applies its own
   --  Set_Object_Properties).  On False, Hit is unchanged.

   function Occluded
     (G : Grid; R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean;
   --  Whether some member is Occluded on (T_Min, T_Max): stops at the
   --  first, and at the cell where the segment ends.

   type Cell_Counts is array (0 .. 2) of Natural;
   --  Cells along x, y and z.

   function Cells (G : Grid) return Cell_Counts;
   --  The resolution of G: all 0 when no member has finite bounds.
   function Reference_Count (G : Grid) return Natural;
   --  The entries of all the cells' lists together.
   function Object_Count (G : Grid) return Natural;
   --  The members in the grid.
   function Unbounded_Count (G : Grid) return Natural;
   --  The members kept in the linear list.

private

   type Access_Array is array (Natural range <>) of Objects.Object_Access;
   type Access_Array_Access is access Access_Array;
   type Index_Array is array (Natural range <>) of Integer_32;
   type Index_Array_Access is access Index_Array;
   type Axis_Values is array (0 .. 2) of LARGE_FLOAT;

   type Grid is limited record
      Box        : Bounding_Boxes.Bounding_Box;
      --  The box cut into cells.
      Lo         : Axis_Values := [others => 0.0];
      --  Its lower corner.
      Size       : Axis_Values := [others => 1.0];
      Inv_Size   : Axis_Values := [others => 1.0];
      --  A cell's widths and their inverses.
      N          : Cell_Counts := [others => 0];
      Starts     : Index_Array_Access;
      --  Cell C (x + Nx (y + Ny z)) lists References (Starts (C) ..
      --  Starts (C + 1) - 1); null when the grid is empty.
      References : Index_Array_Access;
      Members    : Access_Array_Access;
      --  The objects in the grid; References index this.
      Unbounded  : Access_Array_Access;
      --  The members outside the grid, or null.
   end record;

end M_Dart.Acceleration.Grids;
