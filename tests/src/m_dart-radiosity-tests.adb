with Ada.Directories;
with Ada.Exceptions;
with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded;
with Ada.Unchecked_Deallocation;
with AUnit.Assertions;          use AUnit.Assertions;
with AUnit.Test_Cases;          use AUnit.Test_Cases;
with M_Dart.Cameras;
with M_Dart.Graphics.Image_Canvases;
with M_Dart.Integrators.Path_Tracing;
with M_Dart.Rendering;
with M_Dart.Samplers;
with M_Dart.Scene_Files;
with M_Dart.Scenes.Lighting;
with M_Dart.Radiosity.Meshing;
with M_Dart.Radiosity.Form_Factors;
with M_Dart.Radiosity.Solvers;
with M_Dart.Radiosity.Display;
with M_Dart.Radiosity.Files;

package body M_Dart.Radiosity.Tests is

   use AUnit.Test_Cases.Registration;

   package EF is new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   package FF renames Form_Factors;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Radiosity"));

   LF : constant Character := ASCII.LF;

   function Load (Text : String) return Scenes.World is
   begin
      return W : Scenes.World do
         Scene_Files.Load_String (Text, "t.mdart", W);
         Scenes.Lighting.Prepare (W);
      end return;
   end Load;

   function Meshed (W : Scenes.World) return Solution_Access is
      Patches  : Patch_Vectors.Vector;
      Warnings : Scenes.String_Vectors.Vector;
      S        : constant Solution_Access := new Solution;
   begin
      Meshing.Mesh_World (W, W.Settings.Patch_Size, Patches, Warnings);
      Set_Patches (S.all, Patches);
      return S;
   end Meshed;

   type Selector is access function (P : Patch) return Boolean;

   type Weight_Access is access FF.Weight_Array;
   type Index_Access is access FF.Index_Array;
   procedure Free is new Ada.Unchecked_Deallocation
     (FF.Weight_Array, Weight_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (FF.Index_Array, Index_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Row_Entry_Array, Row_Access);

   function Surface_Factor
     (W          : Scenes.World;
      From, To   : Selector;
      Rays       : Positive;
      Method     : Scenes.Form_Factor_Method :=
        Scenes.Ray_Cast_Form_Factors) return LARGE_FLOAT
   is
      --  The form factor from the patches From selects (a surface) to
      --  those To selects: sum of A_i F_ij over A_i.
      S       : constant Solution_Access := Meshed (W);
      N       : constant Natural := Patch_Count (S.all);
      Weights : Weight_Access := new FF.Weight_Array'(1 .. N => 0.0);
      Touched : Index_Access := new FF.Index_Array'(1 .. N => 1);
      Sum, Area : LARGE_FLOAT := 0.0;
      Row     : Row_Access;
      Sky     : RGB_Color;
      Visible : LARGE_FLOAT;
      Traced  : Long_Long_Integer := 0;
   begin
      for I in 1 .. N loop
         if From (S.Patches (I)) then
            FF.Compute_Row (W, S.all, I, Method, Rays, 7, Weights.all,
                            Touched.all, Row, Sky, Visible, Traced);
            Assert (Visible > 0.999, "nothing covers patch" & I'Image
                    & " (visible" & Visible'Image & ")");
            for K in Row'Range loop
               if To (S.Patches (Positive (Row (K).Target))) then
                  Sum := Sum + S.Patches (I).Area
                    * LARGE_FLOAT (Row (K).Factor);
               end if;
            end loop;
            Area := Area + S.Patches (I).Area;
            Free (Row);
         end if;
      end loop;
      Free (Weights);
      Free (Touched);
      Assert (Area > 0.0, "no patch selected");
      return Sum / Area;
   end Surface_Factor;

   procedure Expect_Near
     (Got, Want, Relative : LARGE_FLOAT; What : String) is
   begin
      Assert (abs (Got - Want) <= Relative * abs Want,
              What & ":" & Got'Image & " against" & Want'Image
              & " (tolerance" & Relative'Image & ")");
   end Expect_Near;

   ------------------------------------------------
   -- Howell's catalogue: the closed-form factors --
   ------------------------------------------------

   function Parallel_Rectangles (X, Y : LARGE_FLOAT) return LARGE_FLOAT is
      use EF;
   begin
      --  Two coaxial parallel rectangles a × b at distance c, X = a/c,
      --  Y = b/c (Howell, C-11).
      return 2.0 / (MyPI * X * Y)
        * (Log (Sqrt ((1.0 + X * X) * (1.0 + Y * Y)
                      / (1.0 + X * X + Y * Y)))
           + X * Sqrt (1.0 + Y * Y) * Arctan (X / Sqrt (1.0 + Y * Y))
           + Y * Sqrt (1.0 + X * X) * Arctan (Y / Sqrt (1.0 + X * X))
           - X * Arctan (X) - Y * Arctan (Y));
   end Parallel_Rectangles;

   function Perpendicular_Rectangles (W, H : LARGE_FLOAT) return LARGE_FLOAT
   is
      use EF;
      --  From a rectangle l × w to one l × h at right angles sharing the
      --  edge of length l, W = w/l, H = h/l (Howell, C-14).
      W2 : constant LARGE_FLOAT := W * W;
      H2 : constant LARGE_FLOAT := H * H;
      R  : constant LARGE_FLOAT := Sqrt (H2 + W2);
   begin
      return 1.0 / (MyPI * W)
        * (W * Arctan (1.0 / W) + H * Arctan (1.0 / H) - R * Arctan (1.0 / R)
           + 0.25 * (Log ((1.0 + W2) * (1.0 + H2) / (1.0 + W2 + H2))
                     + W2 * Log (W2 * (1.0 + W2 + H2)
                                 / ((1.0 + W2) * (W2 + H2)))
                     + H2 * Log (H2 * (1.0 + H2 + W2)
                                 / ((1.0 + H2) * (H2 + W2)))));
   end Perpendicular_Rectangles;

   function Coaxial_Discs (R1, R2, H : LARGE_FLOAT) return LARGE_FLOAT is
      --  From a disc of radius R1 to a parallel coaxial one of radius R2 at
      --  distance H (Howell, C-41).
      A : constant LARGE_FLOAT := R1 / H;
      B : constant LARGE_FLOAT := R2 / H;
      X : constant LARGE_FLOAT := 1.0 + (1.0 + B * B) / (A * A);
   begin
      return 0.5 * (X - EF.Sqrt (X * X - 4.0 * (B / A) ** 2));
   end Coaxial_Discs;

   function Bottom_Up (P : Patch) return Boolean is
     (GetZ (P.Centre) < 0.5 and then GetZ (P.Normal) > 0.5);
   function Top_Down (P : Patch) return Boolean is
     (GetZ (P.Centre) > 0.5 and then GetZ (P.Normal) < -0.5);

   procedure Test_Analytic_Checks (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      --  The closed forms against the values Howell tabulates.
      Expect_Near (Parallel_Rectangles (1.0, 1.0), 0.19982, 1.0E-4,
                   "unit squares at distance 1");
      Expect_Near (Perpendicular_Rectangles (1.0, 1.0), 0.20004, 1.0E-4,
                   "unit squares at right angles");
      Expect_Near (Coaxial_Discs (1.0, 1.0, 1.0), 0.38197, 1.0E-4,
                   "unit discs at distance 1");
   end Test_Analytic_Checks;

   procedure Test_Parallel_Squares (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : constant Scenes.World := Load
        ("settings { radiosity { patch_size 10 } }" & LF
         & "rectangle { corner (0, 0, 0) edge1 (1, 0, 0) edge2 (0, 1, 0) }"
         & LF
         & "rectangle { corner (0, 0, 1) edge1 (1, 0, 0) edge2 (0, 1, 0) }");
   begin
      Expect_Near (Surface_Factor (W, Bottom_Up'Access, Top_Down'Access,
                                  400 * 400),
                   Parallel_Rectangles (1.0, 1.0), 0.01,
                   "ray-cast F, parallel squares");
   end Test_Parallel_Squares;

   procedure Test_Hemicube (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : constant Scenes.World := Load
        ("settings { radiosity { patch_size 0.1 } }" & LF
         & "rectangle { corner (0, 0, 0) edge1 (1, 0, 0) edge2 (0, 1, 0) }"
         & LF
         & "rectangle { corner (0, 0, 1) edge1 (1, 0, 0) edge2 (0, 1, 0) }");
   begin
      Expect_Near (Surface_Factor (W, Bottom_Up'Access, Top_Down'Access,
                                  24, Scenes.Hemicube),
                   Parallel_Rectangles (1.0, 1.0), 0.03,
                   "hemicube F, parallel squares");
   end Test_Hemicube;

   procedure Test_Discs (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : constant Scenes.World := Load
        ("settings { radiosity { patch_size 0.1 } }" & LF
         & "disk { center (0, 0, 0) normal (0, 0, 1) radius 1 }" & LF
         & "disk { center (0, 0, 1) normal (0, 0, 1) radius 1 }");
   begin
      Expect_Near (Surface_Factor (W, Bottom_Up'Access, Top_Down'Access,
                                  400),
                   Coaxial_Discs (1.0, 1.0, 1.0), 0.01,
                   "ray-cast F, coaxial discs");
   end Test_Discs;

   function Floor_Up (P : Patch) return Boolean is
     (abs GetY (P.Centre) < 1.0E-9 and then GetY (P.Normal) > 0.5);
   function Wall_Forward (P : Patch) return Boolean is
     (abs GetZ (P.Centre) < 1.0E-9 and then GetZ (P.Normal) > 0.5);

   procedure Test_Perpendicular (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  A floor 1 × 2 (along z) and a wall 1 × 0.5 (along y) sharing the
      --  edge from (0, 0, 0) to (1, 0, 0).
      W : constant Scenes.World := Load
        ("settings { radiosity { patch_size 10 } }" & LF
         & "rectangle { corner (0, 0, 0) edge1 (0, 0, 2) edge2 (1, 0, 0) }"
         & LF
         & "rectangle { corner (0, 0, 0) edge1 (1, 0, 0) edge2 (0, 0.5, 0)"
         & " }");
   begin
      Expect_Near (Surface_Factor (W, Floor_Up'Access, Wall_Forward'Access,
                                  400 * 400),
                   Perpendicular_Rectangles (2.0, 0.5), 0.01,
                   "ray-cast F, perpendicular rectangles");
      Expect_Near (Surface_Factor (W, Wall_Forward'Access, Floor_Up'Access,
                                  400 * 400),
                   Perpendicular_Rectangles (0.5, 2.0), 0.01,
                   "ray-cast F, perpendicular rectangles, the other way");
   end Test_Perpendicular;

   ---------------------------
   -- A closed enclosure     --
   ---------------------------

   Cube : constant String :=
     "settings { radiosity { patch_size 0.5 } }" & LF
     & "rectangle { corner (0, 0, 0) edge1 (1, 0, 0) edge2 (0, 1, 0) }" & LF
     & "rectangle { corner (0, 0, 1) edge1 (1, 0, 0) edge2 (0, 1, 0) }" & LF
     & "rectangle { corner (0, 0, 0) edge1 (0, 1, 0) edge2 (0, 0, 1) }" & LF
     & "rectangle { corner (1, 0, 0) edge1 (0, 1, 0) edge2 (0, 0, 1) }" & LF
     & "rectangle { corner (0, 0, 0) edge1 (0, 0, 1) edge2 (1, 0, 0) }" & LF
     & "rectangle { corner (0, 1, 0) edge1 (0, 0, 1) edge2 (1, 0, 0) }";

   Rho : constant := 0.5;

   function Inner_Cube (W : Scenes.World) return Solution_Access is
      --  The patches on the inside of the unit cube, reflectance Rho, the
      --  first of them emitting 1.
      All_Patches : constant Solution_Access := Meshed (W);
      Inside      : Patch_Vectors.Vector;
      Centre      : constant Point3D := ConstructPoint3D (0.5, 0.5, 0.5);
      S           : constant Solution_Access := new Solution;
   begin
      for I in 1 .. Patch_Count (All_Patches.all) loop
         declare
            P : Patch := All_Patches.Patches (I);
         begin
            if (Centre - P.Centre) * P.Normal > 0.0 then
               P.Reflectance := Gray (Rho);
               P.Emission := (if Inside.Is_Empty then White else Black);
               Inside.Append (P);
            end if;
         end;
      end loop;
      Set_Patches (S.all, Inside);
      return S;
   end Inner_Cube;

   procedure Test_Enclosure_Rows (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W      : constant Scenes.World := Load (Cube);
      S      : constant Solution_Access := Inner_Cube (W);
      Traced : Long_Long_Integer := 0;
   begin
      Assert (Patch_Count (S.all) = 24, "24 inner patches, got"
              & Patch_Count (S.all)'Image);
      FF.Compute_All (W, S.all, Scenes.Ray_Cast_Form_Factors, 400, 3, 2,
                      Traced);
      for I in 1 .. Patch_Count (S.all) loop
         Expect_Near (FF.Row_Sum (S.all, I), 1.0, 1.0E-3,
                      "row" & I'Image & " of a closed enclosure");
      end loop;
      --  Reciprocity, with rows of many rays: patch 1 (on z = 0) to a
      --  patch of the opposite face and to one of a face at right angles.
      declare
         N       : constant Natural := Patch_Count (S.all);
         Weights : Weight_Access := new FF.Weight_Array'(1 .. N => 0.0);
         Touched : Index_Access := new FF.Index_Array'(1 .. N => 1);
         Sky     : RGB_Color;
         Visible : LARGE_FLOAT;
         Opposite, Across : Natural := 0;
         type Pair is array (1 .. 2) of Natural;
      begin
         for J in 1 .. N loop
            if GetZ (S.Patches (J).Normal) < -0.5 and then Opposite = 0 then
               Opposite := J;
            elsif abs GetZ (S.Patches (J).Normal) < 0.5 and then Across = 0
            then
               Across := J;
            end if;
         end loop;
         Assert (GetZ (S.Patches (1).Normal) > 0.5, "patch 1 on z = 0");
         for J of Pair'[Opposite, Across] loop
            Free (S.Rows (1));
            Free (S.Rows (J));
            FF.Compute_Row (W, S.all, 1, Scenes.Ray_Cast_Form_Factors,
                            300 * 300, 11, Weights.all, Touched.all,
                            S.Rows (1), Sky, Visible, Traced);
            FF.Compute_Row (W, S.all, J, Scenes.Ray_Cast_Form_Factors,
                            300 * 300, 13, Weights.all, Touched.all,
                            S.Rows (J), Sky, Visible, Traced);
            Expect_Near (S.Patches (1).Area * FF.Factor (S.all, 1, J),
                         S.Patches (J).Area * FF.Factor (S.all, J, 1), 0.02,
                         "reciprocity A_i F_ij = A_j F_ji, j =" & J'Image);
         end loop;
         Free (Weights);
         Free (Touched);
      end;
   end Test_Enclosure_Rows;

   procedure Test_Geometric_Series (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W      : constant Scenes.World := Load (Cube);
      S      : constant Solution_Access := Inner_Cube (W);
      Traced : Long_Long_Integer := 0;
      E      : Color_Array (1 .. Patch_Count (S.all));

      function Total return LARGE_FLOAT is
         Sum : LARGE_FLOAT := 0.0;
      begin
         for I in 1 .. Patch_Count (S.all) loop
            Sum := Sum + S.Patches (I).Area * S.Radiance (I).G;
         end loop;
         return Sum;
      end Total;

      Want : constant LARGE_FLOAT := S.Patches (1).Area / (1.0 - Rho);
   begin
      FF.Compute_All (W, S.all, Scenes.Ray_Cast_Form_Factors, 64 * 64, 5, 2,
                      Traced);
      Solvers.Initial_Light (W, S.all, E, Traced);
      Assert (E (1) = White and then E (2) = Black, "only patch 1 emits");
      Solvers.Progressive (S.all, E, 1000, 1.0E-6);
      Assert (S.Residual <= 1.0E-6, "progressive refinement converges");
      Expect_Near (Total, Want, 0.01, "progressive: sum A L = A E / (1 - rho)");
      Solvers.Gauss_Seidel (S.all, E, 1000, 1.0E-9);
      Expect_Near (Total, Want, 0.01, "Gauss-Seidel: sum A L = A E / (1 - rho)");
      --  A partial solution: its ambient correction makes up the rest.
      Solvers.Progressive (S.all, E, 1, 1.0E-6);
      declare
         Shown : LARGE_FLOAT := Total;
      begin
         Assert (S.Ambient.G > 0.0, "a partial solution has an ambient term");
         for I in 1 .. Patch_Count (S.all) loop
            Shown := Shown
              + S.Patches (I).Area * S.Patches (I).Reflectance.G
                * S.Ambient.G;
         end loop;
         Expect_Near (Shown, Want, 0.01, "partial solution with ambient");
      end;
   end Test_Geometric_Series;

   --------------------------------------------
   -- Agreement with the path tracer         --
   --------------------------------------------

   Cornell : constant String :=
     "settings { resolution 20 20  max_depth 24  russian_roulette 4"
     & "  integrator radiosity"
     & "  radiosity { patch_size 0.25  subdivide 1  final_gather false"
     & "  tolerance 1e-4 } }" & LF
     & "camera perspective { position (0, 1, 3.9)  look_at (0, 1, 0)"
     & "  fov 39.3 }" & LF
     & "material white matte { color (0.73, 0.73, 0.73) }" & LF
     & "material red   matte { color (0.65, 0.05, 0.05) }" & LF
     & "material green matte { color (0.12, 0.45, 0.15) }" & LF
     & "material lamp  emissive { color (17, 12, 4) }" & LF
     & "rectangle { corner (-1, 0, -1)  edge1 (0, 0, 2)  edge2 (2, 0, 0)"
     & "  material white }" & LF
     & "rectangle { corner (-1, 2, -1)  edge1 (2, 0, 0)  edge2 (0, 0, 2)"
     & "  material white }" & LF
     & "rectangle { corner (-1, 0, -1)  edge1 (2, 0, 0)  edge2 (0, 2, 0)"
     & "  material white }" & LF
     & "rectangle { corner (-1, 0, -1)  edge1 (0, 2, 0)  edge2 (0, 0, 2)"
     & "  material red }" & LF
     & "rectangle { corner ( 1, 0, -1)  edge1 (0, 0, 2)  edge2 (0, 2, 0)"
     & "  material green }" & LF
     & "rectangle { corner (-0.25, 1.99, -0.25)  edge1 (0.5, 0, 0)"
     & "  edge2 (0, 0, 0.5)  material lamp }" & LF
     & "box { min (-0.3, 0, -0.3)  max (0.3, 1.2, 0.3)  rotate y 20"
     & "  translate (-0.33, 0, -0.3)  material white }" & LF
     & "box { min (-0.3, 0, -0.3)  max (0.3, 0.6, 0.3)  rotate y -17"
     & "  translate ( 0.33, 0,  0.3)  material white }";

   type Wall is (Floor, Ceiling, Back, Left, Right);

   function Wall_Of (P : Point3D; N : Normal3D; Found : out Boolean)
     return Wall
   is
      E : constant := 1.0E-6;
   begin
      Found := True;
      if GetY (P) < E and then GetY (N) > 0.5 then
         return Floor;
      elsif GetY (P) > 2.0 - E and then GetY (N) < -0.5 then
         return Ceiling;
      elsif GetZ (P) < -1.0 + E and then GetZ (N) > 0.5 then
         return Back;
      elsif GetX (P) < -1.0 + E and then GetX (N) > 0.5 then
         return Left;
      elsif GetX (P) > 1.0 - E and then GetX (N) < -0.5 then
         return Right;
      end if;
      Found := False;
      return Floor;
   end Wall_Of;

   procedure Test_Cornell_Agreement (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W   : constant Scenes.World := Load (Cornell);
      Res : constant := 32;
      Samples : constant := 64;
      Cam : constant Cameras.Camera := Scenes.Make_Camera (W.Camera, 1.0);
      Sampler : Samplers.Pixel_Sampler :=
        Samplers.Create (Samplers.Sobol, Samples, 1);
      Counters : Integrators.Ray_Counters;
      type Sums is array (Wall) of LARGE_FLOAT;
      Rad, Path : Sums := [others => 0.0];
      Count : array (Wall) of Natural := [others => 0];
   begin
      Solvers.Ensure_Solved (W, Threads => 2);
      for Y in 0 .. Res - 1 loop
         for X in 0 .. Res - 1 loop
            declare
               R : constant Ray := Cameras.Generate_Ray
                 (Cam, (LARGE_FLOAT (X) + 0.5) / LARGE_FLOAT (Res),
                  (LARGE_FLOAT (Y) + 0.5) / LARGE_FLOAT (Res));
               Hit : Hit_Record;
               Found : Boolean;
               Which : Wall;
            begin
               if W.Root.Intersect (R, 0.0, Infinity, Hit) then
                  Which := Wall_Of (Hit.Point, Hit.Geometric_Normal, Found);
                  if Found then
                     Samplers.Start_Pixel_Sample (Sampler, X, Y, 0);
                     Rad (Which) := Rad (Which) + Luminance
                       (Display.Radiance (W, R, Sampler, Counters));
                     for K in 0 .. Samples - 1 loop
                        Samplers.Start_Pixel_Sample (Sampler, X, Y, K);
                        Path (Which) := Path (Which) + Luminance
                          (Integrators.Path_Tracing.Radiance
                             (W, R, Sampler, Counters))
                          / LARGE_FLOAT (Samples);
                     end loop;
                     Count (Which) := Count (Which) + 1;
                  end if;
               end if;
            end;
         end loop;
      end loop;
      for V in Wall loop
         Assert (Count (V) >= 10, V'Image & " seen by" & Count (V)'Image
                 & " pixels only");
         Expect_Near (Rad (V) / LARGE_FLOAT (Count (V)),
                      Path (V) / LARGE_FLOAT (Count (V)), 0.03,
                      "Cornell box, mean radiance of the " & V'Image
                      & " wall, radiosity against path tracing");
      end loop;
   end Test_Cornell_Agreement;

   -------------------------
   -- Save and load       --
   -------------------------

   Small : constant String :=
     "settings { resolution 16 12  samples 2  integrator radiosity"
     & "  radiosity { patch_size 0.5  gather 4 } }" & LF
     & "camera perspective { position (0, 1, 3.9)  look_at (0, 1, 0) }" & LF
     & "rectangle { corner (-1, 0, -1)  edge1 (0, 0, 2)  edge2 (2, 0, 0) }"
     & LF
     & "rectangle { corner (-1, 0, -1)  edge1 (2, 0, 0)  edge2 (0, 2, 0) }"
     & LF
     & "sphere { center (0.3, 0.4, 0) radius 0.4 material mirror { } }" & LF
     & "rectangle { corner (-0.5, 1.5, -0.5)  edge1 (1, 0, 0)"
     & "  edge2 (0, 0, 1)  material emissive { color (4, 4, 4) } }";

   procedure Test_Round_Trip (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path  : constant String := "/tmp/m_dart_radiosity_test.rad";
      One, Two : Graphics.Image_Canvases.Image_Canvas;
      Stats : Rendering.Statistics;
      W1    : constant Scenes.World := Load (Small);
      W2    : constant Scenes.World := Load (Small);
   begin
      One.Initialize (16, 12);
      Two.Initialize (16, 12);
      Rendering.Render (W1, One, Stats, Threads => 2);
      Assert (Stats.Radiosity_Solve > 0.0, "the render solved the scene");
      Files.Save (Solvers.Solution_Of (W1).all, Path);
      W2.Radiosity.Solution :=
        Scenes.Radiosity_Solution_Access (Files.Load (W2, Path));
      Rendering.Render (W2, Two, Stats, Threads => 2);
      Assert (Stats.Radiosity_Solve < 0.05, "a loaded solution is not solved"
              & " again");
      for Y in 0 .. 11 loop
         for X in 0 .. 15 loop
            Assert (One.Picture.Get (X, Y) = Two.Picture.Get (X, Y),
                    "pixel" & X'Image & Y'Image & " differs after loading");
         end loop;
      end loop;
      --  Another scene (one color changed) refuses the file.
      declare
         Other : constant Scenes.World := Load
           (Ada.Strings.Fixed.Replace_Slice
              (Small, Ada.Strings.Fixed.Index (Small, "(4, 4, 4)"),
               Ada.Strings.Fixed.Index (Small, "(4, 4, 4)") + 8,
               "(4, 4, 5)"));
      begin
         declare
            S : constant Solution_Access := Files.Load (Other, Path);
            pragma Unreferenced (S);
         begin
            Assert (False, "a file of another scene is loaded");
         end;
      exception
         when E : Files.Format_Error =>
            Assert (Ada.Strings.Fixed.Index
                      (Ada.Exceptions.Exception_Message (E),
                       "different scene") > 0,
                    "message: " & Ada.Exceptions.Exception_Message (E));
      end;
      Ada.Directories.Delete_File (Path);
   end Test_Round_Trip;

   ---------------------------------------------
   -- Meshing of curved objects, CSG, textures --
   ---------------------------------------------

   function Meshed_Area (Text : String) return LARGE_FLOAT is
      --  The total area of the patches of the scene Text (one object),
      --  which must be meshed without a warning.
      W        : constant Scenes.World := Load (Text);
      Patches  : Patch_Vectors.Vector;
      Warnings : Scenes.String_Vectors.Vector;
      Sum      : LARGE_FLOAT := 0.0;
   begin
      Meshing.Mesh_World (W, W.Settings.Patch_Size, Patches, Warnings);
      Assert (Warnings.Is_Empty, "meshing warned: "
              & (if Warnings.Is_Empty then ""
                 else Ada.Strings.Unbounded.To_String
                        (Warnings.First_Element)));
      Assert (not Patches.Is_Empty, "no patch");
      for I in 1 .. Natural (Patches.Length) loop
         Sum := Sum + Patches.Element (I).Area;
         Assert (Patches.Element (I).Size <= W.Settings.Patch_Size * 1.0001,
                 "patch" & I'Image & " larger than patch_size:"
                 & Patches.Element (I).Size'Image);
      end loop;
      return Sum;
   end Meshed_Area;

   Fine : constant String := "settings { radiosity { patch_size 0.1 } }" & LF;

   procedure Test_Curved_Areas (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Pi : constant LARGE_FLOAT := MyPI;
      --  With patch_size 0.1 every circle of radius 0.5 below is cut into
      --  at least 32 chords: a regular n-gon has (sin (2 pi / n) / (2 pi
      --  / n)) of the disc's area, 1 - 0.64 % for n = 32, and its
      --  perimeter (sin (pi / n) / (pi / n)) of the circle's, 1 - 0.16 %:
      --  1 % covers both.  The torus's tube (radius 0.25, 16 chords) loses
      --  0.64 % of its perimeter, the circle round the axis 0.03 %.
   begin
      Expect_Near (Meshed_Area (Fine & "cylinder { radius 0.5 }"),
                   2.0 * Pi * 0.5 * 1.0 + 2.0 * Pi * 0.25, 0.01,
                   "capped cylinder r 0.5 h 1: 2 pi r h + 2 pi r^2");
      Expect_Near (Meshed_Area (Fine & "cylinder { radius 0.5 open true }"),
                   2.0 * (2.0 * Pi * 0.5 * 1.0), 0.01,
                   "open cylinder: both sides of the tube");
      Expect_Near (Meshed_Area (Fine & "cone { base_radius 0.5 }"),
                   Pi * 0.5 * EF.Sqrt (0.25 + 1.0) + Pi * 0.25, 0.01,
                   "cone r 0.5 h 1: pi r s + pi r^2");
      Expect_Near (Meshed_Area (Fine & "cone { base_radius 0.5 "
                                & "top_radius 0.25 }"),
                   Pi * 0.75 * EF.Sqrt (0.0625 + 1.0)
                   + Pi * 0.25 + Pi * 0.0625, 0.01,
                   "frustum r 0.5 / 0.25: pi (r1 + r2) s + the caps");
      Expect_Near (Meshed_Area (Fine & "torus { major 1 minor 0.25 }"),
                   4.0 * Pi * Pi * 1.0 * 0.25, 0.01,
                   "torus: 4 pi^2 R r");
      Expect_Near (Meshed_Area (Fine & "define c cylinder { radius 0.25 }"
                                & LF & "instance { of c  scale 2 "
                                & "rotate x 90 translate (1, 2, 3) }"),
                   2.0 * Pi * 0.5 * 2.0 + 2.0 * Pi * 0.25, 0.01,
                   "instance of a cylinder scaled by 2");
   end Test_Curved_Areas;

   procedure Test_Implicit_Areas (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Pi : constant LARGE_FLOAT := MyPI;
      --  Marching tetrahedra put the vertices on the surface: the
      --  triangles are chords of cells of 0.1 / sqrt 3 (0.058), whose
      --  area falls short of the sphere's by about (h / r)² / 4, under
      --  0.2 % for r = 0.5; their jagged arrangement adds some: 2 %.
   begin
      --  One ball of radius 1, strength 1, threshold 0.25: the sphere of
      --  radius sqrt (1 - sqrt (0.25)) = sqrt 0.5.
      Expect_Near (Meshed_Area (Fine & "blob { threshold 0.25 ball { center"
                                & " (0, 0, 0) radius 1 strength 1 } }"),
                   4.0 * Pi * 0.5, 0.02,
                   "blob of one ball: 4 pi r^2, r^2 = 0.5");
      Expect_Near (Meshed_Area (Fine & "isosurface { function sqrt (x*x + "
                                & "y*y + z*z) threshold 0.5 bounds box { "
                                & "min (-1, -1, -1) max (1, 1, 1) } "
                                & "lipschitz 1 }"),
                   Pi, 0.02, "isosurface |p| = 0.5: 4 pi r^2");
      --  The isosurface cut by its box: a cube of side 1 (|p|² < 100
      --  everywhere in the box, so the solid is the whole box).  The
      --  tetrahedra chamfer its 12 edges: each loses at most a strip
      --  (2 - sqrt 2) h wide, h = 0.1 / sqrt 3.
      declare
         Got : constant LARGE_FLOAT :=
           Meshed_Area (Fine & "isosurface { function x*x + y*y "
                        & "threshold 100 bounds box { min (0, 0, 0)"
                        & " max (1, 1, 1) } lipschitz 4 }");
         Least : constant LARGE_FLOAT :=
           6.0 - 12.0 * (2.0 - EF.Sqrt (2.0)) * 0.1 / EF.Sqrt (3.0);
      begin
         Assert (Got in Least .. 6.0 * 1.001,
                 "isosurface filling its box: the box's faces, chamfered:"
                 & Got'Image & " not in" & Least'Image & " .. 6");
      end;
   end Test_Implicit_Areas;

   procedure Test_CSG_Area (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Pi : constant LARGE_FLOAT := MyPI;
      --  A unit cube less a ball of radius 0.4 centred on its top face:
      --  6 - pi r² (the hole) + 2 pi r² (the hemispherical dent); the
      --  hole and the dent are 0.50 and 1.01, so keeping or dropping
      --  either wrongly misses by 8 % or more.  Sphere chords (16 × 32)
      --  lose 0.5 % of the dent and the pieces along the seam are at most
      --  0.1 / 16: 1 %.
      Want : constant LARGE_FLOAT := 6.0 + Pi * 0.16;
   begin
      Expect_Near (Meshed_Area (Fine & "difference { box { min (-0.5, -0.5,"
                                & " -0.5) max (0.5, 0.5, 0.5) } sphere { "
                                & "center (0, 0.5, 0) radius 0.4 } }"),
                   Want, 0.01, "box less a ball: 6 + pi r^2");
      --  The same cube and ball intersected: the cap of the ball inside
      --  the cube (the lower hemisphere, 2 pi r²) and the disc of the top
      --  face inside the ball (pi r²).
      Expect_Near (Meshed_Area (Fine & "intersection { box { min (-0.5, "
                                & "-0.5, -0.5) max (0.5, 0.5, 0.5) } sphere {"
                                & " center (0, 0.5, 0) radius 0.4 } }"),
                   3.0 * Pi * 0.16, 0.015, "box and ball: 3 pi r^2");
      --  A merge of two overlapping unit spheres at distance 1: each
      --  loses a cap of height 1/2, 2 pi r h = pi, of its 4 pi.
      Expect_Near (Meshed_Area (Fine & "merge { sphere { } sphere { center"
                                & " (1, 0, 0) } }"),
                   2.0 * 3.0 * Pi, 0.01, "merge of two spheres: 2 × 3 pi");
   end Test_CSG_Area;

   procedure Test_Texture_Average (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  A 0.8 × 0.8 wall in the plane z = 0.05 (the middle of a layer of
      --  checks) checkered by squares of 0.1, cut into patches of 0.4: a
      --  patch covers 4 × 4 squares, half of each color, so its
      --  reflectance is the mean of the two.
      W : constant Scenes.World := Load
        ("settings { radiosity { patch_size 0.4 } }" & LF
         & "material chk matte { color checker { even (0.8, 0.6, 0.2) "
         & "odd (0.2, 0.4, 0.6) size 0.1 } }" & LF
         & "rectangle { corner (0, 0, 0.05) edge1 (0.8, 0, 0) "
         & "edge2 (0, 0.8, 0) material chk }");
      Patches  : Patch_Vectors.Vector;
      Warnings : Scenes.String_Vectors.Vector;
   begin
      Meshing.Mesh_World (W, W.Settings.Patch_Size, Patches, Warnings);
      Assert (Natural (Patches.Length) = 8, "patches:" & Patches.Length'Image);
      for I in 1 .. Natural (Patches.Length) loop
         declare
            Rho : constant RGB_Color := Patches.Element (I).Reflectance;
         begin
            Expect_Near (Rho.R, 0.5, 0.01, "red of patch" & I'Image);
            Expect_Near (Rho.G, 0.5, 0.01, "green of patch" & I'Image);
            Expect_Near (Rho.B, 0.4, 0.01, "blue of patch" & I'Image);
         end;
      end loop;
   end Test_Texture_Average;

   function On_Sphere (P : Patch) return Boolean is
     (GetY (P.Centre) > 1.0);

   procedure Test_True_Occluder (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  A small square (0.02) on the floor under a sphere of radius 0.5
      --  whose centre is 2 above it: the form factor of a point to a
      --  sphere on its normal is (r / d)² = 1/16.  The sphere is cut as
      --  coarsely as it can be (4 × 8 patches, patch_size 10): the
      --  polyhedron's shadow is an octagon inscribed in the circle, 10 %
      --  smaller, so only rays against the true sphere find 1/16.
      W : constant Scenes.World := Load
        ("settings { radiosity { patch_size 10 } }" & LF
         & "rectangle { corner (-0.01, 0, -0.01) edge1 (0, 0, 0.02) "
         & "edge2 (0.02, 0, 0) }" & LF
         & "sphere { center (0, 2, 0) radius 0.5 }");
   begin
      Expect_Near (Surface_Factor (W, Floor_Up'Access, On_Sphere'Access,
                                  300 * 300),
                   1.0 / 16.0, 0.02,
                   "F from a point to a sphere on its normal, (r / d)^2");
   end Test_True_Occluder;

   procedure Test_Subdivision_Rows (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  A floor lit by a point light under a box: its sharp shadow makes
      --  one pass of subdivision split patches.  Solve carries the kept
      --  patches' rows over (only the children's rows are cast); the same
      --  refined mesh solved with every row cast afresh (another seed)
      --  must give the same light: the floor's power within 1 %, and the
      --  floor patches' RMS difference no more than 1.5 times the one
      --  between two solves with every row cast (with two more seeds):
      --  the Monte Carlo noise of 400 rays a row, ±20 % on the smallest
      --  patches, is what separates them.
      W : constant Scenes.World := Load
        ("settings { radiosity { patch_size 0.25  subdivide 1 } }" & LF
         & "material m matte { color 0.8 }" & LF
         & "rectangle { corner (-1, 0, -1) edge1 (0, 0, 2) "
         & "edge2 (2, 0, 0) material m }" & LF
         & "box { min (-1, 0.4, -1) max (1, 0.5, 1) material m }" & LF
         & "box { min (-0.2, 0.05, -0.2) max (0.2, 0.15, 0.2) "
         & "material m }" & LF
         & "light point { position (0.1, 0.3, 0.05)  color 1  "
         & "intensity 0.2 }");
      use type Random.Unsigned_64;
      S       : Solution_Access;
      F       : constant Solution_Access := Meshed (W);
      Traced  : Long_Long_Integer := 0;
      Split   : Natural;

      procedure Solve_All (Seed : Random.Unsigned_64) is
         E : Color_Array (1 .. Patch_Count (F.all));
      begin
         FF.Compute_All (W, F.all, Scenes.Ray_Cast_Form_Factors, 400, Seed,
                         2, Traced);
         Solvers.Initial_Light (W, F.all, E, Traced);
         Solvers.Progressive (F.all, E, W.Settings.Iterations,
                              W.Settings.Tolerance);
         Average_Corners (F.all);
      end Solve_All;

      function Floor_Power (X : Solution) return LARGE_FLOAT is
         Sum : LARGE_FLOAT := 0.0;
      begin
         for I in 1 .. Patch_Count (X) loop
            if Floor_Up (X.Patches (I)) then
               Sum := Sum + X.Patches (I).Area
                 * Luminance (X.Radiance (I));
            end if;
         end loop;
         return Sum;
      end Floor_Power;
   begin
      Solvers.Solve (W, S, null, 2, 400);
      Solve_All (W.Settings.Seed);
      Solvers.Subdivide (W, F.all, 1, 400, 2, Split);
      Assert (Split > 0, "nothing was split");
      Assert (Patch_Count (F.all) = Patch_Count (S.all),
              "the refined meshes differ:" & Patch_Count (F.all)'Image
              & Patch_Count (S.all)'Image);
      for I in 1 .. Patch_Count (F.all) loop
         Assert (Distance (F.Patches (I).Centre, S.Patches (I).Centre)
                   < 1.0E-12, "the refined meshes differ at" & I'Image);
      end loop;
      Solve_All (W.Settings.Seed + 17);
      declare
         Power : constant LARGE_FLOAT := Floor_Power (F.all);
         Fresh : constant Color_Array := F.Radiance.all;
         Area  : LARGE_FLOAT := 0.0;
         Carried_Error, Noise : LARGE_FLOAT := 0.0;
      begin
         Expect_Near (Floor_Power (S.all), Power, 0.01,
                      "floor power, rows carried against rows cast");
         Solve_All (W.Settings.Seed + 29);
         for I in 1 .. Patch_Count (F.all) loop
            if Floor_Up (F.Patches (I)) then
               Area := Area + F.Patches (I).Area;
               Carried_Error := Carried_Error + F.Patches (I).Area
                 * (Luminance (S.Radiance (I)) - Luminance (Fresh (I))) ** 2;
               Noise := Noise + F.Patches (I).Area
                 * (Luminance (F.Radiance (I)) - Luminance (Fresh (I))) ** 2;
            end if;
         end loop;
         Carried_Error := EF.Sqrt (Carried_Error / Area);
         Noise := EF.Sqrt (Noise / Area);
         Assert (Carried_Error <= 1.5 * Noise,
                 "carried rows differ from cast ones by" & Carried_Error'Image
                 & " (RMS), two casts by" & Noise'Image);
      end;
   end Test_Subdivision_Rows;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Analytic_Checks'Access,
                        "Radiosity: Howell's closed forms");
      Register_Routine (T, Test_Parallel_Squares'Access,
                        "Radiosity: form factor of parallel squares");
      Register_Routine (T, Test_Hemicube'Access,
                        "Radiosity: hemicube form factor");
      Register_Routine (T, Test_Discs'Access,
                        "Radiosity: form factor of coaxial discs");
      Register_Routine (T, Test_Perpendicular'Access,
                        "Radiosity: form factor of perpendicular rectangles");
      Register_Routine (T, Test_Enclosure_Rows'Access,
                        "Radiosity: closed rows and reciprocity");
      Register_Routine (T, Test_Geometric_Series'Access,
                        "Radiosity: enclosure total E / (1 - rho)");
      Register_Routine (T, Test_Cornell_Agreement'Access,
                        "Radiosity: Cornell box against the path tracer");
      Register_Routine (T, Test_Round_Trip'Access,
                        "Radiosity: save/load round trip");
      Register_Routine (T, Test_Curved_Areas'Access,
                        "Radiosity: meshed area of cylinders, cones, tori");
      Register_Routine (T, Test_Implicit_Areas'Access,
                        "Radiosity: meshed area of blobs, isosurfaces");
      Register_Routine (T, Test_CSG_Area'Access,
                        "Radiosity: meshed area of CSG results");
      Register_Routine (T, Test_Texture_Average'Access,
                        "Radiosity: textured reflectance averaged");
      Register_Routine (T, Test_True_Occluder'Access,
                        "Radiosity: form factor to the true sphere");
      Register_Routine (T, Test_Subdivision_Rows'Access,
                        "Radiosity: subdivision carries the rows over");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Radiosity.Tests;
