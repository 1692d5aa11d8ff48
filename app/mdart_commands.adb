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
with M_Dart.Random;
with M_Dart.Sphere_Tracer;
with M_Dart.StdTypes;       use M_Dart.StdTypes;

package body Mdart_Commands is

   use Ada.Text_IO;

   Max_Side : constant := 16_384;
   --  The largest width or height accepted on the command line.

   type Resolution is record
      Width, Height : Positive;
   end record;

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

   function To_Seed (Text : String) return Natural is
   begin
      return Natural'Value (Text);
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a whole number >= 0, got '"
           & Text & "'";
   end To_Seed;

   function To_Stops (Text : String) return LARGE_FLOAT is
      Value : LARGE_FLOAT;
   begin
      Value := LARGE_FLOAT'Value (Text);
      if abs Value > 64.0 then
         raise Constraint_Error;
      end if;
      return Value;
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a number of stops between -64"
           & " and 64, got '" & Text & "'";
   end To_Stops;

   function To_Mapper (Text : String) return M_Dart.Colors.Tone_Mapper is
   begin
      if Text = "clamp" then
         return M_Dart.Colors.Clamp_Tone;
      elsif Text = "reinhard" then
         return M_Dart.Colors.Reinhard;
      elsif Text = "aces" then
         return M_Dart.Colors.ACES;
      end if;
      raise Opt_Parse_Error with "expected clamp, reinhard or aces, got '"
        & Text & "'";
   end To_Mapper;

   function Stderr_Is_Terminal return Boolean is
      function Isatty (Fd : Interfaces.C.int) return Interfaces.C.int
        with Import, Convention => C, External_Name => "isatty";
      use type Interfaces.C.int;
   begin
      return Isatty (2) /= 0;
   end Stderr_Is_Terminal;

   package Render_Options is
      Parser : Argument_Parser := Create_Argument_Parser
        (Help         => "Render the built-in default scene: a few spheres"
                         & " and ellipsoids placed by affine transformations,"
                         & " lit by a point light (book chapter 7).",
         Command_Name => "mdart render");

      package Output is new Parse_Option
        (Parser, "-o", "--output", "the picture to write; its extension"
         & " picks the format: .png .ppm (tone-mapped sRGB), .pfm .hdr"
         & " (linear); default render.png",
         Unbounded_String, Default_Val => To_Unbounded_String ("render.png"));

      package Size is new Parse_Option
        (Parser, "", "--resolution", "width x height in pixels, e.g."
         & " 800x600; default 640x480",
         Resolution, Convert => To_Resolution, Default_Val => (640, 480));

      package Samples is new Parse_Option
        (Parser, "", "--spp", "samples per pixel (a square number gives"
         & " jittered strata); default 16",
         Positive, Convert => To_Positive, Default_Val => 16);

      package Seed is new Parse_Option
        (Parser, "", "--seed", "the seed of every random sample; default 1",
         Natural, Convert => To_Seed, Default_Val => 1);

      package Tone is new Parse_Option
        (Parser, "", "--tone-map", "clamp, reinhard or aces (default)",
         M_Dart.Colors.Tone_Mapper, Convert => To_Mapper,
         Default_Val => M_Dart.Colors.ACES);

      package Exposure is new Parse_Option
        (Parser, "", "--exposure", "exposure in stops; default 0",
         LARGE_FLOAT, Convert => To_Stops, Default_Val => 0.0);

      package Quiet is new Parse_Flag
        (Parser, "-q", "--quiet", "no progress on standard error");
   end Render_Options;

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
      Arguments : constant XString_Array := Arguments_After_Command;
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

   function Render return Status is
      use Render_Options;
      use M_Dart;
      Parsed : Parsed_Arguments;
   begin
      if not Parse (Parser, Parsed) then
         return 2;
      end if;

      declare
         Path   : constant String := To_String (Output.Get (Parsed));
         Res    : constant Resolution := Size.Get (Parsed);
         Canvas : Graphics.File_Canvases.File_Canvas;
         Scene  : constant Sphere_Tracer.Scene := Sphere_Tracer.Default_Scene;
      begin
         Canvas.Initialize
           (Res.Width, Res.Height, Path,
            Transform     => (Exposure => Exposure.Get (Parsed),
                              Mapper   => Tone.Get (Parsed)),
            Show_Progress =>
              not Quiet.Get (Parsed) and then Stderr_Is_Terminal);
         Sphere_Tracer.Render
           (Scene, Sphere_Tracer.Default_Camera
                     (LARGE_FLOAT (Res.Width) / LARGE_FLOAT (Res.Height)),
            Canvas,
            Samples_Per_Pixel => Samples.Get (Parsed),
            Seed              => Random.Unsigned_64 (Seed.Get (Parsed)));
         Canvas.Finish;
         return 0;
      end;
   exception
      when E : Images.Output_Error | Images.Format_Error =>
         Put_Line (Standard_Error,
                   "mdart: error: " & Ada.Exceptions.Exception_Message (E));
         return 1;
   end Render;

end Mdart_Commands;
