--  Radiosity's meshing: every object of a world cut into planar patches
--  no larger than a patch size (book chapter 16).
--
--  rectangle  a grid of parallelograms, ceil (|edge| / size) along each
--             edge; two-sided: a patch on each side.
--  box        each face such a grid, outward only (it is closed).
--  triangle   cut into k² triangles, k = ceil (longest edge / size);
--             two-sided.  Mesh triangles the same, each its own surface;
--             two-sided unless the mesh is closed.
--  disk       rings × sectors (at least 8) of quadrilaterals, triangles
--             round the centre; two-sided.
--  sphere     latitude × longitude (at least 4 × 8), triangles at the
--             poles, outward; the chords lie inside the sphere by at most
--             the sag the patches record.
--  plane      infinite: clipped to a square on the plane centred on the
--             scene's bounds (of every finite object) and as wide as their
--             diagonal; front side only (a plane is a half-space).
--
--  cylinder   (and cone, frustum) ns sectors round the axis (at least 8)
--  cone       × ceil (slant / size) rings, planar quadrilaterals (triangles
--             at an apex); caps of rings × the same sectors; outward, and
--             inward too when open (two-sided).
--  torus      trapezoids round the axis (at least 12) × round the tube
--             (at least 8), planar; outward.
--  blob       marching tetrahedra (six per cube of a grid of size / sqrt 3
--  isosurface in world units, at most 96 cells along an axis, warned), the
--             crossings of the edges found by the Illinois method on the
--             field; an isosurface's solid is cut by its box, whose faces
--             are meshed where the solid reaches them (edges chamfered by
--             about a cell).
--  CSG        each operand meshed, its patches kept where they lie on the
--             result's boundary (the rule of M_Dart.Objects.CSG, judged
--             at the centre and near the corners by the other operands'
--             Contains), dropped elsewhere, split into four down to
--             size / 16 where they straddle it (the last pieces kept by
--             their centre); a subtracted operand's patches turned to
--             face out of the result.  A union is meshed as a merge (its
--             inner surfaces are inside a solid, where no diffuse light
--             goes).
--
--  Every transformation on the way from the root (instances) is applied
--  to the corners; materials follow the scene language's inheritance.
--  Each patch takes the diffuse reflectance of its material (BRDFs.
--  Diffuse_Reflectance: the Lambertian part of phong, plastic, ...;
--  black for mirrors, glass and metals) and its emission on its side
--  (Materials.Emitted).  A textured color (and the emission of a
--  textured emitter) is averaged over the patch: its material with the
--  texture's value at 8 × 8 points of it, each found on the true surface
--  by a short ray along -Normal (Scenes.Material_At at the hit: its object
--  point and (u, v)).

with M_Dart.Scenes;

package M_Dart.Radiosity.Meshing is

   procedure Mesh_World
     (W          : Scenes.World;
      Patch_Size : LARGE_FLOAT;
      Patches    : out Patch_Vectors.Vector;
      Warnings   : out Scenes.String_Vectors.Vector)
     with Pre => Patch_Size > 0.0;
   --  The patches of every object of W.Root, in the order of a depth-first
   --  walk, and one warning line per kind of object left out (none of the
   --  scene language's kinds is: "radiosity: 2 X objects are not meshed
   --  ...") and one when a blob's or isosurface's grid was capped.

end M_Dart.Radiosity.Meshing;
