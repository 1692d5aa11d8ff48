with Ada.Characters.Handling;
with Ada.Exceptions;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with Ada.Unchecked_Deallocation;
with M_Dart.Images.Files;
with M_Dart.Lights;
with M_Dart.Materials;
with M_Dart.Scene_Files.Parsing.Shapes;

package body M_Dart.Scene_Files.Parsing.Looks is

   function Color_Image (C : RGB_Color) return String is
     (Image (Value'(3, C.R, C.G, C.B)));

   ------------
   -- Colors --
   ------------

   function Plain_Color (P : in out Parser; Name : String) return RGB_Color
   is
      Start : constant Positive := P.Pos;
      V     : constant Vector3D := Vector (P, Name);
      C     : constant RGB_Color := (GetX (V), GetY (V), GetZ (V));
   begin
      if C.R < 0.0 or else C.G < 0.0 or else C.B < 0.0 then
         Fail (P, Start, "the color '" & Name & "' must not have negative "
               & "components (got " & Color_Image (C) & ")");
      end if;
      return C;
   end Plain_Color;

   function Texture (P : in out Parser) return Textures.Texture_Id;
   --  An inline or named texture's block, at its kind: the texture, added
   --  to the world's table.

   procedure Color
     (P       : in out Parser;
      Name    : String;
      C       : in out RGB_Color;
      Texture : in out Textures.Texture_Id) is
   begin
      if Kind (P) = Identifier then
         declare
            Word : constant String := Current_Text (P);
         begin
            if Contains_Word (Texture_Kinds, Word)
              and then Peek_Kind (P) = Left_Brace
            then
               Texture := Looks.Texture (P);
               return;
            elsif P.Symbols.Contains (Word)
              and then P.Symbols.Element (Word).Kind = Texture_Symbol
            then
               Advance (P);
               Texture := P.Symbols.Element (Word).Texture;
               return;
            end if;
         end;
      end if;
      C := Plain_Color (P, Name);
      Texture := Textures.No_Texture;
   end Color;

   --------------
   -- Textures --
   --------------

   function Without (List, Word : String) return String is
      Result : Unbounded_String;

      procedure Keep (Candidate : String) is
      begin
         if Candidate /= Word then
            Append (Result, (if Length (Result) = 0 then "" else " ")
                    & Candidate);
         end if;
      end Keep;
   begin
      For_Each_Word (List, Keep'Access);
      return To_String (Result);
   end Without;
   --  The names of List other than Word.

   function Is_8_Bit (Path : String) return Boolean is
      Lower : constant String := Ada.Characters.Handling.To_Lower (Path);
   begin
      return Lower'Length >= 4
        and then Lower (Lower'Last - 3 .. Lower'Last)
                 in ".png" | ".ppm" | ".pgm" | ".pbm" | ".pnm";
   end Is_8_Bit;
   --  Whether Path names an 8-bit (sRGB-encoded) picture format.

   type Texel_Store is access Textures.Texel_Array;
   --  Where a picture's texels are decoded, before Textures.Make_Picture
   --  copies them into its pyramid.
   procedure Free is
     new Ada.Unchecked_Deallocation (Textures.Texel_Array, Texel_Store);

   function Picture_Of
     (P : in out Parser; Path : String; SRGB : Boolean; File_At : Positive)
      return Textures.Picture
   is
      Raw : constant Boolean := not SRGB and then Is_8_Bit (Path);
      Key : constant String := (if Raw then "raw:" else "srgb:") & Path;
   begin
      --  Each file is decoded once (per decoding), whatever the number of
      --  textures that name it.
      for I in 1 .. Natural (P.World.Texture_Files.Length) loop
         if To_String (P.World.Texture_Files.Element (I)) = Key then
            return P.World.Texture_Pictures.Element (I);
         end if;
      end loop;
      Scenes.Add_Input (P.World, Path, Scenes.Picture_File);
      declare
         Img : constant Images.Image := Images.Files.Read (Path);
      begin
         if Img.Width = 0 or else Img.Height = 0 then
            Fail (P, File_At, "texture file '" & Path & "' is empty");
         end if;
         declare
            Texels : Texel_Store :=
              new Textures.Texel_Array (0 .. Img.Width * Img.Height - 1);
            --  On the heap: a large picture does not fit on the stack.
            Result : Textures.Picture;
         begin
            for Y in 0 .. Img.Height - 1 loop
               for X in 0 .. Img.Width - 1 loop
                  declare
                     C : constant RGB_Color := Img.Get (X, Y);
                  begin
                     --  Read decodes 8-bit files from sRGB: srgb false
                     --  takes their codes / 255 as they are.
                     Texels (Y * Img.Width + X) :=
                       (if Raw then (Linear_To_SRGB (C.R),
                                     Linear_To_SRGB (C.G),
                                     Linear_To_SRGB (C.B))
                        else C);
                  end;
               end loop;
            end loop;
            --  The mip pyramid is built here, once per file.
            Result := Textures.Make_Picture (Img.Width, Img.Height,
                                             Texels.all);
            Free (Texels);
            P.World.Texture_Files.Append (To_Unbounded_String (Key));
            P.World.Texture_Pictures.Append (Result);
            return Result;
         end;
      end;
   exception
      when E : Images.Format_Error =>
         Fail (P, File_At, Ada.Exceptions.Exception_Message (E));
   end Picture_Of;

   procedure Check_Picture_File
     (P : in out Parser; Name : String; File_At : Positive) is
   begin
      if not File_Exists (Name) then
         Fail (P, File_At, "texture file '" & Name & "' not found");
      elsif not Images.Files.Is_Supported_Input (Name) then
         Fail (P, File_At, "unknown picture format of '" & Name
               & "' (use .png, .ppm, .pfm or .hdr)");
      end if;
   end Check_Picture_File;

   function Image_Texture
     (P : in out Parser; Path : String; File_At : Positive;
      SRGB : Boolean := True) return Textures.Texture_Id
   is
      Tex : Textures.Texture := Textures.Default (Textures.Image);
      Id  : Textures.Texture_Id;
   begin
      Check_Picture_File (P, Path, File_At);
      Tex.Pic := Picture_Of (P, Path, SRGB, File_At);
      Textures.Add (P.World.Textures, Tex, Id);
      return Id;
   end Image_Texture;

   function Texture (P : in out Parser) return Textures.Texture_Id is
      use Textures;
      Entered  : constant Boolean := Enter_Level (P);
      pragma Unreferenced (Entered);
      What     : constant String := Current_Text (P);
      Opened   : constant Positive := Block_Open (P, What & " texture");
      Seen     : Seen_Maps.Map;
      Valid    : constant String :=
        (if What = "checker" then "even odd size"
         elsif What = "checker2d" then "even odd scale"
         elsif What = "image" then "file mapping filter srgb"
         elsif What in "noise" | "turbulence" then
            "color1 color2 scale octaves"
         elsif What = "marble" then "color1 color2 scale turbulence octaves"
         elsif What = "wood" then "color1 color2 scale rings turbulence"
         elsif What = "granite" then "color1 color2 scale"
         else "from to direction");
      --  Only the checker2d's 'scale' is its own (a pair): the others'
      --  is the transformation of the pattern.
      Tex      : Textures.Texture;
      File_At  : Natural := 0;
      Path     : Unbounded_String;
      SRGB     : Boolean := True;
      Id       : Texture_Id;

      procedure Own (P : in out Parser; Name : String; Name_At : Positive) is
         pragma Unreferenced (Name_At);
      begin
         if Name in "even" | "color1" | "from" then
            Color (P, Name, Tex.Color_1, Tex.Child_1);
         elsif Name in "odd" | "color2" | "to" then
            Color (P, Name, Tex.Color_2, Tex.Child_2);
         elsif Name = "size" then
            Tex.Size := Positive_Number (P, Name);
         elsif Name = "rings" then
            Tex.Rings := Positive_Number (P, Name);
         elsif Name = "turbulence" then
            Tex.Strength := Non_Negative (P, Name);
         elsif Name = "octaves" then
            Tex.Octaves := Positive (Whole_Number (P, Name, 1.0, 16.0));
         elsif Name = "scale" then
            declare
               Start : constant Positive := P.Pos;
               S     : constant Value := Pair (P, Name);
            begin
               if S.X <= 0.0 or else S.Y <= 0.0 then
                  Fail (P, Start, "the checker2d 'scale' must be "
                        & "positive, not " & Image (S));
               end if;
               Tex.Scale_U := S.X;
               Tex.Scale_V := S.Y;
            end;
         elsif Name = "direction" then
            Tex.Direction := Nonzero_Vector (P, Name);
         elsif Name = "file" then
            File_At := P.Pos;
            Path := To_Unbounded_String
              (Path_Of (P, P.Pos, String_Value (P, Name)));
         elsif Name = "mapping" then
            declare
               M : constant String :=
                 Choice (P, "mapping", "uv planar spherical cylindrical box");
            begin
               Tex.Mapping := (if M = "uv" then UV_Map
                               else Mapping_Kind'Value (M));
            end;
         elsif Name = "filter" then
            Tex.Filter := Filter_Kind'Value
              (Choice (P, "texture filter", "bilinear nearest"));
         else
            SRGB := Boolean_Value (P, Name);
         end if;
      end Own;

      function Other (P : in out Parser; Name : String; Name_At : Positive)
        return Boolean is
        (Name not in "skew" | "matrix"
         and then Shapes.Transform_Parameter (P, Name, Name_At, Tex.Pattern));
      --  translate, scale and rotate place the pattern.

      procedure Read is new Parameters (Own, Other);
   begin
      if not Contains_Word (Texture_Kinds, What) then
         Fail (P, Opened, "unknown texture kind '" & What & "'"
               & Suggestion (What, Texture_Kinds));
      end if;
      Tex := Default (if What = "checker2d" then Checker_2D
                      else Texture_Kind'Value (What));
      Read (P, Opened, What & " texture", "a " & What & " texture",
            (if What = "checker2d" then Valid else Without (Valid, "scale")),
            Seen, Listed => Valid & " translate scale rotate");
      if What = "image" then
         if File_At = 0 then
            Fail (P, Opened, "the image texture needs a 'file'");
         end if;
         declare
            Name : constant String := To_String (Path);
         begin
            Check_Picture_File (P, Name, File_At);
            Tex.Pic := Picture_Of (P, Name, SRGB, File_At);
         end;
      end if;
      Add (P.World.Textures, Tex, Id);
      Leave (P);
      return Id;
   end Texture;

   procedure Texture_Statement (P : in out Parser) is
      Name_At : constant Positive := New_Name (P);
   begin
      Expect_Kind (P, Texture_Kinds, "a texture kind after 'texture "
                   & Text (P, Name_At) & "'");
      declare
         Id : constant Textures.Texture_Id := Texture (P);
      begin
         Define (P, Name_At, (Kind => Texture_Symbol, Texture => Id,
                              others => <>));
      end;
   end Texture_Statement;

   ---------------
   -- Materials --
   ---------------

   function Material_Block (P : in out Parser) return Materials.Material is
      use Materials;
      What   : constant String := Current_Text (P);
      Sort   : constant Material_Kind := Material_Kind'Value (What);
      Opened : constant Positive := Block_Open (P, What & " material");
      M      : Material := Defaults (Sort);
      Seen   : Seen_Maps.Map;
      Phong_Parameters : constant String :=
        "color diffuse specular exponent specular_color ambient";
      Valid  : constant String :=
        (case Sort is
           when Matte      => "color diffuse ambient",
           when Phong      => Phong_Parameters,
           when Reflective => Phong_Parameters
                              & " reflection reflection_color",
           when Mirror     => "color",
           when Glossy     => "color exponent",
           when Glass      => "ior color absorption",
           when Metal      => "color roughness",
           when Plastic    => "color roughness ior",
           when Emissive   => "color strength two_sided")
        & " bump bump_scale normal_map";

      procedure Own (P : in out Parser; Name : String; Name_At : Positive) is
         pragma Unreferenced (Name_At);
      begin
         if Name = "color" then
            Color (P, Name, M.Color, M.Color_Texture);
         elsif Name = "specular_color" then
            Color (P, Name, M.Specular_Color, M.Specular_Texture);
         elsif Name = "reflection_color" then
            Color (P, Name, M.Reflection_Color, M.Reflection_Texture);
         elsif Name = "absorption" then
            M.Absorption := Plain_Color (P, Name);
         elsif Name = "diffuse" then
            M.Diffuse := Non_Negative (P, Name);
         elsif Name = "ambient" then
            M.Ambient := Non_Negative (P, Name);
         elsif Name = "specular" then
            M.Specular := Non_Negative (P, Name);
         elsif Name = "exponent" then
            M.Exponent := Non_Negative (P, Name);
         elsif Name = "reflection" then
            M.Reflection := Non_Negative (P, Name);
         elsif Name = "ior" then
            M.IOR := Positive_Number (P, Name);
         elsif Name = "roughness" then
            declare
               Start : constant Positive := P.Pos;
            begin
               M.Roughness := Number (P, Name);
               if M.Roughness < 0.0 or else M.Roughness > 1.0 then
                  Fail (P, Start, "'roughness' must be from 0 to 1, not "
                        & Image (M.Roughness));
               end if;
            end;
         elsif Name = "strength" then
            M.Strength := Non_Negative (P, Name);
         elsif Name = "two_sided" then
            M.Two_Sided := Boolean_Value (P, Name);
         elsif Name = "bump" then
            begin
               if Kind (P) /= Identifier
                 or else (not (P.Symbols.Contains (Current_Text (P))
                               and then P.Symbols.Element
                                          (Current_Text (P)).Kind
                                        = Texture_Symbol)
                          and then not (Contains_Word (Texture_Kinds,
                                                       Current_Text (P))
                                        and then Peek_Kind (P)
                                                 = Left_Brace))
               then
                  Fail_Here (P, "expected a texture (its name or an "
                             & "inline texture) after 'bump', got "
                             & Describe (P, P.Pos)
                             & (if Kind (P) = Identifier
                                then Suggestion
                                  (Current_Text (P),
                                   Names_Of (P, Texture_Symbol))
                                else ""));
               end if;
               declare
                  Unused : RGB_Color := Black;
               begin
                  Color (P, Name, Unused, M.Bump);
               end;
            end;
         elsif Name = "bump_scale" then
            M.Bump_Scale := Number (P, Name);
         else
            pragma Assert (Name = "normal_map");
            declare
               File_At : constant Positive := P.Pos;
               Path    : constant String :=
                 Path_Of (P, P.Pos, String_Value (P, Name));
            begin
               if not File_Exists (Path) then
                  Fail (P, File_At, "normal map file '" & Path
                        & "' not found");
               end if;
               --  Normal maps hold vectors, not colors: no sRGB decoding.
               M.Normal_Map := Image_Texture (P, Path, File_At, SRGB => False);
            end;
         end if;
      end Own;

      procedure Read is new Parameters (Own);
   begin
      Read (P, Opened, What & " material", "a " & What & " material", Valid,
            Seen);
      return M;
   end Material_Block;

   procedure Expect_Material_Kind (P : Parser; Context : String) is
   begin
      Expect_Kind (P, Material_Kinds, "a material kind " & Context,
                   Hint => "; the kinds are matte, phong, reflective, "
                   & "mirror, glossy, glass, metal, plastic and emissive");
   end Expect_Material_Kind;

   procedure Material_Statement (P : in out Parser) is
      Name_At : constant Positive := New_Name (P);
   begin
      Expect_Material_Kind (P, "after 'material " & Text (P, Name_At) & "'");
      declare
         M  : constant Materials.Material := Material_Block (P);
         Id : constant Material_Id := Scenes.Add_Material (P.World, M);
      begin
         Define (P, Name_At, (Kind => Material_Symbol, Material => Id,
                              others => <>));
      end;
   end Material_Statement;

   function Material_Use (P : in out Parser) return Material_Id is
   begin
      if Kind (P) /= Identifier then
         Fail_Here (P, "expected a material's name or an inline material "
                    & "(material KIND { ... }) after 'material', got "
                    & Describe (P, P.Pos));
      end if;
      declare
         Name : constant String := Current_Text (P);
      begin
         if Peek_Kind (P) = Left_Brace then
            Expect_Material_Kind (P, "for an inline material");
            return Scenes.Add_Material (P.World, Material_Block (P));
         elsif P.Symbols.Contains (Name) then
            if P.Symbols.Element (Name).Kind /= Material_Symbol then
               Fail_Here (P, "'" & Name & "' is a "
                          & (case P.Symbols.Element (Name).Kind is
                               when Value_Symbol    => "value",
                               when Texture_Symbol  => "texture",
                               when Object_Symbol   => "defined object",
                               when Material_Symbol => "")
                          & ", not a material");
            end if;
            Advance (P);
            return P.Symbols.Element (Name).Material;
         elsif Contains_Word (Material_Kinds, Name) then
            Fail_Here (P, "an inline material needs braces: material "
                       & Name & " { ... }");
         else
            declare
               Hint : constant String :=
                 Suggestion (Name, Names_Of (P, Material_Symbol));
               Kind_Hint : constant String :=
                 Closest (Name, Material_Kinds);
            begin
               Fail_Here (P, "unknown material '" & Name & "'"
                          & (if Hint /= "" or else Kind_Hint = "" then Hint
                             else " (did you mean '" & Kind_Hint
                             & "'? an inline material is written: "
                             & "material " & Kind_Hint & " { ... })"));
            end;
         end if;
      end;
   end Material_Use;

   ------------
   -- Lights --
   ------------

   procedure Light_Statement (P : in out Parser) is
      use Lights;
      Kind_At : Positive;
   begin
      Advance (P);
      Kind_At := P.Pos;
      declare
         What   : constant String :=
           Choice (P, "light kind", "point directional spot ambient");
         L      : Light;
         Seen   : Seen_Maps.Map;
         Valid  : constant String :=
           (if What = "point" then "position color intensity falloff"
            elsif What = "directional" then "direction color intensity"
            elsif What = "spot" then
               "position target angle falloff_angle color intensity falloff"
            else "color intensity occlusion samples distance");
         Opened : Positive;
         Angle_At, Falloff_At, Target_At : Natural := 0;

         procedure Own (P : in out Parser; Name : String; Name_At : Positive)
         is
            pragma Unreferenced (Name_At);
         begin
            if Name = "position" then
               Target_At := P.Pos;
               L.Position := Point (P, Name);
            elsif Name = "direction" then
               L.Direction := Normalize (Nonzero_Vector (P, Name));
            elsif Name = "color" then
               L.Color := Plain_Color (P, Name);
            elsif Name = "intensity" then
               L.Intensity := Non_Negative (P, Name);
            elsif Name = "falloff" then
               L.Falloff := Falloff_Kind'Value
                 (Choice (P, "falloff", "quadratic none"));
            elsif Name = "target" then
               Target_At := P.Pos;
               L.Target := Point (P, Name);
            elsif Name = "angle" then
               Angle_At := P.Pos;
               L.Angle := Positive_Number (P, Name);
               if L.Angle > 180.0 then
                  Fail (P, Angle_At, "'angle' must be at most 180 "
                        & "degrees, not " & Image (L.Angle));
               end if;
            elsif Name = "falloff_angle" then
               Falloff_At := P.Pos;
               L.Falloff_Angle := Non_Negative (P, Name);
            elsif Name = "occlusion" then
               L.Occlusion := Boolean_Value (P, Name);
            elsif Name = "samples" then
               L.Samples := Positive
                 (Whole_Number (P, Name, 1.0, 65_536.0));
            else
               pragma Assert (Name = "distance");
               if Is_Word (P, "inf") then
                  Advance (P);
                  L.Reach := LARGE_FLOAT'Last;
               else
                  L.Reach := Positive_Number (P, Name);
               end if;
            end if;
         end Own;

         procedure Read is new Parameters (Own);
      begin
         P.Pos := Kind_At;
         Opened := Block_Open (P, What & " light");
         L.Kind := Light_Kind'Value (What);
         L.Intensity := (if What = "directional" then 1.0
                         elsif What = "ambient" then 0.1 else 10.0);
         Read (P, Opened, What & " light", "a " & What & " light", Valid,
               Seen);
         if What = "spot" then
            if Falloff_At = 0 then
               L.Falloff_Angle := LARGE_FLOAT'Min (L.Falloff_Angle, L.Angle);
            elsif L.Falloff_Angle > L.Angle then
               Fail (P, Falloff_At, "'falloff_angle' (" & Image
                       (L.Falloff_Angle) & ") must not exceed 'angle' ("
                     & Image (L.Angle) & ")");
            end if;
            if not (Distance (L.Position, L.Target) > 0.0) then
               Fail (P, (if Target_At = 0 then Opened else Target_At),
                     "the spot light's 'position' and 'target' are the "
                     & "same point");
            end if;
         end if;
         P.World.Lights.Append (L);
      end;
   end Light_Statement;

   -----------------
   -- Environment --
   -----------------

   procedure Environment_Statement (P : in out Parser) is
      Env    : Scenes.Environment_Description;
      Seen   : Seen_Maps.Map;
      Opened : Positive;

      procedure Own (P : in out Parser; Name : String; Name_At : Positive) is
      begin
         if (Name = "color" and then Seen.Contains ("image"))
           or else (Name = "image" and then Seen.Contains ("color"))
         then
            Fail (P, Name_At, "the environment has either a 'color' or "
                  & "an 'image', not both");
         end if;
         if Name = "color" then
            Env.Color := Plain_Color (P, Name);
         elsif Name = "image" then
            declare
               File_At : constant Positive := P.Pos;
               Path    : constant String :=
                 Path_Of (P, P.Pos, String_Value (P, Name));
            begin
               if not File_Exists (Path) then
                  Fail (P, File_At, "environment image '" & Path
                        & "' not found");
               elsif not Images.Files.Is_Supported_Input (Path) then
                  Fail (P, File_At, "unknown picture format of '" & Path
                        & "' (use .hdr, .pfm, .png or .ppm)");
               end if;
               Env.Image := To_Unbounded_String (Path);
               Scenes.Add_Input (P.World, Path, Scenes.Picture_File);
               begin
                  Env.Picture := Images.Files.Read (Path);
               exception
                  when E : Images.Format_Error =>
                     Fail (P, File_At, Ada.Exceptions.Exception_Message (E));
               end;
               if Env.Picture.Width = 0 or else Env.Picture.Height = 0 then
                  Fail (P, File_At, "environment image '" & Path
                        & "' is empty");
               end if;
            end;
         elsif Name = "intensity" then
            Env.Intensity := Non_Negative (P, Name);
         else
            if not Is_Word (P, "y") then
               Fail_Here (P, "the environment turns only about the y "
                          & "axis: write rotate y DEGREES");
            end if;
            Advance (P);
            Env.Rotate_Y := Number (P, "rotate y");
         end if;
      end Own;

      procedure Read is new Parameters (Own);
   begin
      Check_Only_One (P, P.Environment_At, "this environment is",
                      "environment", "an environment");
      P.Environment_At := P.Pos;
      Opened := Block_Open (P, "environment");
      Env.Present := True;
      Read (P, Opened, "environment", "the environment",
            "color image intensity rotate", Seen);
      P.World.Environment := Env;
   end Environment_Statement;

end M_Dart.Scene_Files.Parsing.Looks;
