with M_Dart.Scenes;

--  A solved radiosity system in a file (`mdart render --save-radiosity
--  FILE`, `--load-radiosity FILE`), to render other views of a scene
--  without solving it again.
--
--  The file is binary, little-endian as the machine writes it: the magic
--  line "M-DART radiosity 1", the scene hash, the patch count, each patch
--  (corners, sides, normal, reflectance, emission, surface, depth, sag,
--  visible area)
--  and its radiance as 64-bit floats, the ambient correction and the
--  solve's figures.  It is written whole or not at all
--  (Images.Write_File_Atomically).
--
--  The scene hash (Scene_Hash) covers what the solution depends on: the
--  patches meshing gives (so every object's geometry and placement, and
--  the reflectance and emission of its material), the lights, the
--  environment and background, and the radiosity settings that change the
--  solution (patch_size, iterations, tolerance, form_factor, solver,
--  subdivide), and the digest of the data files the scene read (meshes,
--  MTL libraries, pictures: Scenes.Input_Digest with Data_Only) — not the
--  camera, the resolution, the samples nor the display settings
--  (final_gather, gather), so that a change of view in the scene file
--  (or an include) keeps the solution.  A file whose hash is not the
--  scene's is refused.

package M_Dart.Radiosity.Files is

   Format_Error : exception;
   --  A file that cannot be read, is not a radiosity file, or belongs to
   --  another scene; the message says which, with the file's name.

   function Scene_Hash
     (W : Scenes.World; Patches : Patch_Vectors.Vector)
      return Random.Unsigned_64;
   --  The hash of W for the initial patches Patches of its mesh (see the
   --  package comment).

   procedure Save (S : Solution; Path : String);
   --  Write S to Path (Images.Output_Error when it cannot be written).

   function Load (W : Scenes.World; Path : String) return Solution_Access;
   --  The solution in Path, for W: W is meshed to compute its hash, and a
   --  file of another hash is refused (Format_Error: "FILE: the radiosity
   --  solution belongs to a different scene ...").  The result has its
   --  index and corners built, and no form factors.

end M_Dart.Radiosity.Files;
