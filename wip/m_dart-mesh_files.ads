with Ada.Containers.Vectors;
with Ada.Strings.Unbounded;
with M_Dart.StdTypes;        use M_Dart.StdTypes;
with M_Dart.Colors;          use M_Dart.Colors;
with M_Dart.Objects.Meshes;

--  Reading meshes made by modelling tools (book chapter 8.7):
--
--  Wavefront OBJ: v, vt, vn, f with every index form (v, v/vt, v//vn,
--  v/vt/vn), negative (relative) indices, polygons fanned into triangles,
--  o and g (ignored but accepted), usemtl and mtllib (materials with Kd,
--  Ks, Ns, Ke, d, Ni and map_Kd).  Other statements are skipped.
--
--  PLY: ascii, binary_little_endian and binary_big_endian; a vertex
--  element with x y z (and nx ny nz, u v or s t or texture_u texture_v) in
--  any order among other properties of any type; faces as vertex_indices or
--  vertex_index lists of any integer type, polygons fanned; tristrips
--  (-1 restarts a strip).
--
--  Files are memory-mapped (GNATCOLL.Mmap) and parsed without allocation
--  per line.  Every mistake raises Mesh_Error with "FILE:LINE: what" (text
--  formats) or "FILE: byte N: what" (binary PLY).

package M_Dart.Mesh_Files is

   Mesh_Error : exception;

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
      --  map_Kd, as a path relative to the current folder ("" if none).
   end record;
   --  A material of an MTL file.

   package Material_Vectors is
     new Ada.Containers.Vectors (Positive, Mesh_Material);

   type Load_Statistics is record
      Vertices, Triangles : Natural := 0;
      Seconds             : Duration := 0.0;
   end record;

   procedure Load
     (Path      : String;
      Data      : out Objects.Meshes.Mesh_Data;
      Materials : out Material_Vectors.Vector;
      Stats     : out Load_Statistics);
   --  Read the OBJ (.obj) or PLY (.ply) file Path, by its extension (case
   --  insensitive).  Slot k of Data.Slots refers to Materials (k).  The
   --  result satisfies Meshes.Is_Valid.  Mesh_Error for a missing,
   --  malformed or empty file, or an unknown extension.

end M_Dart.Mesh_Files;
