with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded;
with Ada.Text_IO;
with AUnit.Test_Cases;        use AUnit.Test_Cases;
with Test_Support;            use Test_Support;
with M_Dart.Rays;             use M_Dart.Rays;
with M_Dart.Objects;
with M_Dart.Objects.Instances;
with M_Dart.Objects.Planes;
with M_Dart.Objects.Spheres;
with M_Dart.Objects.Meshes;
with M_Dart.Materials;
with M_Dart.BRDFs;
with M_Dart.Frames;
with M_Dart.Scenes;
with M_Dart.Scenes.Lighting;
with M_Dart.Scene_Files;
with M_Dart.Mesh_Files;
with M_Dart.Lights.Sampling;
with M_Dart.Integrators;
with M_Dart.Integrators.Area_Lighting;
with M_Dart.Rendering;
with M_Dart.Graphics.Image_Canvases;

package body M_Dart.Textures.Cone_Tests is

   use AUnit.Test_Cases.Registration;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Textures: cones, uv bumps, MTL, emission"));

   procedure Ignore (Id : Material_Id) is null;

   procedure Write_PPM
     (Path : String; Width, Height : Positive; Codes : String)
   is
      --  An ASCII PPM (P3) whose texels are given row by row from the top
      --  as letters: K black, W white, R red, G green, B blue, or a digit
      --  d for the gray code 28 d.
      F : Ada.Text_IO.File_Type;
   begin
      Ada.Text_IO.Create (F, Ada.Text_IO.Out_File, Path);
      Ada.Text_IO.Put_Line (F, "P3");
      Ada.Text_IO.Put_Line (F, Width'Image & Height'Image);
      Ada.Text_IO.Put_Line (F, "255");
      for C of Codes loop
         Ada.Text_IO.Put_Line
           (F, (case C is
                   when 'K' => "0 0 0",
                   when 'W' => "255 255 255",
                   when 'R' => "255 0 0",
                   when 'G' => "0 255 0",
                   when 'B' => "0 0 255",
                   when others =>
                     Natural'Image (28 * (Character'Pos (C) - 48))
                     & Natural'Image (28 * (Character'Pos (C) - 48))
                     & Natural'Image (28 * (Character'Pos (C) - 48))));
      end loop;
      Ada.Text_IO.Close (F);
   end Write_PPM;

   procedure Write_Text (Path, Text : String) is
      F : Ada.Text_IO.File_Type;
   begin
      Ada.Text_IO.Create (F, Ada.Text_IO.Out_File, Path);
      Ada.Text_IO.Put (F, Text);
      Ada.Text_IO.Close (F);
   end Write_Text;

   LF : constant Character := ASCII.LF;

   procedure Write_Quad (Bump_Line : String) is
   begin
      --  The square [-1, 1]² of the z = 0 plane facing +z, (u, v) = (0, 0)
      --  at its lower left, with an MTL material of a 2 × 2 picture: red
      --  and green on top, blue and white below.
      Write_PPM (Scratch ("tex-quad.ppm"), 2, 2, "RGBW");
      Write_PPM (Scratch ("tex-bump.ppm"), 2, 1, "K9");
      Write_Text (Scratch ("tex-quad.mtl"),
                  "# test" & LF & "newmtl pic" & LF & "Kd 1 1 1" & LF
                  & "map_Kd -o 0 0 0 tex-quad.ppm" & LF & Bump_Line & LF);
      Write_Text (Scratch ("tex-quad.obj"),
                  "mtllib tex-quad.mtl" & LF
                  & "v -1 -1 0" & LF & "v 1 -1 0" & LF & "v 1 1 0" & LF
                  & "v -1 1 0" & LF
                  & "vt 0 0" & LF & "vt 1 0" & LF & "vt 1 1" & LF
                  & "vt 0 1" & LF
                  & "usemtl pic" & LF & "f 1/1 2/2 3/3 4/4" & LF);
   end Write_Quad;

   -----------
   -- Cones --
   -----------

   procedure Test_Cones (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Spread : constant LARGE_FLOAT := 0.001;
      Camera : constant Ray_Cone := (Width => 0.0, Spread => Spread);
      Flat   : constant Ray_Cone := Reflected_Cone (Camera, 2.0, 0.0);
      Twice  : constant Transformations.Transformation :=
        Transformations.Scaling (2.0);
      Mirror : constant Objects.Object_Access :=
        Objects.Instances.Create (Objects.Spheres.Create, Twice);
      Wall   : constant Objects.Object_Access :=
        Objects.Planes.Create (ConstructVector3D (0.0, 0.0, -1.0), -6.0);
      Down   : constant Ray :=
        Make_Ray (ConstructPoint3D (0.0, 0.0, 10.0),
                  ConstructVector3D (0.0, 0.0, -1.0));
      Back   : constant Ray :=
        Make_Ray (ConstructPoint3D (0.0, 0.0, 2.0),
                  ConstructVector3D (0.0, 0.0, 1.0));
      Hit, On_Wall, Straight : Hit_Record;
      Ahead  : constant Ray :=
        Make_Ray (ConstructPoint3D (0.0, 0.0, -6.0),
                  ConstructVector3D (0.0, 0.0, 1.0));
      Curved, Bent : Ray_Cone;
      Reflected, Direct : Footprint;
      Pic    : constant Picture :=
        Make_Picture (256, 256, [0 .. 256 * 256 - 1 => Gray (0.5)]);
      Tex    : Texture := Default (Image);
   begin
      Tex.Pic := Pic;
      --  A flat mirror: the reflected cone goes on as the unfolded one.
      Assert_Near (Flat.Width, 2.0 * Spread, 1.0E-15, "width at the mirror");
      Assert_Near (Flat.Spread, Spread, 0.0, "a flat mirror keeps the spread");
      Assert_Near (Width_At (Flat, 3.0), 5.0 * Spread, 1.0E-15,
                   "after a flat mirror: as far as the path is long");
      --  A sphere of radius 2 (a unit sphere scaled by 2): curvature 1/2.
      Assert (Mirror.Intersect (Down, 0.0, Infinity, Hit), "mirror hit");
      Assert_Near (Hit.T, 8.0, 1.0E-9, "mirror at t = 8");
      Assert_Near (Hit.Curvature, 0.5, 1.0E-12,
                   "curvature of a sphere of radius 2");
      --  The cone is 8 spread wide there; the normal turns by 0.5 · that
      --  across it, the reflection by twice: spread + 8 spread.
      Curved := Reflected_Cone (Camera, Hit.T, Hit.Curvature);
      Assert_Near (Curved.Width, 8.0 * Spread, 1.0E-15, "width on the mirror");
      Assert_Near (Curved.Spread, 9.0 * Spread, 1.0E-15,
                   "spread after the curved mirror");
      --  Through glass of index 1.5 at the same place: (1 - 1/1.5) · 0.5
      --  · 8 spread more.
      Bent := Refracted_Cone (Camera, Hit.T, Hit.Curvature, 1.5);
      Assert_Near (Bent.Spread, Spread * (1.0 + 4.0 / 3.0), 1.0E-15,
                   "spread after a refraction");
      --  The wall z = 6, 4 behind the mirror's point along the reflected
      --  ray, seen head-on: 8 + 9 · 4 = 44 spreads wide, where a direct
      --  ray at the same length of path (12) sees 12.
      Assert (Wall.Intersect (Back, 0.0, Infinity, On_Wall), "wall hit");
      Reflected := Scenes.Cone_Footprint (Curved, Back, On_Wall);
      Assert (Wall.Intersect (Ahead, 0.0, Infinity, Straight), "wall ahead");
      Direct := Scenes.Cone_Footprint (Camera, Ahead, Straight);
      Assert_Near (On_Wall.T, 4.0, 1.0E-12, "the wall 4 behind");
      Assert_Near (Reflected.Width, 44.0 * Spread, 1.0E-12,
                   "footprint behind the curved mirror");
      Assert_Near (Direct.Width, 12.0 * Spread, 1.0E-12,
                   "direct footprint at the same distance");
      --  On a 256 × 256 picture over a unit of u: log2 (256 · width).
      Assert_Near
        (Level_Of (Pic, Footprint_Texels (Tex, Origin, Reflected)),
         Elementary.Log (256.0 * 0.044, 2.0), 1.0E-9,
         "mip level behind the curved mirror");
      Assert
        (Level_Of (Pic, Footprint_Texels (Tex, Origin, Reflected))
         > Level_Of (Pic, Footprint_Texels (Tex, Origin, Direct)) + 1.8,
         "the reflected ray reads a coarser level than the direct one");
   end Test_Cones;

   ---------------
   -- UV bumps --
   ---------------

   procedure Test_UV_Bump (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W     : Scenes.World;
      Up    : constant Normal3D := ConstructNormal3D (0.0, 1.0, 0.0);
      Hit   : Hit_Record;

      function Texture_Of (Pic : Picture) return Texture_Id is
         Tex : Texture := Default (Image);
         Id  : Texture_Id;
      begin
         Tex.Pic := Pic;
         Add (W.Textures, Tex, Id);
         return Id;
      end Texture_Of;

      function Bumped (Id : Texture_Id; Scale : LARGE_FLOAT) return Normal3D
      is
         M : Materials.Material := Materials.Default_Material;
      begin
         M.Bump := Id;
         M.Bump_Scale := Scale;
         Hit.Material := Scenes.Add_Material (W, M);
         Hit.Normal := Hit.Geometric_Normal;
         Scenes.Apply_Bump (W, Hit);
         return Hit.Normal;
      end Bumped;

      Flat_Image : constant Texture_Id :=
        Texture_Of (Make_Picture (2, 2, [0 .. 3 => Gray (0.3)]));
      --  A ramp in u: texel centres (i + ½) / 8 of value (i + ½) / 8, so
      --  the bilinear value is u itself; and one in v (rows from the top).
      Ramp_U : constant Texture_Id :=
        Texture_Of (Make_Picture
          (8, 1, [for I in 0 .. 7 => Gray ((LARGE_FLOAT (I) + 0.5) / 8.0)]));
      Ramp_V : constant Texture_Id :=
        Texture_Of (Make_Picture
          (1, 8, [for I in 0 .. 7 =>
                    Gray (1.0 - (LARGE_FLOAT (I) + 0.5) / 8.0)]));
      Flat_Checker : Texture := Default (Checker_2D);
      Flat_Id      : Texture_Id;
   begin
      Flat_Checker.Color_1 := Gray (0.4);
      Flat_Checker.Color_2 := Gray (0.4);
      Add (W.Textures, Flat_Checker, Flat_Id);
      --  The plane y = 0; u grows by 1/3 per unit of z, v by 1/2 per unit
      --  of x (dP/du × dP/dv along +y).
      Hit.Point := ConstructPoint3D (0.3, 0.0, 0.2);
      Hit.Object_Point := Hit.Point;
      Hit.Geometric_Normal := Up;
      Hit.UV := ConstructPoint2D (0.5, 0.5);
      Hit.DPDU := ConstructVector3D (0.0, 0.0, 3.0);
      Hit.DPDV := ConstructVector3D (2.0, 0.0, 0.0);
      Assert_Near (Bumped (Flat_Image, 0.7), Up, 0.0,
                   "bump of a constant image");
      Assert_Near (Bumped (Flat_Id, 0.7), Up, 0.0,
                   "bump of a constant checker2d");
      --  h = 0.6 u: a slope of 0.2 along +z, so n = normalize (0, 1, -0.2).
      Assert_Near (Bumped (Ramp_U, 0.6),
                   Normalize (ConstructNormal3D (0.0, 1.0, -0.2)), 1.0E-6,
                   "ramp in u");
      --  h = 0.6 v: a slope of 0.3 along +x.
      Assert_Near (Bumped (Ramp_V, 0.6),
                   Normalize (ConstructNormal3D (-0.3, 1.0, 0.0)), 1.0E-6,
                   "ramp in v, by dP/dv");
      --  dP/dv unknown: taken as N × dP/du = (3, 0, 0), a slope of 0.2.
      Hit.DPDV := Zero_Vector;
      Assert_Near (Bumped (Ramp_V, 0.6),
                   Normalize (ConstructNormal3D (-0.2, 1.0, 0.0)), 1.0E-6,
                   "ramp in v, dP/dv taken as N x dP/du");
      --  A real sphere: its dP/dv at (1, 0, 0) is pi (0, 1, 0), and a
      --  ramp in v tilts the normal towards -y by atan (0.6 / pi).
      declare
         Ball : constant Objects.Object_Access := Objects.Spheres.Create;
      begin
         Assert (Ball.Intersect
                   (Make_Ray (ConstructPoint3D (5.0, 0.0, 0.0),
                              ConstructVector3D (-1.0, 0.0, 0.0)),
                    0.0, Infinity, Hit), "sphere hit");
         Assert_Near (Hit.DPDV, ConstructVector3D (0.0, MyPI, 0.0), 1.0E-12,
                      "the sphere's dP/dv at its equator");
         Assert_Near (Bumped (Ramp_V, 0.6),
                      Normalize (ConstructNormal3D (1.0, -0.6 / MyPI, 0.0)),
                      1.0E-6, "ramp in v on the sphere");
      end;
   end Test_UV_Bump;

   ---------
   -- MTL --
   ---------

   procedure Test_MTL_Bump (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Data      : Objects.Meshes.Mesh_Data;
      Materials_Read : Mesh_Files.Material_Vectors.Vector;
      Stats     : Mesh_Files.Load_Statistics;
      W         : Scenes.World;
      use Ada.Strings.Unbounded;
   begin
      Write_Quad ("map_Bump -bm 0.25 tex-bump.ppm");
      Mesh_Files.Load (Scratch ("tex-quad.obj"), Data, Materials_Read, Stats);
      Assert (Natural (Materials_Read.Length) = 1, "one material");
      Assert (Ada.Strings.Fixed.Tail
                (To_String (Materials_Read (1).Bump_Map), 12) = "tex-bump.ppm",
              "map_Bump's file: " & To_String (Materials_Read (1).Bump_Map));
      Assert_Near (Materials_Read (1).Bump_Scale, 0.25, 0.0, "-bm");
      Write_Quad ("bump tex-bump.ppm");
      Mesh_Files.Load (Scratch ("tex-quad.obj"), Data, Materials_Read, Stats);
      Assert (Length (Materials_Read (1).Bump_Map) > 0, "bump");
      Assert_Near (Materials_Read (1).Bump_Scale, 1.0, 0.0, "default scale");
      Write_Quad ("map_Bump -bm");
      begin
         Mesh_Files.Load
           (Scratch ("tex-quad.obj"), Data, Materials_Read, Stats);
         Assert (False, "a map_Bump without a file is refused");
      exception
         when Mesh_Files.Mesh_Error => null;
      end;
      --  Through a scene: the material bumps by the picture (not sRGB).
      Write_Quad ("map_Bump -bm 0.25 tex-bump.ppm");
      Scene_Files.Load_String
        ("mesh { file ""tex-quad.obj"" }", "t.mdart", W,
         Folder => Scratch (""));
      declare
         M : constant Materials.Material := W.Materials.Last_Element;
         Hit : Hit_Record;
      begin
         Assert (M.Bump /= No_Texture and then M.Color_Texture /= No_Texture,
                 "the mesh's material has its bump and color textures");
         Assert_Near (M.Bump_Scale, 0.25, 0.0, "bump_scale from -bm");
         --  The bump picture is black then gray 252 (code / 255, not
         --  sRGB-decoded): its texel at u = 0.75 is 252 / 255.
         Assert_Near (Value (W.Textures, M.Bump, Origin,
                             ConstructPoint2D (0.75, 0.5)),
                      252.0 / 255.0, 1.0E-6, "bump map not sRGB-decoded");
         Hit.Material := Material_Id (W.Materials.Length);
         Hit.Normal := ConstructNormal3D (0.0, 0.0, 1.0);
         Hit.Geometric_Normal := Hit.Normal;
         Hit.DPDU := ConstructVector3D (2.0, 0.0, 0.0);
         Hit.DPDV := ConstructVector3D (0.0, 2.0, 0.0);
         Hit.UV := ConstructPoint2D (0.5, 0.5);
         Scenes.Apply_Bump (W, Hit);
         --  Between the texel centres u = 1/4 and 3/4 the height rises by
         --  0.25 · 252/255 over half a unit of u, a unit of x.
         Assert_Near (Hit.Normal,
                      Normalize (ConstructNormal3D
                                   (-0.25 * 252.0 / 255.0, 0.0, 1.0)),
                      1.0E-6, "the MTL bump tilts the normal");
      end;
   end Test_MTL_Bump;

   ----------------------
   -- Textured emission --
   ----------------------

   function Corner_Factor (A, B, H : LARGE_FLOAT) return LARGE_FLOAT is
      SA : constant LARGE_FLOAT := Elementary.Sqrt (A * A + H * H);
      SB : constant LARGE_FLOAT := Elementary.Sqrt (B * B + H * H);
   begin
      return (A / SA * Elementary.Arctan (B / SA)
              + B / SB * Elementary.Arctan (A / SB)) / (2.0 * MyPI);
   end Corner_Factor;
   --  The view factor from a point to an A × B rectangle parallel to its
   --  surface, H above it, with a corner straight above the point.

   procedure Test_Emission (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W      : Scenes.World;
      P      : constant Point3D := ConstructPoint3D (-0.5, 0.0, 0.5);
      Up     : constant Normal3D := ConstructNormal3D (0.0, 1.0, 0.0);
      Matte  : Materials.Material :=
        Materials.Defaults (Materials.Matte);
      B      : BRDFs.BSDF;
      Frame  : constant Frames.Frame := Frames.From_Normal (To_Vector (Up));
      Wo     : constant Vector3D := ConstructVector3D (0.0, 0.0, 1.0);
      Counters : Integrators.Ray_Counters;
      S      : Lights.Sampling.Light_Sample;
      Found  : Boolean;
      Sum    : LARGE_FLOAT := 0.0;
      N      : constant := 64;
      White_Seen, Black_Seen : Natural := 0;
   begin
      --  A lamp of radiance 3 over x in [-1, 0] (its picture's left,
      --  white texel) and black over x in [0, 1], one unit above the
      --  floor, facing down.
      Write_PPM (Scratch ("tex-halves.ppm"), 2, 1, "WK");
      Scene_Files.Load_String
        ("material lamp emissive { color image { file ""tex-halves.ppm"""
         & " filter nearest }  strength 3 }" & LF
         & "rectangle { corner (-1, 1, 0)  edge1 (2, 0, 0)  edge2 (0, 0, 1)"
         & "  material lamp }", "t.mdart", W, Folder => Scratch (""));
      Scenes.Lighting.Prepare (W);
      Assert (Lights.Sampling.Count (W.Light_Set.all) = 1, "one light");
      Assert (Nearly_Equal
                (Mean (W.Textures, W.Materials.Last_Element.Color_Texture),
                 Gray (0.5), 1.0E-12), "the picture's mean is gray 0.5");
      Matte.Color := Gray (0.5);
      B := BRDFs.For_Material (Matte);
      for I in 0 .. N - 1 loop
         for J in 0 .. N - 1 loop
            Lights.Sampling.Sample
              (W.Light_Set.all, P, 0.5, (LARGE_FLOAT (I) + 0.5) / LARGE_FLOAT (N),
               (LARGE_FLOAT (J) + 0.5) / LARGE_FLOAT (N), S, Found);
            if Found then
               Assert (S.Textured, "the sample knows it is textured");
               declare
                  L : constant RGB_Color :=
                    Integrators.Area_Lighting.Light_Contribution
                      (W, B, Frame, Wo, P, Up, S,
                       Integrators.Area_Lighting.Alone, Counters);
               begin
                  if GetX (S.Point) < -1.0E-6 then
                     White_Seen := White_Seen + 1;
                     Assert (L.R > 0.0, "light from the white half");
                  elsif GetX (S.Point) > 1.0E-6 then
                     Black_Seen := Black_Seen + 1;
                     Assert (Is_Black (L), "no light from the black half");
                  end if;
                  Sum := Sum + L.G;
               end;
            end if;
         end loop;
      end loop;
      Assert (White_Seen > 100 and then Black_Seen > 100,
              "both halves sampled");
      --  ρ L F, F the view factor of the white half: four 0.5 × 0.5
      --  rectangles with a corner above P.
      Assert_Near (Sum / LARGE_FLOAT (N * N),
                   0.5 * 3.0 * 4.0 * Corner_Factor (0.5, 0.5, 1.0),
                   0.01 * 0.5 * 3.0 * 4.0 * Corner_Factor (0.5, 0.5, 1.0),
                   "direct light of the white half");
   end Test_Emission;

   -------------------
   -- Textured OBJ --
   -------------------

   procedure Test_Textured_OBJ (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W      : Scenes.World;
      Canvas : Graphics.Image_Canvases.Image_Canvas;
      Stats  : Rendering.Statistics;

      procedure Expect (X, Y : Natural; Expected : RGB_Color; Where : String)
      is
         C : constant RGB_Color := Canvas.Picture.Get (X, Y);
      begin
         Assert (abs (C.R - Expected.R) < 0.01
                 and then abs (C.G - Expected.G) < 0.01
                 and then abs (C.B - Expected.B) < 0.01,
                 Where & ": expected " & Image (Expected) & ", got "
                 & Image (C));
      end Expect;
   begin
      Write_Quad ("");
      Scene_Files.Load_String
        ("settings { integrator raycast  samples 1  sampler regular }" & LF
         & "camera orthographic { position (0, 0, 5)  look_at (0, 0, 0)"
         & "  width 2 }" & LF
         & "light ambient { color (1, 1, 1)  intensity 1 }" & LF
         & "mesh { file ""tex-quad.obj"" }", "t.mdart", W,
         Folder => Scratch (""));
      W.Settings.Width := 18;
      W.Settings.Height := 18;
      Canvas.Initialize (18, 18);
      Rendering.Render (W, Canvas, Stats, Threads => 1);
      --  Ambient 1 · the picture's color at the centre of each quadrant,
      --  pixels 4 and 13 of 18 (centres at 1/4 and 3/4 of the width: the
      --  texel centres, where the bilinear value is the texel's).
      Expect (4, 4, (1.0, 0.0, 0.0), "top left: red");
      Expect (13, 4, (0.0, 1.0, 0.0), "top right: green");
      Expect (4, 13, (0.0, 0.0, 1.0), "bottom left: blue");
      Expect (13, 13, (1.0, 1.0, 1.0), "bottom right: white");
   end Test_Textured_OBJ;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Cones'Access,
                        "ray cones: mirrors, glass, coarser mip levels");
      Register_Routine (T, Test_UV_Bump'Access,
                        "bump of (u, v) textures by dP/du, dP/dv");
      Register_Routine (T, Test_MTL_Bump'Access, "MTL map_Bump and -bm");
      Register_Routine (T, Test_Emission'Access,
                        "textured emission in light sampling");
      Register_Routine (T, Test_Textured_OBJ'Access,
                        "a textured OBJ renders with its MTL picture");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Textures.Cone_Tests;
