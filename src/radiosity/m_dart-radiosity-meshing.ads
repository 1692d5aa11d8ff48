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
--  Cylinders, cones, tori, blobs and CSG results are not meshed: they are
--  drawn, but take no part in the exchange of light (a warning says so).
--  Every transformation on the way from the root (instances) is applied
--  to the corners; materials follow the scene language's inheritance.
--  Each patch takes the diffuse reflectance of its material (BRDFs.
--  Diffuse_Reflectance: the Lambertian part of phong, plastic, ...;
--  black for mirrors, glass and metals) and its emission on its side
--  (Materials.Emitted).  A textured color is taken as the material's
--  plain Color (warned).

with M_Dart.Scenes;

package M_Dart.Radiosity.Meshing is

   procedure Mesh_World
     (W          : Scenes.World;
      Patch_Size : LARGE_FLOAT;
      Patches    : out Patch_Vectors.Vector;
      Warnings   : out Scenes.String_Vectors.Vector)
     with Pre => Patch_Size > 0.0;
   --  The patches of every object of W.Root, in the order of a depth-first
   --  walk, and one warning line per kind of object left out
   --  ("radiosity: 2 cylinder objects are not meshed ...").

end M_Dart.Radiosity.Meshing;
