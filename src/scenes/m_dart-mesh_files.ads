with Ada.Containers.Vectors;
with Ada.Strings.Unbounded;
with M_Dart.StdTypes;        use M_Dart.StdTypes;
with M_Dart.Colors;          use M_Dart.Colors;
with M_Dart.Objects.Meshes;

--  Reading meshes made by modelling tools (book chapter 8.7):
--
--  Wavefront OBJ: v, vt, vn, f with every index form (v, v/vt, v//vn,
--  v/vt/vn), negative (relative) indices, polygons fanned into triangles
--  from their first corner, o and g (ignored but accepted), usemtl and
--  mtllib (materials with Kd, Ks, Ns, Ke, d, Tr, Ni, map_Kd and map_Bump
--  or bump, whose option -bm gives the bump scale).  Other
--  statements are skipped.  Each distinct (v, vt, vn) triple of the faces
--  becomes one mesh vertex (vertices no face uses are dropped); when some
--  corners have a vt or vn and others not, the others get uv (0, 0) and a
--  zero normal (which Meshes replaces by the faces' normal).  A usemtl
--  name that no library defines gets a slot of its own with the default
--  material; a missing mtllib file is an error.
--
--  PLY: ascii, binary_little_endian and binary_big_endian; a vertex
--  element with x y z (and nx ny nz, u v or s t or texture_u texture_v) in
--  any order among other properties of any type; faces as vertex_indices or
--  vertex_index lists of any integer type, polygons fanned; tristrips
--  (-1 restarts a strip).
--
--  Before anything is allocated, a PLY header's counts are checked: each
--  element's count times its smallest record (binary: its scalars and its
--  lists' counts; ascii: two bytes a property) must fit in the bytes after
--  the header; vertex, face and tristrips counts are at most
--  Limits.Mesh_Elements (M_DART_MAX_MESH_ELEMENTS), and the mesh's memory
--  estimate (64 bytes a vertex, 12 a face) at most Limits.Memory_Bytes.
--  An OBJ file's vertices and triangles are checked against
--  Limits.Mesh_Elements as they are read.
--
--  Files are memory-mapped (GNATCOLL.Mmap) and parsed without allocation
--  per line.  Every mistake raises Mesh_Error with "FILE:LINE: what" (text
--  formats, and the header of binary PLY) or "FILE: byte N: what" (binary
--  PLY data, N counted from 0), or "FILE: what" for the file as a whole:
--
--     m.obj:12: bad number '1.0.3'
--     m.obj:14: vertex index 9 out of range (8 defined)
--     m.obj:15: face with 2 vertices (3 or more needed)
--     m.obj:3: material library 'lib/m.mtl' not found
--     m.ply:4: bad header: unknown property type 'flot'
--     m.ply:3: element 'vertex' declares 1000000000 items, which need at
--       least 6000000000 bytes (with the elements before it), but the file
--       has 18 bytes after its header
--     m.ply: byte 208: truncated data in element 'face' (item 3 of 12)
--     m.ply: empty mesh (no triangles)
--     m.stl: unknown mesh format (expected .obj or .ply)
--     m.obj: file not found

package M_Dart.Mesh_Files is

   Mesh_Error : exception;
   --  A mesh file that is missing or malformed; the message is complete.

   type Mesh_Material is record
      Name        : Ada.Strings.Unbounded.Unbounded_String;
      Diffuse     : RGB_Color := Gray (0.8);
      --  Kd
      Specular    : RGB_Color := Black;
      --  Ks
      Shininess   : LARGE_FLOAT := 0.0;
      --  Ns
      Emission    : RGB_Color := Black;
      --  Ke
      Opacity     : LARGE_FLOAT := 1.0;
      --  d (or 1 − Tr)
      IOR         : LARGE_FLOAT := 1.0;
      --  Ni
      Diffuse_Map : Ada.Strings.Unbounded.Unbounded_String;
      --  map_Kd, as a path relative to the current folder ("" if none):
      --  the MTL file's folder joined to the name it gives.
      Bump_Map    : Ada.Strings.Unbounded.Unbounded_String;
      --  map_Bump or bump (also map_bump), resolved the same way ("" if
      --  none): a height map.
      Bump_Scale  : LARGE_FLOAT := 1.0;
      --  Its -bm option: the height of the map's value 1 (object units).
   end record;
   --  A material of an MTL file.

   package Material_Vectors is
     new Ada.Containers.Vectors (Positive, Mesh_Material);
   --  The materials of a mesh's libraries, by slot.

   package Name_Vectors is new Ada.Containers.Vectors
     (Positive, Ada.Strings.Unbounded.Unbounded_String,
      Ada.Strings.Unbounded."=");

   type Load_Statistics is record
      Vertices, Triangles : Natural := 0;
      --  Of the Mesh_Data made.
      Seconds             : Duration := 0.0;
      --  The wall-clock time of reading and parsing.
      Libraries           : Name_Vectors.Vector;
      --  The MTL files an OBJ file named, as opened, in the order read.
   end record;
   --  What a load did, for the scene summary.

   procedure Load
     (Path      : String;
      Data      : out Objects.Meshes.Mesh_Data;
      Materials : out Material_Vectors.Vector;
      Stats     : out Load_Statistics);
   --  Read the OBJ (.obj) or PLY (.ply) file Path, by its extension (case
   --  insensitive).  Slot k of Data.Slots refers to Materials (k).  The
   --  result satisfies Meshes.Is_Valid.  Mesh_Error for a missing,
   --  malformed or empty file, or an unknown extension.

   function Total_Load_Seconds return Duration;
   --  The Seconds of every Load of the program so far (failed ones too),
   --  added up: for the statistics of a render (any task may load).

end M_Dart.Mesh_Files;
