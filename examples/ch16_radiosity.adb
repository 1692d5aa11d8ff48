--  Book chapter 16, radiosity: solve the Cornell box once, then compare the
--  mean radiance of each wall as the radiosity solution shows it with the
--  path tracer's, through the same camera rays.
--
--     ch16_radiosity [SCENE [SAMPLES]]
--
--  SCENE defaults to scenes/cornell_radiosity.mdart (run from the
--  repository root), SAMPLES (path-traced samples per pixel of a 32 × 32
--  grid of camera rays) to 1024.  Prints the solve's figures and, for each
--  wall, the two means and their difference; writes nothing.

with Ada.Calendar;
with Ada.Command_Line;
with Ada.Text_IO;              use Ada.Text_IO;
with M_Dart.StdTypes;          use M_Dart.StdTypes;
with M_Dart.Math3D;            use M_Dart.Math3D;
with M_Dart.Colors;            use M_Dart.Colors;
with M_Dart.Rays;              use M_Dart.Rays;
with M_Dart.Cameras;
with M_Dart.Integrators;
with M_Dart.Integrators.Path_Tracing;
with M_Dart.Samplers;
with M_Dart.Scenes;
with M_Dart.Scenes.Lighting;
with M_Dart.Scene_Files;
with M_Dart.Radiosity;
with M_Dart.Radiosity.Solvers;
with M_Dart.Radiosity.Display;

procedure Ch16_Radiosity is
   use M_Dart;
   use type Ada.Calendar.Time;

   Path    : constant String :=
     (if Ada.Command_Line.Argument_Count >= 1
      then Ada.Command_Line.Argument (1)
      else "scenes/cornell_radiosity.mdart");
   Samples : constant Positive :=
     (if Ada.Command_Line.Argument_Count >= 2
      then Positive'Value (Ada.Command_Line.Argument (2)) else 1024);
   Res     : constant := 32;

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

   W : Scenes.World;
   Counters : Integrators.Ray_Counters;
   type Sums is array (Wall) of LARGE_FLOAT;
   Rad, Traced : Sums := [others => 0.0];
   Count : array (Wall) of Natural := [others => 0];
begin
   Scene_Files.Load (Path, W);
   W.Settings.Final_Gather := False;
   W.Settings.Max_Depth := 64;
   Scenes.Lighting.Prepare (W);
   Radiosity.Solvers.Ensure_Solved
     (W, Radiosity.Solvers.To_Standard_Error'Access);
   declare
      S : constant Radiosity.Solution_Access :=
        Radiosity.Solvers.Solution_Of (W);
   begin
      Put_Line ("patches:" & Radiosity.Patch_Count (S.all)'Image
                & " (" & Natural'Image (S.Initial_Patches)
                & " before subdivision); solve"
                & Duration'Image (S.Solve_Seconds) & " s");
   end;
   declare
      Cam : constant Cameras.Camera := Scenes.Make_Camera (W.Camera, 1.0);
      Sampler : Samplers.Pixel_Sampler :=
        Samplers.Create (Samplers.Sobol, Samples, 1);
      Start : constant Ada.Calendar.Time := Ada.Calendar.Clock;
   begin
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
                       (Radiosity.Display.Radiance (W, R, Sampler, Counters));
                     for K in 0 .. Samples - 1 loop
                        Samplers.Start_Pixel_Sample (Sampler, X, Y, K);
                        Traced (Which) := Traced (Which) + Luminance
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
      Put_Line ("path tracing:" & Samples'Image & " samples per ray,"
                & Duration'Image (Ada.Calendar.Clock - Start) & " s");
   end;
   Put_Line ("wall      rays  radiosity  path      difference");
   for V in Wall loop
      declare
         package IO is new Ada.Text_IO.Float_IO (LARGE_FLOAT);
         A : constant LARGE_FLOAT := Rad (V) / LARGE_FLOAT (Count (V));
         B : constant LARGE_FLOAT := Traced (V) / LARGE_FLOAT (Count (V));
         Name : String (1 .. 8) := [others => ' '];
      begin
         Name (1 .. V'Image'Length) := V'Image;
         Put (Name & Count (V)'Image & "  ");
         IO.Put (A, Fore => 3, Aft => 4, Exp => 0);
         Put ("   ");
         IO.Put (B, Fore => 3, Aft => 4, Exp => 0);
         Put ("   ");
         IO.Put (100.0 * (A - B) / B, Fore => 3, Aft => 2, Exp => 0);
         Put_Line (" %");
      end;
   end loop;
end Ch16_Radiosity;
