with M_Dart.Objects;

--  Book chapter 14, "Acceleration Methods": how a renderer finds the
--  objects a ray meets without testing every one of them.
--
--  A scene of N objects tested one by one costs N intersection tests per
--  ray.  The structures of this chapter cut that to about log N (a
--  hierarchy) or to the few objects near the ray (a grid):
--
--  * BVH (M_Dart.Acceleration.Hierarchies), a bounding volume hierarchy:
--    a binary tree of boxes, each holding the boxes of its two children,
--    the leaves a few objects each.  A ray that misses a box skips
--    everything below it.  The tree is built top-down, each node split
--    where the surface area heuristic (the chance that a ray through the
--    parent meets a child is the ratio of their surface areas) says the
--    expected cost is least.  It adapts to any distribution of objects and
--    is the default.  The same tree, over triangles instead of objects, is
--    inside every mesh (M_Dart.Objects.Meshes); both are built and walked
--    by M_Dart.Acceleration.Flat_BVH.
--
--  * Grid (M_Dart.Acceleration.Grids), the book's uniform grid: the
--    scene's box cut into equal cells, each listing the objects that
--    overlap it; a ray walks the cells it crosses in order (3-D DDA) and
--    stops at the first cell that holds a hit.  Fast to build and good for
--    objects of similar sizes spread evenly; poor when a few cells hold
--    most of the objects ("the teapot in a stadium").
--
--  * None: every object's bounding box is tested in turn (the linear
--    search of M_Dart.Objects.Groups): the reference the other two are
--    compared with.
--
--  Objects with infinite bounds (planes) cannot be placed in a tree or a
--  grid: both structures keep them in a separate list tested linearly.
--  Both are built once, before rendering, and are then read-only, so any
--  number of tasks may trace rays through them at the same time.

package M_Dart.Acceleration is

   type Method is (BVH, Grid, None);
   --  The structures of this chapter (see above); the scene language's
   --  `settings { acceleration bvh|grid|none }`.

   type Object_Array is array (Positive range <>) of Objects.Object_Access;
   --  The objects a structure is built over (referred to, not copied).

end M_Dart.Acceleration;
