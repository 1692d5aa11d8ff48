with Ada.Directories;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with Ada.Text_IO;
with AUnit.Test_Cases;      use AUnit.Test_Cases;
with GNATCOLL.JSON;         use GNATCOLL.JSON;
with Test_Support;          use Test_Support;
with Tool_Runs;             use Tool_Runs;

package body Mdart_Statistics_Tests is

   use AUnit.Test_Cases.Registration;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("mdart render statistics"));

   function Read_Text (Path : String) return String
     renames Tool_Runs.Read_Lines;

   function Render (Scene, Stats : String; Quiet : Boolean := True)
     return String
   is
      Log : constant String := Scratch ("stats-output.txt");
      R   : constant Run_Result :=
        Run ("render " & Scene & (if Quiet then " --quiet" else "")
             & " -o " & Scratch ("stats.ppm") & " --stats " & Stats, Log);
   begin
      Assert (R.Status = 0, "mdart render " & Scene & " exits"
              & R.Status'Image & ": " & Text (R));
      return Text (R);
   end Render;
   --  Run `mdart render Scene --stats Stats`; what it printed.

   function Mesh_File (Path : String; Side : Positive) return Natural is
      --  An ASCII PLY grid of Side x Side quads (2 Side² triangles) in
      --  z = 0, over [-1, 1]²; the number of triangles.
      File : Ada.Text_IO.File_Type;
      use Ada.Text_IO;

      function Img (X : Float) return String is
        (Ada.Strings.Fixed.Trim (X'Image, Ada.Strings.Left));
      function Img (N : Natural) return String is
        (Ada.Strings.Fixed.Trim (N'Image, Ada.Strings.Left));
   begin
      Create (File, Out_File, Path);
      Put_Line (File, "ply");
      Put_Line (File, "format ascii 1.0");
      Put_Line (File, "element vertex " & Img ((Side + 1) ** 2));
      Put_Line (File, "property float x");
      Put_Line (File, "property float y");
      Put_Line (File, "property float z");
      Put_Line (File, "element face " & Img (2 * Side ** 2));
      Put_Line (File, "property list uchar int vertex_indices");
      Put_Line (File, "end_header");
      for J in 0 .. Side loop
         for I in 0 .. Side loop
            Put_Line (File, Img (2.0 * Float (I) / Float (Side) - 1.0) & " "
                      & Img (2.0 * Float (J) / Float (Side) - 1.0) & " 0");
         end loop;
      end loop;
      for J in 0 .. Side - 1 loop
         for I in 0 .. Side - 1 loop
            declare
               A : constant Natural := J * (Side + 1) + I;
               B : constant Natural := A + 1;
               C : constant Natural := A + Side + 1;
               D : constant Natural := C + 1;
            begin
               Put_Line (File, "3 " & Img (A) & " " & Img (B) & " "
                         & Img (D));
               Put_Line (File, "3 " & Img (A) & " " & Img (D) & " "
                         & Img (C));
            end;
         end loop;
      end loop;
      Close (File);
      return 2 * Side ** 2;
   end Mesh_File;

   Time_Keys : constant array (1 .. 7) of Unbounded_String :=
     [To_Unbounded_String ("parse_seconds"),
      To_Unbounded_String ("load_seconds"),
      To_Unbounded_String ("build_seconds"),
      To_Unbounded_String ("mesh_build_seconds"),
      To_Unbounded_String ("render_seconds"),
      To_Unbounded_String ("write_seconds"),
      To_Unbounded_String ("total_seconds")];

   function Seconds (Stats : JSON_Value; Key : String) return Long_Float is
   begin
      Assert (Stats.Has_Field (Key), "the statistics have no " & Key & ": "
              & Write (Stats));
      Assert (Get (Stats, Key).Kind = JSON_Float_Type,
              Key & " is not a number: " & Write (Stats));
      return Get_Long_Float (Stats, Key);
   end Seconds;

   procedure Check_Times (Stats : JSON_Value; What : String) is
      --  Every time is there and not negative, and the parts are within
      --  the total.
      Sum : Long_Float := 0.0;
   begin
      for Key of Time_Keys loop
         Assert (Seconds (Stats, To_String (Key)) >= 0.0,
                 What & ": " & To_String (Key) & " < 0");
      end loop;
      for K in Time_Keys'Range loop
         if K not in 4 | 7 then
            --  mesh_build_seconds is part of build_seconds.
            Sum := Sum + Seconds (Stats, To_String (Time_Keys (K)));
         end if;
      end loop;
      Assert (Sum <= Seconds (Stats, "total_seconds") * 1.000_001 + 1.0E-6,
              What & ": parse + load + build + render + write exceed the"
              & " total: " & Write (Stats));
      Assert (Seconds (Stats, "mesh_build_seconds")
              <= Seconds (Stats, "build_seconds"),
              What & ": build_seconds does not hold the meshes' builds");
   end Check_Times;

   procedure Test_Mesh_Scene (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Mesh      : constant String :=
        Ada.Directories.Full_Name (Scratch ("stats-grid.ply"));
      Triangles : constant Natural := Mesh_File (Mesh, 40);
      Scene     : constant String := Scratch ("stats-mesh.mdart");
      Json_Path : constant String := Scratch ("stats-mesh.json");
      Stats     : JSON_Value;
   begin
      Write_Text
        (Scene,
         "settings { resolution 32 24  samples 1  tone_map clamp }" & ASCII.LF
         & "camera perspective { position (0, 0, 3)  look_at (0, 0, 0)"
         & "  up (0, 1, 0)  fov 40 }" & ASCII.LF
         & "light point { position (1, 2, 3)  intensity 10 }" & ASCII.LF
         & "mesh { file """ & Mesh & """ }" & ASCII.LF
         & "sphere { center (0, 0, 0.5)  radius 0.2 }" & ASCII.LF);
      declare
         Summary : constant String := Render (Scene, Json_Path, False);
      begin
         Assert (Ada.Strings.Fixed.Index (Summary, "parse ") > 0
                 and then Ada.Strings.Fixed.Index (Summary, " load ") > 0
                 and then Ada.Strings.Fixed.Index (Summary, " build ") > 0
                 and then Ada.Strings.Fixed.Index (Summary, "(meshes ") > 0
                 and then Ada.Strings.Fixed.Index (Summary, " render ") > 0,
                 "the summary gives parse, load, build (meshes) and render:"
                 & ASCII.LF & Summary);
      end;
      Stats := Read (Read_Text (Json_Path), Json_Path);
      Check_Times (Stats, "mesh scene");
      Assert (Integer'(Get (Stats, "triangles")) = Triangles,
              "the grid's triangles: " & Write (Stats));
      Assert (Seconds (Stats, "mesh_build_seconds") > 0.0,
              "a mesh was built: mesh_build_seconds > 0: " & Write (Stats));
      Assert (Seconds (Stats, "load_seconds") > 0.0,
              "a mesh file was read: load_seconds > 0: " & Write (Stats));
      Assert (Seconds (Stats, "build_seconds")
              > Seconds (Stats, "mesh_build_seconds"),
              "the top level is built too: " & Write (Stats));
   end Test_Mesh_Scene;

   procedure Test_Scene_Without_Meshes (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene     : constant String := Scratch ("stats-spheres.mdart");
      Json_Path : constant String := Scratch ("stats-spheres.json");
      Stats     : JSON_Value;
   begin
      Write_Text
        (Scene,
         "settings { resolution 16 12  samples 1 }" & ASCII.LF
         & "light point { position (1, 2, 3)  intensity 10 }" & ASCII.LF
         & "sphere { center (0, 0, 0)  radius 1 }" & ASCII.LF
         & "sphere { center (2, 0, 0)  radius 1 }" & ASCII.LF);
      declare
         Ignored : constant String := Render (Scene, Json_Path);
         pragma Unreferenced (Ignored);
      begin
         Stats := Read (Read_Text (Json_Path), Json_Path);
      end;
      Check_Times (Stats, "spheres");
      Assert (Seconds (Stats, "load_seconds") = 0.0
              and then Seconds (Stats, "mesh_build_seconds") = 0.0,
              "no mesh: no load or mesh build time: " & Write (Stats));
      Assert (Integer'(Get (Stats, "triangles")) = 0, "no triangles");
      Assert (Integer'(Get (Stats, "camera_rays")) = 16 * 12,
              "one camera ray a pixel: " & Write (Stats));
   end Test_Scene_Without_Meshes;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Mesh_Scene'Access,
                        "a mesh scene: parse, load, build and render apart");
      Register_Routine (T, Test_Scene_Without_Meshes'Access,
                        "no mesh: no load or mesh build time");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end Mdart_Statistics_Tests;
