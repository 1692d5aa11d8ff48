--  The limits that keep a bad or hostile input from exhausting the
--  machine (issue 13): each has a generous default, documented in
--  docs/scene-format.md ("Limits"), and an environment variable that
--  raises (or lowers) it, read here and nowhere else.  Every refusal names
--  its variable (Hint).
package M_Dart.Limits is

   type Limit is
     (Picture_Pixels,
      --  M_DART_MAX_PIXELS: the pixels of a rendered picture.
      Nesting_Depth,
      --  M_DART_MAX_NESTING: the nesting of the scene language, one depth
      --  for all: expressions, objects (CSG, groups), loops, textures.
      Include_Depth,
      --  M_DART_MAX_INCLUDE_DEPTH: includes inside includes.
      Include_Count,
      --  M_DART_MAX_INCLUDES: the include directives of a scene, all
      --  files together.
      Loop_Passes,
      --  M_DART_MAX_LOOP_PASSES: the passes of `for` bodies, all loops of
      --  a scene together.
      Mesh_Elements,
      --  M_DART_MAX_MESH_ELEMENTS: the vertices, and the faces, of one
      --  mesh file (declared in a PLY header, read from an OBJ file).
      Memory_Bytes);
      --  M_DART_MAX_MEMORY: the memory, in bytes, of one large allocation
      --  (a decoded picture, a mesh's arrays, the render buffers),
      --  estimated before it is made.

   subtype Amount is Long_Long_Integer range 1 .. Long_Long_Integer'Last;

   type Amounts is array (Limit) of Amount;

   Default : constant Amounts :=
     [Picture_Pixels => 2 ** 28,
      Nesting_Depth  => 200,
      Include_Depth  => 64,
      Include_Count  => 10_000,
      Loop_Passes    => 1_000_000,
      Mesh_Elements  => 2 ** 28,
      Memory_Bytes   => 2 ** 36];
   --  The values without their variable: 268 million pixels, 200 levels,
   --  64 levels, 10000 includes, 10^6 passes, 268 million vertices (and
   --  as many faces), 64 GiB.

   function Variable (L : Limit) return String;
   --  The environment variable of L ("M_DART_MAX_PIXELS", ...).

   function Value (L : Limit) return Amount;
   --  L's limit: its variable's value when that is a whole number from 1
   --  up (read when the program started, or at the last Reload), else
   --  Default (L).

   function Hint (L : Limit) return String is
     ("set " & Variable (L) & " to raise it");
   --  What every refusal of L ends with.

   function Exceeds (L : Limit; Count : Long_Long_Integer) return Boolean is
     (Count > Value (L));
   --  Whether Count is over L's limit.

   function Problem return String;
   --  "" when every variable that is set holds a whole number from 1 up;
   --  otherwise one line naming the first that does not
   --  ("M_DART_MAX_NESTING=abc is not a whole number from 1 up"); such a
   --  variable counts as not set.

   procedure Reload;
   --  Read the variables again (for tests that set them).

end M_Dart.Limits;
