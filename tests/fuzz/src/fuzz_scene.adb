with Fuzz_Support;
with M_Dart.Scene_Files;
with M_Dart.Scenes;

--  AFL++ harness: a scene file (with what it includes and loads).
procedure Fuzz_Scene is
   procedure Load (Path : String) is
      W : M_Dart.Scenes.World;
   begin
      M_Dart.Scene_Files.Load (Path, W);
   end Load;
   function Clean (Name : String) return Boolean is
     (Name = "M_DART.SCENE_FILES.SCENE_ERROR");
   procedure Run is new Fuzz_Support.Run (Load, Clean);
begin
   Run;
end Fuzz_Scene;
