with Ada.Directories;
with Ada.Strings.Unbounded;
with Fuzz_Support;
with M_Dart.Images;
with M_Dart.Rendering.Parts;

--  AFL++ harness: a partial render (MDPART, M_Dart.Rendering.Parts).  The
--  part is read; then, when the file other.mdpart lies beside it (the
--  fuzzing runs put tile 1/2 of the seeds there), the two are merged, so
--  the consistency, overlap and coverage checks see the mutant too.
procedure Fuzz_Part is
   package Parts renames M_Dart.Rendering.Parts;

   procedure Load (Path : String) is
      Header  : Parts.Part_Header;
      Pixels  : M_Dart.Images.Image;
      Other   : constant String :=
        Ada.Directories.Containing_Directory (Path) & "/other.mdpart";
   begin
      Parts.Read (Path, Header, Pixels);
      if Ada.Directories.Exists (Other) then
         declare
            Picture : M_Dart.Images.Image;
         begin
            Parts.Merge
              ([Ada.Strings.Unbounded.To_Unbounded_String (Path),
                Ada.Strings.Unbounded.To_Unbounded_String (Other)],
               Picture, Header);
         end;
      end if;
   end Load;

   function Clean (Name : String) return Boolean is
     (Name = "M_DART.RENDERING.PARTS.PART_ERROR");
   procedure Run is new Fuzz_Support.Run (Load, Clean);
begin
   Run;
end Fuzz_Part;
