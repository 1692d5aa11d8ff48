with Ada.Characters.Handling;
with Ada.Command_Line;
with Ada.Exceptions;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with Ada.Text_IO;
with Interfaces.C;
with GNATCOLL.Opt_Parse;    use GNATCOLL.Opt_Parse;
with GNATCOLL.Strings;     use GNATCOLL.Strings;
with M_Dart.Colors;
with M_Dart.Graphics.File_Canvases;
with M_Dart.Images;
with M_Dart.Materials;
with M_Dart.Random;
with M_Dart.Rendering;
with M_Dart.Scene_Files;
with M_Dart.Scenes;
with M_Dart.Sphere_Tracer;
with M_Dart.StdTypes;       use M_Dart.StdTypes;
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
        (Parser, "", "--integrator", "raycast (the one there is yet),"
         & " whitted, arealight, path, ao, radiosity",
         Integrator_Option, Convert => To_Integrator, Default_Val => Unset);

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

      package Quiet is new Parse_Flag
        (Parser, "-q", "--quiet", "no progress or statistics on standard"
         & " error");
   end Render_Options;

   package Check_Options is
      Parser : Argument_Parser := Create_Argument_Parser
        (Help         => "Parse and validate a scene file and print what"
                         & " it holds, without rendering.",
         Command_Name => "mdart check");

      package Scene is new Parse_Positional_Arg
        (Parser, "scene", "the scene file (.mdart)", Unbounded_String);
   end Check_Options;

   function Arguments_After_Command return XString_Array is
      use Ada.Command_Line;
   begin
      return Result : XString_Array (1 .. Argument_Count - 1) do
         for I in Result'Range loop
            Result (I) := GNATCOLL.Strings.To_XString (Argument (I + 1));
         end loop;
      end return;
   end Arguments_After_Command;

   function Parse
     (Parser : in out Argument_Parser; Parsed : out Parsed_Arguments)
      return Boolean
   is
      Arguments  : constant XString_Array := Arguments_After_Command;
      Wants_Help : Boolean := False;
      OK         : Boolean;
   begin
      for A of Arguments loop
         Wants_Help := Wants_Help or else A = "--help" or else A = "-h";
      end loop;
      --  Opt_Parse prints its one-line complaint on the current output:
      --  send it to standard error, but leave --help on standard output.
      if not Wants_Help then
         Set_Output (Standard_Error);
      end if;
      OK := Parser.Parse (Arguments, Parsed);
      Set_Output (Standard_Output);
      return OK;
   end Parse;
   --  Parse the arguments after the command word; on a mistake, one line on
   --  standard error and False.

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
         if not Is_Shaded_Exactly (M.Kind) and then M.Kind /= Emissive
           and then not Warned (M.Kind)
         then
            Warned (M.Kind) := True;
            Put_Line (Standard_Error,
                      "mdart: warning: the raycast integrator shades "
                      & Ada.Characters.Handling.To_Lower (M.Kind'Image)
                      & " materials by a diffuse approximation");
         end if;
      end loop;
   end Warn_About_Materials;
   --  One warning per material kind that the ray-cast integrator does not
   --  shade as defined.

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

   function Render_Scene
     (Parsed : Parsed_Arguments; Scene_Path : String) return Status
   is
      use Render_Options;
      use M_Dart;
      W : Scenes.World;
   begin
      Scene_Files.Load (Scene_Path, W);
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
      if Integrator.Get (Parsed) not in Unset | Raycast then
         Put_Line (Standard_Error,
                   "mdart: warning: the "
                   & Ada.Characters.Handling.To_Lower
                       (Integrator.Get (Parsed)'Image)
                   & " integrator is not implemented yet: raycast is used");
      end if;
      Warn_About_Materials (W);

      declare
         Path   : constant String := To_String (W.Settings.Output);
         Canvas : Graphics.File_Canvases.File_Canvas;
         Stats  : Rendering.Statistics;
         Quiet_Run : constant Boolean := Quiet.Get (Parsed);
      begin
         Canvas.Initialize
           (W.Settings.Width, W.Settings.Height, Path,
            Transform     => (Exposure => W.Settings.Exposure,
                              Mapper   => W.Settings.Tone),
            Show_Progress => not Quiet_Run and then Stderr_Is_Terminal);
         Rendering.Render (W, Canvas, Stats, Threads.Get (Parsed));
         Canvas.Finish;
         if not Quiet_Run then
            Put_Line (Standard_Error,
                      "mdart: wrote " & Path & " ("
                      & Trim (Long_Long_Integer (W.Settings.Width)) & "x"
                      & Trim (Long_Long_Integer (W.Settings.Height)) & ", "
                      & Trim (Long_Long_Integer (W.Settings.Samples))
                      & " spp, " & Trim (Stats.Camera_Rays)
                      & " camera rays in"
                      & Duration'Image (Stats.Seconds) & " s on"
                      & Stats.Threads'Image & " threads)");
         end if;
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
         elsif Given'Length = 0 then
            return Render_Default (Parsed);
         else
            return Render_Scene (Parsed, To_String (Given (Given'First)));
         end if;
      end;
   exception
      when E : M_Dart.Images.Output_Error | M_Dart.Images.Format_Error =>
         Print_Error ("mdart: error: " & Ada.Exceptions.Exception_Message (E));
         return 1;
      when E : M_Dart.Scene_Files.Scene_Error =>
         Print_Error (Ada.Exceptions.Exception_Message (E));
         return 1;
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
