with Ada.Calendar;
with Ada.Containers;
with Ada.Directories;
with Ada.Exceptions;
with Ada.Numerics;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with Ada.Text_IO;
with AUnit.Test_Cases;      use AUnit.Test_Cases;
with M_Dart.StdTypes;       use M_Dart.StdTypes;
with M_Dart.Math3D;         use M_Dart.Math3D;
with M_Dart.Colors;         use M_Dart.Colors;
with M_Dart.Cameras;
with M_Dart.Rays;           use M_Dart.Rays;
with M_Dart.Images;
with M_Dart.Images.PFM;
with M_Dart.Images.PNG;
with M_Dart.Lights;
with M_Dart.Materials;
with M_Dart.Textures;
with M_Dart.Objects;
with M_Dart.Objects.Instances;
with M_Dart.Random;
with M_Dart.Samplers;        use all type M_Dart.Samplers.Sampler_Kind;
with M_Dart.Scenes;         use M_Dart.Scenes;
use type M_Dart.Cameras.Projection;
with M_Dart.Filters;        use type M_Dart.Filters.Filter_Kind;
with Test_Support;          use Test_Support;

package body M_Dart.Scene_Files.Tests is

   use AUnit.Test_Cases.Registration;
   use type Ada.Containers.Count_Type;
   use type Objects.Object_Access;
   use type Materials.Material_Kind;
   use type Lights.Light_Kind;
   use type Lights.Falloff_Kind;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Scene_Files"));

   Tight : constant := 1.0E-12;

   type Name_Array is array (Positive range <>) of Unbounded_String;

   -------------
   -- Helpers --
   -------------

   function Load (Text : String) return World is
   begin
      return W : World do
         Load_String (Text, "t.mdart", W);
      end return;
   end Load;

   procedure Expect_Error (Text : String; Message : String) is
      W : World;
   begin
      Load_String (Text, "t.mdart", W);
      Assert (False, "no error for: " & Text & "; expected: " & Message);
   exception
      when E : Scene_Error =>
         Assert (Ada.Exceptions.Exception_Message (E) = Message,
                 "for: " & Text & ASCII.LF & "   expected: " & Message
                 & ASCII.LF & "   got:      "
                 & Ada.Exceptions.Exception_Message (E));
   end Expect_Error;

   function Number_Of (Expression : String) return LARGE_FLOAT is
     (Load ("settings { exposure " & Expression & " }").Settings.Exposure);
   --  The value of a number expression, read back through the settings.

   function Vector_Of (Expression : String) return Point3D is
     (Load ("light point { position " & Expression & " }").Lights (1)
      .Position);
   --  The value of a vector expression, through a light's position.

   function P3 (X, Y, Z : LARGE_FLOAT) return Point3D
     renames ConstructPoint3D;
   function V3 (X, Y, Z : LARGE_FLOAT) return Vector3D
     renames ConstructVector3D;

   function Cast
     (W : World; From : Point3D; Direction : Vector3D; Hit : out Hit_Record)
      return Boolean is
   begin
      Hit := (others => <>);
      return W.Root.Intersect (Make_Ray (From, Direction), 0.0, Infinity,
                               Hit);
   end Cast;

   procedure Expect_Hit
     (W : World; From : Point3D; Direction : Vector3D; Expected : Point3D;
      Message : String; Tolerance : LARGE_FLOAT := 1.0E-9)
   is
      Hit : Hit_Record;
   begin
      Assert (Cast (W, From, Direction, Hit), Message & ": no hit");
      Assert_Near (Hit.Point, Expected, Tolerance, Message);
   end Expect_Hit;

   procedure Expect_Miss
     (W : World; From : Point3D; Direction : Vector3D; Message : String)
   is
      Hit   : Hit_Record;
      Found : constant Boolean := Cast (W, From, Direction, Hit);
   begin
      Assert (not Found, Message & ": unexpected hit at "
              & Image (Hit.Point));
   end Expect_Miss;

   function Objects_In (W : World) return Natural is
      Count, Triangles : Natural := 0;
   begin
      W.Root.Count_Primitives (Count, Triangles);
      return Count;
   end Objects_In;

   function Triangles_In (W : World) return Natural is
      Count, Triangles : Natural := 0;
   begin
      W.Root.Count_Primitives (Count, Triangles);
      return Triangles;
   end Triangles_In;

   function Warnings_Of (W : World) return String is
      Result : Unbounded_String;
   begin
      for S of W.Warnings loop
         Append (Result, S & ASCII.LF);
      end loop;
      return To_String (Result);
   end Warnings_Of;

   procedure Write_File (Path, Text : String) is
      F : Ada.Text_IO.File_Type;
   begin
      Ada.Text_IO.Create (F, Ada.Text_IO.Out_File, Path);
      Ada.Text_IO.Put (F, Text);
      Ada.Text_IO.Close (F);
   end Write_File;

   Down : constant Vector3D := V3 (0.0, 0.0, -1.0);
   --  Rays cast from z = 10 towards the origin.

   function Material_Hit (W : World; From : Point3D) return Material_Id is
      Hit : Hit_Record;
   begin
      Assert (Cast (W, From, Down, Hit), "no hit from " & Image (From));
      return Hit.Material;
   end Material_Hit;

   --------------------------------
   -- Objects and their placing  --
   --------------------------------

   procedure Test_Sphere_Placement (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      --  Centre (1, 2, 3) + (1, 0, 0) = (2, 2, 3), radius 0.5: a ray down
      --  the z axis through x = 2, y = 2 meets it at z = 3.5.
      Expect_Hit (Load ("sphere { center (1, 2, 3) radius 0.5 "
                        & "translate (1, 0, 0) }"),
                  P3 (2.0, 2.0, 10.0), Down, P3 (2.0, 2.0, 3.5),
                  "center, radius, translate");
      --  The defaults: the unit sphere at the origin.
      Expect_Hit (Load ("sphere { }"), P3 (0.0, 0.0, 10.0), Down,
                  P3 (0.0, 0.0, 1.0), "default sphere");
      --  Order: scale 2 then translate: centre (1, 0, 0), radius 2; seen
      --  from +x the surface is at x = 3.  The other order: centre (2, 0, 0)
      --  radius 2, surface at x = 4.
      Expect_Hit (Load ("sphere { scale 2 translate (1, 0, 0) }"),
                  P3 (10.0, 0.0, 0.0), V3 (-1.0, 0.0, 0.0),
                  P3 (3.0, 0.0, 0.0), "scale then translate");
      Expect_Hit (Load ("sphere { translate (1, 0, 0) scale 2 }"),
                  P3 (10.0, 0.0, 0.0), V3 (-1.0, 0.0, 0.0),
                  P3 (4.0, 0.0, 0.0), "translate then scale");
      --  A non-uniform scale: the ellipsoid of semi-axes 1, 2, 3 is met
      --  at z = 3 on the z axis.
      Expect_Hit (Load ("sphere { scale (1, 2, 3) }"), P3 (0.0, 0.0, 10.0),
                  Down, P3 (0.0, 0.0, 3.0), "scale vector");
      --  rotate z 90 maps x to y: the small sphere at (1, 0, 0) goes to
      --  (0, 1, 0), so a ray down through (0, 1) meets it at z = 0.25.
      Expect_Hit (Load ("sphere { center (1, 0, 0) radius 0.25 rotate z 90 }"),
                  P3 (0.0, 1.0, 10.0), Down, P3 (0.0, 1.0, 0.25),
                  "rotate z", 1.0E-9);
      --  rotate x 90 maps y to z: (0, 1, 0) goes to (0, 0, 1).
      Expect_Hit (Load ("sphere { center (0, 1, 0) radius 0.25 rotate x 90 }"),
                  P3 (0.0, 0.0, 10.0), Down, P3 (0.0, 0.0, 1.25),
                  "rotate x");
      --  rotate y 90 maps z to x: (0, 0, 1) goes to (1, 0, 0).
      Expect_Hit (Load ("sphere { center (0, 0, 1) radius 0.25 rotate y 90 }"),
                  P3 (1.0, 0.0, 10.0), Down, P3 (1.0, 0.0, 0.25),
                  "rotate y");
      --  rotate (90, 90, 0): about x first, (0, 1, 0) -> (0, 0, 1), then
      --  about y, (0, 0, 1) -> (1, 0, 0).  (The other order would leave it
      --  at (0, 0, 1).)
      Expect_Hit (Load ("sphere { center (0, 1, 0) radius 0.25 "
                        & "rotate (90, 90, 0) }"),
                  P3 (1.0, 0.0, 10.0), Down, P3 (1.0, 0.0, 0.25),
                  "rotate (ax, ay, az)");
      --  rotate axis (0, 1, 0) -90: -90 degrees about y maps x to z, so
      --  (1, 0, 0) goes to (0, 0, 1); the angle is not subtracted from the
      --  axis.
      Expect_Hit (Load ("sphere { center (1, 0, 0) radius 0.25 "
                        & "rotate axis (0, 1, 0) -90 }"),
                  P3 (0.0, 0.0, 10.0), Down, P3 (0.0, 0.0, 1.25),
                  "rotate axis");
      --  skew xy 1 adds y to x: (0, 1, 0) goes to (1, 1, 0).  The sheared
      --  sphere is not round, but its centre is where the ray through
      --  (1, 1) meets it symmetrically; its top there: a point (x, y, z)
      --  of the image comes from (x - y, y, z) on the unit-radius-0.25
      --  sphere at (0, 1, 0): z = 0.25 at x = 1, y = 1.
      Expect_Hit (Load ("sphere { center (0, 1, 0) radius 0.25 skew xy 1 }"),
                  P3 (1.0, 1.0, 10.0), Down, P3 (1.0, 1.0, 0.25),
                  "skew xy");
      --  skew zx 2 adds 2x to z: (1, 0, 0) goes to (1, 0, 2).
      Expect_Hit (Load ("sphere { center (1, 0, 0) radius 0.25 skew zx 2 }"),
                  P3 (1.0, 0.0, 10.0), Down, P3 (1.0, 0.0, 2.25),
                  "skew zx");
      --  A row-major matrix: the last column of the first row is the x
      --  translation.
      Expect_Hit (Load ("sphere { matrix [1, 0, 0, 5,  0, 1, 0, 0,  "
                        & "0, 0, 1, 0,  0, 0, 0, 1] }"),
                  P3 (5.0, 0.0, 10.0), Down, P3 (5.0, 0.0, 1.0), "matrix");
      --  The same numbers separated by white space only.
      Expect_Hit (Load ("sphere { matrix [1 0 0 5  0 1 0 0  "
                        & "0 0 1 0  0 0 0 1] }"),
                  P3 (5.0, 0.0, 10.0), Down, P3 (5.0, 0.0, 1.0),
                  "matrix without commas");
   end Test_Sphere_Placement;

   procedure Test_Shadows_And_Materials (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W   : constant World := Load
        ("material red matte { color (1, 0, 0) }" & ASCII.LF
         & "sphere { shadows false material red }" & ASCII.LF
         & "sphere { center (3, 0, 0) material phong { exponent 7 } }");
      Hit : Hit_Record;
   begin
      Assert (Cast (W, P3 (0.0, 0.0, 10.0), Down, Hit), "hit");
      Assert (not Hit.Casts_Shadows, "shadows false");
      Assert (W.Materials.Length = 2, "two materials");
      Assert (Hit.Material = 1, "the named material is the first");
      Assert (W.Materials (1).Color = (1.0, 0.0, 0.0), "its color");
      Assert (not W.Root.Occluded
                (Make_Ray (P3 (0.0, 0.0, 10.0), Down), 0.0, Infinity),
              "a shadow ray passes");
      Assert (Cast (W, P3 (3.0, 0.0, 10.0), Down, Hit), "second hit");
      Assert (Hit.Casts_Shadows, "shadows by default");
      Assert (Hit.Material = 2, "the inline material");
      Assert (W.Materials (2).Kind = Materials.Phong
              and then W.Materials (2).Exponent = 7.0, "inline phong");
      Assert (W.Root.Occluded (Make_Ray (P3 (3.0, 0.0, 10.0), Down), 0.0,
                               Infinity), "it casts shadows");
   end Test_Shadows_And_Materials;

   procedure Test_Shapes (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : World;
   begin
      --  Box [0, 1] x [0, 2] x [0, 3]: the top face z = 3.
      W := Load ("box { min (0, 0, 0) max (1, 2, 3) }");
      Expect_Hit (W, P3 (0.5, 1.0, 10.0), Down, P3 (0.5, 1.0, 3.0), "box");
      Expect_Miss (W, P3 (1.5, 1.0, 10.0), Down, "beside the box");
      Expect_Hit (Load ("box { }"), P3 (0.0, 0.0, 10.0), Down,
                  P3 (0.0, 0.0, 1.0), "default box");
      --  Cylinder of radius 0.5 from y = 0 to 2: its side at x = 0.5, its
      --  top cap at y = 2.
      W := Load ("cylinder { base (0, 0, 0) top (0, 2, 0) radius 0.5 }");
      Expect_Hit (W, P3 (10.0, 1.0, 0.0), V3 (-1.0, 0.0, 0.0),
                  P3 (0.5, 1.0, 0.0), "cylinder side");
      Expect_Hit (W, P3 (0.0, 10.0, 0.0), V3 (0.0, -1.0, 0.0),
                  P3 (0.0, 2.0, 0.0), "cylinder cap");
      Expect_Miss (Load ("cylinder { base (0, 0, 0) top (0, 2, 0) "
                         & "radius 0.5 open true }"),
                   P3 (0.0, 10.0, 0.0), V3 (0.0, -1.0, 0.0),
                   "an open cylinder along its axis");
      Expect_Hit (Load ("cylinder { }"), P3 (10.0, 0.5, 0.0),
                  V3 (-1.0, 0.0, 0.0), P3 (1.0, 0.5, 0.0),
                  "default cylinder");
      --  Cone of base radius 1 at y = 0, apex at y = 2: radius 0.5 at
      --  y = 1.  The frustum with top radius 1 too is a cylinder.
      Expect_Hit (Load ("cone { base (0, 0, 0) base_radius 1 top (0, 2, 0) "
                        & "top_radius 0 }"),
                  P3 (10.0, 1.0, 0.0), V3 (-1.0, 0.0, 0.0),
                  P3 (0.5, 1.0, 0.0), "cone");
      Expect_Hit (Load ("cone { top (0, 2, 0) top_radius 1 }"),
                  P3 (10.0, 1.0, 0.0), V3 (-1.0, 0.0, 0.0),
                  P3 (1.0, 1.0, 0.0), "frustum", 1.0E-9);
      --  Default cone: radius 0.5 at y = 0.5.
      Expect_Hit (Load ("cone { }"), P3 (10.0, 0.5, 0.0),
                  V3 (-1.0, 0.0, 0.0), P3 (0.5, 0.5, 0.0), "default cone");
      --  Torus major 2 minor 0.5: its outer equator at x = 2.5.
      Expect_Hit (Load ("torus { major 2 minor 0.5 }"), P3 (10.0, 0.0, 0.0),
                  V3 (-1.0, 0.0, 0.0), P3 (2.5, 0.0, 0.0), "torus",
                  1.0E-7);
      Expect_Hit (Load ("torus { }"), P3 (10.0, 0.0, 0.0),
                  V3 (-1.0, 0.0, 0.0), P3 (1.25, 0.0, 0.0), "default torus",
                  1.0E-7);
      --  Planes: normal (0, 2, 0) and distance 2 is the plane y = 1
      --  (normal · p = distance, the normal normalized).
      Expect_Hit (Load ("plane { normal (0, 2, 0) distance 2 }"),
                  P3 (0.0, 10.0, 0.0), V3 (0.0, -1.0, 0.0),
                  P3 (0.0, 1.0, 0.0), "plane");
      Expect_Hit (Load ("plane { }"), P3 (3.0, 10.0, 4.0),
                  V3 (0.0, -1.0, 0.0), P3 (3.0, 0.0, 4.0), "default plane");
      --  Annulus between radius 1 and 2 in the plane y = 1.
      W := Load ("disk { center (0, 1, 0) normal (0, 1, 0) radius 2 "
                 & "hole 1 }");
      Expect_Hit (W, P3 (1.5, 10.0, 0.0), V3 (0.0, -1.0, 0.0),
                  P3 (1.5, 1.0, 0.0), "annulus");
      Expect_Miss (W, P3 (0.5, 10.0, 0.0), V3 (0.0, -1.0, 0.0),
                   "through the hole");
      Expect_Miss (W, P3 (2.5, 10.0, 0.0), V3 (0.0, -1.0, 0.0),
                   "outside the annulus");
      Expect_Hit (Load ("disk { }"), P3 (0.5, 10.0, 0.0),
                  V3 (0.0, -1.0, 0.0), P3 (0.5, 0.0, 0.0), "default disk");
      --  The unit square of the xy-plane.
      W := Load ("rectangle { corner (0, 0, 0) edge1 (1, 0, 0) "
                 & "edge2 (0, 1, 0) }");
      Expect_Hit (W, P3 (0.5, 0.5, 10.0), Down, P3 (0.5, 0.5, 0.0),
                  "rectangle");
      Expect_Miss (W, P3 (1.5, 0.5, 10.0), Down, "beside the rectangle");
      Expect_Hit (Load ("rectangle { }"), P3 (0.9, 10.0, -0.9),
                  V3 (0.0, -1.0, 0.0), P3 (0.9, 0.0, -0.9),
                  "default rectangle");
      --  The triangle (0,0,0) (1,0,0) (0,1,0): (0.25, 0.25) inside,
      --  (0.75, 0.75) beyond the hypotenuse x + y = 1.
      W := Load ("triangle { vertices [(0, 0, 0), (1, 0, 0), (0, 1, 0)] }");
      Expect_Hit (W, P3 (0.25, 0.25, 10.0), Down, P3 (0.25, 0.25, 0.0),
                  "triangle");
      Expect_Miss (W, P3 (0.75, 0.75, 10.0), Down, "beyond the hypotenuse");
      --  Its normal by the right-hand rule: (1,0,0) x (0,1,0) = +z.
      declare
         Hit : Hit_Record;
      begin
         Assert (Cast (W, P3 (0.25, 0.25, 10.0), Down, Hit), "hit");
         Assert_Near (Hit.Geometric_Normal, ConstructNormal3D (0.0, 0.0, 1.0),
                      Tight, "triangle normal");
      end;
      --  A translated box is wrapped in an instance: its top moves up.
      Expect_Hit (Load ("box { translate (0, 0, 1) }"), P3 (0.0, 0.0, 10.0),
                  Down, P3 (0.0, 0.0, 2.0), "translated box");
   end Test_Shapes;

   procedure Test_Meshes (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : World;
   begin
      --  Two triangles making the unit square of the xy-plane.
      W := Load ("mesh { points [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0),]"
                 & " faces [(0, 1, 2), (1, 3, 2)] }");
      Assert (Triangles_In (W) = 2, "two triangles, got"
              & Triangles_In (W)'Image);
      Expect_Hit (W, P3 (0.75, 0.75, 10.0), Down, P3 (0.75, 0.75, 0.0),
                  "mesh, second triangle");
      W := Load ("mesh { points [(0, 0, 0), (1, 0, 0), (0, 1, 0)]"
                 & " normals [(0, 0, 1), (0, 0, 1), (0, 0, 1)]"
                 & " uvs [(0, 0), (1, 0), (0, 1)] faces [(0, 1, 2)]"
                 & " smooth true translate (0, 0, 2) }");
      Expect_Hit (W, P3 (0.25, 0.25, 10.0), Down, P3 (0.25, 0.25, 2.0),
                  "mesh with normals and uvs, translated");
   end Test_Meshes;

   procedure Test_Mesh_Files (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Obj : constant String := Scratch ("scene_files_quad.obj");
      Mtl : constant String := Scratch ("scene_files_quad.mtl");
      W   : World;
   begin
      Write_File (Mtl, "newmtl plain" & ASCII.LF & "Kd 0.5 0.25 0.125"
                  & ASCII.LF & "newmtl shiny" & ASCII.LF & "Kd 0.1 0.2 0.3"
                  & ASCII.LF & "Ks 0.4 0.4 0.4" & ASCII.LF & "Ns 30"
                  & ASCII.LF & "newmtl lamp" & ASCII.LF & "Kd 0 0 0"
                  & ASCII.LF & "Ke 2 3 4" & ASCII.LF);
      Write_File (Obj, "mtllib scene_files_quad.mtl" & ASCII.LF
                  & "v 0 0 0" & ASCII.LF & "v 1 0 0" & ASCII.LF
                  & "v 1 1 0" & ASCII.LF & "v 0 1 0" & ASCII.LF
                  & "v 2 0 0" & ASCII.LF & "v 2 1 0" & ASCII.LF
                  & "v 3 0 0" & ASCII.LF & "v 3 1 0" & ASCII.LF
                  & "usemtl plain" & ASCII.LF & "f 1 2 3" & ASCII.LF
                  & "usemtl shiny" & ASCII.LF & "f 2 5 6" & ASCII.LF
                  & "usemtl lamp" & ASCII.LF & "f 5 7 8" & ASCII.LF);
      Load_String ("mesh { file ""scene_files_quad.obj"" }", "m.mdart", W,
                   Folder => Ada.Directories.Containing_Directory (Obj));
      Assert (Triangles_In (W) = 3, "three triangles");
      Assert (W.Materials.Length = 3, "three materials from the MTL file");
      --  Kd only: matte of that color.
      Assert (W.Materials (1).Kind = Materials.Matte
              and then W.Materials (1).Color = (0.5, 0.25, 0.125),
              "Kd -> matte");
      --  Ks > 0: phong with specular_color Ks and exponent Ns.
      Assert (W.Materials (2).Kind = Materials.Phong
              and then W.Materials (2).Color = (0.1, 0.2, 0.3)
              and then W.Materials (2).Specular_Color = (0.4, 0.4, 0.4)
              and then W.Materials (2).Exponent = 30.0, "Ks, Ns -> phong");
      --  Ke > 0: emissive of color Ke.
      Assert (W.Materials (3).Kind = Materials.Emissive
              and then W.Materials (3).Color = (2.0, 3.0, 4.0),
              "Ke -> emissive");
      --  The triangle of x in [2, 3] has slot 3: the lamp.
      Assert (Material_Hit (W, P3 (2.9, 0.1, 10.0)) = 3,
              "the slot's material");
      Assert (Material_Hit (W, P3 (0.9, 0.1, 10.0)) = 1,
              "the first slot's material");
      --  A material on the mesh overrides the file's.
      Load_String ("material m matte { }" & ASCII.LF
                   & "mesh { file ""scene_files_quad.obj"" material m }",
                   "m.mdart", W,
                   Folder => Ada.Directories.Containing_Directory (Obj));
      Assert (W.Materials.Length = 1, "the file's materials are not used");
      Assert (Material_Hit (W, P3 (2.9, 0.1, 10.0)) = 1,
              "the mesh's material wins");
      --  map_Kd: an image texture read through the mesh's (u, v).
      declare
         Pic : Images.Image := Images.Create (2, 1);
         Hit : Hit_Record;

         function Color_At (X : LARGE_FLOAT) return RGB_Color is
         begin
            Assert (W.Root.Intersect
                      (Make_Ray (P3 (X, 0.5, 10.0),
                                 ConstructVector3D (0.0, 0.0, -1.0)),
                       0.0, Infinity, Hit), "hit the textured quad");
            return Material_At (W, Hit).Color;
         end Color_At;
      begin
         Pic.Set (0, 0, (0.25, 0.5, 0.75));
         Pic.Set (1, 0, (0.75, 0.5, 0.25));
         Images.PFM.Write (Pic, Scratch ("scene_files_kd.pfm"));
         Write_File (Mtl, "newmtl pictured" & ASCII.LF
                     & "map_Kd scene_files_kd.pfm" & ASCII.LF);
         Write_File (Scratch ("scene_files_tex.obj"),
                     "mtllib scene_files_quad.mtl" & ASCII.LF
                     & "v 0 0 0" & ASCII.LF & "v 1 0 0" & ASCII.LF
                     & "v 1 1 0" & ASCII.LF & "v 0 1 0" & ASCII.LF
                     & "vt 0 0" & ASCII.LF & "vt 1 0" & ASCII.LF
                     & "vt 1 1" & ASCII.LF & "vt 0 1" & ASCII.LF
                     & "usemtl pictured" & ASCII.LF
                     & "f 1/1 2/2 3/3 4/4" & ASCII.LF);
         Load_String ("mesh { file ""scene_files_tex.obj"" }", "m.mdart", W,
                      Folder => Ada.Directories.Containing_Directory (Obj));
         Assert (W.Materials (1).Color_Texture = 1 and then W.Warnings.Is_Empty,
                 "map_Kd becomes a texture, without a warning");
         --  Nearest texel centres of a 2-pixel row: bilinear at u = 0.25
         --  and 0.75 gives the texels themselves.
         Assert (Nearly_Equal (Color_At (0.25), (0.25, 0.5, 0.75), 1.0E-9),
                 "left half: the left texel");
         Assert (Nearly_Equal (Color_At (0.75), (0.75, 0.5, 0.25), 1.0E-9),
                 "right half: the right texel");
      end;
      --  A loader error keeps the loader's own file and line.
      Write_File (Scratch ("scene_files_bad.obj"),
                  "v 0 0 0" & ASCII.LF & "f 1 2 3" & ASCII.LF);
      declare
         W2 : World;
      begin
         Load_String ("mesh {" & ASCII.LF & "  file ""scene_files_bad.obj"" }",
                      "m.mdart", W2,
                      Folder => Ada.Directories.Containing_Directory (Obj));
         Assert (False, "no error for a malformed OBJ file");
      exception
         when E : Scene_Error =>
            declare
               Message : constant String :=
                 Ada.Exceptions.Exception_Message (E);
               Prefix  : constant String := "m.mdart:2:8: error: "
                 & Scratch ("scene_files_bad.obj") & ":2";
            begin
               Assert (Message'Length > Prefix'Length
                       and then Message (Message'First
                                         .. Message'First + Prefix'Length - 1)
                                = Prefix,
                       "the loader's message: " & Message);
            end;
      end;
      Expect_Error ("mesh { file ""no_such_mesh.obj"" }",
                    "t.mdart:1:13: error: mesh file 'no_such_mesh.obj' not "
                    & "found");
   end Test_Mesh_Files;

   procedure Test_Blob (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : World;
   begin
      --  One ball of radius 2 and strength 1, threshold 0.25: its own field
      --  reaches 0.25 at d = 2 sqrt (1 - sqrt (0.25)) = 2 sqrt (0.5).
      W := Load ("blob { threshold 0.25 ball { center (0, 0, 1) radius 2 "
                 & "strength 1 } }");
      Expect_Hit (W, P3 (0.0, 0.0, 10.0), Down,
                  P3 (0.0, 0.0, 1.0 + 2.0 * 0.707_106_781_186_547_52),
                  "one ball", 1.0E-9);
      Assert (W.Warnings.Is_Empty, "blobs warn: " & Warnings_Of (W));
      --  Two balls of strength 0.6 at one place: neither reaches 1 alone,
      --  together they are the ball of strength 1.2, (1 − d²/4)² = 1/1.2,
      --  d = 2 sqrt (1 − sqrt (1/1.2)) = 0.590352677049.
      W := Load ("blob { threshold 1 ball { radius 2 strength 0.6 } "
                 & "ball { radius 2 strength 0.6 } }");
      Expect_Hit (W, P3 (0.0, 0.0, 10.0), Down,
                  P3 (0.0, 0.0, 0.590_352_677_049),
                  "two weak balls together", 1.0E-9);
      Expect_Error ("blob { threshold 2 ball { } }",
                    "t.mdart:1:18: error: the blob has no surface: its "
                    & "positive strengths sum to 1, not above its threshold "
                    & "(2)");
   end Test_Blob;

   ------------------------------
   -- CSG, groups, instances   --
   ------------------------------

   procedure Test_CSG_And_Groups (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : World;
   begin
      W := Load ("union { sphere { } box { translate (3, 0, 0) } "
                 & "difference { sphere { } plane { } } }");
      Assert (Objects_In (W) = 4, "the operands are counted:"
              & Objects_In (W)'Image);
      W := Load ("group { sphere { } sphere { center (3, 0, 0) } "
                 & "translate (0, 0, 1) material matte { color 0.5 } }");
      Assert (Objects_In (W) = 2, "a group of two");
      --  The group's transform and material reach its children.
      Expect_Hit (W, P3 (3.0, 0.0, 10.0), Down, P3 (3.0, 0.0, 2.0),
                  "grouped sphere moved");
      Assert (Material_Hit (W, P3 (3.0, 0.0, 10.0)) = 1, "inherited");
      --  An empty group is allowed.
      Assert (Objects_In (Load ("group { }")) = 0, "empty group");
      --  A child's own material wins over the group's.
      W := Load ("material a matte { } material b matte { }"
                 & " group { material a sphere { material b } }");
      Assert (Material_Hit (W, P3 (0.0, 0.0, 10.0)) = 2, "innermost wins");
      --  Every operator with two or more operands.
      for Op of Name_Array'(To_Unbounded_String ("union"),
                            To_Unbounded_String ("merge"),
                            To_Unbounded_String ("intersection"),
                            To_Unbounded_String ("difference"))
      loop
         Assert (Objects_In (Load (To_String (Op) & " { sphere { } "
                                   & "torus { } cone { } cylinder { } }"))
                 = 4, To_String (Op));
      end loop;
      --  Operands that are not closed.
      Expect_Error ("union { sphere { } disk { } }",
                    "t.mdart:1:20: error: the operands of a union must be "
                    & "closed solids, and this disk is not (it has no "
                    & "inside)");
      Expect_Error ("merge { rectangle { } sphere { } }",
                    "t.mdart:1:9: error: the operands of a merge must be "
                    & "closed solids, and this rectangle is not (it has no "
                    & "inside)");
      Expect_Error ("intersection { sphere { }" & ASCII.LF
                    & "  triangle { vertices [(0,0,0), (1,0,0), (0,1,0)] } }",
                    "t.mdart:2:3: error: the operands of an intersection "
                    & "must be closed solids, and this triangle is not (it "
                    & "has no inside)");
      Expect_Error ("difference { sphere { } cylinder { open true } }",
                    "t.mdart:1:25: error: the operands of a difference must "
                    & "be closed solids, and this cylinder is not (it is "
                    & "open: it has no caps)");
      Expect_Error ("difference { sphere { } cone { open true } }",
                    "t.mdart:1:25: error: the operands of a difference must "
                    & "be closed solids, and this cone is not (it is open: "
                    & "it has no caps)");
      Expect_Error ("union { sphere { } group { sphere { } } }",
                    "t.mdart:1:20: error: the operands of a union must be "
                    & "closed solids, and this group is not (use a union to "
                    & "combine solids)");
      Expect_Error ("union { sphere { } }",
                    "t.mdart:1:1: error: a union needs at least two objects,"
                    & " not 1");
      Expect_Error ("intersection { }",
                    "t.mdart:1:1: error: an intersection needs at least two "
                    & "objects, not 0");
      Expect_Error ("sphere { box { } }",
                    "t.mdart:1:10: error: a sphere cannot contain objects: "
                    & "use a group or a union");
      Expect_Error ("group { light point { } }",
                    "t.mdart:1:9: error: unknown object or parameter 'light' "
                    & "in a group");
   end Test_CSG_And_Groups;

   procedure Test_Define_Instance (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : World;
   begin
      W := Load ("define ball sphere { radius 0.5 }" & ASCII.LF
                 & "instance { of ball translate (2, 0, 0) }" & ASCII.LF
                 & "instance { of ball translate (-2, 0, 0) shadows false }");
      Assert (W.Root.Length = 2, "the definition itself is not rendered");
      declare
         use Objects.Instances;
         A : constant Objects.Object_Access :=
           Geometry (Instance (W.Root.Child (1).all));
         B : constant Objects.Object_Access :=
           Geometry (Instance (W.Root.Child (2).all));
      begin
         Assert (A = B, "the geometry is shared, not copied");
      end;
      Expect_Hit (W, P3 (2.0, 0.0, 10.0), Down, P3 (2.0, 0.0, 0.5),
                  "first instance");
      Expect_Hit (W, P3 (-2.0, 0.0, 10.0), Down, P3 (-2.0, 0.0, 0.5),
                  "second instance");
      Expect_Miss (W, P3 (0.0, 0.0, 10.0), Down, "nothing at the origin");
      declare
         Hit : Hit_Record;
      begin
         Assert (Cast (W, P3 (-2.0, 0.0, 10.0), Down, Hit), "hit");
         Assert (not Hit.Casts_Shadows, "per-instance shadows");
         Assert (Cast (W, P3 (2.0, 0.0, 10.0), Down, Hit), "hit");
         Assert (Hit.Casts_Shadows, "the other instance casts shadows");
      end;
      --  An instance may be a CSG operand; a defined CSG may be instanced.
      W := Load ("define d difference { box { } sphere { radius 1.2 } }"
                 & " union { instance { of d } sphere { center (5, 0, 0) } }");
      Assert (Objects_In (W) = 3, "instance of a CSG inside a union");
      Expect_Error ("instance { of bal }",
                    "t.mdart:1:15: error: unknown object 'bal'");
      Expect_Error ("define ball sphere { } instance { of bal }",
                    "t.mdart:1:38: error: unknown object 'bal' (did you mean "
                    & "'ball'?)");
      Expect_Error ("let r = 1 instance { of r }",
                    "t.mdart:1:25: error: 'r' is a value, not a defined "
                    & "object");
      Expect_Error ("instance { translate 1 }",
                    "t.mdart:1:1: error: the instance needs 'of NAME', the "
                    & "name of a defined object");
      Expect_Error ("define ball sphere { }" & ASCII.LF & "ball",
                    "t.mdart:2:1: error: 'ball' is a defined object: write "
                    & "instance { of ball } to render it");
      Expect_Error ("define ball light",
                    "t.mdart:1:13: error: expected an object after 'define "
                    & "ball', got 'light'");
   end Test_Define_Instance;

   --------------------
   -- Expressions    --
   --------------------

   procedure Test_Expressions (T : in out Test_Case'Class) is
      pragma Unreferenced (T);

      procedure Check (Expression : String; Expected : LARGE_FLOAT;
                       Tolerance : LARGE_FLOAT := 1.0E-12) is
      begin
         Assert_Near (Number_Of (Expression), Expected, Tolerance, Expression);
      end Check;

      procedure Check (Expression : String; Expected : Point3D) is
      begin
         Assert_Near (Vector_Of (Expression), Expected, 1.0E-12, Expression);
      end Check;

      Pi : constant := Ada.Numerics.Pi;
   begin
      Check ("1 + 2 * 3", 7.0);
      Check ("(1 + 2) * 3", 9.0);
      Check ("-2 * 3", -6.0);
      Check ("2 - -1", 3.0);
      Check ("10 / 4", 2.5);
      Check ("8 / 2 / 2", 2.0);
      Check ("7 - 2 - 1", 4.0);
      Check ("1e-3 * 1000", 1.0);
      Check ("2.5E+2", 250.0);
      Check (".5 + .25", 0.75);
      Check ("pi", Pi);
      Check ("sin (pi / 2)", 1.0);
      Check ("cos (0)", 1.0);
      Check ("tan (pi / 4)", 1.0);
      Check ("asin (1)", Pi / 2.0);
      Check ("acos (-1)", Pi);
      Check ("atan (1)", Pi / 4.0);
      Check ("atan2 (1, -1)", 3.0 * Pi / 4.0);
      Check ("sqrt (16)", 4.0);
      Check ("abs (-3)", 3.0);
      Check ("min (3, -1, 2)", -1.0);
      Check ("max (3, -1, 2)", 3.0);
      Check ("pow (2, 10)", 1024.0);
      Check ("pow (4, 0.5)", 2.0);
      Check ("pow (-2, 3)", -8.0);
      Check ("pow (2, -1)", 0.5);
      Check ("exp (0)", 1.0);
      Check ("log (exp (2))", 2.0);
      Check ("floor (-1.5)", -2.0);
      Check ("ceil (-1.5)", -1.0);
      Check ("radians (180)", Pi);
      Check ("degrees (pi / 2)", 90.0);
      Check ("-(2 + 3)", -5.0);
      --  Vectors.
      Check ("(1, 2, 3) * 2 + (0, 0.5, 0)", P3 (2.0, 4.5, 6.0));
      Check ("2 * (1, 2, 3)", P3 (2.0, 4.0, 6.0));
      Check ("(1, 2, 3) * (4, 5, 6)", P3 (4.0, 10.0, 18.0));
      Check ("(2, 4, 6) / 2", P3 (1.0, 2.0, 3.0));
      Check ("(2, 4, 6) / (2, 4, 6)", P3 (1.0, 1.0, 1.0));
      Check ("-(1, 2, 3)", P3 (-1.0, -2.0, -3.0));
      Check ("(1, 2, 3) - (1, 1, 1)", P3 (0.0, 1.0, 2.0));
      Check ("1 + (1, 2, 3)", P3 (2.0, 3.0, 4.0));
      Check ("abs ((-1, 2, -3))", P3 (1.0, 2.0, 3.0));
      Check ("max ((1, 5, 3), 2)", P3 (2.0, 5.0, 3.0));
      Check ("((1 + 1), 2 * 2, -(3))", P3 (2.0, 4.0, -3.0));
      --  A number where a vector is expected means (n, n, n).
      Check ("2", P3 (2.0, 2.0, 2.0));
      --  The example of the language's design.
      Assert_Near
        (Load ("let radius = 0.5" & ASCII.LF
               & "let gold = (1.0, 0.78, 0.34)" & ASCII.LF
               & "let p = (1, 2, 3) * 2 + (0, radius, 0)" & ASCII.LF
               & "light point { position p color gold }").Lights (1).Position,
         P3 (2.0, 4.5, 6.0), Tight, "let p");
      --  Comments anywhere.
      Check ("1 /* one */ + // to the end of the line" & ASCII.LF & "2", 3.0);
   end Test_Expressions;

   procedure Test_Expression_Errors (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Prefix : constant String := "settings { exposure ";
      --  20 characters: the expression starts in column 21.
   begin
      Expect_Error (Prefix & "sqrt (-1) }",
                    "t.mdart:1:21: error: sqrt of a negative number (-1)");
      Expect_Error (Prefix & "log (0) }", "t.mdart:1:21: error: log of zero");
      Expect_Error (Prefix & "log (-2) }",
                    "t.mdart:1:21: error: log of a negative number (-2)");
      Expect_Error (Prefix & "1 / 0 }",
                    "t.mdart:1:23: error: division by zero");
      Expect_Error (Prefix & "1 / (1 - 1) }",
                    "t.mdart:1:23: error: division by zero");
      Expect_Error (Prefix & "asin (2) }",
                    "t.mdart:1:21: error: asin needs a number from -1 to 1, "
                    & "not 2");
      Expect_Error (Prefix & "acos (-1.5) }",
                    "t.mdart:1:21: error: acos needs a number from -1 to 1, "
                    & "not -1.5");
      Expect_Error (Prefix & "atan2 (0, 0) }",
                    "t.mdart:1:21: error: atan2 (0, 0) is undefined");
      Expect_Error (Prefix & "pow (-8, 0.5) }",
                    "t.mdart:1:21: error: pow of a negative number (-8) to a "
                    & "fractional power (0.5)");
      Expect_Error (Prefix & "pow (0, -1) }",
                    "t.mdart:1:21: error: pow (0, -1) divides by zero");
      Expect_Error (Prefix & "exp (1000) }",
                    "t.mdart:1:21: error: exp (1000) is not a finite number");
      Expect_Error (Prefix & "1e300 * 1e300 }",
                    "t.mdart:1:27: error: the result of '*' is not a finite "
                    & "number");
      Expect_Error (Prefix & "1e400 }",
                    "t.mdart:1:21: error: number out of range: 1e400");
      Expect_Error (Prefix & "sin (1, 2) }",
                    "t.mdart:1:21: error: sin takes 1 argument, not 2");
      Expect_Error (Prefix & "atan2 (1) }",
                    "t.mdart:1:21: error: atan2 takes 2 arguments, not 1");
      Expect_Error (Prefix & "min (1) }",
                    "t.mdart:1:21: error: min needs at least two arguments");
      Expect_Error (Prefix & "sin }",
                    "t.mdart:1:21: error: 'sin' is a function: write sin "
                    & "(...)");
      Expect_Error (Prefix & "(1, 2, 3) }",
                    "t.mdart:1:21: error: expected a number for 'exposure', "
                    & "got the vector (1, 2, 3)");
      Expect_Error (Prefix & "(1, 2, 3, 4) }",
                    "t.mdart:1:31: error: a vector has at most three "
                    & "components");
      Expect_Error (Prefix & "((1, 2, 3), 1, 2) }",
                    "t.mdart:1:22: error: the components of a vector are "
                    & "numbers, not the vector (1, 2, 3)");
      Expect_Error (Prefix & "(1, 2) + (1, 2, 3) }",
                    "t.mdart:1:28: error: cannot combine the pair (1, 2) with"
                    & " the vector (1, 2, 3)");
      Expect_Error (Prefix & "(1 + 2 }",
                    "t.mdart:1:28: error: expected ')' to close the '(' at "
                    & "line 1 column 21, got '}'");
      Expect_Error (Prefix & "radius }",
                    "t.mdart:1:21: error: unknown name 'radius'");
      Expect_Error ("let radius = 1 " & Prefix & "raduis }",
                    "t.mdart:1:36: error: unknown name 'raduis' (did you mean"
                    & " 'radius'?)");
      Expect_Error ("material m matte { } " & Prefix & "m }",
                    "t.mdart:1:42: error: 'm' is a material, not a number or"
                    & " vector");
      Expect_Error (Prefix & "true }",
                    "t.mdart:1:21: error: expected a number or vector, got "
                    & "'true'");
      Expect_Error (Prefix & "} }",
                    "t.mdart:1:21: error: expected a number or vector, got "
                    & "'}'");
      Expect_Error ("light point { position (1, 2) }",
                    "t.mdart:1:24: error: expected a vector (x, y, z) for "
                    & "'position', got the pair (1, 2)");
   end Test_Expression_Errors;

   procedure Test_Let_Scoping (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : World;
   begin
      --  Names defined in a loop body are local to one pass: the same name
      --  may be defined again after the loop.
      W := Load ("for i in 0 .. 2 { let r = i + 1 sphere { radius r } }"
                 & ASCII.LF & "let r = 5 let i = 6"
                 & ASCII.LF & "settings { exposure r + i }");
      Assert (Objects_In (W) = 3, "three spheres");
      Assert (W.Settings.Exposure = 11.0, "the top-level r and i");
      --  A name defined outside a loop cannot be redefined inside it.
      Expect_Error ("let r = 1" & ASCII.LF & "for i in 0 .. 1 { let r = 2 }",
                    "t.mdart:2:23: error: redefinition of 'r': it is already "
                    & "defined at line 1");
      --  Names are usable only after their definition.
      Expect_Error ("let a = b" & ASCII.LF & "let b = 1",
                    "t.mdart:1:9: error: unknown name 'b'");
      --  One namespace for let, material, texture and define.
      Expect_Error ("material x matte { }" & ASCII.LF & "let x = 1",
                    "t.mdart:2:5: error: redefinition of 'x': it is already "
                    & "defined at line 1");
      Expect_Error ("let x = 1 texture x checker { }",
                    "t.mdart:1:19: error: redefinition of 'x': it is already "
                    & "defined at line 1");
      Expect_Error ("texture x checker { } define x sphere { }",
                    "t.mdart:1:30: error: redefinition of 'x': it is already "
                    & "defined at line 1");
      Expect_Error ("let i = 0 for i in 0 .. 1 { }",
                    "t.mdart:1:15: error: redefinition of 'i': it is already "
                    & "defined at line 1");
      Expect_Error ("let pi = 3",
                    "t.mdart:1:5: error: 'pi' is a reserved word and cannot "
                    & "be defined");
      Expect_Error ("let sin = 3",
                    "t.mdart:1:5: error: 'sin' is a reserved word and cannot "
                    & "be defined");
      --  Function names are free for materials, textures and objects.
      Assert (Load ("material floor matte { } define max sphere { }"
                    & " instance { of max material floor }").Materials.Length
              = 1, "a material named floor");
      --  Names defined inside a group belong to the group.
      W := Load ("group { let k = 2 sphere { radius k } } let k = 3");
      Assert (Objects_In (W) = 1, "group with a local let");
      Expect_Error ("let x = 1 = 2",
                    "t.mdart:1:11: error: expected a statement or an object, "
                    & "got '='");
      Expect_Error ("let x 1",
                    "t.mdart:1:7: error: expected '=' after 'let x', got the "
                    & "number 1");
   end Test_Let_Scoping;

   procedure Test_Loops (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : World;
   begin
      Assert (Objects_In (Load ("for i in 0 .. 9 { sphere { } }")) = 10,
              "0 .. 9 is inclusive");
      Assert (Objects_In (Load ("for i in 0..9 { sphere { } }")) = 10,
              "0..9 reads as 0 .. 9");
      Assert (Objects_In (Load ("for i in 0 .. 9 step 3 { sphere { } }")) = 4,
              "0, 3, 6, 9");
      Assert (Objects_In (Load ("for i in 5 .. 1 step -2 { sphere { } }"))
              = 3, "5, 3, 1");
      Assert (Objects_In (Load ("for i in 3 .. 1 { sphere { } }")) = 0,
              "an empty range");
      Assert (Objects_In (Load ("for i in 1 .. 3 { for j in 1 .. 4 {"
                                & " sphere { center (i, j, 0) } } }")) = 12,
              "nested loops");
      --  The loop variable takes each value in turn.
      W := Load ("for i in 1 .. 3 { light point { position (i, 2 * i, 0) } }");
      Assert (W.Lights.Length = 3, "three lights");
      for K in 1 .. 3 loop
         Assert_Near (W.Lights (K).Position,
                      P3 (LARGE_FLOAT (K), 2.0 * LARGE_FLOAT (K), 0.0),
                      Tight, "light" & K'Image);
      end loop;
      --  Loops inside CSG and groups.
      W := Load ("union { for i in 0 .. 2 { sphere { center (3 * i, 0, 0) }"
                 & " } }");
      Assert (Objects_In (W) = 3, "a loop in a union");
      Expect_Hit (W, P3 (6.0, 0.0, 10.0), Down, P3 (6.0, 0.0, 1.0),
                  "the third sphere");
      --  Materials and defines inside loops, one per pass.
      W := Load ("for i in 1 .. 2 { material m matte { color i / 4 }"
                 & " define d sphere { center (4 * i, 0, 0) material m }"
                 & " instance { of d } }");
      Assert (W.Materials.Length = 2, "a material per pass");
      Assert (Material_Hit (W, P3 (8.0, 0.0, 10.0)) = 2, "second pass");
      Assert (W.Materials (2).Color = (0.5, 0.5, 0.5), "its color");
      --  Errors.
      Expect_Error ("for i in 0 .. 2000000 { }",
                    "t.mdart:1:1: error: this loop would make 2000001 "
                    & "passes, more than a scene may make (1000000 passes of"
                    & " all loops together; set M_DART_MAX_LOOP_PASSES to"
                    & " raise it)");
      Expect_Error ("for i in 0 .. 1000 { for j in 0 .. 1000 { } }",
                    "t.mdart:1:22: error: this loop would make 1001 passes, "
                    & "more than a scene may make (1000000 passes of all "
                    & "loops together; set M_DART_MAX_LOOP_PASSES to raise"
                    & " it)");
      Expect_Error ("for i in 0 .. 1.5 { }",
                    "t.mdart:1:15: error: 'for' must be a whole number from "
                    & "-1e+15 to 1e+15, not 1.5");
      Expect_Error ("for i in 0 .. 3 step 0 { }",
                    "t.mdart:1:22: error: the 'step' of a loop must not be 0");
      Expect_Error ("for i from 0 .. 3 { }",
                    "t.mdart:1:7: error: expected 'in' after 'for i', got "
                    & "'from'");
      Expect_Error ("for i in 0 .. 3 { sphere { }",
                    "t.mdart:1:17: error: missing '}': the body of the loop "
                    & "at line 1 is not closed");
      Expect_Error ("for i in 0 .. 3 sphere { }",
                    "t.mdart:1:17: error: expected '{' to open the body of "
                    & "the loop, got 'sphere'");
      Expect_Error ("for i in 0 .. 1 { settings { } }",
                    "t.mdart:1:19: error: these settings are in a loop that "
                    & "makes more than one pass: a scene has at most one "
                    & "settings");
      Assert (Load ("for i in 0 .. 0 { settings { samples 3 } }").Settings
              .Samples = 3, "settings in a loop of one pass");
      Expect_Error ("union { for i in 0 .. 1 { light point { } } }",
                    "t.mdart:1:27: error: 'light' cannot appear inside an "
                    & "object: only objects, let and for can");
   end Test_Loops;

   procedure Test_Include (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A : constant String := Scratch ("scene_files_a.mdart");
      B : constant String := Scratch ("scene_files_b.mdart");
      W : World;
   begin
      Write_File (A, "let r = 2" & ASCII.LF & "include ""scene_files_b.mdart"""
                  & ASCII.LF & "sphere { radius q }" & ASCII.LF);
      Write_File (B, "// b" & ASCII.LF & "let q = r * 2" & ASCII.LF
                  & "material shared matte { }" & ASCII.LF);
      Load (A, W);
      Expect_Hit (W, P3 (0.0, 0.0, 10.0), Down, P3 (0.0, 0.0, 4.0),
                  "names flow through includes");
      Assert (W.Materials.Length = 1, "the included material");
      --  Relative to the folder given to Load_String.
      Load_String ("let r = 1 include ""scene_files_b.mdart"" "
                   & "settings { exposure q }", "s.mdart", W,
                   Folder => Ada.Directories.Containing_Directory (B));
      Assert (W.Settings.Exposure = 2.0, "include from Load_String");
   end Test_Include;

   procedure Test_Include_Errors (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A : constant String := Scratch ("scene_files_ca.mdart");
      B : constant String := Scratch ("scene_files_cb.mdart");
      S : constant String := Scratch ("scene_files_self.mdart");
      E : constant String := Scratch ("scene_files_err.mdart");
      W : World;

      procedure Expect_Load_Error (Path, Message : String) is
      begin
         Load (Path, W);
         Assert (False, "no error loading " & Path);
      exception
         when X : Scene_Error =>
            Assert (Ada.Exceptions.Exception_Message (X) = Message,
                    "expected: " & Message & ASCII.LF & "got:      "
                    & Ada.Exceptions.Exception_Message (X));
      end Expect_Load_Error;
   begin
      Write_File (A, "include ""scene_files_cb.mdart""" & ASCII.LF);
      Write_File (B, "sphere { }" & ASCII.LF
                  & "include ""scene_files_ca.mdart""" & ASCII.LF);
      Expect_Load_Error
        (A, B & ":2:9: error: include cycle: " & A & " -> " & B & " -> " & A);
      Write_File (S, "  include ""scene_files_self.mdart""");
      Expect_Load_Error (S, S & ":1:11: error: include cycle: " & S & " -> "
                         & S);
      --  A mistake in an included file names that file.
      Write_File (E, "sphere {" & ASCII.LF & "  radius -1 }");
      begin
         Load_String ("// first" & ASCII.LF
                      & "include ""scene_files_err.mdart""", "s.mdart", W,
                      Folder => Ada.Directories.Containing_Directory (E));
         Assert (False, "no error from the included file");
      exception
         when X : Scene_Error =>
            Assert (Ada.Exceptions.Exception_Message (X)
                    = E & ":2:10: error: 'radius' must be positive, not -1",
                    "error in an included file: "
                    & Ada.Exceptions.Exception_Message (X));
      end;
   end Test_Include_Errors;

   ---------------------------
   -- Materials and colors  --
   ---------------------------

   procedure Test_Materials (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      use Materials;
      W : constant World := Load
        ("material a matte { color (0.1, 0.2, 0.3) diffuse 0.7 ambient 0.2 }"
         & ASCII.LF
         & "material b phong { color 0.5 diffuse 0.6 specular 0.8 "
         & "exponent 20 specular_color (1, 1, 0) ambient 0.3 }" & ASCII.LF
         & "material c reflective { reflection 0.25 "
         & "reflection_color (1, 0, 0) exponent 5 }" & ASCII.LF
         & "material d mirror { color (0.9, 0.9, 1) }" & ASCII.LF
         & "material e glossy { color 0.4 exponent 300 }" & ASCII.LF
         & "material f glass { ior 1.33 color (0.9, 1, 0.9) "
         & "absorption (0.1, 0, 0) }" & ASCII.LF
         & "material g metal { color (1, 0.8, 0.3) roughness 0.05 }"
         & ASCII.LF
         & "material h plastic { color (0, 0, 1) roughness 0.3 ior 1.4 }"
         & ASCII.LF
         & "material i emissive { color (17, 12, 4) strength 2 "
         & "two_sided true }" & ASCII.LF
         & "material dm mirror { } material dg glossy { }"
         & " material dgl glass { } material dme metal { }"
         & " material dp plastic { } material de emissive { }"
         & " material dma matte { } material dph phong { }");
      M : Material;
   begin
      Assert (W.Materials.Length = 17, "seventeen materials");
      M := W.Materials (1);
      Assert (M.Kind = Matte and then M.Color = (0.1, 0.2, 0.3)
              and then M.Diffuse = 0.7 and then M.Ambient = 0.2, "matte");
      M := W.Materials (2);
      Assert (M.Kind = Phong and then M.Color = (0.5, 0.5, 0.5)
              and then M.Diffuse = 0.6 and then M.Specular = 0.8
              and then M.Exponent = 20.0
              and then M.Specular_Color = (1.0, 1.0, 0.0)
              and then M.Ambient = 0.3, "phong");
      M := W.Materials (3);
      Assert (M.Kind = Reflective and then M.Reflection = 0.25
              and then M.Reflection_Color = (1.0, 0.0, 0.0)
              and then M.Exponent = 5.0 and then M.Specular = 0.5,
              "reflective");
      M := W.Materials (4);
      Assert (M.Kind = Mirror and then M.Color = (0.9, 0.9, 1.0), "mirror");
      M := W.Materials (5);
      Assert (M.Kind = Glossy and then M.Color = (0.4, 0.4, 0.4)
              and then M.Exponent = 300.0, "glossy");
      M := W.Materials (6);
      Assert (M.Kind = Glass and then M.IOR = 1.33
              and then M.Color = (0.9, 1.0, 0.9)
              and then M.Absorption = (0.1, 0.0, 0.0), "glass");
      M := W.Materials (7);
      Assert (M.Kind = Metal and then M.Color = (1.0, 0.8, 0.3)
              and then M.Roughness = 0.05, "metal");
      M := W.Materials (8);
      Assert (M.Kind = Plastic and then M.Color = (0.0, 0.0, 1.0)
              and then M.Roughness = 0.3 and then M.IOR = 1.4, "plastic");
      M := W.Materials (9);
      Assert (M.Kind = Emissive and then M.Color = (17.0, 12.0, 4.0)
              and then M.Strength = 2.0 and then M.Two_Sided, "emissive");
      --  The defaults of scene-format section 5, written out by hand.
      M := W.Materials (10);
      Assert (M.Kind = Mirror and then M.Color = (1.0, 1.0, 1.0),
              "mirror defaults");
      M := W.Materials (11);
      Assert (M.Kind = Glossy and then M.Exponent = 100.0
              and then M.Color = (0.8, 0.8, 0.8), "glossy defaults");
      M := W.Materials (12);
      Assert (M.Kind = Glass and then M.IOR = 1.5
              and then M.Color = (1.0, 1.0, 1.0)
              and then M.Absorption = (0.0, 0.0, 0.0), "glass defaults");
      M := W.Materials (13);
      Assert (M.Kind = Metal and then M.Color = (0.9, 0.9, 0.9)
              and then M.Roughness = 0.2, "metal defaults");
      M := W.Materials (14);
      Assert (M.Kind = Plastic and then M.Roughness = 0.1
              and then M.IOR = 1.5, "plastic defaults");
      M := W.Materials (15);
      Assert (M.Kind = Emissive and then M.Color = (1.0, 1.0, 1.0)
              and then M.Strength = 1.0 and then not M.Two_Sided,
              "emissive defaults");
      M := W.Materials (16);
      Assert (M.Kind = Matte and then M.Color = (0.8, 0.8, 0.8)
              and then M.Diffuse = 1.0 and then M.Ambient = 1.0,
              "matte defaults");
      M := W.Materials (17);
      Assert (M.Kind = Phong and then M.Specular = 0.5
              and then M.Exponent = 50.0
              and then M.Specular_Color = (1.0, 1.0, 1.0), "phong defaults");
      Assert (W.Warnings.Is_Empty, "no warnings: " & Warnings_Of (W));
   end Test_Materials;

   procedure Test_Material_Errors (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Expect_Error ("material m matte { exponent 5 }",
                    "t.mdart:1:20: error: unknown parameter 'exponent' for a"
                    & " matte material");
      Expect_Error ("material m phong { exponnet 5 }",
                    "t.mdart:1:20: error: unknown parameter 'exponnet' for a"
                    & " phong material (did you mean 'exponent'?)");
      Expect_Error ("material m glas { }",
                    "t.mdart:1:12: error: expected a material kind after "
                    & "'material m', got 'glas' (did you mean 'glass'?); the "
                    & "kinds are matte, phong, reflective, mirror, glossy, "
                    & "glass, metal, plastic and emissive");
      Expect_Error ("sphere { material glas }",
                    "t.mdart:1:19: error: unknown material 'glas' (did you"
                    & " mean 'glass'? an inline material is written: "
                    & "material glass { ... })");
      Expect_Error ("material glass glass { } sphere { material glas }",
                    "t.mdart:1:44: error: unknown material 'glas' (did you "
                    & "mean 'glass'?)");
      Expect_Error ("sphere { material matte }",
                    "t.mdart:1:19: error: an inline material needs braces: "
                    & "material matte { ... }");
      Expect_Error ("sphere { material mate { } }",
                    "t.mdart:1:19: error: expected a material kind for an "
                    & "inline material, got 'mate' (did you mean 'matte'?); "
                    & "the kinds are matte, phong, reflective, mirror, "
                    & "glossy, glass, metal, plastic and emissive");
      Expect_Error ("let v = 1 sphere { material v }",
                    "t.mdart:1:29: error: 'v' is a value, not a material");
      Expect_Error ("material m matte { color (1, -1, 0) }",
                    "t.mdart:1:26: error: the color 'color' must not have "
                    & "negative components (got (1, -1, 0))");
      Expect_Error ("material m metal { roughness 2 }",
                    "t.mdart:1:30: error: 'roughness' must be from 0 to 1, "
                    & "not 2");
      Expect_Error ("material m glass { ior 0 }",
                    "t.mdart:1:24: error: 'ior' must be positive, not 0");
      Expect_Error ("material m matte { diffuse -1 }",
                    "t.mdart:1:28: error: 'diffuse' must not be negative, "
                    & "not -1");
      Expect_Error ("material m matte { color 1 color 2 }",
                    "t.mdart:1:28: error: 'color' is given twice (first at "
                    & "line 1)");
      Expect_Error ("sphere { material matte { } material matte { } }",
                    "t.mdart:1:29: error: 'material' is given twice (first "
                    & "at line 1)");
      Expect_Error ("material m emissive { two_sided yes }",
                    "t.mdart:1:33: error: expected true or false for "
                    & "'two_sided', got 'yes'");
      Expect_Error ("material m matte { normal_map ""none.png"" }",
                    "t.mdart:1:31: error: normal map file 'none.png' not "
                    & "found");
      Expect_Error ("material m matte { bump 1 }",
                    "t.mdart:1:25: error: expected a texture (its name or an"
                    & " inline texture) after 'bump', got the number 1");
   end Test_Material_Errors;

   procedure Test_Textures (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      use type M_Dart.Textures.Texture_Kind;
      use type M_Dart.Textures.Texel_Access;
      W   : World;
      Img : Images.Image := Images.Create (2, 1);
      Pic : constant String := Scratch ("scene_files_texture.pfm");
      Png : constant String := Scratch ("scene_files_texture.png");
      Raster : Images.Byte_Raster := Images.Create (1, 1, 3);
      Hit : Hit_Record;

      function At_Point (X, Y, Z : LARGE_FLOAT) return Materials.Material is
      begin
         Hit.Object_Point := P3 (X, Y, Z);
         return Material_At (W, Hit);
      end At_Point;
   begin
      Hit.Material := 1;
      Hit.UV := ConstructPoint2D (0.01, 0.01);
      --  An inline checker, its pattern moved by 0.25 along x.
      W := Load ("material m matte { color checker { even (1, 0, 0) "
                 & "odd (0, 0, 1) size 0.5 translate (0.25, 0, 0) } }");
      Assert (W.Materials (1).Color_Texture = 1
              and then W.Textures.Length = 1
              and then W.Textures (1).Kind = M_Dart.Textures.Checker
              and then W.Textures (1).Size = 0.5, "inline checker");
      Assert (At_Point (0.3, 0.1, 0.1).Color = (1.0, 0.0, 0.0),
              "x = 0.3 is x = 0.05 in the pattern: even");
      Assert (At_Point (0.2, 0.1, 0.1).Color = (0.0, 0.0, 1.0),
              "x = 0.2 is x = -0.05 in the pattern: odd");
      Assert (W.Warnings.Is_Empty, "textures are rendered: no warning");
      --  A named texture, nested textures, every kind.
      W := Load ("texture t marble { color1 (1, 1, 1) color2 (0, 0, 0) "
                 & "scale 2 turbulence 3 octaves 4 }" & ASCII.LF
                 & "texture u checker2d { even t odd checker { } "
                 & "scale (8, 4) }" & ASCII.LF
                 & "texture n noise { color1 1 color2 0.5 octaves 2 }"
                 & ASCII.LF
                 & "texture tu turbulence { }" & ASCII.LF
                 & "texture wd wood { rings 12 turbulence 0.5 }" & ASCII.LF
                 & "texture gr granite { scale (1, 2, 3) }" & ASCII.LF
                 & "texture gd gradient { from (1, 0, 0) to (0, 1, 0) "
                 & "direction (1, 0, 0) }" & ASCII.LF
                 & "material a matte { color u }" & ASCII.LF
                 & "material b phong { color n specular_color gd }");
      Assert (W.Textures.Length = 8, "eight textures (one inline)");
      Assert (W.Textures (1).Kind = M_Dart.Textures.Marble
              and then W.Textures (1).Octaves = 4
              and then W.Textures (1).Strength = 3.0, "marble parameters");
      Assert (W.Textures (3).Kind = M_Dart.Textures.Checker_2D
              and then W.Textures (3).Child_1 = 1
              and then W.Textures (3).Child_2 = 2
              and then W.Textures (3).Scale_U = 8.0
              and then W.Textures (3).Scale_V = 4.0,
              "a checker2d of a marble and a checker");
      Assert (W.Textures (4).Octaves = 2 and then W.Textures (5).Octaves = 6
              and then W.Textures (6).Rings = 12.0
              and then W.Textures (6).Strength = 0.5,
              "noise, turbulence, wood parameters");
      Assert (W.Materials (1).Color_Texture = 3
              and then W.Materials (2).Color_Texture = 4
              and then W.Materials (2).Specular_Texture = 8,
              "materials name their textures");
      --  The marble is scaled by 2: at x = pi (pattern x = pi/2) the
      --  marble's sine term is 1 up to its turbulence; the even cell of
      --  the checker2d (uv 0.01, 0.01) shows it, the odd one (u = 0.13)
      --  the inner checker.
      Assert (Nearly_Equal
                (At_Point (MyPI, 0.2, 0.3).Color,
                 M_Dart.Textures.Evaluate (W.Textures, 1,
                                           P3 (MyPI, 0.2, 0.3), Hit.UV),
                 0.0), "checker2d even cell: the marble");
      Hit.UV := ConstructPoint2D (0.13, 0.01);
      Assert (At_Point (0.5, 0.5, 0.5).Color = (1.0, 1.0, 1.0)
              and then At_Point (1.5, 0.5, 0.5).Color = (0.0, 0.0, 0.0),
              "checker2d odd cell: the inner checker");
      Hit.Material := 2;
      Assert (At_Point (0.25, 9.0, 9.0).Specular_Color = (0.75, 0.25, 0.0),
              "the gradient as specular color");
      --  An image texture (PFM keeps its values linear).
      Img.Set (0, 0, (0.25, 0.5, 0.75));
      Img.Set (1, 0, (0.75, 0.5, 0.25));
      Images.PFM.Write (Img, Pic);
      Load_String ("material m matte { color image { file "
                   & """scene_files_texture.pfm"" mapping spherical "
                   & "filter nearest srgb true } }" & ASCII.LF
                   & "texture again image { file "
                   & """scene_files_texture.pfm"" }",
                   "t.mdart", W,
                   Folder => Ada.Directories.Containing_Directory (Pic));
      Hit.Material := 1;
      Assert (At_Point (0.0, 0.0, 1.0).Color = (0.75, 0.5, 0.25),
              "spherical u = 0.5: the right texel");
      Assert (At_Point (-1.0, 0.0, 0.0).Color = (0.25, 0.5, 0.75),
              "spherical u = 0.25: the left texel");
      Assert (W.Texture_Files.Length = 1
              and then W.Textures (1).Pic.Texels = W.Textures (2).Pic.Texels,
              "a file named twice is decoded once");
      --  8-bit files are sRGB-decoded unless srgb false.
      Raster.Set_Sample (0, 0, 1, 128);
      Raster.Set_Sample (0, 0, 2, 0);
      Raster.Set_Sample (0, 0, 3, 255);
      Images.PNG.Write (Raster, Png);
      Load_String ("texture a image { file ""scene_files_texture.png"" }"
                   & ASCII.LF & "texture b image { file "
                   & """scene_files_texture.png"" srgb false }",
                   "t.mdart", W,
                   Folder => Ada.Directories.Containing_Directory (Png));
      Assert_Near (W.Textures (1).Pic.Texels (0).R,
                   0.215860500113899, 1.0E-9, "sRGB decoding of code 128");
      --  ((128 / 255 + 0.055) / 1.055) ** 2.4 (IEC 61966-2-1).
      Assert_Near (W.Textures (1).Pic.Texels (0).B, 1.0, 1.0E-12,
                   "sRGB decoding of code 255");
      Assert_Near (W.Textures (2).Pic.Texels (0).R, 128.0 / 255.0, 1.0E-9,
                   "srgb false: code / 255");
      Assert (W.Texture_Files.Length = 2, "two decodings of one file");
      --  A normal map is an image texture of the stored codes.
      Load_String ("material m matte { normal_map "
                   & """scene_files_texture.png"" }", "t.mdart", W,
                   Folder => Ada.Directories.Containing_Directory (Png));
      Assert (W.Materials (1).Normal_Map = 1 and then W.Warnings.Is_Empty,
              "normal map, no warning");
      Assert_Near (W.Textures (1).Pic.Texels (0).R, 128.0 / 255.0, 1.0E-9,
                   "a normal map is not sRGB-decoded");
      --  Bump maps: the material names its height texture.
      W := Load ("texture b noise { }" & ASCII.LF
                 & "material m matte { bump b bump_scale 0.5 }");
      Assert (W.Materials (1).Bump = 1
              and then W.Materials (1).Bump_Scale = 0.5
              and then W.Warnings.Is_Empty, "bump texture and scale");
      Expect_Error ("material m matte { color image { file ""none.png"" } }",
                    "t.mdart:1:39: error: texture file 'none.png' not found");
      Expect_Error ("material m matte { color checker { evn 1 } }",
                    "t.mdart:1:36: error: unknown parameter 'evn' for a "
                    & "checker texture (did you mean 'even'?)");
      Expect_Error ("texture t checker { } texture t checker { }",
                    "t.mdart:1:31: error: redefinition of 't': it is already"
                    & " defined at line 1");
      Expect_Error ("texture t chekcer { }",
                    "t.mdart:1:11: error: expected a texture kind after "
                    & "'texture t', got 'chekcer' (did you mean 'checker'?)");
      Expect_Error ("texture t noise { octaves 0 }",
                    "t.mdart:1:27: error: 'octaves' must be a whole number "
                    & "from 1 to 16, not 0");
      Expect_Error ("texture t image { }",
                    "t.mdart:1:11: error: the image texture needs a 'file'");
   end Test_Textures;

   --------------------------------------
   -- Lights, environment, settings    --
   --------------------------------------

   procedure Test_Lights (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      use Lights;
      W : constant World := Load
        ("light point { position (1, 2, 3) color (1, 0.5, 0) intensity 20 "
         & "falloff none }" & ASCII.LF
         & "light directional { direction (0, 0, -2) color 0.5 "
         & "intensity 3 }" & ASCII.LF
         & "light spot { position (0, 4, 0) target (0, 0, 1) angle 40 "
         & "falloff_angle 30 color 1 intensity 7 falloff quadratic }"
         & ASCII.LF
         & "light ambient { color (0.2, 0.2, 0.2) intensity 0.5 "
         & "occlusion true samples 32 distance 2 }" & ASCII.LF
         & "light point { } light directional { } light spot { angle 20 }"
         & " light ambient { distance inf }");
      L : Light;
   begin
      Assert (W.Lights.Length = 8, "eight lights");
      L := W.Lights (1);
      Assert (L.Kind = Point and then L.Position = P3 (1.0, 2.0, 3.0)
              and then L.Color = (1.0, 0.5, 0.0) and then L.Intensity = 20.0
              and then L.Falloff = None, "point light");
      L := W.Lights (2);
      Assert (L.Kind = Directional and then L.Intensity = 3.0
              and then L.Color = (0.5, 0.5, 0.5), "directional light");
      Assert_Near (L.Direction, V3 (0.0, 0.0, -1.0), Tight,
                   "direction normalized");
      L := W.Lights (3);
      Assert (L.Kind = Spot and then L.Position = P3 (0.0, 4.0, 0.0)
              and then L.Target = P3 (0.0, 0.0, 1.0) and then L.Angle = 40.0
              and then L.Falloff_Angle = 30.0 and then L.Intensity = 7.0
              and then L.Falloff = Quadratic, "spot light");
      L := W.Lights (4);
      Assert (L.Kind = Ambient and then L.Color = (0.2, 0.2, 0.2)
              and then L.Intensity = 0.5 and then L.Occlusion
              and then L.Samples = 32 and then L.Reach = 2.0,
              "ambient light");
      --  Defaults (scene-format section 7).
      L := W.Lights (5);
      Assert (L.Position = P3 (0.0, 5.0, 5.0) and then L.Intensity = 10.0
              and then L.Color = (1.0, 1.0, 1.0)
              and then L.Falloff = Quadratic, "point defaults");
      L := W.Lights (6);
      Assert (L.Direction = V3 (0.0, -1.0, 0.0) and then L.Intensity = 1.0,
              "directional defaults");
      L := W.Lights (7);
      Assert (L.Target = P3 (0.0, 0.0, 0.0) and then L.Angle = 20.0
              and then L.Falloff_Angle = 20.0 and then L.Intensity = 10.0,
              "spot defaults, the falloff angle within the angle");
      L := W.Lights (8);
      Assert (L.Intensity = 0.1 and then not L.Occlusion
              and then L.Samples = 16 and then L.Reach = LARGE_FLOAT'Last,
              "ambient defaults");
      Assert_Near (Ambient_Light (W).R, 0.2 * 0.5 + 0.1, Tight,
                   "ambient radiance");
      Expect_Error ("light lamp { }",
                    "t.mdart:1:7: error: unknown light kind 'lamp'; expected"
                    & " one of point, directional, spot, ambient");
      Expect_Error ("light spto { }",
                    "t.mdart:1:7: error: unknown light kind 'spto' (did you "
                    & "mean 'spot'?); expected one of point, directional, "
                    & "spot, ambient");
      Expect_Error ("light point { target (1, 1, 1) }",
                    "t.mdart:1:15: error: unknown parameter 'target' for a "
                    & "point light");
      Expect_Error ("light point { intensity -2 }",
                    "t.mdart:1:25: error: 'intensity' must not be negative, "
                    & "not -2");
      Expect_Error ("light point { falloff linear }",
                    "t.mdart:1:23: error: unknown falloff 'linear'; expected "
                    & "one of quadratic, none");
      Expect_Error ("light spot { angle 20 falloff_angle 25 }",
                    "t.mdart:1:37: error: 'falloff_angle' (25) must not "
                    & "exceed 'angle' (20)");
      Expect_Error ("light spot { position 0 }",
                    "t.mdart:1:23: error: the spot light's 'position' and "
                    & "'target' are the same point");
      Expect_Error ("light directional { direction 0 }",
                    "t.mdart:1:31: error: 'direction' must not be the zero "
                    & "vector");
      Expect_Error ("light ambient { samples 0 }",
                    "t.mdart:1:25: error: 'samples' must be a whole number "
                    & "from 1 to 65536, not 0");
   end Test_Lights;

   procedure Test_Environment (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W   : World;
      Pic : constant String := Scratch ("scene_files_sky.pfm");
   begin
      W := Load ("environment { color (0.1, 0.2, 0.3) intensity 2 "
                 & "rotate y 45 }");
      Assert (W.Environment.Present
              and then W.Environment.Color = (0.1, 0.2, 0.3)
              and then W.Environment.Intensity = 2.0
              and then W.Environment.Rotate_Y = 45.0, "environment");
      Assert (not Load ("").Environment.Present, "no environment");
      Images.PFM.Write (Images.Create (2, 1, (1.0, 1.0, 1.0)), Pic);
      Load_String ("environment { image ""scene_files_sky.pfm"" }", "e.mdart",
                   W, Folder => Ada.Directories.Containing_Directory (Pic));
      Assert (To_String (W.Environment.Image) = Pic, "image path resolved");
      Assert (W.Environment.Picture.Width = 2
              and then W.Environment.Picture.Height = 1
              and then W.Environment.Picture.Get (1, 0) = (1.0, 1.0, 1.0),
              "the environment image is decoded when the scene loads");
      Assert (W.Warnings.Is_Empty, "environment images are rendered: "
              & Warnings_Of (W));
      --  A malformed picture is an error at its name, with the decoder's
      --  own message.
      Write_File (Scratch ("scene_files_bad_sky.hdr"), "not a picture");
      declare
         W2 : World;
      begin
         Load_String ("environment { image ""scene_files_bad_sky.hdr"" }",
                      "e.mdart", W2,
                      Folder => Ada.Directories.Containing_Directory (Pic));
         Assert (False, "no error for a malformed environment image");
      exception
         when E : Scene_Error =>
            declare
               Message : constant String :=
                 Ada.Exceptions.Exception_Message (E);
               Prefix  : constant String := "e.mdart:1:21: error: "
                 & Scratch ("scene_files_bad_sky.hdr") & ":";
            begin
               Assert (Message'Length > Prefix'Length
                       and then Message (Message'First
                                         .. Message'First + Prefix'Length - 1)
                                = Prefix,
                       "bad environment image: " & Message);
            end;
      end;
      Expect_Error ("environment { } environment { }",
                    "t.mdart:1:17: error: the scene has an environment "
                    & "already (at line 1)");
      Expect_Error ("environment { color 1 image ""x.hdr"" }",
                    "t.mdart:1:23: error: the environment has either a "
                    & "'color' or an 'image', not both");
      Expect_Error ("environment { rotate x 10 }",
                    "t.mdart:1:22: error: the environment turns only about "
                    & "the y axis: write rotate y DEGREES");
      Expect_Error ("environment { image ""sky.hdr"" }",
                    "t.mdart:1:21: error: environment image 'sky.hdr' not "
                    & "found");
   end Test_Environment;

   procedure Test_Settings (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      use type Random.Unsigned_64;
      W : World;
      S : Settings_Record;
   begin
      W := Load ("settings {" & ASCII.LF
                 & "  resolution 640 480  samples 4  sampler jittered"
                 & ASCII.LF
                 & "  filter gaussian 1.5  integrator radiosity  max_depth 3"
                 & ASCII.LF
                 & "  russian_roulette 0  background (0.1, 0.2, 0.3)"
                 & ASCII.LF
                 & "  tone_map reinhard  exposure -1.5  output ""x.pfm"""
                 & "  seed 7"
                 & ASCII.LF
                 & "  radiosity { patch_size 0.5 iterations 10 tolerance 1e-4"
                 & " final_gather false form_factor hemicube"
                 & " solver gauss_seidel subdivide 2 gather 8 }"
                 & ASCII.LF & "}");
      S := W.Settings;
      Assert (S.Width = 640 and then S.Height = 480, "resolution");
      Assert (S.Samples = 4, "samples");
      Assert (S.Sampler = Jittered, "sampler");
      Assert (S.Filter = Gaussian and then S.Filter_Radius = 1.5, "filter");
      Assert (S.Integrator = Radiosity, "integrator");
      Assert (S.Max_Depth = 3 and then S.Russian_Roulette = 0, "depths");
      Assert (S.Background = (0.1, 0.2, 0.3), "background");
      Assert (S.Tone = Reinhard and then S.Exposure = -1.5, "tone");
      Assert (To_String (S.Output) = "x.pfm", "output");
      Assert (S.Seed = 7, "seed");
      Assert (S.Patch_Size = 0.5 and then S.Iterations = 10
              and then S.Tolerance = 1.0E-4 and then not S.Final_Gather,
              "radiosity");
      --  Samplers and filters are rendered as written: no warning.
      Assert (Ada.Strings.Fixed.Index (Warnings_Of (W), "sampler") = 0
              and then Ada.Strings.Fixed.Index (Warnings_Of (W), "filter")
                       = 0,
              "samplers and filters warn: " & Warnings_Of (W));
      Assert (S.Form_Factor = Hemicube and then S.Solver = Gauss_Seidel
              and then S.Subdivide = 2 and then S.Gather_Rays = 8,
              "radiosity methods");
      Assert (Ada.Strings.Fixed.Index (Warnings_Of (W), "radiosity") = 0,
              "the radiosity integrator is implemented: " & Warnings_Of (W));
      --  The defaults (section 9) and every choice of each keyword.
      S := Load ("").Settings;
      Assert (S.Width = 800 and then S.Height = 600 and then S.Samples = 16
              and then S.Sampler = Multi_Jittered
              and then S.Filter = Box_Filter and then S.Filter_Radius = 0.5
              and then S.Max_Depth = 8 and then S.Russian_Roulette = 3
              and then S.Background = Black and then S.Tone = ACES
              and then S.Exposure = 0.0
              and then To_String (S.Output) = "render.png"
              and then S.Seed = 1 and then S.Patch_Size = 0.25
              and then S.Iterations = 64 and then S.Tolerance = 1.0E-3
              and then S.Final_Gather, "defaults");
      W := Load ("settings { filter box 0.5 sampler multijittered "
                 & "integrator raycast tone_map clamp }");
      Assert (W.Warnings.Is_Empty, "the defaults give no warnings: "
              & Warnings_Of (W));
      Assert (W.Settings.Tone = Colors.Clamp_Tone, "clamp");
      Assert (Load ("settings { filter mitchell }").Settings.Filter
              = Mitchell, "filter without a radius");
      Assert (Load ("settings { sampler sobol }").Settings.Sampler = Sobol,
              "sobol");
      Assert (Load ("settings { integrator ao }").Settings.Integrator
              = Ambient_Occlusion, "ao");
      --  The output is relative to the scene's folder.
      Load_String ("settings { output ""out/x.png"" }", "t.mdart", W,
                   Folder => "scenes");
      Assert (To_String (W.Settings.Output) = "scenes/out/x.png",
              "output relative to the scene");
      Expect_Error ("settings { samples 0 }",
                    "t.mdart:1:20: error: 'samples' must be a whole number "
                    & "from 1 to 1000000, not 0");
      Expect_Error ("settings { resolution 800 }",
                    "t.mdart:1:27: error: expected a number or vector, got "
                    & "'}'");
      Expect_Error ("settings { resolution 800.5 600 }",
                    "t.mdart:1:23: error: 'resolution' must be a whole "
                    & "number from 1 to 65536, not 800.5");
      Expect_Error ("settings { sampler jitterd }",
                    "t.mdart:1:20: error: unknown sampler 'jitterd' (did you"
                    & " mean 'jittered'?); expected one of random, regular, "
                    & "jittered, nrooks, multijittered, hammersley, sobol");
      Expect_Error ("settings { smaples 4 }",
                    "t.mdart:1:12: error: unknown parameter 'smaples' for the"
                    & " settings (did you mean 'samples'?)");
      Expect_Error ("settings { output ""x.tga"" }",
                    "t.mdart:1:19: error: unknown output format of 'x.tga' "
                    & "(use .png, .ppm, .pfm, .hdr or .exr)");
      Expect_Error ("settings { output x }",
                    "t.mdart:1:19: error: expected a file name in quotes for"
                    & " 'output', got 'x'");
      Expect_Error ("settings { samples 4 samples 8 }",
                    "t.mdart:1:22: error: 'samples' is given twice (first at"
                    & " line 1)");
      Expect_Error ("settings { }" & ASCII.LF & "settings { }",
                    "t.mdart:2:1: error: the scene has settings already (at "
                    & "line 1)");
      Expect_Error ("settings { radiosity { patches 3 } }",
                    "t.mdart:1:24: error: unknown parameter 'patches' for "
                    & "radiosity (did you mean 'gather'?)");
      Expect_Error ("settings { samples 4",
                    "t.mdart:1:21: error: missing '}': the settings at line "
                    & "1 is not closed");
   end Test_Settings;

   procedure Test_Acceleration (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : World;
   begin
      --  The default (section 11) is the bounding volume hierarchy.
      Assert (Load ("").Settings.Acceleration = BVH, "default, no settings");
      Assert (Load ("settings { samples 2 }").Settings.Acceleration = BVH,
              "default, settings without the key");
      Assert (Load ("settings { acceleration grid }").Settings.Acceleration
              = Grid, "grid");
      Assert (Load ("settings { acceleration none }").Settings.Acceleration
              = None, "none");
      --  Among other keys, which keep their values; no warning (the
      --  structures are the renderer's, not a feature read and ignored).
      W := Load ("settings { samples 2 acceleration bvh seed 3 }");
      Assert (W.Settings.Acceleration = BVH and then W.Settings.Samples = 2,
              "bvh among other keys");
      Assert (W.Warnings.Is_Empty, "no warnings: " & Warnings_Of (W));
      W := Load ("settings { acceleration none  samples 5 }");
      Assert (W.Settings.Acceleration = None and then W.Settings.Samples = 5,
              "none before another key");
      --  Errors; columns counted by hand: "settings { " is 11 characters,
      --  so the key starts at 12 and its value at 12 + 13 = 25.
      Expect_Error ("settings { acceleration octree }",
                    "t.mdart:1:25: error: unknown acceleration 'octree'; "
                    & "expected one of bvh, grid, none");
      Expect_Error ("settings { acceleration gird }",
                    "t.mdart:1:25: error: unknown acceleration 'gird' (did "
                    & "you mean 'grid'?); expected one of bvh, grid, none");
      Expect_Error ("settings { acceleration bhv }",
                    "t.mdart:1:25: error: unknown acceleration 'bhv' (did "
                    & "you mean 'bvh'?); expected one of bvh, grid, none");
      Expect_Error ("settings { acceleration 3 }",
                    "t.mdart:1:25: error: expected acceleration (one of bvh,"
                    & " grid, none), got the number 3");
      Expect_Error ("settings { acceleration }",
                    "t.mdart:1:25: error: expected acceleration (one of bvh,"
                    & " grid, none), got '}'");
      --  "grid " ends at 29: the second key is at 30.
      Expect_Error ("settings { acceleration grid acceleration none }",
                    "t.mdart:1:30: error: 'acceleration' is given twice "
                    & "(first at line 1)");
      Expect_Error ("settings { acceleraton bvh }",
                    "t.mdart:1:12: error: unknown parameter 'acceleraton' "
                    & "for the settings (did you mean 'acceleration'?)");
   end Test_Acceleration;

   procedure Test_Camera (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : World;
   begin
      W := Load ("camera perspective { position (0, 1, 5) look_at (0, 1, 0) "
                 & "up (0, 1, 0) fov 30 aperture 0.1 focus_distance 4 }");
      Assert (W.Camera.Position = P3 (0.0, 1.0, 5.0)
              and then W.Camera.Look_At = P3 (0.0, 1.0, 0.0)
              and then W.Camera.Up = V3 (0.0, 1.0, 0.0)
              and then W.Camera.Fov = 30.0 and then W.Camera.Aperture = 0.1
              and then W.Camera.Focus_Distance = 4.0, "perspective");
      --  direction V: looking at position + V.
      W := Load ("camera perspective { position (1, 2, 3) "
                 & "direction (0, 0, -2) }");
      Assert (W.Camera.Look_At = P3 (1.0, 2.0, 1.0), "direction");
      --  Defaults: at (0, 0, 5) looking at the origin, fov 40.
      W := Load ("");
      Assert (W.Camera.Position = P3 (0.0, 0.0, 5.0)
              and then W.Camera.Look_At = P3 (0.0, 0.0, 0.0)
              and then W.Camera.Fov = 40.0
              and then W.Camera.Aperture = 0.0, "default camera");
      Assert (W.Camera.Kind = M_Dart.Cameras.Perspective, "perspective");
      --  The other kinds, without warnings.
      W := Load ("camera orthographic { position (0, 0, 9) width 4 }");
      Assert (W.Camera.Position = P3 (0.0, 0.0, 9.0)
              and then W.Camera.Kind = M_Dart.Cameras.Orthographic
              and then W.Camera.Width = 4.0, "orthographic");
      Assert (W.Warnings.Is_Empty, "orthographic warns: " & Warnings_Of (W));
      W := Load ("camera fisheye { fov 270 }");
      Assert (W.Camera.Kind = M_Dart.Cameras.Fisheye
              and then W.Camera.Fov = 270.0, "fisheye");
      Assert (Load ("camera fisheye { }").Camera.Fov = 180.0,
              "a fisheye's fov is 180 by default");
      Assert (Load ("camera orthographic { }").Camera.Width = 0.0,
              "an orthographic camera's width is computed by default");
      W := Load ("camera spherical { look_at (1, 0, 5) }");
      Assert (W.Camera.Kind = M_Dart.Cameras.Spherical
              and then W.Warnings.Is_Empty, "spherical");
      Expect_Error ("camera spherical { fov 90 }",
                    "t.mdart:1:20: error: unknown parameter 'fov' for a "
                    & "spherical camera");
      Expect_Error ("camera perspective { look_at (0, 0, 0) "
                    & "direction (0, 0, 1) }",
                    "t.mdart:1:40: error: the camera takes either 'look_at' "
                    & "or 'direction', not both");
      Expect_Error ("camera perspective { fov 180 }",
                    "t.mdart:1:26: error: 'fov' must be between 0 and 180 "
                    & "degrees (exclusive), not 180");
      Expect_Error ("camera perspective { fov 0 }",
                    "t.mdart:1:26: error: 'fov' must be between 0 and 180 "
                    & "degrees (exclusive), not 0");
      Expect_Error ("camera fisheye { fov 361 }",
                    "t.mdart:1:22: error: 'fov' must be between 0 and 360 "
                    & "degrees, not 361");
      Expect_Error ("camera perspective { up (0, 0, 1) }",
                    "t.mdart:1:25: error: the camera's 'up' is parallel to "
                    & "its viewing direction");
      Expect_Error ("camera perspective { position 0 }",
                    "t.mdart:1:31: error: the camera's 'position' and "
                    & "'look_at' are the same point");
      Expect_Error ("camera perspective { width 3 }",
                    "t.mdart:1:22: error: unknown parameter 'width' for a "
                    & "perspective camera");
      Expect_Error ("camera perspective { } camera perspective { }",
                    "t.mdart:1:24: error: the scene has a camera already (at"
                    & " line 1)");
      Expect_Error ("camera pinhole { }",
                    "t.mdart:1:8: error: unknown camera kind 'pinhole'; "
                    & "expected one of perspective, orthographic, fisheye, "
                    & "spherical");
      Expect_Error ("camera perspective { aperture -1 }",
                    "t.mdart:1:31: error: 'aperture' must not be negative, "
                    & "not -1");
   end Test_Camera;

   -----------------------------
   -- Errors of the objects   --
   -----------------------------

   procedure Test_Object_Errors (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Expect_Error ("sphere { raduis 1 }",
                    "t.mdart:1:10: error: unknown parameter 'raduis' for a "
                    & "sphere (did you mean 'radius'?)");
      Expect_Error ("sphere { colour 1 }",
                    "t.mdart:1:10: error: unknown parameter 'colour' for a "
                    & "sphere");
      Expect_Error ("sphere {" & ASCII.LF & "   radius -1 }",
                    "t.mdart:2:11: error: 'radius' must be positive, not -1");
      Expect_Error ("sphere { radius 0 }",
                    "t.mdart:1:17: error: 'radius' must be positive, not 0");
      Expect_Error ("sphere { radius (1, 2, 3) }",
                    "t.mdart:1:17: error: expected a number for 'radius', "
                    & "got the vector (1, 2, 3)");
      Expect_Error ("sphere { radius 1 radius 2 }",
                    "t.mdart:1:19: error: 'radius' is given twice (first at "
                    & "line 1)");
      Expect_Error ("spher { }",
                    "t.mdart:1:1: error: unknown object kind 'spher' (did "
                    & "you mean 'sphere'?)");
      Expect_Error ("sphere" & ASCII.LF & "{ center (1, 2 }",
                    "t.mdart:2:16: error: expected ')' to close the '(' at "
                    & "line 2 column 10, got '}'");
      Expect_Error ("sphere { radius 1",
                    "t.mdart:1:18: error: missing '}': the sphere at line 1 "
                    & "is not closed");
      Expect_Error ("sphere radius 1",
                    "t.mdart:1:8: error: expected '{' after 'sphere', got "
                    & "'radius'");
      Expect_Error ("sphere { 1 }",
                    "t.mdart:1:10: error: expected a parameter of the sphere "
                    & "or '}', got the number 1");
      Expect_Error ("box { min 1 max 0 }",
                    "t.mdart:1:17: error: the box's 'min' (1, 1, 1) must be "
                    & "below its 'max' (0, 0, 0) in every coordinate");
      Expect_Error ("box { max (1, 1, -1) }",
                    "t.mdart:1:11: error: the box's 'min' (-1, -1, -1) must "
                    & "be below its 'max' (1, 1, -1) in every coordinate");
      Expect_Error ("cylinder { base (0, 1, 0) }",
                    "t.mdart:1:17: error: the cylinder's 'base' and 'top' "
                    & "are the same point (0, 1, 0)");
      Expect_Error ("cylinder { radius -0.5 }",
                    "t.mdart:1:19: error: 'radius' must be positive, not "
                    & "-0.5");
      Expect_Error ("cylinder { open 1 }",
                    "t.mdart:1:17: error: expected true or false for 'open', "
                    & "got the number 1");
      Expect_Error ("cone { top_radius -1 }",
                    "t.mdart:1:19: error: 'top_radius' must not be negative, "
                    & "not -1");
      Expect_Error ("cone { base_radius 0 }",
                    "t.mdart:1:20: error: 'base_radius' must be positive, "
                    & "not 0");
      Expect_Error ("torus { minor 0 }",
                    "t.mdart:1:15: error: 'minor' must be positive, not 0");
      Expect_Error ("plane { normal (0, 0, 0) }",
                    "t.mdart:1:16: error: 'normal' must not be the zero "
                    & "vector");
      Expect_Error ("disk { radius 1 hole 1 }",
                    "t.mdart:1:22: error: the disk's 'hole' (1) must be "
                    & "smaller than its 'radius' (1)");
      Expect_Error ("rectangle { edge1 (1, 0, 0) edge2 (2, 0, 0) }",
                    "t.mdart:1:35: error: the rectangle's 'edge1' and "
                    & "'edge2' are parallel (or zero): it has no area");
      Expect_Error ("triangle { vertices [(0, 0, 0), (1, 1, 1), (2, 2, 2)] }",
                    "t.mdart:1:12: error: the triangle is degenerate: its "
                    & "vertices are on one line");
      Expect_Error ("triangle { vertices [(0, 0, 0), (1, 1, 1)] }",
                    "t.mdart:1:12: error: a triangle has three 'vertices', "
                    & "not 2");
      Expect_Error ("triangle { }",
                    "t.mdart:1:1: error: the triangle needs its 'vertices "
                    & "[p1, p2, p3]'");
      Expect_Error ("triangle { vertices [(0, 0, 0) (1, 0, 0)] }",
                    "t.mdart:1:12: error: a triangle has three 'vertices', "
                    & "not 2");
      --  (List items may be separated by white space alone.)
      Expect_Error ("triangle { vertices [(0, 0, 0) { (1, 0, 0)] }",
                    "t.mdart:1:32: error: expected ',' or ']' in the list of"
                    & " 'vertices', got '{'");
      Expect_Error ("sphere { matrix [1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 -1] }",
                    "t.mdart:1:17: error: 'matrix' needs 16 numbers (4 rows"
                    & " of 4), not 15 (without commas, '0 -1' is one number,"
                    & " 0 - 1: separate the numbers with commas)");
      Expect_Error ("mesh { }",
                    "t.mdart:1:1: error: the mesh needs a 'file' or inline "
                    & "'points' and 'faces'");
      Expect_Error ("mesh { points [(0, 0, 0)] }",
                    "t.mdart:1:1: error: the mesh needs 'faces' as well as "
                    & "'points'");
      Expect_Error ("mesh { points [0, 1, (0, 1, 0)] faces [(0, 1, 3)] }",
                    "t.mdart:1:40: error: the vertex number 3 is out of "
                    & "range: the mesh has 3 points (numbered from 0)");
      Expect_Error ("mesh { points [0, 1, 2] faces [(0, 1, 2)] }",
                    "t.mdart:1:1: error: every triangle of the mesh is "
                    & "degenerate (no area)");
      Expect_Error ("mesh { points [0, (1, 0, 0), (0, 1, 0)] "
                    & "faces [(0, 1.5, 2)] }",
                    "t.mdart:1:48: error: a face's vertex numbers are whole "
                    & "numbers counted from 0; got (0, 1.5, 2)");
      Expect_Error ("mesh { points [0, (1, 0, 0), (0, 1, 0)] faces [(0, 1)] }",
                    "t.mdart:1:48: error: a face is (i, j, k): three vertex "
                    & "numbers, counted from 0; got (0, 1)");
      Expect_Error ("mesh { points [0, (1, 0, 0), (0, 1, 0)] "
                    & "normals [(0, 0, 1)] faces [(0, 1, 2)] }",
                    "t.mdart:1:41: error: 'normals' has 1 entries but "
                    & "'points' has 3: give one normal per point");
      Expect_Error ("mesh { file ""x.obj"" points [0] }",
                    "t.mdart:1:21: error: a mesh takes either a 'file' or "
                    & "inline 'points' and 'faces', not both");
      --  Common parameters.
      Expect_Error ("sphere { scale (1, 0, 1) }",
                    "t.mdart:1:16: error: 'scale' must not have a zero "
                    & "component (got (1, 0, 1))");
      Expect_Error ("sphere { scale 0 }",
                    "t.mdart:1:16: error: 'scale' must not have a zero "
                    & "component (got (0, 0, 0))");
      Expect_Error ("sphere { matrix [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0, 0,"
                    & "  0, 0, 0, 1] }",
                    "t.mdart:1:17: error: singular matrix: it has no "
                    & "inverse");
      Expect_Error ("sphere { matrix [1, 0, 0, 0] }",
                    "t.mdart:1:17: error: 'matrix' needs 16 numbers (4 rows "
                    & "of 4), not 4");
      Expect_Error ("sphere { rotate w 30 }",
                    "t.mdart:1:17: error: expected x, y, z, axis or (ax, ay,"
                    & " az) after 'rotate', got 'w'");
      Expect_Error ("sphere { rotate 30 }",
                    "t.mdart:1:17: error: expected x, y, z, axis or a vector"
                    & " of three angles after 'rotate', got 30");
      Expect_Error ("sphere { rotate axis (0, 0, 0) 30 }",
                    "t.mdart:1:22: error: 'rotate axis' must not be the zero"
                    & " vector");
      Expect_Error ("sphere { skew xx 1 }",
                    "t.mdart:1:15: error: unknown skew 'xx' (did you mean "
                    & "'xy'?); expected one of xy, xz, yx, yz, zx, zy");
      Expect_Error ("sphere { shadows maybe }",
                    "t.mdart:1:18: error: expected true or false for "
                    & "'shadows', got 'maybe'");
      Expect_Error ("sphere { shadows ture }",
                    "t.mdart:1:18: error: expected true or false for "
                    & "'shadows', got 'ture' (did you mean 'true'?)");
      --  Statements.
      Expect_Error ("sphere { } }",
                    "t.mdart:1:12: error: unexpected '}': no block is open");
      Expect_Error ("42",
                    "t.mdart:1:1: error: expected a statement or an object, "
                    & "got the number 42");
      Expect_Error ("lihgt point { }",
                    "t.mdart:1:1: error: unknown statement 'lihgt' (did you "
                    & "mean 'light'?)");
      Expect_Error ("  Sphere { }",
                    "t.mdart:1:3: error: unknown object kind 'Sphere' (did "
                    & "you mean 'sphere'?)");
   end Test_Object_Errors;

   procedure Test_Lexical (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Expect_Error ("sphere {" & ASCII.NUL & "}",
                    "t.mdart:1:9: error: not a text file (a NUL byte)");
      Expect_Error ("// comment" & ASCII.LF & "  @",
                    "t.mdart:2:3: error: unexpected character '@'");
      Expect_Error ("sphere { radius 1. }",
                    "t.mdart:1:17: error: malformed number '1.': a number "
                    & "never ends in '.'");
      Expect_Error ("sphere { radius 12abc }",
                    "t.mdart:1:17: error: malformed number '12abc'");
      Expect_Error ("sphere { radius 1e }",
                    "t.mdart:1:17: error: malformed number: an exponent needs"
                    & " digits");
      Expect_Error ("sphere { } /* unclosed" & ASCII.LF & "comment",
                    "t.mdart:1:12: error: unterminated comment: '/*' without"
                    & " '*/'");
      Expect_Error ("mesh { file ""abc" & ASCII.LF & """ }",
                    "t.mdart:1:13: error: unterminated string: a string ends"
                    & " on its line");
      Expect_Error ("sphere { radius . }",
                    "t.mdart:1:17: error: unexpected '.' (a number never ends"
                    & " in '.'; a range is written '..')");
      Expect_Error ("sphere { } " & Character'Val (200),
                    "t.mdart:1:12: error: unexpected character (byte 200)");
      Expect_Error ("include sphere",
                    "t.mdart:1:9: error: include needs a file name in quotes:"
                    & " include ""file.mdart""");
      Expect_Error ("include ""nothere.mdart""",
                    "t.mdart:1:9: error: include file 'nothere.mdart' not "
                    & "found");
      --  Comments, carriage returns and tabs are white space; columns count
      --  bytes.
      Expect_Error ("/* a" & ASCII.LF & " b */ sphere {" & ASCII.CR & ASCII.LF
                    & ASCII.HT & "radius -1 }",
                    "t.mdart:3:9: error: 'radius' must be positive, not -1");
      Assert (Objects_In (Load ("sphere{radius .5}sphere{center(1,0,0)}"))
              = 2, "no spaces needed");
   end Test_Lexical;

   procedure Test_Load (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path : constant String := Scratch ("scene_files_load.mdart");
      W    : World;
   begin
      Write_File (Path, "sphere { radius 2 }" & ASCII.LF);
      Load (Path, W);
      Assert (Objects_In (W) = 1, "loaded from a file");
      begin
         Load (Scratch ("scene_files_missing.mdart"), W);
         Assert (False, "no error for a missing scene");
      exception
         when E : Scene_Error =>
            Assert (Ada.Exceptions.Exception_Message (E)
                    = Scratch ("scene_files_missing.mdart")
                      & ": error: not found",
                    Ada.Exceptions.Exception_Message (E));
      end;
   end Test_Load;

   --------------
   -- Examples --
   --------------

   procedure Test_Examples (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  The complete example of the language's design: the Cornell box.
      Cornell : constant String :=
        "// The classic Cornell box (dimensions in metres)." & ASCII.LF
        & "settings { resolution 512 512  samples 64  integrator path  "
        & "max_depth 8 }" & ASCII.LF
        & "camera perspective { position (0, 1, 3.9)  look_at (0, 1, 0)  "
        & "fov 39.3 }" & ASCII.LF
        & "material white matte { color (0.73, 0.73, 0.73) }" & ASCII.LF
        & "material red   matte { color (0.65, 0.05, 0.05) }" & ASCII.LF
        & "material green matte { color (0.12, 0.45, 0.15) }" & ASCII.LF
        & "material lamp  emissive { color (17, 12, 4) }" & ASCII.LF
        & "rectangle { corner (-1, 0, -1)  edge1 (0, 0, 2)  edge2 (2, 0, 0)"
        & "  material white }  // floor" & ASCII.LF
        & "rectangle { corner (-1, 2, -1)  edge1 (2, 0, 0)  edge2 (0, 0, 2)"
        & "  material white }  // ceiling" & ASCII.LF
        & "rectangle { corner (-1, 0, -1)  edge1 (2, 0, 0)  edge2 (0, 2, 0)"
        & "  material white }  // back" & ASCII.LF
        & "rectangle { corner (-1, 0, -1)  edge1 (0, 2, 0)  edge2 (0, 0, 2)"
        & "  material red }    // left" & ASCII.LF
        & "rectangle { corner ( 1, 0, -1)  edge1 (0, 0, 2)  edge2 (0, 2, 0)"
        & "  material green }  // right" & ASCII.LF
        & "rectangle { corner (-0.25, 1.99, -0.25)  edge1 (0.5, 0, 0)  "
        & "edge2 (0, 0, 0.5)  material lamp }" & ASCII.LF
        & "box { min (-0.3, 0, -0.3)  max (0.3, 1.2, 0.3)  rotate y 20  "
        & "translate (-0.33, 0, -0.3)  material white }" & ASCII.LF
        & "box { min (-0.3, 0, -0.3)  max (0.3, 0.6, 0.3)  rotate y -17 "
        & "translate ( 0.33, 0,  0.3)  material white }" & ASCII.LF;
      W : constant World := Load (Cornell);
      Search : Ada.Directories.Search_Type;
      Item   : Ada.Directories.Directory_Entry_Type;
      Count  : Natural := 0;
   begin
      Assert (Objects_In (W) = 8, "eight objects");
      Assert (W.Materials.Length = 4, "four materials");
      Assert (W.Settings.Width = 512 and then W.Settings.Samples = 64,
              "settings");
      Assert (W.Camera.Fov = 39.3, "camera");
      --  The lamp: the ray straight up from the floor's centre meets it at
      --  y = 1.99 (material 4).
      declare
         Hit : Hit_Record;
      begin
         Assert (Cast (W, P3 (0.0, 0.5, 0.0), V3 (0.0, 1.0, 0.0), Hit),
                 "the lamp is hit");
         Assert_Near (Hit.Point, P3 (0.0, 1.99, 0.0), 1.0E-9, "lamp");
         Assert (Hit.Material = 4, "the lamp's material");
      end;
      Assert (W.Settings.Integrator = Path
              and then Natural (W.Warnings.Length) = 0,
              "the path tracer renders it, with no warning");
      --  Every scene of the repository's scenes/ folder loads.
      if Ada.Directories.Exists ("scenes") then
         Ada.Directories.Start_Search (Search, "scenes", "*.mdart");
         while Ada.Directories.More_Entries (Search) loop
            Ada.Directories.Get_Next_Entry (Search, Item);
            declare
               Path : constant String := Ada.Directories.Full_Name (Item);
               V    : World;
            begin
               Load (Path, V);
               Count := Count + 1;
            exception
               when E : Scene_Error =>
                  Assert (False, Ada.Exceptions.Exception_Message (E));
            end;
         end loop;
         Ada.Directories.End_Search (Search);
         Assert (Count > 0, "scenes/ holds scenes");
      end if;
   end Test_Examples;

   ----------
   -- Fuzz --
   ----------

   Fuzz_Scene : constant String :=
     "// A scene that uses most of the language." & ASCII.LF
     & "settings { resolution 64 48 samples 2 tone_map aces exposure 0.5 }"
     & ASCII.LF
     & "camera perspective { position (0, 1, 5) look_at (0, 0.5, 0) fov 45 }"
     & ASCII.LF
     & "let r = 0.5" & ASCII.LF
     & "let c = (1, 0.5, 0.25) * 0.8" & ASCII.LF
     & "texture tx checker { even c odd (0.1, 0.1, 0.1) size 0.5 }"
     & ASCII.LF
     & "material gold phong { color c specular 0.7 exponent 40 }" & ASCII.LF
     & "material floor matte { color tx }" & ASCII.LF
     & "/* a block comment */" & ASCII.LF
     & "plane { normal (0, 1, 0) distance -1 material floor }" & ASCII.LF
     & "for i in 0 .. 2 {" & ASCII.LF
     & "  sphere { center (i - 1, 0, 0) radius r * (1 + i / 4) "
     & "material gold }" & ASCII.LF
     & "}" & ASCII.LF
     & "define post cylinder { base (0, -1, 0) top (0, 1, 0) radius 0.1 }"
     & ASCII.LF
     & "instance { of post translate (2, 0, 0) rotate y 30 }" & ASCII.LF
     & "difference { box { min -0.5 max 0.5 } sphere { radius 0.6 } "
     & "translate (0, 0, -2) }" & ASCII.LF
     & "group { torus { major 1 minor 0.2 } disk { radius 0.5 hole 0.1 }"
     & " scale (1, 2, 1) }" & ASCII.LF
     & "mesh { points [(0, 0, 0), (1, 0, 0), (0, 1, 0)] faces [(0, 1, 2)] }"
     & ASCII.LF
     & "triangle { vertices [(0, 0, 1), (1, 0, 1), (0, 1, 1)] skew xy 0.5 }"
     & ASCII.LF
     & "light point { position (2, 4, 3) intensity 40 }" & ASCII.LF
     & "light ambient { intensity sqrt (0.01) }" & ASCII.LF
     & "environment { color (0.1, 0.1, 0.2) }" & ASCII.LF;

   procedure Test_Fuzz (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      use Ada.Calendar;
      Source  : Random_Source := Make (20_240_601);
      Started : constant Time := Clock;
      Loaded, Refused : Natural := 0;
      Cases   : constant := 3_000;

      function Pick (Low, High : Natural) return Natural is
         X : LARGE_FLOAT;
      begin
         Uniform (Source, LARGE_FLOAT (Low), LARGE_FLOAT (High) + 1.0, X);
         return Natural'Min (High, Natural (LARGE_FLOAT'Floor (X)));
      end Pick;

      function Mutate (Text : String) return String is
         S : Unbounded_String := To_Unbounded_String (Text);
      begin
         for Step in 1 .. Pick (1, 3) loop
            declare
               N : constant Natural := Length (S);
            begin
               exit when N = 0;
               case Pick (0, 4) is
                  when 0 =>
                     --  Truncate.
                     S := Head (S, Pick (0, N - 1));
                  when 1 =>
                     --  Flip a byte: any byte, or one of the characters
                     --  that matter to the language.
                     declare
                        Specials : constant String := "(){}[],.-+*/=""09e ";
                        C : constant Character :=
                          (if Pick (0, 1) = 0
                           then Character'Val (Pick (0, 255))
                           else Specials (Pick (Specials'First,
                                                Specials'Last)));
                     begin
                        Replace_Element (S, Pick (1, N), C);
                     end;
                  when 2 =>
                     --  Duplicate a span.
                     declare
                        First : constant Positive := Pick (1, N);
                        Last  : constant Positive :=
                          Natural'Min (N, First + Pick (0, 40));
                        At_I  : constant Positive := Pick (1, N);
                     begin
                        Insert (S, At_I, Slice (S, First, Last));
                     end;
                  when 3 =>
                     --  Insert a word of the language.
                     declare
                        Words : constant Name_Array :=
                          [To_Unbounded_String (" sphere { "),
                           To_Unbounded_String (" } "),
                           To_Unbounded_String (" ( "),
                           To_Unbounded_String (", "),
                           To_Unbounded_String (" - "),
                           To_Unbounded_String (" / 0 "),
                           To_Unbounded_String (" 1e308 * 10 "),
                           To_Unbounded_String (" material gold "),
                           To_Unbounded_String (" union { "),
                           To_Unbounded_String (" for k in 0 .. 3 { "),
                           To_Unbounded_String (" let z = 2 "),
                           To_Unbounded_String (" include ""f.mdart"" "),
                           To_Unbounded_String (" instance { of post } "),
                           To_Unbounded_String (" checker { } "),
                           To_Unbounded_String (" rotate axis (0, 0, 0) 1 "),
                           To_Unbounded_String (" scale 0 "),
                           To_Unbounded_String (" [ "),
                           To_Unbounded_String (" ] "),
                           To_Unbounded_String (" true "),
                           To_Unbounded_String (" sqrt (-1) ")];
                     begin
                        Insert (S, Pick (1, N),
                                To_String (Words (Pick (1, Words'Last))));
                     end;
                  when others =>
                     --  Delete a span.
                     declare
                        First : constant Positive := Pick (1, N);
                        Last  : constant Positive :=
                          Natural'Min (N, First + Pick (0, 40));
                     begin
                        Delete (S, First, Last);
                     end;
               end case;
            end;
         end loop;
         return To_String (S);
      end Mutate;

   begin
      --  The scene itself is valid.
      Assert (Objects_In (Load (Fuzz_Scene)) = 11, "the fuzz scene loads");
      for I in 1 .. Cases loop
         declare
            Text : constant String := Mutate (Fuzz_Scene);
            W    : World;
         begin
            Load_String (Text, "f.mdart", W);
            Loaded := Loaded + 1;
         exception
            when E : Scene_Error =>
               Refused := Refused + 1;
               declare
                  Message : constant String :=
                    Ada.Exceptions.Exception_Message (E);
               begin
                  Assert (Message'Length > 8
                          and then Message (Message'First
                                            .. Message'First + 7)
                                   = "f.mdart:"
                          and then Ada.Strings.Fixed.Index
                                     (Message, ": error: ") > 0
                          and then Ada.Strings.Fixed.Index
                                     (Message, "internal error") = 0,
                          "case" & I'Image & ": a malformed message: "
                          & Message & ASCII.LF & "for:" & ASCII.LF & Text);
               end;
            when E : others =>
               Assert (False, "case" & I'Image & ": "
                       & Ada.Exceptions.Exception_Information (E)
                       & ASCII.LF & "for:" & ASCII.LF & Text);
         end;
      end loop;
      Assert (Loaded > 0 and then Refused > 0,
              "some mutations load, others are refused:" & Loaded'Image
              & Refused'Image);
      Assert (Clock - Started < 30.0, "the fuzz test took"
              & Duration'Image (Clock - Started) & " s");
   end Test_Fuzz;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Sphere_Placement'Access,
                        "sphere: center, radius, every transformation");
      Register_Routine (T, Test_Shadows_And_Materials'Access,
                        "shadows false, named and inline materials");
      Register_Routine (T, Test_Shapes'Access,
                        "every shape with its parameters and defaults");
      Register_Routine (T, Test_Meshes'Access, "inline meshes");
      Register_Routine (T, Test_Mesh_Files'Access,
                        "mesh files, their MTL materials and errors");
      Register_Routine (T, Test_Blob'Access, "blobs");
      Register_Routine (T, Test_CSG_And_Groups'Access,
                        "CSG, groups, operand errors");
      Register_Routine (T, Test_Define_Instance'Access,
                        "define and instance share geometry");
      Register_Routine (T, Test_Expressions'Access,
                        "expressions and functions against hand values");
      Register_Routine (T, Test_Expression_Errors'Access,
                        "domain and type errors of expressions");
      Register_Routine (T, Test_Let_Scoping'Access, "let and its scoping");
      Register_Routine (T, Test_Loops'Access, "for loops");
      Register_Routine (T, Test_Include'Access, "include");
      Register_Routine (T, Test_Include_Errors'Access,
                        "include cycles and errors in included files");
      Register_Routine (T, Test_Materials'Access,
                        "every material kind, parameter and default");
      Register_Routine (T, Test_Material_Errors'Access, "material errors");
      Register_Routine (T, Test_Textures'Access,
                        "textures: table, nesting, images shared, sRGB");
      Register_Routine (T, Test_Lights'Access, "lights and their errors");
      Register_Routine (T, Test_Environment'Access, "environment");
      Register_Routine (T, Test_Settings'Access, "settings");
      Register_Routine (T, Test_Acceleration'Access,
                        "settings: acceleration");
      Register_Routine (T, Test_Camera'Access, "camera");
      Register_Routine (T, Test_Object_Errors'Access,
                        "object errors, positions and suggestions");
      Register_Routine (T, Test_Lexical'Access, "lexical rules and errors");
      Register_Routine (T, Test_Load'Access, "Load from a file");
      Register_Routine (T, Test_Examples'Access,
                        "the Cornell box and every scene of scenes/");
      Register_Routine (T, Test_Fuzz'Access,
                        "3000 mutated scenes raise only Scene_Error");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Scene_Files.Tests;
