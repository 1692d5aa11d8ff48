with Ada.Calendar;
with Ada.Directories;
with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Strings.Fixed;
with Interfaces;
with AUnit.Test_Cases;   use AUnit.Test_Cases;
with GNAT.OS_Lib;
with M_Dart.Colors;
with M_Dart.Graphics.Image_Canvases;
with M_Dart.Images;      use M_Dart.Images;
with M_Dart.Images.PFM;
with M_Dart.Images.PNG;
with M_Dart.Images.PPM;
with M_Dart.Sphere_Tracer;
with M_Dart.StdTypes;    use M_Dart.StdTypes;
with Test_Support;       use Test_Support;
with Tool_Runs;          use Tool_Runs;

package body Mdart_Cli_Tests is

   use AUnit.Test_Cases.Registration;
   use type Interfaces.Unsigned_8;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("mdart tool"));

   subtype Run_Result is Tool_Runs.Run_Result;

   function Run (Arguments : String) return Run_Result is
     (Tool_Runs.Run (Arguments, Scratch ("cli-output.txt")));

   function Lines (R : Run_Result) return Natural is
     (Ada.Strings.Fixed.Count (Text (R), [1 => ASCII.LF]));

   procedure Test_Version_And_Help (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      R : Run_Result := Run ("--version");
   begin
      Assert (R.Status = 0, "--version exits 0");
      Assert (Contains (R, "mdart 0."), "--version prints the version: "
              & Text (R));
      R := Run ("--help");
      Assert (R.Status = 0 and then Contains (R, "render"),
              "--help exits 0 and names render");
      R := Run ("render --help");
      Assert (R.Status = 0 and then Contains (R, "--resolution"),
              "render --help lists --resolution: " & Text (R));
   end Test_Version_And_Help;

   procedure Test_Bad_Use (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      procedure Expect_2 (Arguments, Words : String) is
         R : constant Run_Result := Run (Arguments);
      begin
         Assert (R.Status = 2, "'" & Arguments & "' must exit 2, got"
                 & R.Status'Image & ": " & Text (R));
         Assert (Lines (R) = 1, "'" & Arguments & "': one line expected: "
                 & Text (R));
         Assert (Contains (R, Words), "'" & Arguments & "': message should"
                 & " say '" & Words & "': " & Text (R));
      end Expect_2;
   begin
      Expect_2 ("frobnicate", "unknown command");
      Expect_2 ("render --no-such-option", "--no-such-option");
      Expect_2 ("render --resolution 0x10", "between 1 and");
      Expect_2 ("render --resolution banana", "expected WxH");
      Expect_2 ("render --spp -3", "positive");
      Expect_2 ("render --tone-map sepia", "clamp, reinhard or aces");
      declare
         R : constant Run_Result := Run ("");
      begin
         Assert (R.Status = 2, "no arguments: exit 2");
      end;
   end Test_Bad_Use;

   procedure Test_Bad_Output (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      R : Run_Result :=
        Run ("render --resolution 8x6 -o build/no/such/folder/x.png");
   begin
      Assert (R.Status = 1, "unwritable output: exit 1, got"
              & R.Status'Image & ": " & Text (R));
      Assert (Lines (R) = 1 and then Contains (R, "error"),
              "one error line: " & Text (R));
      Assert (not Ada.Directories.Exists ("build/no/such/folder/x.png"),
              "no file");
      R := Run ("render --resolution 8x6 -o " & Scratch ("x.xyz"));
      Assert (R.Status = 1 and then Contains (R, "unknown picture format"),
              "unknown extension: exit 1 with a message: " & Text (R));
      Assert (not Ada.Directories.Exists (Scratch ("x.xyz")), "no file");
   end Test_Bad_Output;

   procedure Test_Render (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path   : constant String := Scratch ("cli-render.png");
      R      : Run_Result;
      Canvas : M_Dart.Graphics.Image_Canvases.Image_Canvas;
   begin
      if Ada.Directories.Exists (Path) then
         Ada.Directories.Delete_File (Path);
      end if;
      R := Run ("render --resolution 40x30 --spp 4 --quiet -o " & Path);
      Assert (R.Status = 0, "render exits 0: " & Text (R));
      Assert (Ada.Directories.Exists (Path), "render writes the file");
      --  The tool must draw the default scene exactly as the library does.
      Canvas.Initialize (40, 30);
      M_Dart.Sphere_Tracer.Render
        (M_Dart.Sphere_Tracer.Default_Scene,
         M_Dart.Sphere_Tracer.Default_Camera (40.0 / 30.0), Canvas,
         Samples_Per_Pixel => 4, Seed => 1);
      declare
         Got  : constant Byte_Raster := M_Dart.Images.PNG.Read (Path);
         Want : constant Byte_Raster :=
           To_Raster (Canvas.Picture, M_Dart.Colors.Default_Display);
      begin
         Assert (Got.Width = 40 and then Got.Height = 30
                 and then Got.Channels = 3, "40 x 30 RGB picture");
         for Y in 0 .. 29 loop
            for X in 0 .. 39 loop
               for C in 1 .. 3 loop
                  Assert (Got.Sample (X, Y, C) = Want.Sample (X, Y, C),
                          "pixel" & X'Image & Y'Image & " differs");
               end loop;
            end loop;
         end loop;
      end;
      Assert (not Ada.Directories.Exists
                (Path & ".part" & GNAT.OS_Lib.Pid_To_Integer
                   (GNAT.OS_Lib.Current_Process_Id)'Image),
              "no temporary file left");
   end Test_Render;

   procedure Test_Check_Scene (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene : constant String := Scratch ("check.mdart");
      R     : Run_Result;
   begin
      Write_Text
        (Scene,
         "sphere { }" & ASCII.LF
         & "sphere { center (3, 0, 0) }" & ASCII.LF
         & "box { min (0, 0, 0) max (1, 2, 3) }" & ASCII.LF
         & "mesh { points [(0,0,0), (1,0,0), (0,1,0), (1,1,0)]"
         & " faces [(0,1,2), (1,3,2)] }" & ASCII.LF
         & "light point { }" & ASCII.LF
         & "light ambient { }" & ASCII.LF);
      R := Run ("check " & Scene);
      Assert (R.Status = 0, "check exits 0: " & Text (R));
      Assert (Contains (R, "objects: 4 (box 1, mesh 1, sphere 2)"),
              "objects by kind: " & Text (R));
      Assert (Contains (R, "triangles: 2"), "triangles: " & Text (R));
      Assert (Contains (R, "lights: 2 (ambient 1, point 1)"),
              "lights by kind: " & Text (R));
      --  The spheres span x from -1 to 4, the box reaches y = 2, z = 3.
      Assert (Contains (R, "bounds: (-1.000, -1.000, -1.000) .. "
                        & "(4.000, 2.000, 3.000)"),
              "bounds: " & Text (R));
   end Test_Check_Scene;

   procedure Test_Scene_Error (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene  : constant String := Scratch ("broken.mdart");
      Output : constant String := Scratch ("broken.png");
      R      : Run_Result;
   begin
      if Ada.Directories.Exists (Output) then
         Ada.Directories.Delete_File (Output);
      end if;
      Write_Text
        (Scene,
         "material glass_ball matte { color (1, 1, 1) }" & ASCII.LF
         & "sphere {" & ASCII.LF
         & "  radius -2" & ASCII.LF
         & "}" & ASCII.LF);
      R := Run ("render " & Scene & " -o " & Output);
      Assert (R.Status = 1, "a bad scene exits 1, got" & R.Status'Image
              & ": " & Text (R));
      Assert (Contains (R, Scene & ":3:"), "the message names file and line: "
              & Text (R));
      Assert (Contains (R, "error:"), "an error line: " & Text (R));
      Assert (Lines (R) = 1, "one line: " & Text (R));
      Assert (not Ada.Directories.Exists (Output), "no picture written");
      R := Run ("check " & Scene);
      Assert (R.Status = 1 and then Contains (R, Scene & ":3:"),
              "check reports the same error: " & Text (R));
   end Test_Scene_Error;

   procedure Test_Render_Scene (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene  : constant String := Scratch ("small.mdart");
      Output : constant String := Scratch ("small.ppm");
      R      : Run_Result;
   begin
      Write_Text
        (Scene,
         "settings { resolution 16 12  samples 1  background (1, 0, 0)"
         & "  tone_map clamp }" & ASCII.LF);
      R := Run ("render " & Scene & " --quiet -o " & Output & " --stats "
                & Scratch ("small.json"));
      Assert (R.Status = 0, "render of an empty scene exits 0: " & Text (R));
      declare
         Stats : constant String :=
           Read_Bytes (Scratch ("small.json"));
      begin
         Assert (Ada.Strings.Fixed.Index (Stats, """camera_rays"":192") > 0,
                 "16 x 12 pixels, 1 sample: 192 camera rays: " & Stats);
         Assert (Ada.Strings.Fixed.Index (Stats, """render_seconds"":") > 0,
                 "the render time is in the statistics: " & Stats);
      end;
      declare
         Picture : constant Byte_Raster := M_Dart.Images.PPM.Read (Output);
      begin
         Assert (Picture.Width = 16 and then Picture.Height = 12,
                 "the scene's resolution");
         Assert (Picture.Sample (5, 5, 1) = 255
                 and then Picture.Sample (5, 5, 2) = 0,
                 "the background, red");
      end;
      R := Run ("render " & Scene & " --quiet --resolution 8x4 -o " & Output);
      Assert (R.Status = 0, "render with --resolution: " & Text (R));
      Assert (M_Dart.Images.PPM.Read (Output).Width = 8,
              "--resolution overrides the scene");
   end Test_Render_Scene;

   procedure Test_Sampler_Option_And_Demo (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Regular_Scene : constant String := Scratch ("sampler-regular.mdart");
      Sobol_Scene   : constant String := Scratch ("sampler-sobol.mdart");
      Body_Text     : constant String :=
        "  samples 4  tone_map clamp }" & ASCII.LF
        & "sphere { radius 1.2 }" & ASCII.LF & "light point { }" & ASCII.LF;
      Folder        : constant String := Scratch ("demo");
      R             : Run_Result;

      function Bytes (Path : String) return String renames Read_Bytes;

      procedure Check_Picture (Name : String) is
      begin
         Assert (Contains (R, Name), "demo names " & Name & ": " & Text (R));
         declare
            Picture : constant Byte_Raster :=
              M_Dart.Images.PNG.Read (Folder & "/" & Name);
         begin
            --  At least one column of pictures per sample count and one row
            --  per sampler (or two rows of four point plots).
            Assert (Picture.Width > 4 * 12 and then Picture.Height > 2 * 12,
                    Name & " is too small");
         end;
      end Check_Picture;
   begin
      Write_Text (Regular_Scene, "settings { resolution 24 16  sampler regular"
                  & Body_Text);
      Write_Text (Sobol_Scene, "settings { resolution 24 16  sampler sobol"
                  & Body_Text);
      R := Run ("render " & Regular_Scene & " --quiet --sampler sobol -o "
                & Scratch ("option.ppm"));
      Assert (R.Status = 0, "render --sampler sobol: " & Text (R));
      R := Run ("render " & Sobol_Scene & " --quiet -o "
                & Scratch ("setting.ppm"));
      Assert (R.Status = 0, "render with sampler sobol: " & Text (R));
      R := Run ("render " & Regular_Scene & " --quiet -o "
                & Scratch ("regular.ppm"));
      Assert (R.Status = 0, "render with sampler regular: " & Text (R));
      Assert (Bytes (Scratch ("option.ppm")) = Bytes (Scratch ("setting.ppm")),
              "--sampler sobol renders as `sampler sobol` does");
      Assert (Bytes (Scratch ("option.ppm"))
              /= Bytes (Scratch ("regular.ppm")),
              "--sampler overrides the scene's sampler");
      R := Run ("render " & Regular_Scene & " --sampler jitterd");
      Assert (R.Status = 2 and then Contains (R, "expected random, regular"),
              "a misspelt sampler: exit 2 with the choices: " & Text (R));

      if Ada.Directories.Exists (Folder) then
         Ada.Directories.Delete_Tree (Folder);
      end if;
      R := Run ("demo sampling --size 12 -o " & Folder);
      Assert (R.Status = 0, "demo sampling exits 0: " & Text (R));
      Check_Picture ("sampling_extent4.png");
      Check_Picture ("sampling_extent10.png");
      Check_Picture ("sampling_points.png");
      R := Run ("demo aliasing");
      Assert (R.Status = 2 and then Contains (R, "sampling"),
              "an unknown demo: exit 2 naming the one there is: " & Text (R));
      R := Run ("demo");
      Assert (R.Status = 2, "demo without a name: exit 2: " & Text (R));
   end Test_Sampler_Option_And_Demo;

   procedure Test_Progressive_And_AOVs (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      use type Ada.Calendar.Time;
      --  A plane z = -1 of albedo (0.25, 0.5, 0.75) facing the default
      --  camera at (0, 0, 5) (vertical field of view 40 degrees) and a
      --  sphere in front of it, lit by the sun and the sky.
      Scene : constant String := Scratch ("progressive.mdart");
      R     : Run_Result;
      Start : Ada.Calendar.Time;
      Took  : Duration;

      function Bytes (Path : String) return String renames Read_Bytes;
      package EF is
        new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
      type Image_Array is array (Positive range <>) of M_Dart.Images.Image;
   begin
      Write_Text
        (Scene,
         "settings { resolution 24 16  samples 4  sampler sobol"
         & "  integrator path  background (0.2, 0.3, 0.5) }" & ASCII.LF
         & "plane { normal (0, 0, 1)  distance -1"
         & "  material matte { color (0.25, 0.5, 0.75) } }" & ASCII.LF
         & "sphere { center (0.5, 0, 0)  radius 0.8 }" & ASCII.LF
         & "light directional { direction (0.2, -0.3, -1)  intensity 2 }"
         & ASCII.LF);

      --  A time limit of 1 s: done in well under 3 s, with a whole number
      --  of passes of 4 samples reported.
      Start := Ada.Calendar.Clock;
      R := Run ("render " & Scene & " --quiet --time-limit 1 -o "
                & Scratch ("progressive.pfm") & " --stats "
                & Scratch ("progressive.json"));
      Took := Ada.Calendar.Clock - Start;
      Assert (R.Status = 0, "render --time-limit 1: " & Text (R));
      Assert (Took < 3.0, "--time-limit 1 took" & Took'Image & " s");
      declare
         Stats : constant String := Bytes (Scratch ("progressive.json"));
         Key   : constant String := """samples_per_pixel"":";
         At_Key : constant Natural := Ada.Strings.Fixed.Index (Stats, Key);
         Last  : Natural;
         Spp   : Natural;
      begin
         Assert (At_Key > 0, "samples_per_pixel in --stats: " & Stats);
         Last := At_Key + Key'Length;
         while Last <= Stats'Last and then Stats (Last) in '0' .. '9' loop
            Last := Last + 1;
         end loop;
         Spp := Natural'Value (Stats (At_Key + Key'Length .. Last - 1));
         Assert (Spp >= 4 and then Spp mod 4 = 0,
                 "whole passes of 4 samples, at least one:" & Spp'Image);
      end;

      --  3 passes of 4 samples: the very file --spp 12 writes.
      R := Run ("render " & Scene & " --quiet --passes 3 -o "
                & Scratch ("passes3.pfm"));
      Assert (R.Status = 0, "render --passes 3: " & Text (R));
      R := Run ("render " & Scene & " --quiet --spp 12 -o "
                & Scratch ("spp12.pfm"));
      Assert (R.Status = 0, "render --spp 12: " & Text (R));
      Assert (Bytes (Scratch ("passes3.pfm")) = Bytes (Scratch ("spp12.pfm")),
              "3 passes of 4 sobol samples = 12 samples, bit for bit");

      --  The auxiliary outputs beside the picture, with analytic values on
      --  the plane at pixel (1, 1).
      R := Run ("render " & Scene & " --quiet --aov albedo,normal,depth -o "
                & Scratch ("aov.png"));
      Assert (R.Status = 0, "render --aov: " & Text (R));
      declare
         Albedo : constant M_Dart.Images.Image := M_Dart.Images.PFM.Read
           (Scratch ("aov_albedo.pfm"));
         Normal : constant M_Dart.Images.Image := M_Dart.Images.PFM.Read
           (Scratch ("aov_normal.pfm"));
         Depth  : constant M_Dart.Images.Image := M_Dart.Images.PFM.Read
           (Scratch ("aov_depth.pfm"));
         Tan_H  : constant LARGE_FLOAT := 0.363_970_234_266_202_36;
         --  tan 20 degrees.
         Dx     : constant LARGE_FLOAT := (2.0 * 1.5 / 24.0 - 1.0) * Tan_H
           * 1.5;
         Dy     : constant LARGE_FLOAT := (1.0 - 2.0 * 1.5 / 16.0) * Tan_H;
         Want   : constant LARGE_FLOAT :=
           6.0 * EF.Sqrt (1.0 + Dx * Dx + Dy * Dy);
      begin
         for Picture of Image_Array'[Albedo, Normal, Depth] loop
            Assert (Picture.Width = 24 and then Picture.Height = 16,
                    "an auxiliary picture of the picture's size");
         end loop;
         Assert_Near (Albedo.Get (1, 1).R, 0.25, 1.0E-6, "albedo R");
         Assert_Near (Albedo.Get (1, 1).G, 0.5, 1.0E-6, "albedo G");
         Assert_Near (Albedo.Get (1, 1).B, 0.75, 1.0E-6, "albedo B");
         Assert_Near (Normal.Get (1, 1).R, 0.0, 1.0E-6, "normal x");
         Assert_Near (Normal.Get (1, 1).B, 1.0, 1.0E-6, "normal z");
         Assert_Near (Depth.Get (1, 1).R, Want, 1.0E-3 * Want, "depth");
         Assert (abs (Albedo.Get (14, 8).R - 0.25) > 0.1,
                 "the sphere's albedo (0.8) is not the plane's");
      end;

      R := Run ("render " & Scene & " --aov albedo,specular");
      Assert (R.Status = 2 and then Contains (R, "albedo, normal, depth"),
              "an unknown AOV: exit 2 with the choices: " & Text (R));
      R := Run ("render --aov depth");
      Assert (R.Status = 2, "--aov without a scene: exit 2: " & Text (R));
   end Test_Progressive_And_AOVs;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Version_And_Help'Access, "--version, --help");
      Register_Routine (T, Test_Bad_Use'Access,
                        "bad command-line use: one line, exit 2");
      Register_Routine (T, Test_Bad_Output'Access,
                        "bad output: exit 1, no file");
      Register_Routine (T, Test_Render'Access,
                        "render writes the default scene");
      Register_Routine (T, Test_Check_Scene'Access,
                        "check prints the right counts");
      Register_Routine (T, Test_Scene_Error'Access,
                        "a bad scene: file:line:col, exit 1, no file");
      Register_Routine (T, Test_Sampler_Option_And_Demo'Access,
                        "--sampler and demo sampling");
      Register_Routine (T, Test_Render_Scene'Access,
                        "render a scene file, options override it");
      Register_Routine (T, Test_Progressive_And_AOVs'Access,
                        "--time-limit, --passes and --aov");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end Mdart_Cli_Tests;
