with Fuzz_Support;
with M_Dart.Mesh_Files;
with M_Dart.Objects.Meshes;

--  AFL++ harness: an OBJ (with its MTL) or PLY file, by its extension
--  (afl-fuzz -f NAME.obj or NAME.ply).
procedure Fuzz_Mesh is
   procedure Load (Path : String) is
      Data      : M_Dart.Objects.Meshes.Mesh_Data;
      Materials : M_Dart.Mesh_Files.Material_Vectors.Vector;
      Stats     : M_Dart.Mesh_Files.Load_Statistics;
   begin
      M_Dart.Mesh_Files.Load (Path, Data, Materials, Stats);
   end Load;
   function Clean (Name : String) return Boolean is
     (Name = "M_DART.MESH_FILES.MESH_ERROR");
   procedure Run is new Fuzz_Support.Run (Load, Clean);
begin
   Run;
end Fuzz_Mesh;
