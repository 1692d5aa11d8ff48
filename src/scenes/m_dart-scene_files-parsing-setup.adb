with Ada.Strings.Unbounded;
with M_Dart.Cameras;
with M_Dart.Images.Files;
with M_Dart.Random;
with M_Dart.Scene_Files.Parsing.Looks;

package body M_Dart.Scene_Files.Parsing.Setup is

   use Scenes;

   --------------
   -- Settings --
   --------------

   Keys : constant String :=
     "resolution samples sampler filter integrator max_depth "
     & "russian_roulette background tone_map exposure output seed radiosity";

   procedure Radiosity_Block (P : in out Parser; S : in out Settings_Record)
   is
      Opened : constant Positive := P.Pos - 1;
      --  The word `radiosity`, already read.
      Seen   : Seen_Maps.Map;
      Valid  : constant String :=
        "patch_size iterations tolerance final_gather";
   begin
      Expect (P, Left_Brace, "after 'radiosity'");
      while Block_Continues (P, Opened, "radiosity block") loop
         declare
            Name_At : constant Positive := P.Pos;
            Name    : constant String :=
              Parameter_Name (P, "radiosity block");
         begin
            if not Contains_Word (Valid, Name) then
               Unknown_Parameter (P, Name_At, "radiosity", Valid);
            end if;
            Once (P, Seen, Name, Name_At);
            if Name = "patch_size" then
               S.Patch_Size := Positive_Number (P, Name);
            elsif Name = "iterations" then
               S.Iterations :=
                 Positive (Whole_Number (P, Name, 1.0, 1_000_000.0));
            elsif Name = "tolerance" then
               S.Tolerance := Positive_Number (P, Name);
            else
               S.Final_Gather := Boolean_Value (P, Name);
            end if;
         end;
      end loop;
      Advance (P);
   end Radiosity_Block;

   procedure Settings_Statement (P : in out Parser) is
      S      : Settings_Record := P.World.Settings;
      Seen   : Seen_Maps.Map;
      Opened : Positive;
   begin
      if P.Settings_At = P.Pos then
         Fail_Here (P, "these settings are in a loop that makes more than "
                    & "one pass: a scene has at most one settings");
      elsif P.Settings_At /= 0 then
         Fail_Here (P, "the scene has settings already (at "
                    & Line_Of (P, P.Settings_At, P.Pos) & ")");
      end if;
      P.Settings_At := P.Pos;
      Opened := Block_Open (P, "settings");
      while Block_Continues (P, Opened, "settings") loop
         declare
            Name_At : constant Positive := P.Pos;
            Name    : constant String := Parameter_Name (P, "settings");
         begin
            if not Contains_Word (Keys, Name) then
               Unknown_Parameter (P, Name_At, "the settings", Keys);
            end if;
            Once (P, Seen, Name, Name_At);
            if Name = "resolution" then
               S.Width := Positive (Whole_Number (P, "resolution", 1.0,
                                                  65_536.0, As_Term => True));
               S.Height := Positive (Whole_Number (P, "resolution", 1.0,
                                                   65_536.0));
            elsif Name = "samples" then
               S.Samples := Positive (Whole_Number (P, Name, 1.0,
                                                    1_000_000.0));
            elsif Name = "sampler" then
               declare
                  Kind_At : constant Positive := P.Pos;
                  K : constant String :=
                    Choice (P, "sampler", "random regular jittered nrooks "
                            & "multijittered hammersley sobol");
               begin
                  S.Sampler :=
                    (if K = "random" then Random_Sampler
                     elsif K = "regular" then Regular
                     elsif K = "jittered" then Jittered
                     elsif K = "nrooks" then N_Rooks
                     elsif K = "multijittered" then Multi_Jittered
                     elsif K = "hammersley" then Hammersley
                     else Sobol);
                  if S.Sampler /= Multi_Jittered then
                     Warn (P, Kind_At, "the " & K & " sampler is not "
                           & "implemented yet: the default sampler is used");
                  end if;
               end;
            elsif Name = "filter" then
               declare
                  Kind_At : constant Positive := P.Pos;
                  K : constant String :=
                    Choice (P, "filter", "box tent gaussian mitchell");
               begin
                  S.Filter :=
                    (if K = "box" then Box_Filter
                     elsif K = "tent" then Tent
                     elsif K = "gaussian" then Gaussian
                     else Mitchell);
                  if Starts_Value (P) then
                     S.Filter_Radius := Positive_Number (P, "filter radius");
                  end if;
                  if S.Filter /= Box_Filter or else S.Filter_Radius /= 0.5
                  then
                     Warn (P, Kind_At, "the filter " & K & " "
                           & Image (S.Filter_Radius) & " is not implemented "
                           & "yet: the samples of each pixel are averaged "
                           & "(box 0.5)");
                  end if;
               end;
            elsif Name = "integrator" then
               declare
                  Kind_At : constant Positive := P.Pos;
                  K : constant String :=
                    Choice (P, "integrator", "raycast whitted arealight path"
                            & " ao radiosity");
               begin
                  S.Integrator :=
                    (if K = "raycast" then Ray_Cast
                     elsif K = "whitted" then Whitted
                     elsif K = "arealight" then Area_Light
                     elsif K = "path" then Path
                     elsif K = "ao" then Ambient_Occlusion
                     else Radiosity);
                  if S.Integrator /= Ray_Cast then
                     Warn (P, Kind_At, "the " & K & " integrator is not "
                           & "implemented yet: raycast is used");
                  end if;
               end;
            elsif Name = "max_depth" then
               S.Max_Depth := Natural (Whole_Number (P, Name, 0.0, 1000.0));
            elsif Name = "russian_roulette" then
               S.Russian_Roulette :=
                 Natural (Whole_Number (P, Name, 0.0, 1000.0));
            elsif Name = "background" then
               S.Background := Looks.Plain_Color (P, Name);
            elsif Name = "tone_map" then
               declare
                  K : constant String :=
                    Choice (P, "tone mapper", "clamp reinhard aces");
               begin
                  S.Tone := (if K = "clamp" then Colors.Clamp_Tone
                             elsif K = "reinhard" then Colors.Reinhard
                             else Colors.ACES);
               end;
            elsif Name = "exposure" then
               S.Exposure := Number (P, Name);
            elsif Name = "output" then
               declare
                  File_At : constant Positive := P.Pos;
                  Path    : constant String :=
                    Path_Of (P, P.Pos, String_Value (P, Name));
               begin
                  if not Images.Files.Is_Supported_Output (Path) then
                     Fail (P, File_At, "unknown output format of '" & Path
                           & "' (use .png, .ppm, .pfm or .hdr)");
                  end if;
                  S.Output := Ada.Strings.Unbounded.To_Unbounded_String
                    (Path);
               end;
            elsif Name = "seed" then
               S.Seed := Random.Unsigned_64
                 (Whole_Number (P, Name, 0.0, 2.0 ** 53));
            else
               Radiosity_Block (P, S);
            end if;
         end;
      end loop;
      Advance (P);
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
      if P.Camera_At = P.Pos then
         Fail_Here (P, "this camera is in a loop that makes more than one "
                    & "pass: a scene has at most one camera");
      elsif P.Camera_At /= 0 then
         Fail_Here (P, "the scene has a camera already (at "
                    & Line_Of (P, P.Camera_At, P.Pos) & ")");
      end if;
      P.Camera_At := P.Pos;
      Advance (P);
      Kind_At := P.Pos;
      declare
         What  : constant String :=
           Choice (P, "camera kind",
                   "perspective orthographic fisheye spherical");
         Valid : constant String := "position look_at direction up"
           & (if What = "perspective" then " fov aperture focus_distance"
              elsif What = "orthographic" then " width"
              elsif What = "fisheye" then " fov"
              else "");
      begin
         P.Pos := Kind_At;
         Opened := Block_Open (P, What & " camera");
         while Block_Continues (P, Opened, What & " camera") loop
            declare
               Name_At : constant Positive := P.Pos;
               Name    : constant String :=
                 Parameter_Name (P, What & " camera");
            begin
               if not Contains_Word (Valid, Name) then
                  Unknown_Parameter (P, Name_At, "a " & What & " camera",
                                     Valid);
               end if;
               Once (P, Seen, Name, Name_At);
               if (Name = "look_at" and then Seen.Contains ("direction"))
                 or else (Name = "direction"
                          and then Seen.Contains ("look_at"))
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
                  declare
                     Ignored : constant LARGE_FLOAT :=
                       Positive_Number (P, Name);
                  begin
                     null;
                  end;
               end if;
            end;
         end loop;
         Advance (P);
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
         if What /= "perspective" then
            Warn (P, Kind_At, What & " cameras are not rendered yet: a "
                  & "perspective camera with the same position and "
                  & "direction is used (fov" & " "
                  & Image (Cameras.Default_Fov) & ")");
            Cam.Fov := Cameras.Default_Fov;
         end if;
      end;
      P.World.Camera := Cam;
   end Camera_Statement;

end M_Dart.Scene_Files.Parsing.Setup;
