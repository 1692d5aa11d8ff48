with Ada.Directories;
with Ada.Exceptions;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with AUnit.Test_Cases;      use AUnit.Test_Cases;
with GNAT.OS_Lib;
with M_Dart.Scene_Files;
with M_Dart.Scenes;
with M_Dart.StdTypes;       use M_Dart.StdTypes;
with Test_Support;          use Test_Support;
with Tool_Runs;             use Tool_Runs;

package body Mdart_Cluster_Tests is

   use AUnit.Test_Cases.Registration;
   use type GNAT.OS_Lib.String_Access;

   type String_List is array (Positive range <>) of Unbounded_String;

   type Animation_Case is new Test_Case with null record;
   overriding procedure Register_Tests (T : in out Animation_Case);
   overriding function Name (T : Animation_Case) return AUnit.Message_String
   is (AUnit.Format ("Animation: clock, frame and render --frames"));

   type Animation_Access is access all Animation_Case;

   type Partial_Case is new Test_Case with null record;
   type Partial_Access is access all Partial_Case;
   overriding procedure Register_Tests (T : in out Partial_Case);
   overriding function Name (T : Partial_Case) return AUnit.Message_String is
     (AUnit.Format ("Partial renders: render --tile/--region, merge,"
                    & " submit"));

   subtype Run_Result is Tool_Runs.Run_Result;

   function File (Name : String) return String is
     (Scratch ("frames-" & Name));
   --  This suite's scratch files (build/test-output/frames-*).

   function Run (Arguments : String) return Run_Result is
     (Tool_Runs.Run (Arguments, File ("output.txt")));

   procedure Run_OK (Arguments : String) is
      R : constant Run_Result := Run (Arguments);
   begin
      Assert (R.Status = 0, "mdart " & Arguments & ": exit" & R.Status'Image
              & ": " & Text (R));
   end Run_OK;

   procedure Expect (Arguments : String; Status : Integer; Words : String)
   is
      R : constant Run_Result := Run (Arguments);
   begin
      Assert (R.Status = Status, "mdart " & Arguments & ": exit"
              & R.Status'Image & " instead of" & Status'Image & ": "
              & Text (R));
      Assert (Contains (R, Words), "mdart " & Arguments & " should say '"
              & Words & "': " & Text (R));
   end Expect;

   function Bytes (Path : String) return String
     renames Tool_Runs.Read_Bytes;

   procedure Assert_Same_Files (A, B, What : String) is
   begin
      Assert (Ada.Directories.Exists (A) and then Ada.Directories.Exists (B),
              What & ": " & A & " or " & B & " is missing");
      Assert (Bytes (A) = Bytes (B), What & ": " & A & " and " & B
              & " differ");
   end Assert_Same_Files;

   ---------------
   -- Animation --
   ---------------

   procedure Test_Clock_And_Frame_Names (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      use M_Dart.Scene_Files;
      W : M_Dart.Scenes.World;
      Scene : constant String :=
        "settings { samples (1 + frame)  exposure (4 * clock) }";
   begin
      Load_String (Scene, "clock.mdart", W, Time => (0.25, 7));
      Assert (W.Settings.Samples = 8, "frame 7: samples 1 + frame = 8, got"
              & W.Settings.Samples'Image);
      Assert (W.Settings.Exposure = 1.0, "clock 0.25: exposure 4 * clock"
              & " = 1, got" & W.Settings.Exposure'Image);
      Load_String (Scene, "clock.mdart", W);
      Assert (W.Settings.Samples = 1 and then W.Settings.Exposure = 0.0,
              "a still is read at clock 0, frame 0");
      for Name of String_List'[To_Unbounded_String ("clock"),
                   To_Unbounded_String ("frame")]
      loop
         begin
            Load_String ("let " & To_String (Name) & " = 2", "bad.mdart", W);
            Assert (False, "let " & To_String (Name) & " should fail");
         exception
            when E : Scene_Error =>
               Assert (Contains (Ada.Exceptions.Exception_Message (E),
                                 "bad.mdart:1:5: error: '" & To_String (Name)
                                 & "' is a reserved word"),
                       "the message: "
                       & Ada.Exceptions.Exception_Message (E));
         end;
      end loop;
   end Test_Clock_And_Frame_Names;

   Moving_Scene : constant String :=
     "settings { integrator raycast  resolution 24 16  samples 4"
     & "  background (0.2, 0.3, 0.5) }" & ASCII.LF
     & "sphere { center (-1.5 + 3 * clock, 0.1 * frame, 0)  radius 0.7 }"
     & ASCII.LF
     & "light directional { direction (0.2, -0.3, -1)  intensity 2 }"
     & ASCII.LF;
   --  A sphere that moves right with the clock and up with the frame.

   procedure Test_Frames (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene : constant String := File ("moving.mdart");
   begin
      Write_Text (Scene, Moving_Scene);
      for K in 0 .. 4 loop
         if Ada.Directories.Exists (File ("anim_0" & Character'Val (48 + K)
                                          & ".pfm"))
         then
            Ada.Directories.Delete_File
              (File ("anim_0" & Character'Val (48 + K) & ".pfm"));
         end if;
      end loop;
      Run_OK ("render " & Scene & " -q --frames 0..4 -o "
              & File ("anim_%02d.pfm"));
      --  Frame k of 0..4 is clock k/4; --clock gives frame 0, so the
      --  scene's use of `frame` is 0 there: compare frame 0 (clock 0,
      --  frame 0) whole, and the others through a scene without `frame`.
      Run_OK ("render " & Scene & " -q --clock 0 -o " & File ("clock0.pfm"));
      Assert_Same_Files (File ("anim_00.pfm"), File ("clock0.pfm"),
                         "frame 0 = --clock 0");
      Assert (Bytes (File ("anim_00.pfm")) /= Bytes (File ("anim_04.pfm")),
              "the clock moves the sphere: frames 0 and 4 differ");
      declare
         Still : constant String := File ("moving_clock.mdart");
      begin
         Write_Text (Still, Ada.Strings.Fixed.Replace_Slice
                       (Moving_Scene,
                        Ada.Strings.Fixed.Index (Moving_Scene, "0.1 * frame"),
                        Ada.Strings.Fixed.Index (Moving_Scene, "0.1 * frame")
                        + 10, "0"));
         Run_OK ("render " & Still & " -q --frames 0..4 -o "
                 & File ("still_%d.pfm"));
         Run_OK ("render " & Still & " -q --clock 1/4 -o "
                 & File ("clock_q.pfm"));
         Assert_Same_Files (File ("still_1.pfm"), File ("clock_q.pfm"),
                            "frame 1 of 0..4 = --clock 1/4");
         Run_OK ("render " & Still & " -q --clock 0.75 -o "
                 & File ("clock_3q.pfm"));
         Assert_Same_Files (File ("still_3.pfm"), File ("clock_3q.pfm"),
                            "frame 3 of 0..4 = --clock 0.75");
         Assert (Bytes (File ("still_1.pfm")) /= Bytes (File ("still_3.pfm")),
                 "frames 1 and 3 differ");
      end;
      --  `frame` is the frame's number: --frames 3..3 is clock 0, frame
      --  3, not frame 0.
      Run_OK ("render " & Scene & " -q --frames 3..3 -o "
              & File ("only3.pfm"));
      Assert (Bytes (File ("only3.pfm")) /= Bytes (File ("anim_00.pfm")),
              "frame 3 at clock 0 differs from frame 0 at clock 0");
      --  --frame K of A..B: that frame alone, with its clock.
      Run_OK ("render " & Scene & " -q --frames 0..4 --frame 2 -o "
              & File ("pick_%d.pfm"));
      Assert_Same_Files (File ("anim_02.pfm"), File ("pick_2.pfm"),
                         "--frame 2 of 0..4");
      Expect ("render " & Scene & " --frames 0..4 -o " & File ("x.png"), 2,
              "%0Nd");
      Expect ("render " & Scene & " --frames 0..4", 2, "%0Nd");
      Expect ("render " & Scene & " --frames 4..2 -o "
              & File ("x_%d.png"), 2, "A..B");
      Expect ("render " & Scene & " --frames 0..2 --clock 0.5 -o "
              & File ("x_%d.png"), 2, "not both");
      Expect ("render " & Scene & " --clock 1.5", 2, "between 0 and 1");
      Expect ("render " & Scene & " --frames 0..2 --frame 5 -o "
              & File ("x_%d.png"), 2, "not in --frames");
      Expect ("render --frames 0..2", 2, "need a scene file");
   end Test_Frames;

   overriding procedure Register_Tests (T : in out Animation_Case) is
   begin
      Register_Routine (T, Test_Clock_And_Frame_Names'Access,
                        "clock and frame in expressions, reserved");
      Register_Routine (T, Test_Frames'Access,
                        "frame k of n = --clock k/(n-1), byte for byte");
   end Register_Tests;

   ---------------------
   -- Partial renders --
   ---------------------

   Partial_Scene : constant String :=
     "settings { resolution 30 21  samples 4  sampler sobol"
     & "  filter mitchell 2  background (0.2, 0.3, 0.5)  tone_map reinhard"
     & "  exposure 0.5 }" & ASCII.LF
     & "plane { normal (0, 1, 0)  distance -1"
     & "  material matte { color (0.25, 0.5, 0.75) } }" & ASCII.LF
     & "sphere { center (0.5, 0, 0)  radius 0.8 }" & ASCII.LF
     & "light directional { direction (0.2, -0.3, -1)  intensity 2 }"
     & ASCII.LF
     & "light point { position (-2, 3, 3)  intensity 20 }" & ASCII.LF;

   procedure Test_Tiles_And_Regions (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene : constant String := File ("partial.mdart");
   begin
      Write_Text (Scene, Partial_Scene);
      for Integrator of String_List'[To_Unbounded_String ("raycast"),
                         To_Unbounded_String ("path")]
      loop
         declare
            I : constant String := To_String (Integrator);
            Common : constant String :=
              "render " & Scene & " -q --integrator " & I;
            Tiles : Unbounded_String;
         begin
            Run_OK (Common & " -o " & File (I & "_whole.pfm"));
            Run_OK (Common & " -o " & File (I & "_whole.png"));
            for K in reverse 0 .. 3 loop
               Run_OK (Common & " --threads 1 --tile" & K'Image & "/4 -o "
                       & File (I & "_t" & Character'Val (48 + K)
                               & ".mdpart"));
               Append (Tiles, " " & File (I & "_t" & Character'Val (48 + K)
                                          & ".mdpart"));
            end loop;
            Run_OK ("merge -o " & File (I & "_merged.pfm") & To_String (Tiles));
            Run_OK ("merge -o " & File (I & "_merged.png") & To_String (Tiles));
            Assert_Same_Files (File (I & "_whole.pfm"),
                               File (I & "_merged.pfm"),
                               I & ": tiles 0..3/4 merged, PFM");
            Assert_Same_Files (File (I & "_whole.png"),
                               File (I & "_merged.png"),
                               I & ": tiles 0..3/4 merged, PNG (tone map"
                               & " and exposure of the scene)");
            --  Irregular regions (and the default part name).
            Run_OK (Common & " --region 0,0,11,21 -o " & File (I & "_a.x"));
            Run_OK (Common & " --region 11,0,30,5 -o " & File (I & "_b.x"));
            Run_OK (Common & " --region 11,5,30,21 -o " & File (I & "_c.x"));
            Run_OK ("merge -o " & File (I & "_blocks.pfm") & " "
                    & File (I & "_c.x") & " " & File (I & "_a.x") & " "
                    & File (I & "_b.x"));
            Assert_Same_Files (File (I & "_whole.pfm"),
                               File (I & "_blocks.pfm"),
                               I & ": three irregular regions merged, PFM");
         end;
      end loop;

      --  Refusals: another scene, a missing tile, an overlap.
      Write_Text (File ("other.mdart"),
                  Ada.Strings.Fixed.Replace_Slice
                    (Partial_Scene,
                     Ada.Strings.Fixed.Index (Partial_Scene, "radius 0.8"),
                     Ada.Strings.Fixed.Index (Partial_Scene, "radius 0.8")
                     + 9, "radius 0.7"));
      Run_OK ("render " & File ("other.mdart") & " -q --integrator raycast"
              & " --tile 1/4 -o " & File ("other_t1.mdpart"));
      Expect ("merge -o " & File ("bad.pfm") & " " & File ("raycast_t0.mdpart")
              & " " & File ("other_t1.mdpart") & " "
              & File ("raycast_t2.mdpart") & " "
              & File ("raycast_t3.mdpart"), 1, "another scene");
      Run_OK ("render " & Scene & " -q --integrator raycast --spp 9"
              & " --tile 1/4 -o " & File ("spp_t1.mdpart"));
      Expect ("merge -o " & File ("bad.pfm") & " " & File ("raycast_t0.mdpart")
              & " " & File ("spp_t1.mdpart") & " "
              & File ("raycast_t2.mdpart") & " "
              & File ("raycast_t3.mdpart"), 1, "samples per pixel 9");
      Expect ("merge -o " & File ("bad.pfm") & " " & File ("raycast_t0.mdpart")
              & " " & File ("raycast_t1.mdpart") & " "
              & File ("raycast_t3.mdpart"), 1,
              "(X0,Y0,X1,Y1; X1 and Y1 exclusive) of the 30x21 picture:"
              & " missing tile 2/4");
      Expect ("merge -o " & File ("bad.pfm") & " " & File ("raycast_t0.mdpart")
              & " " & File ("raycast_t1.mdpart") & " "
              & File ("raycast_t2.mdpart") & " "
              & File ("raycast_t3.mdpart") & " " & File ("raycast_a.x"), 1,
              "raycast_a.x: error: overlaps");
      Assert (not Ada.Directories.Exists (File ("bad.pfm")),
              "a refused merge writes nothing");
      --  Bad use: exit 2.
      Expect ("render " & Scene & " --tile 4/4", 2, "0 <= K < N");
      Expect ("render " & Scene & " --tile 0/22", 2, "more tiles than");
      Expect ("render " & Scene & " --region 0,0,31,5", 2,
              "not inside the picture");
      Expect ("render " & Scene & " --region 5,0,5,5", 2, "X1 > X0");
      Expect ("render " & Scene & " --tile 0/2 --time-limit 1", 2,
              "no --time-limit");
      Expect ("render " & Scene & " --tile 0/2 --region 0,0,1,1", 2,
              "not both");
      Expect ("merge " & File ("raycast_t0.mdpart"), 2, "-o PICTURE");
      Expect ("merge -o " & File ("bad.pfm"), 2, "no parts");
   end Test_Tiles_And_Regions;

   procedure Test_Frames_And_Tiles (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene : constant String := File ("moving.mdart");
   begin
      Write_Text (Scene, Moving_Scene);
      Run_OK ("render " & Scene & " -q --frames 0..4 --frame 3 -o "
              & File ("ft_%d.pfm"));
      for K in 0 .. 1 loop
         Run_OK ("render " & Scene & " -q --frames 0..4 --frame 3 --tile"
                 & K'Image & "/2 -o " & File ("ft_%d_" & Character'Val (48 + K)
                                              & ".mdpart"));
      end loop;
      Run_OK ("merge -o " & File ("ft_merged.pfm") & " "
              & File ("ft_3_0.mdpart") & " " & File ("ft_3_1.mdpart"));
      Assert_Same_Files (File ("ft_3.pfm"), File ("ft_merged.pfm"),
                         "frame 3 of 0..4 in 2 tiles");
      --  Tiles of two frames do not merge.
      Run_OK ("render " & Scene & " -q --frames 0..4 --frame 2 --tile 1/2 -o "
              & File ("ft_%d_1.mdpart"));
      Expect ("merge -o " & File ("bad.pfm") & " " & File ("ft_3_0.mdpart")
              & " " & File ("ft_2_1.mdpart"), 1, "frame 2 instead of 3");
   end Test_Frames_And_Tiles;

   procedure Test_Submit (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene : constant String := File ("partial.mdart");
      Dir   : constant String := File ("job");
      Fake  : constant String :=
        Ada.Directories.Full_Name (File ("bin"));
      Old_Path : GNAT.OS_Lib.String_Access := GNAT.OS_Lib.Getenv ("PATH");
      R : Run_Result;
   begin
      Write_Text (Scene, Partial_Scene);
      R := Run ("submit " & Scene & " --engine slurm --tasks 4 --dry-run"
                & " --dir " & Dir & " --partition debug --time 00:10:00"
                & " --spp 8 -o " & File ("cluster.png"));
      Assert (R.Status = 0, "submit --dry-run: " & Text (R));
      declare
         Render_Script : constant String := Bytes (Dir & "/render.sbatch");
         Merge_Script  : constant String := Bytes (Dir & "/merge.sbatch");
      begin
         for Part of String_List'[To_Unbounded_String ("#SBATCH --array=0-3"),
                      To_Unbounded_String ("#SBATCH --partition=debug"),
                      To_Unbounded_String ("#SBATCH --time=00:10:00"),
                      To_Unbounded_String ("--tile ""$ID/$TILES"""),
                      To_Unbounded_String ("TILES=4"),
                      To_Unbounded_String ("RENDER_OPTIONS=('--spp' '8')"),
                      To_Unbounded_String ("ID=$SLURM_ARRAY_TASK_ID")]
         loop
            Assert (Contains (Render_Script, To_String (Part)),
                    "render.sbatch should hold " & To_String (Part) & ": "
                    & Render_Script);
         end loop;
         Assert (Contains (Merge_Script, """$MDART"" merge -o ""$OUT""")
                 and then Contains (Merge_Script, "afterok"),
                 "merge.sbatch merges the tiles: " & Merge_Script);
      end;
      Expect ("submit " & Scene & " --tasks 4", 2, "--engine slurm");
      Expect ("submit " & Scene & " --engine slurm", 2, "--tasks N");
      Expect ("submit " & Scene & " --engine slurm --tasks 2 --frames 0..3"
              & " --dry-run --dir " & Dir, 2, "%0Nd");
      Expect ("submit " & File ("absent.mdart") & " --engine slurm --tasks 2",
              1, "not found");

      --  A stand-in sbatch that records its arguments and prints a job id;
      --  then one that fails like sbatch without a controller.
      Ada.Directories.Create_Path (Fake);
      Write_Text (Fake & "/sbatch",
                  "#!/bin/sh" & ASCII.LF
                  & "echo ""$@"" >> " & Fake & "/calls.txt" & ASCII.LF
                  & "if [ -e " & Fake & "/fail ]; then echo 'sbatch: error:"
                  & " Batch job submission failed: Invalid partition' >&2;"
                  & " exit 1; fi" & ASCII.LF
                  & "n=$(wc -l < " & Fake & "/calls.txt)" & ASCII.LF
                  & "echo $((4000 + n))" & ASCII.LF);
      begin
         GNAT.OS_Lib.Set_Executable (Fake & "/sbatch");
         if Ada.Directories.Exists (Fake & "/calls.txt") then
            Ada.Directories.Delete_File (Fake & "/calls.txt");
         end if;
         if Ada.Directories.Exists (Fake & "/fail") then
            Ada.Directories.Delete_File (Fake & "/fail");
         end if;
         GNAT.OS_Lib.Setenv ("PATH", Fake & ":" & Old_Path.all);
         R := Run ("submit " & Scene & " --engine slurm --tasks 3 --dir " & Dir
                   & " -o " & File ("cluster.png"));
         Write_Text (Fake & "/fail", "");
         declare
            Failed : constant Run_Result :=
              Run ("submit " & Scene & " --engine slurm --tasks 3 --dir "
                   & Dir);
         begin
            GNAT.OS_Lib.Setenv ("PATH", Old_Path.all);
            GNAT.OS_Lib.Free (Old_Path);
            Assert (R.Status = 0, "submit through sbatch: " & Text (R));
            Assert (Contains (R, "render job 4001 (3 tasks)")
                    and then Contains (R, "merge job 4002 (after render job"
                                       & " 4001)"),
                    "submit prints the job ids: " & Text (R));
            declare
               Calls : constant String := Bytes (Fake & "/calls.txt");
            begin
               Assert (Contains (Calls, "--parsable " & Ada.Directories
                                   .Full_Name (Dir) & "/render.sbatch")
                       and then Contains (Calls, "--parsable"
                                          & " --dependency=afterok:4001 "
                                          & Ada.Directories.Full_Name (Dir)
                                          & "/merge.sbatch"),
                       "sbatch calls: " & Calls);
            end;
            Assert (Failed.Status = 1
                    and then Contains (Failed, "sbatch failed")
                    and then Contains (Failed, "Invalid partition"),
                    "a failing sbatch: exit 1 with its message: "
                    & Text (Failed));
         end;
      exception
         when others =>
            if Old_Path /= null then
               GNAT.OS_Lib.Setenv ("PATH", Old_Path.all);
               GNAT.OS_Lib.Free (Old_Path);
            end if;
            raise;
      end;
   end Test_Submit;

   function Run_Words (Program : String; Words : String_List)
     return Run_Result
   is
      Args : GNAT.OS_Lib.Argument_List (Words'Range);
   begin
      for I in Words'Range loop
         Args (I) := new String'(To_String (Words (I)));
      end loop;
      return R : constant Run_Result :=
        Run_Program (Program, Args, File ("output.txt"))
      do
         for A of Args loop
            GNAT.OS_Lib.Free (A);
         end loop;
      end return;
   end Run_Words;
   --  Program run with the words Words, spaces and all.

   procedure Test_Submit_Forwards (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      function "+" (S : String) return Unbounded_String
        renames To_Unbounded_String;
      Folder   : constant String := File ("sub dir");
      Scene    : constant String := Folder & "/my scene.mdart";
      Solution : constant String := Folder & "/it's.rad";
      Dir      : constant String := File ("fwd-job");
      Options  : constant String_List :=
        [+"--load-radiosity", +Solution, +"--spp", +"2", +"--tone-map",
         +"aces", +"--exposure", +"-0.5", +"--tile-split", +"rows"];
      --  Each changes the picture but --load-radiosity (the tasks would
      --  solve alike) and --tile-split (the bands, not the pixels).
      R : Run_Result;
   begin
      Ada.Directories.Create_Path (Folder);
      Write_Text (Scene,
                  "settings { resolution 16 12  samples 1"
                  & "  integrator radiosity"
                  & "  radiosity { patch_size 0.5  gather 2 } }" & ASCII.LF
                  & "camera perspective { position (0, 0.5, 4)"
                  & "  look_at (0, 0, 0) }" & ASCII.LF
                  & "rectangle { corner (-1, -1, -1)  edge1 (0, 0, 2)"
                  & "  edge2 (2, 0, 0)  material matte { color 0.7 } }"
                  & ASCII.LF
                  & "rectangle { corner (-0.5, 1, -0.5)  edge1 (1, 0, 0)"
                  & "  edge2 (0, 0, 1)  material emissive"
                  & " { color (4, 4, 4) } }" & ASCII.LF);
      R := Run_Words (Tool_Path, [+"render", +Scene, +"-q", +"-o",
                                  +File ("fwd-plain.png"),
                                  +"--save-radiosity", +Solution]);
      Assert (R.Status = 0, "the solve: " & Text (R));
      R := Run_Words (Tool_Path, [+"render", +Scene, +"-q", +"-o",
                                  +File ("fwd-local.png")] & Options);
      Assert (R.Status = 0, "the local render: " & Text (R));
      R := Run_Words (Tool_Path, [+"submit", +Scene, +"--engine", +"slurm",
                                  +"--tasks", +"3", +"--dry-run", +"--dir",
                                  +Dir, +"-o", +File ("fwd.png")] & Options);
      Assert (R.Status = 0, "submit with render options: " & Text (R));
      declare
         Script : constant String := Bytes (Dir & "/render.sbatch");
      begin
         Assert (Contains (Script, "RENDER_OPTIONS=('--load-radiosity' '"
                           & File ("sub dir/it'\''s.rad") & "' '--spp' '2'"
                           & " '--tone-map' 'aces' '--exposure' '-0.5'"
                           & " '--tile-split' 'rows')"),
                 "every render option, in order, one quoted word each"
                 & " (the space and the quote kept): " & Script);
      end;
      --  The scripts run as Slurm would run them, task after task here.
      R := Run_Words ("/bin/bash",
                      [+"-c", +("for k in 0 1 2; do SLURM_ARRAY_TASK_ID=$k"
                       & " bash " & Dir & "/render.sbatch || echo failed;"
                       & " done; bash " & Dir & "/merge.sbatch")]);
      Assert (R.Status = 0 and then not Contains (R, "failed"),
              "the tasks and the merge: " & Text (R));
      Assert_Same_Files (File ("fwd-local.png"), File ("fwd.png"),
                         "the tasks rendered with the options given");
      Assert (Bytes (File ("fwd-plain.png")) /= Bytes (File ("fwd.png")),
              "the options change the picture (so they were passed on)");
      --  What submit cannot pass on, and what render refuses.
      Expect ("submit " & File ("partial.mdart") & " --engine slurm"
              & " --tasks 2 --dry-run --dir " & Dir & " --aov albedo", 2,
              "takes no --aov");
      Expect ("submit " & File ("partial.mdart") & " --engine slurm"
              & " --tasks 2 --dry-run --dir " & Dir & " --threads 2", 2,
              "--cpus-per-task");
      Expect ("submit " & File ("partial.mdart") & " --engine slurm"
              & " --tasks 2 --dry-run --dir " & Dir & " --spq 2", 2,
              "Unrecognized argument --spq");
   end Test_Submit_Forwards;

   ------------------
   -- Input digest --
   ------------------

   type Digest_Case is new Test_Case with null record;
   type Digest_Access is access all Digest_Case;
   overriding procedure Register_Tests (T : in out Digest_Case);
   overriding function Name (T : Digest_Case) return AUnit.Message_String is
     (AUnit.Format ("Input digest: included files, meshes, MTL, textures"));

   LF : constant Character := ASCII.LF;

   Include_Text : constant String :=
     "settings { resolution 16 12  samples 1 }" & LF
     & "camera perspective { position (0, 0.5, 4)  look_at (0, 0, 0) }" & LF;
   Texture_Text : constant String :=
     "P3" & LF & "2 2" & LF & "255" & LF
     & "255 0 0  0 255 0" & LF & "0 0 255  255 255 255" & LF;
   Changed_Texture : constant String :=
     Ada.Strings.Fixed.Replace_Slice (Texture_Text, 14, 14, "4");
   --  The first texel's 255 becomes 254.
   Mesh_Text    : constant String :=
     "mtllib frames-dig.mtl" & LF & "v -1 -0.5 0" & LF & "v 1 -0.5 0" & LF
     & "v 0 1 0" & LF & "usemtl m" & LF & "f 1 2 3" & LF;
   Library_Text : constant String := "newmtl m" & LF & "Kd 0.8 0.2 0.2" & LF;

   procedure Write_Inputs is
   begin
      Write_Text (File ("dig-inc.mdart"), Include_Text);
      Write_Text (File ("dig-tex.ppm"), Texture_Text);
      Write_Text (File ("dig-mesh.obj"), Mesh_Text);
      Write_Text (File ("dig.mtl"), Library_Text);
   end Write_Inputs;
   --  The files the scenes below read (beside them).

   procedure Test_Merge_Refuses_Changed_Inputs (T : in out Test_Case'Class)
   is
      pragma Unreferenced (T);
      Scene  : constant String := File ("dig.mdart");
      Common : constant String := "render " & Scene & " -q --tile 1/2 -o ";
      type Change is record
         Name, Text : Unbounded_String;
      end record;
      function "+" (S : String) return Unbounded_String
        renames To_Unbounded_String;
      Changes : constant array (1 .. 4) of Change :=
        [(+"dig-inc.mdart", +(Include_Text & "// changed" & LF)),
         (+"dig-mesh.obj", +(Mesh_Text & "# changed" & LF)),
         (+"dig.mtl", +(Library_Text & "# changed" & LF)),
         (+"dig-tex.ppm", +Changed_Texture)];
      --  Bytes changed, none of the scene file's.
   begin
      Write_Inputs;
      Write_Text (Scene,
                  "include ""frames-dig-inc.mdart""" & LF
                  & "material tiled matte { color image"
                  & " { file ""frames-dig-tex.ppm"" } }" & LF
                  & "plane { normal (0, 1, 0)  distance -1  material tiled }"
                  & LF & "mesh { file ""frames-dig-mesh.obj"" }" & LF
                  & "light point { position (-2, 3, 3)  intensity 20 }"
                  & LF);
      Run_OK ("render " & Scene & " -q --tile 0/2 -o "
              & File ("dig0.mdpart"));
      Run_OK (Common & File ("dig1.mdpart"));
      Run_OK ("merge -o " & File ("dig.pfm") & " " & File ("dig0.mdpart")
              & " " & File ("dig1.mdpart"));
      for C of Changes loop
         Write_Text (File (To_String (C.Name)), To_String (C.Text));
         Run_OK (Common & File ("dig1x.mdpart"));
         Expect ("merge -o " & File ("digx.pfm") & " " & File ("dig0.mdpart")
                 & " " & File ("dig1x.mdpart"), 1, "another scene");
         Write_Inputs;
      end loop;
      Run_OK (Common & File ("dig1x.mdpart"));
      Run_OK ("merge -o " & File ("digx.pfm") & " " & File ("dig0.mdpart")
              & " " & File ("dig1x.mdpart"));
      Assert_Same_Files (File ("dig.pfm"), File ("digx.pfm"),
                         "the inputs restored, the parts merge again");
   end Test_Merge_Refuses_Changed_Inputs;

   procedure Test_Resume_Refuses_Changed_Texture
     (T : in out Test_Case'Class)
   is
      pragma Unreferenced (T);
      Scene       : constant String := File ("dig-live.mdart");
      Out_Picture : constant String := File ("dig-live.png");
      Command     : constant String :=
        Tool_Path & " render " & Scene & " -o " & Out_Picture
        & " --resolution 64x48 --spp 16 --passes 5000 --checkpoint 100 -q";
      Script      : constant String :=
        "set -m; rm -f " & Out_Picture & ".mdstate" & LF
        & Command & " & p=$!; sleep 0.5; kill -INT $p; wait $p;"
        & " echo interrupted=$?" & LF
        & "test -f " & Out_Picture & ".mdstate && echo state=kept" & LF
        & "printf 'P3\n2 2\n255\n9 9 9 9 9 9 9 9 9 9 9 9\n' > "
        & File ("dig-tex.ppm") & LF
        & Command & " --resume; echo resumed=$?" & LF
        & "rm -f " & Out_Picture & ".mdstate" & LF;
      Args : GNAT.OS_Lib.Argument_List :=
        [new String'("-c"), new String'(Script)];
      R : Run_Result;
   begin
      Write_Inputs;
      Write_Text (Scene,
                  "include ""frames-dig-inc.mdart""" & LF
                  & "plane { normal (0, 1, 0)  distance -1  material matte"
                  & " { color image { file ""frames-dig-tex.ppm"" } } }" & LF
                  & "sphere { radius 0.5 }" & LF
                  & "light point { position (-2, 3, 3)  intensity 20 }"
                  & LF);
      R := Run_Program ("/bin/bash", Args, File ("dig-live.txt"));
      for A of Args loop
         GNAT.OS_Lib.Free (A);
      end loop;
      Write_Inputs;
      Assert (Contains (R, "interrupted=130")
              and then Contains (R, "state=kept"),
              "the interrupted render keeps its state: " & Text (R));
      Assert (Contains (R, "resumed=1") and then Contains (R, "another"),
              "--resume after the texture changed is refused: " & Text (R));
   end Test_Resume_Refuses_Changed_Texture;

   procedure Test_Radiosity_Refuses_Changed_Texture
     (T : in out Test_Case'Class)
   is
      pragma Unreferenced (T);
      Scene    : constant String := File ("dig-rad.mdart");
      Solution : constant String := File ("dig-rad.rad");
      Common   : constant String :=
        "render " & Scene & " -q -o " & File ("dig-rad.pfm") & " ";
      function View (X : String) return String is
        ("settings { resolution 16 12  samples 1  integrator radiosity"
         & "  radiosity { patch_size 0.5  gather 2 } }" & LF
         & "camera perspective { position (" & X & ", 0.5, 4)"
         & "  look_at (0, 0, 0) }" & LF);
      --  The settings and a camera at X.
   begin
      Write_Inputs;
      Write_Text (File ("dig-radinc.mdart"), View ("0"));
      Write_Text (Scene,
                  "include ""frames-dig-radinc.mdart""" & LF
                  & "rectangle { corner (-1, -1, -1)  edge1 (0, 0, 2)"
                  & "  edge2 (2, 0, 0)  material matte { color image"
                  & " { file ""frames-dig-tex.ppm"" } } }" & LF
                  & "rectangle { corner (-0.5, 1, -0.5)  edge1 (1, 0, 0)"
                  & "  edge2 (0, 0, 1)  material emissive"
                  & " { color (4, 4, 4) } }" & LF);
      Run_OK (Common & "--save-radiosity " & Solution);
      Run_OK (Common & "--load-radiosity " & Solution);
      --  Another view (the camera is in the include): the same solution.
      Write_Text (File ("dig-radinc.mdart"), View ("1"));
      Run_OK (Common & "--load-radiosity " & Solution);
      Write_Text (File ("dig-tex.ppm"), Changed_Texture);
      Expect (Common & "--load-radiosity " & Solution, 1, "different scene");
      Write_Inputs;
   end Test_Radiosity_Refuses_Changed_Texture;

   overriding procedure Register_Tests (T : in out Digest_Case) is
   begin
      Register_Routine (T, Test_Merge_Refuses_Changed_Inputs'Access,
                        "merge refuses a part made after an include, a"
                        & " mesh, its MTL or a texture changed");
      Register_Routine (T, Test_Resume_Refuses_Changed_Texture'Access,
                        "--resume refuses a state made before a texture"
                        & " changed");
      Register_Routine (T, Test_Radiosity_Refuses_Changed_Texture'Access,
                        "--load-radiosity: another view accepted, a"
                        & " changed texture refused");
   end Register_Tests;

   overriding procedure Register_Tests (T : in out Partial_Case) is
   begin
      Register_Routine (T, Test_Tiles_And_Regions'Access,
                        "tiles and regions merged = the whole render;"
                        & " refusals");
      Register_Routine (T, Test_Frames_And_Tiles'Access,
                        "--frames with --tile");
      Register_Routine (T, Test_Submit'Access,
                        "submit: the scripts, sbatch's ids and failure");
      Register_Routine (T, Test_Submit_Forwards'Access,
                        "submit passes every render option on, quoted");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Animation_Access'(new Animation_Case));
      Result.Add_Test (Partial_Access'(new Partial_Case));
      Result.Add_Test (Digest_Access'(new Digest_Case));
      return Result;
   end Suite;

end Mdart_Cluster_Tests;
