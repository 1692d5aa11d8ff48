with Ada.Strings.Unbounded;
with GNAT.OS_Lib;
with M_Dart.Cameras;
with M_Dart.Images.Files;
with M_Dart.Random;
with M_Dart.Scene_Files.Parsing.Looks;

package body M_Dart.Scene_Files.Parsing.Setup is

   use Scenes;
   use type Cameras.Projection;

   --------------
   -- Settings --
   --------------

   Keys : constant String :=
     "resolution samples sampler filter integrator max_depth "
     & "russian_roulette background tone_map exposure output seed radiosity"
     & " acceleration clamp";

   generic
      type Kind is (<>);
      Words : String;
      --  The scene language's names of the values of Kind, in their order.
   function Enumerated (P : in out Parser; Name : String) return Kind;
   --  One of Words (Choice (P, Name, Words)) as the value of Kind in the
   --  same place: the settings whose values are enumerations.

   function Enumerated (P : in out Parser; Name : String) return Kind is
     (Kind'Val (Kind'Pos (Kind'First) + Word_Number (Words, Choice (P, Name,
                                                                     Words))
                - 1));

   function Sampler is new Enumerated
     (Sampler_Kind,
      "random regular jittered nrooks multijittered hammersley sobol");
   function Filter is new Enumerated
     (Filter_Kind, "box tent gaussian mitchell");
   function Integrator is new Enumerated
     (Integrator_Kind, "raycast whitted arealight path ao radiosity");
   function Tone_Map is new Enumerated
     (Colors.Tone_Mapper, "clamp reinhard aces");
   function Acceleration is new Enumerated
     (Acceleration_Kind, "bvh grid none");
   function Form_Factor is new Enumerated
     (Form_Factor_Method, "raycast hemicube");
   function Solver is new Enumerated
     (Radiosity_Solver, "progressive gauss_seidel");

   procedure Radiosity_Block (P : in out Parser; S : in out Settings_Record)
   is
      Opened : constant Positive := P.Pos - 1;
      --  The word `radiosity`, already read.
      Seen   : Seen_Maps.Map;

      procedure Own (P : in out Parser; Name : String; Name_At : Positive) is
         pragma Unreferenced (Name_At);
      begin
         if Name = "patch_size" then
            S.Patch_Size := Positive_Number (P, Name);
         elsif Name = "iterations" then
            S.Iterations :=
              Positive (Whole_Number (P, Name, 1.0, 1_000_000.0));
         elsif Name = "tolerance" then
            S.Tolerance := Positive_Number (P, Name);
         elsif Name = "form_factor" then
            S.Form_Factor := Form_Factor (P, "form factor method");
         elsif Name = "solver" then
            S.Solver := Solver (P, "radiosity solver");
         elsif Name = "subdivide" then
            S.Subdivide := Natural (Whole_Number (P, Name, 0.0, 8.0));
         elsif Name = "gather" then
            S.Gather_Rays := Positive (Whole_Number (P, Name, 1.0, 4096.0));
         else
            S.Final_Gather := Boolean_Value (P, Name);
         end if;
      end Own;

      procedure Read is new Parameters (Own);
   begin
      Expect (P, Left_Brace, "after 'radiosity'");
      Read (P, Opened, "radiosity block", "radiosity",
            "patch_size iterations tolerance final_gather form_factor"
            & " solver subdivide gather", Seen);
   end Radiosity_Block;

   procedure Settings_Statement (P : in out Parser) is
      S      : Settings_Record := P.World.Settings;
      Seen   : Seen_Maps.Map;
      Opened : Positive;

      procedure Own (P : in out Parser; Name : String; Name_At : Positive) is
         pragma Unreferenced (Name_At);
         Value_At : constant Positive := P.Pos;
         --  For warnings about the value: its first token.
      begin
         if Name = "resolution" then
            S.Width := Positive (Whole_Number (P, "resolution", 1.0,
                                               65_536.0, As_Term => True));
            S.Height := Positive (Whole_Number (P, "resolution", 1.0,
                                                65_536.0));
         elsif Name = "samples" then
            S.Samples := Positive (Whole_Number (P, Name, 1.0,
                                                 1_000_000.0));
         elsif Name = "sampler" then
            S.Sampler := Sampler (P, "sampler");
         elsif Name = "filter" then
            S.Filter := Filter (P, "filter");
            if Starts_Value (P) then
               S.Filter_Radius := Positive_Number (P, "filter radius");
            end if;
         elsif Name = "integrator" then
            S.Integrator := Integrator (P, "integrator");
         elsif Name = "max_depth" then
            S.Max_Depth := Natural (Whole_Number (P, Name, 0.0, 1000.0));
         elsif Name = "russian_roulette" then
            S.Russian_Roulette :=
              Natural (Whole_Number (P, Name, 0.0, 1000.0));
         elsif Name = "clamp" then
            S.Clamp := Non_Negative (P, Name);
         elsif Name = "background" then
            S.Background := Looks.Plain_Color (P, Name);
         elsif Name = "tone_map" then
            S.Tone := Tone_Map (P, "tone mapper");
         elsif Name = "exposure" then
            S.Exposure := Number (P, Name);
         elsif Name = "output" then
            declare
               Path : constant String :=
                 Path_Of (P, P.Pos, String_Value (P, Name));
            begin
               if not Images.Files.Is_Supported_Output (Path) then
                  Fail (P, Value_At, "unknown output format of '" & Path
                        & "' (use .png, .ppm, .pfm, .hdr or .exr)");
               elsif GNAT.OS_Lib.Is_Directory (Path) then
                  Fail (P, Value_At, "output '" & Path & "' is a folder:"
                        & " give a file name (e.g. '" & Path
                        & "/render.png')");
               end if;
               for I in 1 .. Natural (P.Stream.Files.Length) loop
                  --  The scene file and its includes, by any name.
                  declare
                     Source : constant String :=
                       Ada.Strings.Unbounded.To_String
                         (P.Stream.Files.Element (I).Name);
                  begin
                     if GNAT.OS_Lib.Is_Regular_File (Path)
                       and then GNAT.OS_Lib.Is_Regular_File (Source)
                       and then GNAT.OS_Lib.Normalize_Pathname
                                  (Path, Resolve_Links => True)
                                = GNAT.OS_Lib.Normalize_Pathname
                                    (Source, Resolve_Links => True)
                     then
                        Fail (P, Value_At, "output '" & Path & "' is the"
                              & (if I = 1 then " scene file itself"
                                 else " included file " & Source)
                              & ": it would be overwritten (give a picture"
                              & " name, e.g. 'render.png')");
                     end if;
                  end;
               end loop;
               S.Output := Ada.Strings.Unbounded.To_Unbounded_String (Path);
            end;
         elsif Name = "seed" then
            S.Seed := Random.Unsigned_64
              (Whole_Number (P, Name, 0.0, 2.0 ** 53));
         elsif Name = "acceleration" then
            S.Acceleration := Acceleration (P, "acceleration");
         else
            Radiosity_Block (P, S);
         end if;
      end Own;

      procedure Read is new Parameters (Own);
   begin
      Check_Only_One (P, P.Settings_At, "these settings are", "settings",
                      "settings");
      P.Settings_At := P.Pos;
      Opened := Block_Open (P, "settings");
      Read (P, Opened, "settings", "the settings", Keys, Seen);
      P.World.Settings := S;
   end Settings_Statement;

   ------------
   -- Camera --
   ------------

   procedure Camera_Statement (P : in out Parser) is
      Cam     : Camera_Description;
      Seen    : Seen_Maps.Map;
      Kind_At : Positive;
      Opened  : Positive;
      Direction : Vector3D := ConstructVector3D (0.0, 0.0, -1.0);
      Has_Direction : Boolean := False;
      View_At, Up_At, Position_At : Natural := 0;
   begin
      Check_Only_One (P, P.Camera_At, "this camera is", "camera",
                      "a camera");
      P.Camera_At := P.Pos;
      Advance (P);
      Kind_At := P.Pos;
      declare
         What  : constant String :=
           Choice (P, "camera kind",
                   "perspective orthographic fisheye spherical");
         Kind  : constant Cameras.Projection :=
           (if What = "perspective" then Cameras.Perspective
            elsif What = "orthographic" then Cameras.Orthographic
            elsif What = "fisheye" then Cameras.Fisheye
            else Cameras.Spherical);
         Valid : constant String := "position look_at direction up"
           & (if What = "perspective" then " fov aperture focus_distance"
              elsif What = "orthographic" then " width"
              elsif What = "fisheye" then " fov"
              else "");

         procedure Own (P : in out Parser; Name : String; Name_At : Positive)
         is
         begin
            if (Name = "look_at" and then Seen.Contains ("direction"))
              or else (Name = "direction" and then Seen.Contains ("look_at"))
            then
               Fail (P, Name_At, "the camera takes either 'look_at' or "
                     & "'direction', not both");
            end if;
            if Name = "position" then
               Position_At := P.Pos;
               Cam.Position := Point (P, Name);
            elsif Name = "look_at" then
               View_At := P.Pos;
               Cam.Look_At := Point (P, Name);
            elsif Name = "direction" then
               View_At := P.Pos;
               Direction := Nonzero_Vector (P, Name);
               Has_Direction := True;
            elsif Name = "up" then
               Up_At := P.Pos;
               Cam.Up := Nonzero_Vector (P, Name);
            elsif Name = "fov" then
               declare
                  Start : constant Positive := P.Pos;
                  Limit : constant LARGE_FLOAT :=
                    (if What = "fisheye" then 360.0 else 180.0);
               begin
                  Cam.Fov := Number (P, Name);
                  if Cam.Fov <= 0.0 or else Cam.Fov > Limit
                    or else (What = "perspective" and then Cam.Fov = Limit)
                  then
                     Fail (P, Start, "'fov' must be between 0 and "
                           & Image (Limit) & " degrees"
                           & (if What = "perspective" then " (exclusive)"
                              else "")
                           & ", not " & Image (Cam.Fov));
                  end if;
               end;
            elsif Name = "aperture" then
               Cam.Aperture := Non_Negative (P, Name);
            elsif Name = "focus_distance" then
               Cam.Focus_Distance := Positive_Number (P, Name);
            else
               pragma Assert (Name = "width");
               Cam.Width := Positive_Number (P, Name);
            end if;
         end Own;

         procedure Read is new Parameters (Own);
      begin
         Cam.Kind := Kind;
         if Kind = Cameras.Fisheye then
            Cam.Fov := Cameras.Default_Fisheye_Fov;
         end if;
         P.Pos := Kind_At;
         Opened := Block_Open (P, What & " camera");
         Read (P, Opened, What & " camera", "a " & What & " camera", Valid,
               Seen);
         if Has_Direction then
            Cam.Look_At := Cam.Position + Direction;
         elsif not (Distance (Cam.Position, Cam.Look_At) > 0.0) then
            Fail (P, (if View_At /= 0 then View_At
                      elsif Position_At /= 0 then Position_At else Opened),
                  "the camera's 'position' and 'look_at' are the same "
                  & "point");
         end if;
         declare
            View : constant Vector3D := Cam.Look_At - Cam.Position;
            Side : constant Vector3D := View ** Cam.Up;
         begin
            if not (Length_Squared (Side)
                    > 1.0E-18 * Length_Squared (View)
                              * Length_Squared (Cam.Up))
            then
               Fail (P, (if Up_At = 0 then Opened else Up_At),
                     "the camera's 'up' is parallel to its viewing "
                     & "direction");
            end if;
         end;
      end;
      P.World.Camera := Cam;
   end Camera_Statement;

end M_Dart.Scene_Files.Parsing.Setup;
