with Ada.Exceptions;
with Ada.Streams.Stream_IO;
with Ada.Strings.Fixed;
with Ada.Text_IO;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with Interfaces;       use Interfaces;
with AUnit.Test_Cases; use AUnit.Test_Cases;
with Test_Support;     use Test_Support;

package body M_Dart.Mesh_Files.Tests is

   use AUnit.Test_Cases.Registration;
   use Objects.Meshes;
   use type Ada.Containers.Count_Type;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Mesh_Files"));

   LF : constant Character := ASCII.LF;

   -------------
   -- Helpers --
   -------------

   procedure Write (Path, Content : String) is
      use Ada.Streams.Stream_IO;
      F : File_Type;
   begin
      Create (F, Out_File, Path);
      String'Write (Stream (F), Content);
      Close (F);
   end Write;
   --  The file Path holding exactly the bytes of Content.

   function Byte (V : Unsigned_64; K : Natural) return Character is
     (Character'Val (Shift_Right (V, 8 * K) and 16#FF#));

   function LE (V : Unsigned_64; Size : Positive) return String is
     ([for K in 1 .. Size => Byte (V, K - 1)]);
   --  The Size bytes of V, least significant first.

   function BE (V : Unsigned_64; Size : Positive) return String is
     ([for K in 1 .. Size => Byte (V, Size - K)]);
   --  The Size bytes of V, most significant first.

   function Load_File (Path : String) return Mesh_Data is
      Materials : Material_Vectors.Vector;
      Stats     : Load_Statistics;
   begin
      return Data : Mesh_Data do
         Load (Path, Data, Materials, Stats);
         Assert (Stats.Vertices = Vertex_Count (Data)
                 and then Stats.Triangles = Triangle_Count (Data),
                 Path & ": statistics disagree with the data");
         Assert (Stats.Seconds >= 0.0, Path & ": negative load time");
         Assert (Is_Valid (Data), Path & ": the result is not valid");
      end return;
   end Load_File;

   procedure Expect_Error (Path, Message : String) is
      Data      : Mesh_Data;
      Materials : Material_Vectors.Vector;
      Stats     : Load_Statistics;
   begin
      Load (Path, Data, Materials, Stats);
      Assert (False, Path & ": loaded, but expected the error '" & Message
              & "'");
   exception
      when E : Mesh_Error =>
         Assert (Ada.Exceptions.Exception_Message (E) = Message,
                 "expected the message '" & Message & "', got '"
                 & Ada.Exceptions.Exception_Message (E) & "'");
   end Expect_Error;
   --  Loading Path must raise Mesh_Error with exactly Message.

   procedure Expect_Triangles
     (Data : Mesh_Data; Expected : Index_Vectors.Vector; What : String) is
   begin
      Assert (Data.Triangles.Length = Expected.Length,
              What & ": expected" & Expected.Length'Image
              & " indices, got" & Data.Triangles.Length'Image);
      for I in 0 .. Natural (Expected.Length) - 1 loop
         Assert (Data.Triangles (I) = Expected (I),
                 What & ": index" & I'Image & " is"
                 & Natural'(Data.Triangles (I))'Image & ", expected"
                 & Natural'(Expected (I))'Image);
      end loop;
   end Expect_Triangles;

   function Indices (Items : Index_Vectors.Vector) return Index_Vectors.Vector
     is (Items);

   procedure Expect_Vertex
     (Data : Mesh_Data; Vertex : Natural; X, Y, Z : SMALL_FLOAT;
      What : String) is
   begin
      Assert (Data.Positions (3 * Vertex) = X
              and then Data.Positions (3 * Vertex + 1) = Y
              and then Data.Positions (3 * Vertex + 2) = Z,
              What & ": vertex" & Vertex'Image & " is at ("
              & SMALL_FLOAT'(Data.Positions (3 * Vertex))'Image & ","
              & SMALL_FLOAT'(Data.Positions (3 * Vertex + 1))'Image & ","
              & SMALL_FLOAT'(Data.Positions (3 * Vertex + 2))'Image & ")");
   end Expect_Vertex;
   --  Exact: every coordinate in these tests is a short binary fraction.

   procedure Expect_UV
     (Data : Mesh_Data; Vertex : Natural; U, V : SMALL_FLOAT;
      What : String) is
   begin
      Assert (Data.UVs (2 * Vertex) = U and then Data.UVs (2 * Vertex + 1) = V,
              What & ": uv of vertex" & Vertex'Image & " is ("
              & SMALL_FLOAT'(Data.UVs (2 * Vertex))'Image & ","
              & SMALL_FLOAT'(Data.UVs (2 * Vertex + 1))'Image & ")");
   end Expect_UV;

   procedure Expect_Normal
     (Data : Mesh_Data; Vertex : Natural; X, Y, Z : SMALL_FLOAT;
      What : String) is
   begin
      Assert (Data.Normals (3 * Vertex) = X
              and then Data.Normals (3 * Vertex + 1) = Y
              and then Data.Normals (3 * Vertex + 2) = Z,
              What & ": normal of vertex" & Vertex'Image & " is ("
              & SMALL_FLOAT'(Data.Normals (3 * Vertex))'Image & ","
              & SMALL_FLOAT'(Data.Normals (3 * Vertex + 1))'Image & ","
              & SMALL_FLOAT'(Data.Normals (3 * Vertex + 2))'Image & ")");
   end Expect_Normal;

   ---------
   -- OBJ --
   ---------

   procedure Test_OBJ_Index_Forms (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path : constant String := Scratch ("mesh_forms.obj");
      Data : Mesh_Data;
   begin
      Write (Path,
             "# every index form" & LF
             & "o thing" & LF & "g group1" & LF
             & "v 0 0 0" & LF & "v 1 0 0" & LF
             & "v 0 1 0" & LF & "v 0 0 1" & LF
             & "vt 0.25 0.5" & LF & "vt 0.75 0.5" & LF & "vt 0.5 1" & LF
             & "vn 0 0 1" & LF & "vn 0 1 0" & LF
             & "s off" & LF
             & "f 1 2 3" & LF
             & "f 1/1 2/2 3/3" & LF
             & "f 1//1 2//1 3//2" & LF
             & "f 1/1/1 2/2/1 4/3/2" & LF
             & "f 1/1/1 4/3/2 3/3/2   # corners seen before" & LF);
      Data := Load_File (Path);
      --  Mesh vertices in the order their (v, vt, vn) first appears:
      --  0 (1,-,-) 1 (2,-,-) 2 (3,-,-) 3 (1,1,-) 4 (2,2,-) 5 (3,3,-)
      --  6 (1,-,1) 7 (2,-,1) 8 (3,-,2) 9 (1,1,1) 10 (2,2,1) 11 (4,3,2)
      --  and, in the last face, 12 (3,3,2).
      Assert (Vertex_Count (Data) = 13,
              "13 distinct corners, got" & Vertex_Count (Data)'Image);
      Expect_Triangles
        (Data, Indices ([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 9, 11, 12]),
         "index forms");
      Expect_Vertex (Data, 0, 0.0, 0.0, 0.0, "v");
      Expect_Vertex (Data, 4, 1.0, 0.0, 0.0, "v/vt");
      Expect_Vertex (Data, 8, 0.0, 1.0, 0.0, "v//vn");
      Expect_Vertex (Data, 11, 0.0, 0.0, 1.0, "v/vt/vn");
      Expect_Vertex (Data, 12, 0.0, 1.0, 0.0, "v/vt/vn");
      Assert (Data.UVs.Length = 26 and then Data.Normals.Length = 39,
              "one uv and one normal per vertex");
      Expect_UV (Data, 0, 0.0, 0.0, "no vt: (0, 0)");
      Expect_UV (Data, 3, 0.25, 0.5, "vt 1");
      Expect_UV (Data, 4, 0.75, 0.5, "vt 2");
      Expect_UV (Data, 5, 0.5, 1.0, "vt 3");
      Expect_UV (Data, 7, 0.0, 0.0, "v//vn: no uv");
      Expect_UV (Data, 11, 0.5, 1.0, "vt 3");
      Expect_Normal (Data, 2, 0.0, 0.0, 0.0, "no vn: zero");
      Expect_Normal (Data, 6, 0.0, 0.0, 1.0, "vn 1");
      Expect_Normal (Data, 8, 0.0, 1.0, 0.0, "vn 2");
      Expect_Normal (Data, 10, 0.0, 0.0, 1.0, "vn 1");
      Expect_Normal (Data, 12, 0.0, 1.0, 0.0, "vn 2");
      Assert (Data.Slots.Is_Empty, "no usemtl: no slots");
   end Test_OBJ_Index_Forms;

   procedure Test_OBJ_Negative_And_Polygons (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path : constant String := Scratch ("mesh_negative.obj");
      Data : Mesh_Data;
   begin
      Write (Path,
             "v 0 0 0" & LF & "v 1 0 0" & LF & "v 0 1 0" & LF
             & "f -3 -2 -1" & LF
             --  Relative to the 4 vertices and 3 uvs defined so far:
             --  -3/-3 is v 2 / vt 1, -2/-2 v 3 / vt 2, -1/-1 v 4 / vt 3.
             & "v 1 1 0" & LF
             & "vt 0 0" & LF & "vt 1 0" & LF & "vt 1 1" & LF
             & "f -3/-3 -2/-2 -1/-1" & ASCII.CR & LF
             --  A quad and a pentagon, fanned from their first corner.
             & "f 1 2 4 3" & LF
             & "f 1/1 2/2 4/3 3/3 1/2" & LF);
      Data := Load_File (Path);
      --  Mesh vertices (v/vt): 0 (1) 1 (2) 2 (3); 3 (2/1) 4 (3/2)
      --  5 (4/3); the quad reuses 0, 1 and 2 and adds 6 (4); the pentagon
      --  adds 7 (1/1), 8 (2/2), reuses 5 (4/3), adds 9 (3/3) and 10 (1/2).
      Expect_Triangles
        (Data, Indices ([0, 1, 2, 3, 4, 5, 0, 1, 6, 0, 6, 2,
                         7, 8, 5, 7, 5, 9, 7, 9, 10]),
         "negative indices, quad, pentagon");
      Assert (Vertex_Count (Data) = 11, "11 distinct corners");
      Expect_Vertex (Data, 3, 1.0, 0.0, 0.0, "-3 is v 2");
      Expect_Vertex (Data, 4, 0.0, 1.0, 0.0, "-2 is v 3");
      Expect_Vertex (Data, 5, 1.0, 1.0, 0.0, "-1 is v 4");
      Expect_UV (Data, 3, 0.0, 0.0, "-3 is vt 1");
      Expect_UV (Data, 4, 1.0, 0.0, "-2 is vt 2");
      Expect_UV (Data, 5, 1.0, 1.0, "-1 is vt 3");
      Assert (Data.Normals.Is_Empty, "no vn: no normals");
   end Test_OBJ_Negative_And_Polygons;

   procedure Test_OBJ_Materials (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Library   : constant String := Scratch ("mesh_materials.mtl");
      Path      : constant String := Scratch ("mesh_materials.obj");
      Data      : Mesh_Data;
      Materials : Material_Vectors.Vector;
      Stats     : Load_Statistics;
      Folder    : constant String :=
        Library (Library'First .. Ada.Strings.Fixed.Index
                   (Library, "/", Ada.Strings.Backward));
   begin
      Write (Library,
             "# two materials" & LF
             & "newmtl red paint" & LF
             & "Ka 0.1 0.1 0.1" & LF
             & "Kd 0.8 0.125 0.25" & LF
             & "Ks 0.5 0.5 0.5" & LF
             & "Ns 96" & LF
             & "Ke 1 2 3" & LF
             & "d 0.75" & LF
             & "Ni 1.45" & LF
             & "illum 2" & LF
             & "map_Kd -s 1 1 1 textures/red.png" & LF
             & LF
             & "newmtl glass" & LF
             & "Kd 0.5" & LF
             & "Tr 0.25" & LF);
      Write (Path,
             "mtllib mesh_materials.mtl" & LF
             & "v 0 0 0" & LF & "v 1 0 0" & LF & "v 0 1 0" & LF
             & "f 1 2 3" & LF
             & "usemtl glass" & LF & "f 1 2 3" & LF
             & "usemtl red paint" & LF & "f 1 2 3" & LF
             & "usemtl nowhere" & LF & "f 1 2 3" & LF);
      Load (Path, Data, Materials, Stats);
      Assert (Materials.Length = 3,
              "two library materials and one unknown, got"
              & Materials.Length'Image);
      declare
         Red   : constant Mesh_Material := Materials (1);
         Glass : constant Mesh_Material := Materials (2);
         Other : constant Mesh_Material := Materials (3);
      begin
         Assert (To_String (Red.Name) = "red paint", "name with a space");
         Assert (Red.Diffuse = (0.8, 0.125, 0.25), "Kd");
         Assert (Red.Specular = (0.5, 0.5, 0.5), "Ks");
         Assert (Red.Shininess = 96.0, "Ns");
         Assert (Red.Emission = (1.0, 2.0, 3.0), "Ke");
         Assert (Red.Opacity = 0.75, "d");
         Assert (Red.IOR = 1.45, "Ni");
         Assert (To_String (Red.Diffuse_Map) = Folder & "textures/red.png",
                 "map_Kd relative to the library's folder, options skipped:"
                 & " got '" & To_String (Red.Diffuse_Map) & "'");
         Assert (To_String (Glass.Name) = "glass", "second name");
         Assert (Glass.Diffuse = (0.5, 0.5, 0.5), "Kd with one number");
         Assert (Glass.Opacity = 0.75, "Tr 0.25 is opacity 0.75");
         Assert (Glass.Specular = Black and then Glass.IOR = 1.0
                 and then Glass.Shininess = 0.0
                 and then To_String (Glass.Diffuse_Map) = "",
                 "defaults of what glass does not set");
         Assert (To_String (Other.Name) = "nowhere"
                 and then Other.Diffuse = Gray (0.8),
                 "an unknown material gets the defaults");
      end;
      Assert (Data.Slots.Length = 4, "one slot per triangle");
      Assert (Data.Slots (0) = 0 and then Data.Slots (1) = 2
              and then Data.Slots (2) = 1 and then Data.Slots (3) = 3,
              "slots 0 (before usemtl), 2 (glass), 1 (red), 3 (nowhere)");
   end Test_OBJ_Materials;

   ---------
   -- PLY --
   ---------

   --  One mesh in three encodings: four vertices with their properties in
   --  an unusual order among others to skip, a triangle and a quad with an
   --  extra face property, and an element the loader does not know.
   --
   --     vertex  x      y     z    (s, t)  normal
   --       0     1     -2     0.5  (0, 0)  (0, 0, 1)
   --       1    -1.25   3     0.5  (1, 0)  (0, 0, 1)
   --       2     0      0.25  0.5  (0, 1)  (0, 1, 0)
   --       3     2      2     0.5  (1, 1)  (1, 0, 0)
   --
   --  faces: 0 1 2, and 0 2 3 1 fanned into 0 2 3 and 0 3 1.

   procedure Expect_Reference_Mesh (Data : Mesh_Data; What : String) is
   begin
      Assert (Vertex_Count (Data) = 4, What & ": 4 vertices");
      Expect_Vertex (Data, 0, 1.0, -2.0, 0.5, What);
      Expect_Vertex (Data, 1, -1.25, 3.0, 0.5, What);
      Expect_Vertex (Data, 2, 0.0, 0.25, 0.5, What);
      Expect_Vertex (Data, 3, 2.0, 2.0, 0.5, What);
      Expect_UV (Data, 1, 1.0, 0.0, What);
      Expect_UV (Data, 2, 0.0, 1.0, What);
      Expect_UV (Data, 3, 1.0, 1.0, What);
      Expect_Normal (Data, 0, 0.0, 0.0, 1.0, What);
      Expect_Normal (Data, 2, 0.0, 1.0, 0.0, What);
      Expect_Normal (Data, 3, 1.0, 0.0, 0.0, What);
      Expect_Triangles (Data, Indices ([0, 1, 2, 0, 2, 3, 0, 3, 1]), What);
   end Expect_Reference_Mesh;

   procedure Test_PLY_ASCII (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path : constant String := Scratch ("mesh_ascii.ply");
   begin
      Write (Path,
             "ply" & LF & "format ascii 1.0" & LF
             & "comment made by hand" & LF
             & "element vertex 4" & LF
             & "property uchar red" & LF
             & "property float z" & LF
             & "property float x" & LF
             & "property double y" & LF
             & "property float s" & LF
             & "property float t" & LF
             & "property float nx" & LF
             & "property float ny" & LF
             & "property float nz" & LF
             & "element face 2" & LF
             & "property list uchar int vertex_indices" & LF
             & "property uchar flags" & LF
             & "element edge 1" & LF
             & "property int vertex1" & LF
             & "property int vertex2" & LF
             & "end_header" & LF
             & "7 0.5 1 -2 0 0 0 0 1" & LF
             & "8 0.5 -1.25 3 1 0 0 0 1" & LF
             & "9 .5 0 0.25e0 0 1 0 1 0" & LF
             & "10 5e-1 2.0 2 1 1 1 0 0" & LF
             & "3 0 1 2 5" & LF
             & "4 0 2 3 1 6" & LF
             & "0 1" & LF);
      Expect_Reference_Mesh (Load_File (Path), "ASCII");
   end Test_PLY_ASCII;

   --  Single- and double-precision bit patterns, worked out by hand:
   --  0.5 = 3F00_0000, 1 = 3F80_0000, -1.25 = BFA0_0000, 2 = 4000_0000,
   --  3 = 4040_0000, 0.25 = 3E80_0000, -2 = C000_0000; as doubles,
   --  -2 = C000_0000_0000_0000, 3 = 4008_0000_0000_0000,
   --  0.25 = 3FD0_0000_0000_0000, 2 = 4000_0000_0000_0000.

   type Vertex_Bits is record
      X, Z, S, T, NX, NY, NZ : Unsigned_64;
      --  Single precision.
      Y : Unsigned_64;
      --  Double precision.
   end record;

   Reference_Bits : constant array (0 .. 3) of Vertex_Bits :=
     [(X => 16#3F80_0000#, Y => 16#C000_0000_0000_0000#, Z => 16#3F00_0000#,
       S => 0, T => 0, NX => 0, NY => 0, NZ => 16#3F80_0000#),
      (X => 16#BFA0_0000#, Y => 16#4008_0000_0000_0000#, Z => 16#3F00_0000#,
       S => 16#3F80_0000#, T => 0, NX => 0, NY => 0, NZ => 16#3F80_0000#),
      (X => 0, Y => 16#3FD0_0000_0000_0000#, Z => 16#3F00_0000#,
       S => 0, T => 16#3F80_0000#, NX => 0, NY => 16#3F80_0000#, NZ => 0),
      (X => 16#4000_0000#, Y => 16#4000_0000_0000_0000#, Z => 16#3F00_0000#,
       S => 16#3F80_0000#, T => 16#3F80_0000#, NX => 16#3F80_0000#,
       NY => 0, NZ => 0)];

   function Header (Format, Red, Y, List, Flags : String; Vertices : Natural)
     return String is
     ("ply" & LF & "format " & Format & " 1.0" & LF
      & "element vertex" & Vertices'Image & LF
      & "property " & Red & " red" & LF
      & "property float z" & LF
      & "property float x" & LF
      & "property " & Y & " y" & LF
      & "property float s" & LF
      & "property float t" & LF
      & "property float nx" & LF
      & "property float ny" & LF
      & "property float nz" & LF
      & "element face 2" & LF
      & "property list " & List & " vertex_indices" & LF
      & "property " & Flags & " flags" & LF
      & "element edge 1" & LF
      & "property int vertex1" & LF
      & "property int vertex2" & LF
      & "end_header" & LF);

   --  Little endian: red uchar, y double, faces "list uchar int", flags
   --  uchar; a vertex is 1 + 4 + 4 + 8 + 5 · 4 = 37 bytes, a triangle
   --  face 1 + 3 · 4 + 1 = 14.

   function LE_Vertex (B : Vertex_Bits) return String is
     (LE (7, 1) & LE (B.Z, 4) & LE (B.X, 4) & LE (B.Y, 8) & LE (B.S, 4)
      & LE (B.T, 4) & LE (B.NX, 4) & LE (B.NY, 4) & LE (B.NZ, 4));

   LE_Header : constant String :=
     Header ("binary_little_endian", "uchar", "double", "uchar int",
             "uchar", 4);

   function LE_Vertices return String is
     (LE_Vertex (Reference_Bits (0)) & LE_Vertex (Reference_Bits (1))
      & LE_Vertex (Reference_Bits (2)) & LE_Vertex (Reference_Bits (3)));

   function LE_Faces (Last_Index : Unsigned_64) return String is
     (LE (3, 1) & LE (0, 4) & LE (1, 4) & LE (2, 4) & LE (5, 1)
      & LE (4, 1) & LE (0, 4) & LE (2, 4) & LE (3, 4) & LE (Last_Index, 4)
      & LE (6, 1)
      & LE (0, 4) & LE (1, 4));

   procedure Test_PLY_Little_Endian (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path : constant String := Scratch ("mesh_le.ply");
   begin
      Write (Path, LE_Header & LE_Vertices & LE_Faces (1));
      Expect_Reference_Mesh (Load_File (Path), "binary little endian");
   end Test_PLY_Little_Endian;

   --  Big endian: red ushort, y float (the single-precision bits), faces
   --  "list int uint", flags char.

   function BE_Vertex (B : Vertex_Bits; Y : Unsigned_64) return String is
     (BE (7, 2) & BE (B.Z, 4) & BE (B.X, 4) & BE (Y, 4) & BE (B.S, 4)
      & BE (B.T, 4) & BE (B.NX, 4) & BE (B.NY, 4) & BE (B.NZ, 4));

   procedure Test_PLY_Big_Endian (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path : constant String := Scratch ("mesh_be.ply");
   begin
      Write (Path,
             Header ("binary_big_endian", "ushort", "float", "int uint",
                     "char", 4)
             & BE_Vertex (Reference_Bits (0), 16#C000_0000#)
             & BE_Vertex (Reference_Bits (1), 16#4040_0000#)
             & BE_Vertex (Reference_Bits (2), 16#3E80_0000#)
             & BE_Vertex (Reference_Bits (3), 16#4000_0000#)
             & BE (3, 4) & BE (0, 4) & BE (1, 4) & BE (2, 4) & BE (5, 1)
             & BE (4, 4) & BE (0, 4) & BE (2, 4) & BE (3, 4) & BE (1, 4)
             & BE (16#FF#, 1)
             & BE (0, 4) & BE (1, 4));
      Expect_Reference_Mesh (Load_File (Path), "binary big endian");
   end Test_PLY_Big_Endian;

   procedure Test_PLY_Strips_And_Aliases (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Strips : constant String := Scratch ("mesh_strips.ply");
      Other  : constant String := Scratch ("mesh_aliases.ply");
      Data   : Mesh_Data;
      Minus_One : constant Unsigned_64 := 16#FFFF_FFFF#;
   begin
      --  Strip 0 1 2 3: triangles 0 1 2 and (odd, swapped) 2 1 3.  After
      --  the restart, 2 3 4 4 5 0: 2 3 4, two joints with a repeated
      --  corner (left out), then the fourth triangle of the strip, odd:
      --  corners 4 5 0 swapped into 5 4 0.
      Write (Strips,
             "ply" & LF & "format binary_little_endian 1.0" & LF
             & "element vertex 6" & LF
             & "property int8 x" & LF & "property uint8 y" & LF
             & "property int16 z" & LF
             & "element tristrips 1" & LF
             & "property list int32 int32 vertex_indices" & LF
             & "end_header" & LF
             & LE (16#FF#, 1) & LE (200, 1) & LE (16#FFFE#, 2)
             & LE (1, 1) & LE (0, 1) & LE (0, 2)
             & LE (2, 1) & LE (1, 1) & LE (0, 2)
             & LE (3, 1) & LE (1, 1) & LE (0, 2)
             & LE (4, 1) & LE (2, 1) & LE (0, 2)
             & LE (5, 1) & LE (2, 1) & LE (1, 2)
             & LE (11, 4)
             & LE (0, 4) & LE (1, 4) & LE (2, 4) & LE (3, 4)
             & LE (Minus_One, 4)
             & LE (2, 4) & LE (3, 4) & LE (4, 4) & LE (4, 4) & LE (5, 4)
             & LE (0, 4));
      Data := Load_File (Strips);
      Expect_Triangles
        (Data, Indices ([0, 1, 2, 2, 1, 3, 2, 3, 4, 5, 4, 0]), "tristrips");
      --  int8 FF = -1, uint8 200, int16 FFFE = -2.
      Expect_Vertex (Data, 0, -1.0, 200.0, -2.0, "signed and unsigned bytes");
      Expect_Vertex (Data, 5, 5.0, 2.0, 1.0, "small integer coordinates");
      Assert (Data.Normals.Is_Empty and then Data.UVs.Is_Empty,
              "no normals, no uvs");

      --  ASCII, texture_u / texture_v before x y z, vertex_index with
      --  ushort counts and uint indices, CR LF line ends.
      Write (Other,
             "ply" & ASCII.CR & LF & "format ascii 1.0" & ASCII.CR & LF
             & "element vertex 3" & ASCII.CR & LF
             & "property float texture_u" & ASCII.CR & LF
             & "property float texture_v" & ASCII.CR & LF
             & "property double x" & ASCII.CR & LF
             & "property double y" & ASCII.CR & LF
             & "property double z" & ASCII.CR & LF
             & "element face 1" & ASCII.CR & LF
             & "property list ushort uint vertex_index" & ASCII.CR & LF
             & "end_header" & ASCII.CR & LF
             & "0.5 0.25 0 0 0" & ASCII.CR & LF
             & "1 0 1 0 0" & ASCII.CR & LF
             & "0 1 0 1 0" & ASCII.CR & LF
             & "3 2 1 0" & ASCII.CR & LF);
      Data := Load_File (Other);
      Expect_Triangles (Data, Indices ([2, 1, 0]), "vertex_index");
      Expect_UV (Data, 0, 0.5, 0.25, "texture_u, texture_v");
      Expect_Vertex (Data, 1, 1.0, 0.0, 0.0, "x after the uv");
   end Test_PLY_Strips_And_Aliases;

   ---------------------
   -- Malformed files --
   ---------------------

   procedure Test_OBJ_Errors (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path : constant String := Scratch ("mesh_bad.obj");
      Three : constant String :=
        "v 0 0 0" & LF & "v 1 0 0" & LF & "v 0 1 0" & LF;
   begin
      Expect_Error (Scratch ("no_such_mesh.obj"),
                    Scratch ("no_such_mesh.obj") & ": file not found");
      Expect_Error (Scratch ("mesh.stl"),
                    Scratch ("mesh.stl")
                    & ": unknown mesh format (expected .obj or .ply)");
      Write (Path, "v 0 0 0" & LF & "v 1 2 x3" & LF);
      Expect_Error (Path, Path & ":2: bad number 'x3'");
      Write (Path, "v 0 0 0" & LF & "v 1 2.5.1 3" & LF);
      Expect_Error (Path, Path & ":2: bad number '2.5.1'");
      Write (Path, "v 0 0" & LF);
      Expect_Error (Path, Path & ":1: 'v' needs 3 numbers");
      Write (Path, "v 1e39 0 0" & LF);
      Expect_Error (Path, Path & ":1: number out of range '1e39'");
      Write (Path, Three & "# comment" & LF & "f 1 2 5" & LF);
      Expect_Error (Path, Path & ":5: vertex index 5 out of range"
                    & " (3 defined)");
      Write (Path, Three & "f -4 1 2" & LF);
      Expect_Error (Path, Path & ":4: vertex index -4 out of range"
                    & " (3 defined)");
      Write (Path, Three & "f 0 1 2" & LF);
      Expect_Error (Path, Path & ":4: vertex index 0 out of range"
                    & " (3 defined)");
      Write (Path, Three & "vt 0 0" & LF & "f 1/1 2/2 3/1" & LF);
      Expect_Error (Path, Path & ":5: texture index 2 out of range"
                    & " (1 defined)");
      Write (Path, Three & "f 1//1 2//1 3//1" & LF);
      Expect_Error (Path, Path & ":4: normal index 1 out of range"
                    & " (0 defined)");
      Write (Path, Three & "f 1/a 2 3" & LF);
      Expect_Error (Path, Path & ":4: bad texture index 'a'");
      Write (Path, Three & "f 1/1/1/1 2 3" & LF);
      Expect_Error (Path, Path & ":4: bad face corner '1/1/1/1'");
      Write (Path, Three & LF & "f 1 2" & LF);
      Expect_Error (Path, Path & ":5: face with 2 vertices (3 or more"
                    & " needed)");
      Write (Path, Three);
      Expect_Error (Path, Path & ": empty mesh (no triangles)");
      Write (Path, "");
      Expect_Error (Path, Path & ": empty mesh (no triangles)");
      Write (Path, "mtllib nowhere.mtl" & LF & Three & "f 1 2 3" & LF);
      Expect_Error (Path, Path & ":1: material library '"
                    & Scratch ("nowhere.mtl") & "' not found");
      Write (Scratch ("mesh_bad.mtl"), "newmtl a" & LF & "Kd 1 0.5 z" & LF);
      Write (Path, "mtllib mesh_bad.mtl" & LF & Three & "f 1 2 3" & LF);
      Expect_Error (Path, Scratch ("mesh_bad.mtl") & ":2: bad number 'z'");
      Write (Scratch ("mesh_bad.mtl"), "Ns 10" & LF);
      Expect_Error (Path, Scratch ("mesh_bad.mtl")
                    & ":1: 'Ns' before 'newmtl'");
   end Test_OBJ_Errors;

   procedure Test_PLY_Errors (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path : constant String := Scratch ("mesh_bad.ply");
      ASCII_Start : constant String :=
        "ply" & LF & "format ascii 1.0" & LF & "element vertex 3" & LF
        & "property float x" & LF & "property float y" & LF
        & "property float z" & LF & "element face 1" & LF
        & "property list uchar int vertex_indices" & LF & "end_header" & LF;
   begin
      Write (Path, "plx" & LF & "format ascii 1.0" & LF);
      Expect_Error (Path, Path & ":1: bad header: not a PLY file (the first"
                    & " line is not 'ply')");
      Write (Path, "ply" & LF & "format ascii 1.0" & LF
             & "element vertex 3" & LF & "property flot x" & LF);
      Expect_Error (Path, Path & ":4: bad header: unknown property type"
                    & " 'flot'");
      Write (Path, "ply" & LF & "format binary_middle_endian 1.0" & LF);
      Expect_Error (Path, Path & ":2: bad header: unknown format"
                    & " 'binary_middle_endian'");
      Write (Path, "ply" & LF & "format ascii 1.0" & LF
             & "element vertex 3" & LF & "property float x" & LF);
      Expect_Error (Path, Path & ":4: bad header: no 'end_header' line");
      Write (Path, "ply" & LF & "format ascii 1.0" & LF
             & "element vertex 0" & LF & "property float x" & LF
             & "property float z" & LF & "end_header" & LF);
      Expect_Error (Path, Path & ":3: bad header: element 'vertex' has no"
                    & " 'y' property");
      Write (Path, "ply" & LF & "format ascii 1.0" & LF
             & "property float x" & LF);
      Expect_Error (Path, Path & ":3: bad header: property before any"
                    & " element");
      Write (Path, "ply" & LF & "format ascii 1.0" & LF
             & "element vertex 1" & LF & "property float x" & LF
             & "property float y" & LF & "property float z" & LF
             & "element face 1" & LF
             & "property list float int vertex_indices" & LF);
      Expect_Error (Path, Path & ":8: bad header: list count type 'float'"
                    & " is not an integer type");
      Write (Path, ASCII_Start & "0 0 0" & LF & "1 0 1.5.2" & LF & "0 1 0"
             & LF & "3 0 1 2" & LF);
      Expect_Error (Path, Path & ":11: bad number '1.5.2'");
      Write (Path, ASCII_Start & "0 0 0 1 0 0 0 1 0" & LF & "3 0 1 3" & LF);
      Expect_Error (Path, Path & ":11: vertex index 3 out of range"
                    & " (3 defined)");
      Write (Path, ASCII_Start & "0 0 0 1 0 0 0 1 0" & LF & "2 0 1" & LF);
      Expect_Error (Path, Path & ":11: face with 2 vertices (3 or more"
                    & " needed)");
      Write (Path, ASCII_Start & "0 0 0 1 0 0 0 1 0" & LF & "-1 0 1" & LF);
      Expect_Error (Path, Path & ":11: bad list length -1");
      Write (Path, ASCII_Start & "0 0 0 1 0 0 0 1 0" & LF
             & "4000000000 0 1 2" & LF);
      Expect_Error (Path, Path & ":11: bad list length 4000000000");
      Write (Path, ASCII_Start & "0 0 0 1 0 0 0 1 0" & LF & "3 0 1" & LF);
      Expect_Error (Path, Path & ":11: truncated data in element 'face'"
                    & " (item 1 of 1)");

      --  Binary: the third vertex (item 3) stops after its red, z and x:
      --  4 vertices of 37 bytes cannot be in the 86 bytes after the
      --  header, refused there before anything is read (issue 13).
      Write (Path, LE_Header & LE_Vertex (Reference_Bits (0))
             & LE_Vertex (Reference_Bits (1))
             & LE_Vertex (Reference_Bits (2)) (1 .. 12));
      Expect_Error (Path, Path & ":3: element 'vertex' declares 4 items,"
                    & " which need at least 148 bytes (with the elements"
                    & " before it), but the file has 86 bytes after its"
                    & " header");
      --  The fourth index of the second face, 7, at byte H + 4 · 37 + 14
      --  + 1 + 3 · 4.
      Write (Path, LE_Header & LE_Vertices & LE_Faces (7));
      Expect_Error (Path, Path & ": byte"
                    & Natural'Image (LE_Header'Length + 4 * 37 + 14 + 1 + 12)
                    & ": vertex index 7 out of range (4 defined)");
      --  A vertex x that is NaN (7FC0_0000), at byte H + 5.
      Write (Path, LE_Header & LE (7, 1) & LE (0, 4) & LE (16#7FC0_0000#, 4)
             & LE_Vertices & LE_Faces (1));
      --  (As long as a whole file: the counts fit its size.)
      Expect_Error (Path, Path & ": byte"
                    & Natural'Image (LE_Header'Length + 5)
                    & ": bad coordinate (not a finite single-precision"
                    & " number)");
      --  Vertices but no faces.
      Write (Path, "ply" & LF & "format ascii 1.0" & LF
             & "element vertex 1" & LF & "property float x" & LF
             & "property float y" & LF & "property float z" & LF
             & "element face 0" & LF
             & "property list uchar int vertex_indices" & LF
             & "end_header" & LF & "0 0 0" & LF);
      Expect_Error (Path, Path & ": empty mesh (no triangles)");
   end Test_PLY_Errors;

   --------------------------------------
   -- The direct loop of common PLYs   --
   --------------------------------------

   --  Float x y z and faces of "list uchar int" only: the layout the
   --  loader reads with a direct loop; anything else in it is left to the
   --  general loop, which must then say exactly what it says for any PLY.

   Fast_Header : constant String :=
     "ply" & LF & "format binary_little_endian 1.0" & LF
     & "element vertex 4" & LF & "property float x" & LF
     & "property float y" & LF & "property float z" & LF
     & "element face 3" & LF & "property list uchar int vertex_indices"
     & LF & "end_header" & LF;

   One : constant Unsigned_64 := 16#3F80_0000#;
   --  1.0 in single precision.

   Fast_Vertices : constant String :=
     LE (0, 4) & LE (0, 4) & LE (0, 4)    & LE (One, 4) & LE (0, 4)
     & LE (0, 4)    & LE (0, 4) & LE (One, 4) & LE (0, 4)
     & LE (0, 4) & LE (0, 4) & LE (One, 4);
   --  (0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1): 48 bytes.

   function Fast_Faces (Last : Unsigned_64) return String is
     (LE (3, 1) & LE (0, 4) & LE (1, 4) & LE (2, 4)
      & LE (4, 1) & LE (0, 4) & LE (2, 4) & LE (3, 4) & LE (1, 4)
      & LE (3, 1) & LE (1, 4) & LE (2, 4) & LE (Last, 4));
   --  A triangle, a quad (which the direct loop leaves to the general
   --  one), a triangle: 13 + 17 + 13 bytes.

   procedure Test_PLY_Direct_Loop (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path : constant String := Scratch ("mesh_fast.ply");
      H    : constant Natural := Fast_Header'Length;
      Data : Mesh_Data;
   begin
      Write (Path, Fast_Header & Fast_Vertices & Fast_Faces (3));
      Data := Load_File (Path);
      Assert (Vertex_Count (Data) = 4, "four vertices");
      Expect_Vertex (Data, 0, 0.0, 0.0, 0.0, "direct loop");
      Expect_Vertex (Data, 1, 1.0, 0.0, 0.0, "direct loop");
      Expect_Vertex (Data, 2, 0.0, 1.0, 0.0, "direct loop");
      Expect_Vertex (Data, 3, 0.0, 0.0, 1.0, "direct loop");
      Expect_Triangles
        (Data, Indices ([0, 1, 2,  0, 2, 3,  0, 3, 1,  1, 2, 3]),
         "a triangle, a fanned quad, a triangle");

      --  Faults the general loop reports, at their bytes.
      Write (Path, Fast_Header & Fast_Vertices & Fast_Faces (4));
      Expect_Error (Path, Path & ": byte"
                    & Natural'Image (H + 48 + 13 + 17 + 9)
                    & ": vertex index 4 out of range (4 defined)");
      Write (Path, Fast_Header & Fast_Vertices & Fast_Faces (16#FFFF_FFFF#));
      Expect_Error (Path, Path & ": byte"
                    & Natural'Image (H + 48 + 13 + 17 + 9)
                    & ": vertex index -1 out of range (4 defined)");
      --  Two vertices of four: refused at the header (issue 13), before
      --  anything is allocated.
      Write (Path, Fast_Header & Fast_Vertices (1 .. 32));
      Expect_Error (Path, Path & ":3: element 'vertex' declares 4 items,"
                    & " which need at least 48 bytes (with the elements"
                    & " before it), but the file has 32 bytes after its"
                    & " header");
      Write (Path, Fast_Header & Fast_Vertices (1 .. 16) & LE (16#7FC0_0000#, 4)
             & Fast_Vertices (21 .. 48) & Fast_Faces (3));
      Expect_Error (Path, Path & ": byte" & Natural'Image (H + 16)
                    & ": bad coordinate (not a finite single-precision"
                    & " number)");
      Write (Path, Fast_Header & Fast_Vertices & Fast_Faces (3) (1 .. 9));
      Expect_Error (Path, Path & ": byte" & Natural'Image (H + 48 + 9)
                    & ": truncated data in element 'face' (item 1 of 3)");
   end Test_PLY_Direct_Loop;

   --------------------------
   -- The shared bunny     --
   --------------------------

   procedure Test_Shared_Bunny (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Assets : constant String := Shared_Assets;
   begin
      if Assets = "" then
         Ada.Text_IO.Put_Line
           ("Mesh_Files: skipped the bunny test (no shared assets folder)");
         return;
      end if;
      declare
         Path  : constant String := Assets & "/meshes/stanford-bunny.obj";
         File  : Ada.Text_IO.File_Type;
         Faces : Natural := 0;
         Data  : Mesh_Data;
      begin
         --  Counted independently: the lines that start with "f ", each a
         --  triangle in this file.
         Ada.Text_IO.Open (File, Ada.Text_IO.In_File, Path);
         while not Ada.Text_IO.End_Of_File (File) loop
            declare
               Line : constant String := Ada.Text_IO.Get_Line (File);
            begin
               if Line'Length >= 2
                 and then Line (Line'First .. Line'First + 1) = "f "
               then
                  Faces := Faces + 1;
               end if;
            end;
         end loop;
         Ada.Text_IO.Close (File);
         Assert (Faces > 60_000, "the bunny has its faces");
         Data := Load_File (Path);
         Assert (Triangle_Count (Data) = Faces,
                 "bunny: " & Faces'Image & " 'f ' lines, loaded"
                 & Triangle_Count (Data)'Image & " triangles");
      end;
   end Test_Shared_Bunny;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_OBJ_Index_Forms'Access,
                        "OBJ: every index form, shared corners");
      Register_Routine (T, Test_OBJ_Negative_And_Polygons'Access,
                        "OBJ: negative indices, polygons fanned");
      Register_Routine (T, Test_OBJ_Materials'Access,
                        "OBJ: mtllib and usemtl, every MTL key");
      Register_Routine (T, Test_PLY_ASCII'Access, "PLY: ASCII");
      Register_Routine (T, Test_PLY_Little_Endian'Access,
                        "PLY: binary little endian");
      Register_Routine (T, Test_PLY_Big_Endian'Access,
                        "PLY: binary big endian");
      Register_Routine (T, Test_PLY_Strips_And_Aliases'Access,
                        "PLY: tristrips, type and name aliases");
      Register_Routine (T, Test_OBJ_Errors'Access,
                        "OBJ and MTL: malformed files");
      Register_Routine (T, Test_PLY_Errors'Access, "PLY: malformed files");
      Register_Routine (T, Test_PLY_Direct_Loop'Access,
                        "PLY: the direct loop and its faults");
      Register_Routine (T, Test_Shared_Bunny'Access,
                        "the shared bunny's triangle count");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Mesh_Files.Tests;
