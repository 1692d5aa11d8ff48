with Ada.Directories;
with Ada.Streams;             use Ada.Streams;
with Interfaces;              use Interfaces;
with Fuzz_Support;
with M_Dart.Images;
with M_Dart.Radiosity;
with M_Dart.Radiosity.Files;
with M_Dart.Radiosity.Meshing;
with M_Dart.Scene_Files;
with M_Dart.Scenes;

--  AFL++ harness: a radiosity solution file (M_Dart.Radiosity.Files) for
--  the scene radiosity.mdart beside it (the seeds' scene).  The file's
--  scene hash (the 8 bytes after the magic line) is first set to that
--  scene's, in the harness only, so that mutants are not all refused as
--  another scene's: as a checksum, it would hide the rest of the reader.
procedure Fuzz_Radiosity is
   use M_Dart;

   Magic_Length : constant := 19;
   --  "M-DART radiosity 1" and a line feed.

   procedure Load (Path : String) is
      W        : Scenes.World;
      Scene    : constant String :=
        Ada.Directories.Containing_Directory (Path) & "/radiosity.mdart";
      Repaired : constant String := Path & ".hashed";
      Initial  : Radiosity.Patch_Vectors.Vector;
      Warnings : Scenes.String_Vectors.Vector;
      Solution : Radiosity.Solution_Access;
      pragma Unreferenced (Solution);
   begin
      Scene_Files.Load (Scene, W);
      declare
         Data : Images.Byte_Array := Images.Read_File (Path);
         H    : Unsigned_64;
      begin
         if Data'Length >= Magic_Length + 8 then
            Radiosity.Meshing.Mesh_World
              (W, W.Settings.Patch_Size, Initial, Warnings);
            H := Radiosity.Files.Scene_Hash (W, Initial);
            for K in 0 .. 7 loop
               Data (Data'First + Magic_Length + Stream_Element_Offset (K)) :=
                 Stream_Element (Shift_Right (H, 8 * K) and 255);
            end loop;
         end if;
         Images.Write_File_Atomically (Repaired, Data);
      end;
      Solution := Radiosity.Files.Load (W, Repaired);
   end Load;

   function Clean (Name : String) return Boolean is
     (Name = "M_DART.RADIOSITY.FILES.FORMAT_ERROR");
   procedure Run is new Fuzz_Support.Run (Load, Clean);
begin
   Run;
end Fuzz_Radiosity;
