with Ada.Calendar;
with Ada.Characters.Handling;
with Ada.Exceptions;
with Ada.Streams;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with Ada.Text_IO;
with Cli_Values;
with Interfaces;
with Interfaces.C;
with GNATCOLL.JSON;
with GNATCOLL.Opt_Parse;    use GNATCOLL.Opt_Parse;
with M_Dart.Acceleration;
with M_Dart.Colors;
with M_Dart.Graphics.File_Canvases;
with M_Dart.Graphics.Live_Canvases;
with M_Dart.Graphics.Image_Canvases;
with M_Dart.Images;
with M_Dart.Images.PFM;
with M_Dart.Integrators;
with M_Dart.Integrators.Dispatch;
with M_Dart.Materials;
with M_Dart.Mesh_Files;
with M_Dart.Objects.Meshes;
with M_Dart.Random;
with M_Dart.Radiosity.Files;
with M_Dart.Radiosity.Solvers;
with M_Dart.Rendering;
with M_Dart.Rendering.Control;
with M_Dart.Rendering.Parts;
with M_Dart.Samplers;
with M_Dart.Scene_Files;
with M_Dart.Scenes;
with M_Dart.Scenes.Lighting;
with M_Dart.Sphere_Tracer;
with M_Dart.StdTypes;       use M_Dart.StdTypes;
with Mdart_Live;
with Output_Safety;
with Process_Info;
with Scene_Summary;

package body Mdart_Commands is

   use Ada.Text_IO;
   use type M_Dart.Scenes.Integrator_Kind;

   Max_Side : constant := 16_384;
   --  The largest width or height accepted on the command line.

   type Resolution is record
      Width, Height : Natural;
   end record;
   --  (0, 0): not given on the command line.

   function To_Resolution (Text : String) return Resolution is
      X : constant Natural := Ada.Strings.Fixed.Index (Text, "x");
   begin
      if X = 0 then
         raise Opt_Parse_Error with "expected WxH, e.g."
           & " 640x480, got '" & Text & "'";
      end if;
      declare
         W : constant Integer := Integer'Value (Text (Text'First .. X - 1));
         H : constant Integer := Integer'Value (Text (X + 1 .. Text'Last));
      begin
         if W not in 1 .. Max_Side or else H not in 1 .. Max_Side then
            raise Opt_Parse_Error with "width and height must"
              & " be between 1 and" & Max_Side'Image & ", got '" & Text & "'";
         end if;
         return (W, H);
      end;
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected WxH, e.g."
           & " 640x480, got '" & Text & "'";
   end To_Resolution;

   function To_Positive (Text : String) return Positive is
   begin
      return Positive'Value (Text);
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a positive whole number, got '"
           & Text & "'";
   end To_Positive;

   function To_Seed (Text : String) return Integer is
   begin
      return Natural'Value (Text);
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a whole number >= 0, got '"
           & Text & "'";
   end To_Seed;

   type Stops is record
      Given : Boolean := False;
      Value : LARGE_FLOAT := 0.0;
   end record;

   function To_Stops (Text : String) return Stops is
      Value : LARGE_FLOAT;
   begin
      Value := LARGE_FLOAT'Value (Text);
      if not (abs Value <= 64.0) then
         raise Constraint_Error;
      end if;
      return (True, Value);
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a number of stops between -64"
           & " and 64, got '" & Text & "'";
   end To_Stops;

   type Mapper_Option is (Unset, Clamp, Reinhard, ACES);

   function To_Mapper (Text : String) return Mapper_Option is
   begin
      if Text = "clamp" then
         return Clamp;
      elsif Text = "reinhard" then
         return Reinhard;
      elsif Text = "aces" then
         return ACES;
      end if;
      raise Opt_Parse_Error with "expected clamp, reinhard or aces, got '"
        & Text & "'";
   end To_Mapper;

   type Integrator_Option is
     (Unset, Raycast, Whitted, Arealight, Path, AO, Radiosity);

   function To_Integrator (Text : String) return Integrator_Option is
   begin
      for Option in Raycast .. Radiosity loop
         if Ada.Characters.Handling.To_Lower (Option'Image) = Text then
            return Option;
         end if;
      end loop;
      raise Opt_Parse_Error with "expected raycast, whitted, arealight,"
        & " path, ao or radiosity, got '" & Text & "'";
   end To_Integrator;

   Sampler_Words : constant String :=
     "random regular jittered nrooks multijittered hammersley sobol ";
   --  The scene language's sampler names, in M_Dart.Samplers.Sampler_Kind
   --  order.

   function To_Sampler (Text : String) return Integer is
      Start : Positive := Sampler_Words'First;
      Count : Natural := 0;
   begin
      for I in Sampler_Words'Range loop
         if Sampler_Words (I) = ' ' then
            if Sampler_Words (Start .. I - 1) = Text then
               return Count;
            end if;
            Count := Count + 1;
            Start := I + 1;
         end if;
      end loop;
      raise Opt_Parse_Error with "expected random, regular, jittered,"
        & " nrooks, multijittered, hammersley or sobol, got '" & Text & "'";
   end To_Sampler;
   --  The position of Text in Sampler_Words.

   function To_Time_Limit (Text : String) return Duration is
      Value : Duration;
   begin
      Value := Duration'Value (Text);
      if Value <= 0.0 or else Value > 1.0E6 then
         raise Constraint_Error;
      end if;
      return Value;
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a number of seconds above 0"
           & " and at most 1000000, got '" & Text & "'";
   end To_Time_Limit;

   function To_AOVs (Text : String) return M_Dart.Rendering.AOV_Selection is
      use M_Dart.Rendering;
      Result : AOV_Selection := No_AOVs;
      Start  : Positive := Text'First;
      Known  : Boolean;
   begin
      for I in Text'First .. Text'Last + 1 loop
         if I > Text'Last or else Text (I) = ',' then
            Known := False;
            for A in AOV_Kind loop
               if Ada.Characters.Handling.To_Lower (A'Image)
                 = Text (Start .. I - 1)
               then
                  Result (A) := True;
                  Known := True;
               end if;
            end loop;
            if not Known then
               raise Opt_Parse_Error with "expected a comma-separated list of"
                 & " albedo, normal, depth, got '" & Text & "'";
            end if;
            Start := I + 1;
         end if;
      end loop;
      return Result;
   end To_AOVs;
   --  "albedo,normal,depth" or any part of it.

   function AOV_Path
     (Output : String; A : M_Dart.Rendering.AOV_Kind) return String
   is
      Dot   : Natural := 0;
      Slash : constant Natural :=
        Ada.Strings.Fixed.Index (Output, "/", Ada.Strings.Backward);
   begin
      for I in reverse Output'Range loop
         if Output (I) = '.' then
            Dot := I;
            exit;
         end if;
      end loop;
      if Dot <= Slash + 1 then
         --  No extension (or a leading dot): keep the whole name.
         Dot := Output'Last + 1;
      end if;
      return Output (Output'First .. Dot - 1) & "_"
        & Ada.Characters.Handling.To_Lower (A'Image) & ".pfm";
   end AOV_Path;
   --  out/pic.png -> out/pic_albedo.pfm.

   function To_Threads (Text : String) return Natural is
   begin
      return Positive'Value (Text);
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a positive number of threads,"
           & " got '" & Text & "'";
   end To_Threads;

   function Stderr_Is_Terminal return Boolean is
      function Isatty (Fd : Interfaces.C.int) return Interfaces.C.int
        with Import, Convention => C, External_Name => "isatty";
      use type Interfaces.C.int;
   begin
      return Isatty (2) /= 0;
   end Stderr_Is_Terminal;

   function Trim (N : Long_Long_Integer) return String is
     (Ada.Strings.Fixed.Trim (N'Image, Ada.Strings.Left));

   subtype Frame_Range is Cli_Values.Frame_Range;
   --  --frames A..B.

   function To_Frames (Text : String) return Frame_Range
     renames Cli_Values.To_Frames;

   type Clock_Option is record
      Given : Boolean := False;
      Value : LARGE_FLOAT := 0.0;
   end record;
   --  --clock X.

   function To_Clock (Text : String) return Clock_Option is
      Slash : constant Natural := Ada.Strings.Fixed.Index (Text, "/");
      Value : LARGE_FLOAT;
   begin
      if Slash > 0 then
         Value := LARGE_FLOAT (Natural'Value (Text (Text'First .. Slash - 1)))
           / LARGE_FLOAT (Positive'Value (Text (Slash + 1 .. Text'Last)));
      else
         Value := LARGE_FLOAT'Value (Text);
      end if;
      if not (Value in 0.0 .. 1.0) then
         raise Constraint_Error;
      end if;
      return (True, Value);
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a clock between 0 and 1 (a"
           & " number or a fraction P/Q), got '" & Text & "'";
   end To_Clock;

   type Tile_Option is record
      Given        : Boolean := False;
      Index, Count : Natural := 0;
   end record;
   --  --tile K/N.

   function To_Tile (Text : String) return Tile_Option is
      Slash : constant Natural := Ada.Strings.Fixed.Index (Text, "/");
   begin
      if Slash = 0 then
         raise Constraint_Error;
      end if;
      declare
         K : constant Natural :=
           Natural'Value (Text (Text'First .. Slash - 1));
         N : constant Positive := Positive'Value (Text (Slash + 1 .. Text'Last));
      begin
         if K >= N then
            raise Constraint_Error;
         end if;
         return (True, K, N);
      end;
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a tile K/N with 0 <= K < N,"
           & " e.g. 0/4, got '" & Text & "'";
   end To_Tile;

   function To_Split (Text : String) return Boolean is
   begin
      if Text = "cost" then
         return True;
      elsif Text = "rows" then
         return False;
      end if;
      raise Opt_Parse_Error with "expected cost or rows, got '" & Text & "'";
   end To_Split;
   --  --tile-split: True for bands of near-equal cost.

   type Region_Option is record
      Given  : Boolean := False;
      Region : M_Dart.Rendering.Pixel_Region;
   end record;
   --  --region X0,Y0,X1,Y1.

   function To_Region (Text : String) return Region_Option is
      Values : array (1 .. 4) of Natural := [others => 0];
      Start  : Positive := Text'First;
      Got    : Natural := 0;
   begin
      for I in Text'First .. Text'Last + 1 loop
         if I > Text'Last or else Text (I) = ',' then
            Got := Got + 1;
            Values (Got) := Natural'Value (Text (Start .. I - 1));
            Start := I + 1;
         end if;
      end loop;
      if Got /= 4 or else Values (1) >= Values (3)
        or else Values (2) >= Values (4)
      then
         raise Constraint_Error;
      end if;
      return (True, (Values (1), Values (2), Values (3), Values (4)));
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a region X0,Y0,X1,Y1 in"
           & " pixels (X1 > X0, Y1 > Y0, X1 and Y1 exclusive), got '"
           & Text & "'";
   end To_Region;

   function To_Preview_Option (Text : String) return Mdart_Live.Preview_Kind
   is
   begin
      return Mdart_Live.To_Preview (Text);
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected --preview, --preview window or"
           & " --preview terminal, got '" & Text & "'";
   end To_Preview_Option;

   package Render_Options is
      Parser : Argument_Parser := Create_Argument_Parser
        (Help         => "Render a scene file (docs/scene-format.md) to a"
                         & " picture. Without a scene, the built-in scene of"
                         & " book chapter 7: spheres and ellipsoids placed by"
                         & " affine transformations. Options override the"
                         & " scene's settings.",
         Command_Name => "mdart render");

      package Scene is new Parse_Positional_Arg_List
        (Parser, "scene", "the scene file (.mdart); none: the built-in"
         & " scene", Allow_Empty => True, Arg_Type => Unbounded_String);

      package Output is new Parse_Option
        (Parser, "-o", "--output", "the picture to write; its extension"
         & " picks the format: .png .ppm (tone-mapped sRGB), .pfm .hdr"
         & " (linear); default: the scene's output, else render.png",
         Unbounded_String, Default_Val => Null_Unbounded_String);

      package Size is new Parse_Option
        (Parser, "", "--resolution", "width x height in pixels, e.g."
         & " 800x600; default: the scene's, or 640x480",
         Resolution, Convert => To_Resolution, Default_Val => (0, 0));

      package Samples is new Parse_Option
        (Parser, "", "--spp", "samples per pixel (a square number gives"
         & " jittered strata); default: the scene's, or 16",
         Natural, Convert => To_Positive, Default_Val => 0);

      package Seed is new Parse_Option
        (Parser, "", "--seed", "the seed of every random sample; default:"
         & " the scene's, or 1",
         Integer, Convert => To_Seed, Default_Val => -1);

      package Integrator is new Parse_Option
        (Parser, "", "--integrator", "raycast, whitted, arealight,"
         & " path, ao, radiosity; default: the scene's, or path",
         Integrator_Option, Convert => To_Integrator, Default_Val => Unset);

      package Sampler is new Parse_Option
        (Parser, "", "--sampler", "random, regular, jittered, nrooks,"
         & " multijittered, hammersley, sobol; default: the scene's, or"
         & " multijittered",
         Integer, Convert => To_Sampler, Default_Val => -1);

      package Threads is new Parse_Option
        (Parser, "", "--threads", "render tasks; default: one per"
         & " processor",
         Natural, Convert => To_Threads, Default_Val => 0);

      package Tone is new Parse_Option
        (Parser, "", "--tone-map", "clamp, reinhard or aces; default: the"
         & " scene's, or aces",
         Mapper_Option, Convert => To_Mapper, Default_Val => Unset);

      package Exposure is new Parse_Option
        (Parser, "", "--exposure", "exposure in stops; default: the"
         & " scene's, or 0",
         Stops, Convert => To_Stops, Default_Val => (False, 0.0));

      package Stats_File is new Parse_Option
        (Parser, "", "--stats", "also write the statistics as JSON to this"
         & " file",
         Unbounded_String, Default_Val => Null_Unbounded_String);

      package Quiet is new Parse_Flag
        (Parser, "-q", "--quiet", "no progress or statistics on standard"
         & " error");

      package Time_Limit is new Parse_Option
        (Parser, "", "--time-limit", "render progressively, in passes of"
         & " the scene's samples per pixel, for about this many seconds"
         & " (at least one pass)",
         Duration, Convert => To_Time_Limit, Default_Val => 0.0);

      package Passes is new Parse_Option
        (Parser, "", "--passes", "render progressively, at most this many"
         & " passes of the scene's samples per pixel",
         Natural, Convert => To_Positive, Default_Val => 0);

      package AOVs is new Parse_Option
        (Parser, "", "--aov", "also write auxiliary pictures, a comma-"
         & "separated list of albedo, normal, depth: OUTPUT_albedo.pfm"
         & " and so on beside the picture",
         M_Dart.Rendering.AOV_Selection, Convert => To_AOVs,
         Default_Val => M_Dart.Rendering.No_AOVs);

      package Frames is new Parse_Option
        (Parser, "", "--frames", "render the frames A..B of an animation,"
         & " one picture each, the scene read again per frame with clock ="
         & " (k - A) / (B - A) and frame = k; -o needs a %0Nd (or %d) for"
         & " the frame number, e.g. drip_%04d.png",
         Frame_Range, Convert => To_Frames, Default_Val => (others => <>));

      package Only_Frame is new Parse_Option
        (Parser, "", "--frame", "with --frames A..B: render only frame K"
         & " of the range (with its clock, (K - A) / (B - A)); what a"
         & " cluster task does",
         Integer, Convert => To_Seed, Default_Val => -1);

      package Clock is new Parse_Option
        (Parser, "", "--clock", "render one frame at this clock (0 .. 1,"
         & " a number or a fraction P/Q)",
         Clock_Option, Convert => To_Clock, Default_Val => (others => <>));

      package Tile is new Parse_Option
        (Parser, "", "--tile", "render only tile K of N (from 0; bands of"
         & " whole rows, see --tile-split) and write a partial render (MDPART) for mdart"
         & " merge",
         Tile_Option, Convert => To_Tile, Default_Val => (others => <>));

      package Tile_Split is new Parse_Option
        (Parser, "", "--tile-split", "how --tile cuts the picture: cost"
         & " (the default: bands of near-equal estimated cost, the same in"
         & " every task) or rows (bands of equal numbers of rows)",
         Boolean, Convert => To_Split, Default_Val => True);

      package Region is new Parse_Option
        (Parser, "", "--region", "render only the pixels X0,Y0,X1,Y1 (X1"
         & " and Y1 exclusive) and write a partial render (MDPART)",
         Region_Option, Convert => To_Region,
         Default_Val => (others => <>));

      package Preview is new Parse_Option
        (Parser, "", "--preview", "show the picture as it renders: window"
         & " (the default; GtkAda) or terminal (24-bit color characters);"
         & " closing the window stops the render like Ctrl-C",
         Mdart_Live.Preview_Kind, Convert => To_Preview_Option,
         Default_Val => Mdart_Live.No_Preview);

      package Preview_Hold is new Parse_Option
        (Parser, "", "--preview-hold", "keep the preview window this many"
         & " seconds after the render (less if it is closed)",
         Duration, Convert => To_Time_Limit, Default_Val => 0.0);

      package Checkpoint is new Parse_Option
        (Parser, "", "--checkpoint", "every this many seconds, rewrite the"
         & " picture with what is rendered so far; keep the sums in"
         & " OUTPUT.mdstate (at pass ends and on Ctrl-C) for --resume",
         Duration, Convert => To_Time_Limit, Default_Val => 0.0);

      package Resume is new Parse_Flag
        (Parser, "", "--resume", "continue the interrupted render of"
         & " OUTPUT.mdstate (same scene and options): the picture is the"
         & " uninterrupted render's, bit for bit");

      package Save_Radiosity is new Parse_Option
        (Parser, "", "--save-radiosity", "integrator radiosity: write the"
         & " solved radiosity system to this file",
         Unbounded_String, Default_Val => Null_Unbounded_String);

      package Load_Radiosity is new Parse_Option
        (Parser, "", "--load-radiosity", "integrator radiosity: render"
         & " with the solution in this file instead of solving (refused"
         & " if it belongs to another scene)",
         Unbounded_String, Default_Val => Null_Unbounded_String);
   end Render_Options;

   package Check_Options is
      Parser : Argument_Parser := Create_Argument_Parser
        (Help         => "Parse and validate a scene file and print what"
                         & " it holds, without rendering.",
         Command_Name => "mdart check");

      package Scene is new Parse_Positional_Arg
        (Parser, "scene", "the scene file (.mdart)", Unbounded_String);
   end Check_Options;

   function Parse
     (Parser : in out Argument_Parser; Parsed : out Parsed_Arguments)
      return Boolean
   is (Cli_Values.Parse (Parser, Parsed, Preview_Shorthand => True));
   --  Parse the arguments after the command word; on a mistake, one line on
   --  standard error and False.

   function Valid_Render_Options
     (Words : GNATCOLL.Strings.XString_Array) return Boolean
   is
      Parsed : Parsed_Arguments;
   begin
      return Words'Length = 0
        or else Cli_Values.Parse (Render_Options.Parser, Words, Parsed);
   end Valid_Render_Options;

   procedure Print_Error (Message : String) is
   begin
      Put_Line (Standard_Error, Message);
   end Print_Error;

   procedure Print_Warnings (W : M_Dart.Scenes.World) is
   begin
      for Warning of W.Warnings loop
         Put_Line (Standard_Error, To_String (Warning));
      end loop;
   end Print_Warnings;

   procedure Warn_About_Materials (W : M_Dart.Scenes.World) is
      use M_Dart.Materials;
      Warned : array (Material_Kind) of Boolean := [others => False];
   begin
      for M of W.Materials loop
         declare
            Warning : constant String :=
              M_Dart.Integrators.Dispatch.Material_Warning
                (W.Settings.Integrator, M.Kind);
         begin
            if Warning /= "" and then not Warned (M.Kind) then
               Warned (M.Kind) := True;
               Put_Line (Standard_Error, "mdart: warning: " & Warning);
            end if;
         end;
      end loop;
   end Warn_About_Materials;
   --  One warning per material kind that the scene's integrator does not
   --  shade as defined.

   type Render_Report is record
      Parse_Seconds, Load_Seconds, Build_Seconds, Render_Seconds,
      Write_Seconds, Total_Seconds : Duration;
      --  Build_Seconds holds Mesh_Build_Seconds.
      Mesh_Build_Seconds : Duration;
      Stats         : M_Dart.Rendering.Statistics;
      Width, Height, Samples : Positive;
      Triangles     : Natural;
      Peak_Memory   : Long_Long_Integer;
   end record;
   --  What one render took, for the summary and for --stats.

   function Seconds_Text (D : Duration) return String is
     (Ada.Strings.Fixed.Trim (Duration'Image (D), Ada.Strings.Left));

   function Rays_Per_Second (R : Render_Report) return Long_Long_Integer is
     (if R.Render_Seconds > 0.0
      then Long_Long_Integer
        (Long_Float (M_Dart.Integrators.Total (R.Stats.Rays))
         / Long_Float (R.Render_Seconds))
      else 0);

   function Summary_Text (R : Render_Report) return String is
      Rays : M_Dart.Integrators.Ray_Counters renames R.Stats.Rays;
      Per_Second : constant Long_Float :=
        Long_Float (Rays_Per_Second (R)) / 1.0E6;
      Tenths : constant Long_Long_Integer :=
        Long_Long_Integer (Long_Float'Floor (Per_Second * 100.0 + 0.5));
      Hundredths : constant String := Long_Long_Integer'Image
        (100 + Tenths mod 100);
   begin
      return "  " & Trim (Long_Long_Integer (R.Width)) & "x"
        & Trim (Long_Long_Integer (R.Height)) & ", "
        & Trim (Long_Long_Integer (R.Samples)) & " spp"
        & (if R.Stats.Passes > 1
           then " in " & Trim (Long_Long_Integer (R.Stats.Passes))
                & " passes"
           else "") & ", "
        & Trim (Long_Long_Integer (R.Triangles)) & " triangles, "
        & Trim (Long_Long_Integer (R.Stats.Threads)) & " threads" & ASCII.LF
        & "  parse " & Seconds_Text (R.Parse_Seconds) & " s, load "
        & Seconds_Text (R.Load_Seconds) & " s, build "
        & Seconds_Text (R.Build_Seconds) & " s (meshes "
        & Seconds_Text (R.Mesh_Build_Seconds) & " s), render "
        & Seconds_Text (R.Render_Seconds) & " s, write "
        & Seconds_Text (R.Write_Seconds) & " s, "
        & (if R.Stats.Radiosity_Solve > 0.0
           then "radiosity solve " & Seconds_Text (R.Stats.Radiosity_Solve)
                & " s, "
           else "") & "total "
        & Seconds_Text (R.Total_Seconds) & " s" & ASCII.LF
        & "  rays: " & Trim (Rays.Camera) & " camera, "
        & Trim (Rays.Shadow) & " shadow, " & Trim (Rays.Secondary)
        & " secondary; " & Trim (Tenths / 100) & "."
        & Hundredths (Hundredths'Last - 1 .. Hundredths'Last)
        & " million rays/s"
        & (if Rays.Discarded > 0
           then "; " & Trim (Rays.Discarded)
                & " samples discarded (not finite or negative)"
           else "") & ASCII.LF
        & "  peak memory " & Trim (R.Peak_Memory / 2 ** 20) & " MiB";
   end Summary_Text;

   function JSON_Text (R : Render_Report) return String is
      use GNATCOLL.JSON;
      Object : constant JSON_Value := Create_Object;
   begin
      Object.Set_Field ("parse_seconds", Create (Long_Float (R.Parse_Seconds)));
      Object.Set_Field ("load_seconds", Create (Long_Float (R.Load_Seconds)));
      Object.Set_Field ("build_seconds", Create (Long_Float (R.Build_Seconds)));
      Object.Set_Field ("mesh_build_seconds",
                        Create (Long_Float (R.Mesh_Build_Seconds)));
      Object.Set_Field ("render_seconds",
                        Create (Long_Float (R.Render_Seconds)));
      Object.Set_Field ("write_seconds", Create (Long_Float (R.Write_Seconds)));
      Object.Set_Field ("total_seconds", Create (Long_Float (R.Total_Seconds)));
      Object.Set_Field ("camera_rays", Create (R.Stats.Rays.Camera));
      Object.Set_Field ("shadow_rays", Create (R.Stats.Rays.Shadow));
      Object.Set_Field ("secondary_rays", Create (R.Stats.Rays.Secondary));
      Object.Set_Field ("discarded_samples",
                        Create (R.Stats.Rays.Discarded));
      Object.Set_Field ("rays_per_second", Create (Rays_Per_Second (R)));
      Object.Set_Field ("peak_memory_bytes", Create (R.Peak_Memory));
      Object.Set_Field ("threads", Create (R.Stats.Threads));
      Object.Set_Field ("tiles", Create (R.Stats.Tiles));
      Object.Set_Field ("width", Create (R.Width));
      Object.Set_Field ("height", Create (R.Height));
      Object.Set_Field ("samples", Create (R.Samples));
      Object.Set_Field ("samples_per_pixel",
                        Create (R.Stats.Samples_Per_Pixel));
      Object.Set_Field ("passes", Create (R.Stats.Passes));
      Object.Set_Field ("triangles", Create (R.Triangles));
      return Write (Object);
   end JSON_Text;

   type Loading_Times is record
      Parse, Load, Mesh_Build : Duration := 0.0;
   end record;
   --  The wall time of loading a scene file, in parts: reading the mesh
   --  files and making the meshes' arrays (Load), building the meshes'
   --  BVHs (Mesh_Build), and the rest (Parse).

   function Split_Loading
     (Total         : Duration;
      Loads_Before  : Duration;
      Meshes_Before : M_Dart.Objects.Meshes.Creation_Times)
      return Loading_Times
   is
      Meshes : constant M_Dart.Objects.Meshes.Creation_Times :=
        M_Dart.Objects.Meshes.Total_Creation_Times;
      Load   : constant Duration :=
        (M_Dart.Mesh_Files.Total_Load_Seconds - Loads_Before)
        + (Meshes.Preparation - Meshes_Before.Preparation);
      Build  : constant Duration := Meshes.BVH - Meshes_Before.BVH;
   begin
      return (Parse      => Duration'Max (0.0, Total - Load - Build),
              Load       => Load,
              Mesh_Build => Build);
   end Split_Loading;
   --  Total cut into its parts, from the mesh statistics before and now.

   function To_Bytes (S : String) return M_Dart.Images.Byte_Array is
   begin
      return B : M_Dart.Images.Byte_Array (1 .. S'Length) do
         for I in S'Range loop
            B (Ada.Streams.Stream_Element_Offset (I - S'First + 1)) :=
              Character'Pos (S (I));
         end loop;
      end return;
   end To_Bytes;

   function Triangle_Count (W : M_Dart.Scenes.World) return Natural is
      Objects, Triangles : Natural := 0;
   begin
      W.Root.Count_Primitives (Objects, Triangles);
      return Triangles;
   end Triangle_Count;

   procedure Accelerate (W : in out M_Dart.Scenes.World) is
      use M_Dart;
   begin
      W.Root.Accelerate
        (case W.Settings.Acceleration is
            when Scenes.BVH  => Acceleration.BVH,
            when Scenes.Grid => Acceleration.Grid,
            when Scenes.None => Acceleration.None);
   end Accelerate;
   --  Build the acceleration structure of Settings.Acceleration over the
   --  scene (chapter 14).

   function Render_Default (Parsed : Parsed_Arguments) return Status is
      use Render_Options;
      use M_Dart;
      Path   : constant String :=
        (if Length (Output.Get (Parsed)) = 0 then "render.png"
         else To_String (Output.Get (Parsed)));
      Res    : constant Resolution :=
        (if Size.Get (Parsed).Width = 0 then (640, 480)
         else Size.Get (Parsed));
      Canvas : Graphics.File_Canvases.File_Canvas;
      Scene  : constant Sphere_Tracer.Scene := Sphere_Tracer.Default_Scene;
      Mapper : constant Mapper_Option := Tone.Get (Parsed);
   begin
      Canvas.Initialize
        (Res.Width, Res.Height, Path,
         Transform     =>
           (Exposure => Exposure.Get (Parsed).Value,
            Mapper   => (case Mapper is
                            when Clamp            => Colors.Clamp_Tone,
                            when Reinhard         => Colors.Reinhard,
                            when ACES | Unset     => Colors.ACES)),
         Show_Progress => not Quiet.Get (Parsed) and then Stderr_Is_Terminal);
      Sphere_Tracer.Render
        (Scene, Sphere_Tracer.Default_Camera
                  (LARGE_FLOAT (Res.Width) / LARGE_FLOAT (Res.Height)),
         Canvas,
         Samples_Per_Pixel =>
           (if Samples.Get (Parsed) = 0 then 16 else Samples.Get (Parsed)),
         Seed              =>
           Random.Unsigned_64 (Integer'Max (Seed.Get (Parsed), 1)));
      Canvas.Finish;
      return 0;
   end Render_Default;

   function Frame_Path (Pattern : String; Frame : Natural) return String is
      Percent : constant Natural := Ada.Strings.Fixed.Index (Pattern, "%");
      Last    : Natural := Percent + 1;
   begin
      if Percent = 0 then
         return "";
      end if;
      while Last <= Pattern'Last and then Pattern (Last) in '0' .. '9' loop
         Last := Last + 1;
      end loop;
      if Last > Pattern'Last or else Pattern (Last) /= 'd'
        or else Last - Percent > 4
      then
         return "";
      end if;
      declare
         Width  : constant Natural :=
           (if Last = Percent + 1 then 0
            else Natural'Value (Pattern (Percent + 1 .. Last - 1)));
         Number : constant String := Trim (Long_Long_Integer (Frame));
         Zeros  : constant String (1 .. Natural'Max (0, Width - Number'Length))
           := [others => '0'];
      begin
         return Pattern (Pattern'First .. Percent - 1) & Zeros & Number
           & Pattern (Last + 1 .. Pattern'Last);
      end;
   end Frame_Path;
   --  Pattern with its first %d or %0Nd (N < 100) replaced by Frame; ""
   --  when it has none.

   function Render_Part
     (Parsed     : Parsed_Arguments;
      Scene_Path : String;
      Time       : M_Dart.Scene_Files.Animation_Time;
      Path_Given : Boolean;
      W          : in out M_Dart.Scenes.World) return Status
   is
      use Render_Options;
      use M_Dart;
      package Parts renames Rendering.Parts;
      Width  : constant Positive := W.Settings.Width;
      Height : constant Positive := W.Settings.Height;
      T      : constant Tile_Option := Tile.Get (Parsed);
      R      : Rendering.Pixel_Region;
   begin
      if T.Given and then Region.Get (Parsed).Given then
         Print_Error ("mdart render: --tile or --region, not both");
         return 2;
      elsif Time_Limit.Get (Parsed) > 0.0
        or else (for some A of AOVs.Get (Parsed) => A)
      then
         Print_Error ("mdart render: a partial render (--tile, --region)"
                      & " takes no --time-limit (its passes would depend on"
                      & " the machine) and no --aov");
         return 2;
      end if;
      if T.Given then
         if T.Count > Height then
            Print_Error ("mdart render: --tile" & T.Index'Image & "/"
                         & Trim (Long_Long_Integer (T.Count))
                         & ": more tiles than the" & Height'Image
                         & " rows of the picture");
            return 2;
         end if;
         if Tile_Split.Get (Parsed) then
            Accelerate (W);
            R := Parts.Balanced_Tile_Region
              ((T.Index, T.Count), Width,
               Parts.Estimate_Costs (W, Width, Height));
         else
            R := Parts.Tile_Region ((T.Index, T.Count), Width, Height);
         end if;
      else
         R := Region.Get (Parsed).Region;
         if R.X1 > Width or else R.Y1 > Height then
            Print_Error ("mdart render: --region" & R.X0'Image & ","
                         & Trim (Long_Long_Integer (R.Y0)) & ","
                         & Trim (Long_Long_Integer (R.X1)) & ","
                         & Trim (Long_Long_Integer (R.Y1))
                         & " is not inside the picture of"
                         & Width'Image & "x"
                         & Trim (Long_Long_Integer (Height)));
            return 2;
         end if;
      end if;
      declare
         Output : constant String := To_String (W.Settings.Output);
         Dot    : constant Natural :=
           Ada.Strings.Fixed.Index (Output, ".", Ada.Strings.Backward);
         Stem   : constant String :=
           (if Dot > Ada.Strings.Fixed.Index (Output, "/", Ada.Strings.Backward)
              + 1
            then Output (Output'First .. Dot - 1) else Output);
         function Img (N : Natural) return String is
           (Trim (Long_Long_Integer (N)));
         Path   : constant String :=
           (if Path_Given then Output
            elsif T.Given
            then Stem & "_tile_" & Img (T.Index) & "_of_" & Img (T.Count)
                 & ".mdpart"
            else Stem & "_region_" & Img (R.X0) & "_" & Img (R.Y0) & "_"
                 & Img (R.X1) & "_" & Img (R.Y1) & ".mdpart");
         Hashed : Scenes.Settings_Record := W.Settings;
         Key    : Parts.Hash_Value;
         Canvas : Graphics.Image_Canvases.Image_Canvas;
         Stats  : Rendering.Statistics;
         Unused : Rendering.AOV_Pictures;
         Header : Parts.Part_Header;
      begin
         --  The hash: the digest of every file the scene loader read (the
         --  scene, its includes, meshes, textures...), then every setting
         --  after the command line's overrides (but the output's name),
         --  the passes and the animation time.
         Hashed.Output := Null_Unbounded_String;
         Key := Parts.Hash (Scenes.Input_Digest (W));
         Key := Parts.Hash (Hashed'Image, Key);
         Key := Parts.Hash
           ("passes=" & Passes.Get (Parsed)'Image & " clock="
            & Time.Clock'Image & " frame=" & Time.Frame'Image, Key);
         Canvas.Initialize (Width, Height);
         if not (T.Given and then Tile_Split.Get (Parsed)) then
            Accelerate (W);
            --  (Else built already, for the cost estimate.)
         end if;
         Rendering.Render
           (W, Canvas, Stats,
            (Time_Limit => 0.0, Passes => Passes.Get (Parsed)),
            Rendering.No_AOVs, Unused, Threads.Get (Parsed),
            Region => R);
         Header :=
           (Version    => To_Unbounded_String (M_Dart.Version),
            Hash       => Key,
            Width      => Width,
            Height     => Height,
            Region     => R,
            Tile       => (if T.Given then (T.Index, T.Count) else (0, 0)),
            Samples    => Stats.Samples_Per_Pixel,
            Integrator => To_Unbounded_String
                            (Ada.Characters.Handling.To_Lower
                               (W.Settings.Integrator'Image)),
            Sampler    => To_Unbounded_String
                            (Ada.Characters.Handling.To_Lower
                               (W.Settings.Sampler'Image)),
            Seed       => Interfaces.Unsigned_64 (W.Settings.Seed),
            Frame      => Time.Frame,
            Display    => (Exposure => W.Settings.Exposure,
                           Mapper   => W.Settings.Tone),
            Scene      => To_Unbounded_String (Scene_Path));
         Parts.Write (Path, Header, Canvas.Picture);
         if not Quiet.Get (Parsed) then
            Put_Line (Standard_Error, "mdart: wrote " & Path & " (region "
                      & Img (R.X0) & "," & Img (R.Y0) & "," & Img (R.X1)
                      & "," & Img (R.Y1) & " of" & Width'Image & "x"
                      & Img (Height) & ", " & Img (Stats.Samples_Per_Pixel)
                      & " spp, render " & Seconds_Text (Stats.Seconds)
                      & " s)");
         end if;
      end;
      return 0;
   end Render_Part;
   --  The partial render of --tile or --region of the loaded W, written
   --  as an MDPART file (M_Dart.Rendering.Parts).

   procedure Render_Watched
     (Parsed     : Parsed_Arguments;
      Scene_Path : String;
      W          : M_Dart.Scenes.World;
      Canvas     : in out M_Dart.Graphics.Live_Canvases.Live_Canvas;
      Stats      : out M_Dart.Rendering.Statistics;
      Auxiliary  : out M_Dart.Rendering.AOV_Pictures)
   is
      use Render_Options;
      use M_Dart;
      package Control renames Rendering.Control;
      Path      : constant String := To_String (W.Settings.Output);
      Resumable : constant Boolean :=
        Checkpoint.Get (Parsed) > 0.0 or else Resume.Get (Parsed);
      Plan      : Rendering.Pass_Plan :=
        (Time_Limit => Time_Limit.Get (Parsed),
         Passes     => Passes.Get (Parsed));
   begin
      Control.Reset;
      Mdart_Live.Install_Handlers;
      if Resumable then
         if (for some A of AOVs.Get (Parsed) => A) then
            raise Control.State_Error with "--checkpoint and --resume keep"
              & " no auxiliary outputs: render them without --aov";
         end if;
         --  A resumable render is progressive (one pass of the scene's
         --  samples if no --passes or --time-limit), so that it keeps its
         --  sums; one pass gives the single-pass render's picture, bit for
         --  bit (at 1 sample per pixel too: the pixel's centre).
         if not Rendering.Is_Progressive (Plan) then
            Plan.Passes := 1;
         end if;
         Control.Make_Resumable
           (Mdart_Live.State_Path (Path),
            Mdart_Live.Key
              (Scenes.Input_Digest (W),
               Mdart_Live.Settings_Words (Scene_Path)),
            Checkpoint.Get (Parsed));
         if Resume.Get (Parsed) then
            Control.Load
              (Mdart_Live.State_Path (Path),
               Mdart_Live.Key
                 (Scenes.Input_Digest (W),
                  Mdart_Live.Settings_Words (Scene_Path)));
         end if;
      end if;
      Mdart_Live.Start_Viewers
        (Canvas, Preview.Get (Parsed), Scene_Path, Checkpoint.Get (Parsed),
         Path);
      Rendering.Render
        (W, Canvas, Stats, Plan, AOVs.Get (Parsed), Auxiliary,
         Threads.Get (Parsed));
      Mdart_Live.Stop_Checkpoints;
   end Render_Watched;
   --  Render W on Canvas with the previews, checkpoints, interruption and
   --  resumption the options ask for (Mdart_Live); Control.Stop_Requested
   --  afterwards when it was interrupted.

   function Interrupted
     (Parsed : Parsed_Arguments; Path : String) return Status
   is
      package Control renames M_Dart.Rendering.Control;
   begin
      Mdart_Live.Stop_Viewers (0.0);
      Put_Line (Standard_Error, "mdart: interrupted: wrote the picture so"
                & " far to " & Path
                & (if Control.Saved
                   then " and its state to " & Control.Path
                        & " (" & Trim (Long_Long_Integer
                                         (Control.Whole_Passes))
                        & " whole passes and"
                        & Control.Pixels_Ahead'Image & " of"
                        & Control.Pixel_Count'Image
                        & " pixels of the next; continue with the same"
                        & " command and --resume)"
                   elsif Control.Is_Resumable then ""
                   else " (not resumable: render with --checkpoint SECONDS"
                        & " to keep a state file)"));
      pragma Unreferenced (Parsed);
      return 130;
   end Interrupted;
   --  What the tool says and returns when a render was interrupted.

   procedure Prepare_Radiosity
     (Parsed : Parsed_Arguments; W : M_Dart.Scenes.World; Quiet : Boolean;
      Solve_Time : out Duration)
   is
      use Render_Options;
      use M_Dart;
      use type Ada.Calendar.Time;
      Save : constant String := To_String (Save_Radiosity.Get (Parsed));
      Load : constant String := To_String (Load_Radiosity.Get (Parsed));
      Start : constant Ada.Calendar.Time := Ada.Calendar.Clock;
   begin
      Solve_Time := 0.0;
      if W.Settings.Integrator /= Scenes.Radiosity then
         if Save /= "" or else Load /= "" then
            Put_Line (Standard_Error, "mdart: warning: --save-radiosity and"
                      & " --load-radiosity are for integrator radiosity:"
                      & " ignored");
         end if;
         return;
      end if;
      if Load /= "" then
         W.Radiosity.Solution := Scenes.Radiosity_Solution_Access
           (M_Dart.Radiosity.Files.Load (W, Load));
         if not Quiet then
            Put_Line (Standard_Error, "mdart: radiosity solution read from "
                      & Load & " (" & Trim (Long_Long_Integer
                        (M_Dart.Radiosity.Patch_Count
                           (M_Dart.Radiosity.Solvers.Solution_Of (W).all)))
                      & " patches)");
         end if;
      else
         --  Solved here, with progress, rather than quietly by Render.
         Scenes.Lighting.Prepare (W);
         M_Dart.Radiosity.Solvers.Ensure_Solved
           (W, (if Quiet then null
                else M_Dart.Radiosity.Solvers.To_Standard_Error'Access));
         Solve_Time := Ada.Calendar.Clock - Start;
      end if;
      if Save /= "" then
         M_Dart.Radiosity.Files.Save
           (M_Dart.Radiosity.Solvers.Solution_Of (W).all, Save);
         if not Quiet then
            Put_Line (Standard_Error, "mdart: wrote " & Save);
         end if;
      end if;
   end Prepare_Radiosity;
   --  The radiosity solution of W for `integrator radiosity`: read from
   --  --load-radiosity, else solved (progress on standard error unless
   --  Quiet; Solve_Time: how long it took, else 0); written to
   --  --save-radiosity.

   function Render_Scene
     (Parsed       : Parsed_Arguments;
      Scene_Path   : String;
      Time         : M_Dart.Scene_Files.Animation_Time :=
        M_Dart.Scene_Files.Still;
      Frame_Output : String := "") return Status
   is
      use Render_Options;
      use M_Dart;
      use type Ada.Calendar.Time;
      W          : Scenes.World;
      Started    : constant Ada.Calendar.Time := Ada.Calendar.Clock;
      Parse_Time : Duration;
      Loads_Before  : constant Duration := Mesh_Files.Total_Load_Seconds;
      Meshes_Before : constant Objects.Meshes.Creation_Times :=
        Objects.Meshes.Total_Creation_Times;
      Loading       : Loading_Times;
   begin
      Scene_Files.Load (Scene_Path, W, Time);
      Parse_Time := Ada.Calendar.Clock - Started;
      Loading := Split_Loading (Parse_Time, Loads_Before, Meshes_Before);
      Print_Warnings (W);

      --  Command-line options override the scene's settings.
      if Size.Get (Parsed).Width /= 0 then
         W.Settings.Width := Size.Get (Parsed).Width;
         W.Settings.Height := Size.Get (Parsed).Height;
      end if;
      if Samples.Get (Parsed) /= 0 then
         W.Settings.Samples := Samples.Get (Parsed);
      end if;
      if Seed.Get (Parsed) >= 0 then
         W.Settings.Seed := Random.Unsigned_64 (Seed.Get (Parsed));
      end if;
      if Sampler.Get (Parsed) >= 0 then
         W.Settings.Sampler :=
           Samplers.Sampler_Kind'Val (Sampler.Get (Parsed));
      end if;
      if Length (Output.Get (Parsed)) /= 0 then
         W.Settings.Output := Output.Get (Parsed);
      end if;
      case Tone.Get (Parsed) is
         when Unset    => null;
         when Clamp    => W.Settings.Tone := Colors.Clamp_Tone;
         when Reinhard => W.Settings.Tone := Colors.Reinhard;
         when ACES     => W.Settings.Tone := Colors.ACES;
      end case;
      if Exposure.Get (Parsed).Given then
         W.Settings.Exposure := Exposure.Get (Parsed).Value;
      end if;
      case Integrator.Get (Parsed) is
         when Unset     => null;
         when Raycast   => W.Settings.Integrator := Scenes.Ray_Cast;
         when Whitted   => W.Settings.Integrator := Scenes.Whitted;
         when Arealight => W.Settings.Integrator := Scenes.Area_Light;
         when Path      => W.Settings.Integrator := Scenes.Path;
         when AO        => W.Settings.Integrator := Scenes.Ambient_Occlusion;
         when Radiosity => W.Settings.Integrator := Scenes.Radiosity;
      end case;
      Warn_About_Materials (W);
      if Output_Safety.Size_Refusal (W.Settings.Width, W.Settings.Height)
        /= ""
      then
         Print_Error (Output_Safety.Size_Refusal
                        (W.Settings.Width, W.Settings.Height));
         return 1;
      end if;
      if Frame_Output /= "" then
         W.Settings.Output := To_Unbounded_String (Frame_Output);
      end if;
      if Tile.Get (Parsed).Given or else Region.Get (Parsed).Given then
         return Render_Part
           (Parsed, Scene_Path, Time,
            Length (Output.Get (Parsed)) /= 0, W);
      end if;

      declare
         Path       : constant String := To_String (W.Settings.Output);
         Canvas     : Graphics.Live_Canvases.Live_Canvas;
         Stats      : Rendering.Statistics;
         Quiet_Run  : constant Boolean := Quiet.Get (Parsed);
         Build_Start : Ada.Calendar.Time;
         Build_Time : Duration;
         Write_Time : Duration;
         Solve_Time : Duration;
      begin
         Canvas.Initialize
           (W.Settings.Width, W.Settings.Height, Path,
            Transform     => (Exposure => W.Settings.Exposure,
                              Mapper   => W.Settings.Tone),
            Show_Progress => not Quiet_Run and then Stderr_Is_Terminal
                             and then Mdart_Live."/="
                                        (Preview.Get (Parsed),
                                         Mdart_Live.Terminal_Preview));
         Build_Start := Ada.Calendar.Clock;
         Accelerate (W);
         Build_Time := Ada.Calendar.Clock - Build_Start;
         Prepare_Radiosity (Parsed, W, Quiet_Run, Solve_Time);
         declare
            Auxiliary : Rendering.AOV_Pictures;
         begin
            Render_Watched (Parsed, Scene_Path, W, Canvas, Stats, Auxiliary);
            Stats.Radiosity_Solve := Stats.Radiosity_Solve + Solve_Time;
            for A in Rendering.AOV_Kind loop
               if AOVs.Get (Parsed) (A) then
                  Images.PFM.Write (Auxiliary (A), AOV_Path (Path, A));
               end if;
            end loop;
         end;
         Build_Start := Ada.Calendar.Clock;
         Canvas.Finish;
         Write_Time := Ada.Calendar.Clock - Build_Start;
         if Rendering.Control.Stop_Requested then
            return Interrupted (Parsed, Path);
         end if;
         Mdart_Live.Stop_Viewers (Preview_Hold.Get (Parsed));
         declare
            Report : constant Render_Report :=
              (Parse_Seconds  => Loading.Parse,
               Load_Seconds   => Loading.Load,
               Build_Seconds  =>
                 Loading.Mesh_Build + Build_Time + Stats.Preparation,
               Mesh_Build_Seconds => Loading.Mesh_Build,
               Render_Seconds => Stats.Seconds,
               Write_Seconds  => Write_Time,
               Total_Seconds  => Ada.Calendar.Clock - Started,
               Stats          => Stats,
               Width          => W.Settings.Width,
               Height         => W.Settings.Height,
               Samples        => Stats.Samples_Per_Pixel,
               Triangles      => Triangle_Count (W),
               Peak_Memory    => Process_Info.Peak_Memory_Bytes);
         begin
            if not Quiet_Run then
               Put_Line (Standard_Error, "mdart: wrote " & Path);
               Put_Line (Standard_Error, Summary_Text (Report));
            end if;
            if Length (Stats_File.Get (Parsed)) > 0 then
               Images.Write_File_Atomically
                 (To_String (Stats_File.Get (Parsed)),
                  To_Bytes (JSON_Text (Report) & ASCII.LF));
            end if;
         end;
      end;
      return 0;
   end Render_Scene;

   function Render return Status is
      use Render_Options;
      Parsed : Parsed_Arguments;
   begin
      if not Parse (Parser, Parsed) then
         return 2;
      end if;
      declare
         Given : constant Scene.Result_Array := Scene.Get (Parsed);
      begin
         if Given'Length > 1 then
            Print_Error ("mdart render: one scene at a time, got"
                         & Given'Length'Image);
            return 2;
         elsif Output_Safety.Refusal
           (To_String (Output.Get (Parsed)),
            (if Given'Length = 1 then To_String (Given (Given'First))
             else "")) /= ""
         then
            Print_Error (Output_Safety.Refusal
              (To_String (Output.Get (Parsed)),
               (if Given'Length = 1 then To_String (Given (Given'First))
                else "")));
            return 2;
         elsif Given'Length = 0
           and then (Time_Limit.Get (Parsed) > 0.0
                     or else Passes.Get (Parsed) > 0
                     or else (for some A of AOVs.Get (Parsed) => A))
         then
            Print_Error ("mdart render: --time-limit, --passes and --aov"
                         & " need a scene file");
            return 2;
         elsif Given'Length = 0
           and then (Frames.Get (Parsed).Given or else Clock.Get (Parsed).Given
                     or else Tile.Get (Parsed).Given
                     or else Region.Get (Parsed).Given)
         then
            Print_Error ("mdart render: --frames, --clock, --tile and"
                         & " --region need a scene file");
            return 2;
         elsif Only_Frame.Get (Parsed) >= 0
           and then not Frames.Get (Parsed).Given
         then
            Print_Error ("mdart render: --frame K needs --frames A..B");
            return 2;
         elsif Given'Length = 0 then
            return Render_Default (Parsed);
         elsif Frames.Get (Parsed).Given and then Clock.Get (Parsed).Given
         then
            Print_Error ("mdart render: --frames or --clock, not both");
            return 2;
         elsif Clock.Get (Parsed).Given then
            return Render_Scene
              (Parsed, To_String (Given (Given'First)),
               (Clock => Clock.Get (Parsed).Value, Frame => 0));
         elsif Frames.Get (Parsed).Given then
            declare
               F       : constant Frame_Range := Frames.Get (Parsed);
               Pattern : constant String := To_String (Output.Get (Parsed));
               Result  : Status := 0;
            begin
               if F.Last > F.First and then Only_Frame.Get (Parsed) < 0
                 and then Frame_Path (Pattern, 0) = ""
               then
                  Print_Error ("mdart render: --frames" & F.First'Image
                               & ".." & Trim (Long_Long_Integer (F.Last))
                               & " writes one file per frame: -o needs a"
                               & " %0Nd for the frame number, e.g. -o"
                               & " drip_%04d.png");
                  return 2;
               end if;
               if Only_Frame.Get (Parsed) >= 0
                 and then Only_Frame.Get (Parsed) not in F.First .. F.Last
               then
                  Print_Error ("mdart render: --frame"
                               & Only_Frame.Get (Parsed)'Image
                               & " is not in --frames" & F.First'Image
                               & ".." & Trim (Long_Long_Integer (F.Last)));
                  return 2;
               end if;
               for K in F.First .. F.Last loop
                  if Only_Frame.Get (Parsed) < 0
                    or else Only_Frame.Get (Parsed) = K
                  then
                     Result := Render_Scene
                       (Parsed, To_String (Given (Given'First)),
                        (Clock =>
                           (if F.Last = F.First then 0.0
                            else LARGE_FLOAT (K - F.First)
                                 / LARGE_FLOAT (F.Last - F.First)),
                         Frame => K),
                        Frame_Path (Pattern, K));
                  end if;
                  exit when Result /= 0;
               end loop;
               return Result;
            end;
         else
            return Render_Scene (Parsed, To_String (Given (Given'First)));
         end if;
      end;
   exception
      when E : M_Dart.Images.Output_Error | M_Dart.Images.Format_Error =>
         Mdart_Live.Stop_Viewers (0.0);
         Print_Error ("mdart: error: " & Ada.Exceptions.Exception_Message (E));
         return 1;
      when E : M_Dart.Scene_Files.Scene_Error =>
         Mdart_Live.Stop_Viewers (0.0);
         Print_Error (Ada.Exceptions.Exception_Message (E));
         return 1;
      when E : M_Dart.Rendering.Control.State_Error
             | M_Dart.Radiosity.Files.Format_Error =>
         Mdart_Live.Stop_Viewers (0.0);
         Print_Error ("mdart: error: " & Ada.Exceptions.Exception_Message (E));
         return 1;
      when others =>
         --  The preview's and checkpoints' tasks must not keep the program
         --  alive, nor the terminal broken.
         Mdart_Live.Stop_Viewers (0.0);
         raise;
   end Render;

   function Check return Status is
      use Check_Options;
      use M_Dart;
      Parsed : Parsed_Arguments;
      W      : Scenes.World;
   begin
      if not Parse (Parser, Parsed) then
         return 2;
      end if;
      declare
         Path : constant String := To_String (Scene.Get (Parsed));
      begin
         Scene_Files.Load (Path, W);
         Print_Warnings (W);
         Put_Line (Path & ": ok");
         Put_Line (Scene_Summary.Summary (W));
      end;
      return 0;
   exception
      when E : M_Dart.Scene_Files.Scene_Error =>
         Print_Error (Ada.Exceptions.Exception_Message (E));
         return 1;
   end Check;

end Mdart_Commands;
