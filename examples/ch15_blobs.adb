--  Book chapter 15, dripping objects: a blob built with the library API
--  (M_Dart.Objects.Blobs), rendered twice — through the blob's bounding
--  hierarchy over its components and by testing every component on every
--  ray — to show what the hierarchy is worth.
--
--     ch15_blobs [COMPONENTS [WIDTH]]
--
--  COMPONENTS (default 1000) drops of water lie in a puddle on a floor,
--  seen by the Whitted tracer at WIDTH × 2/3 WIDTH pixels (default 320),
--  one sample per pixel.  Prints both render times and how many pixels
--  differ (none should), and writes ch15_blobs.png (run it from where
--  the picture should go).

with Ada.Command_Line;
with Ada.Text_IO;              use Ada.Text_IO;
with M_Dart.StdTypes;          use M_Dart.StdTypes;
with M_Dart.Math3D;            use M_Dart.Math3D;
with M_Dart.Colors;            use M_Dart.Colors;
with Ada.Numerics.Generic_Elementary_Functions;
with M_Dart.Images;
with M_Dart.Random;
with M_Dart.Acceleration;
with M_Dart.Graphics.File_Canvases;
with M_Dart.Graphics.Image_Canvases;
with M_Dart.Objects;
with M_Dart.Objects.Blobs;     use M_Dart.Objects.Blobs;
with M_Dart.Rendering;
with M_Dart.Scenes;
with M_Dart.Scene_Files;

procedure Ch15_Blobs is
   use M_Dart;
   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   Count : constant Positive :=
     (if Ada.Command_Line.Argument_Count >= 1
      then Positive'Value (Ada.Command_Line.Argument (1)) else 1000);
   Width : constant Positive :=
     (if Ada.Command_Line.Argument_Count >= 2
      then Positive'Value (Ada.Command_Line.Argument (2)) else 320);

   --  The stage: camera, lights, floor and the water, in the scene
   --  language; the blob itself is made below.
   Stage : constant String :=
     "settings { integrator whitted  max_depth 6  samples 1"
     & "  background (0.45, 0.6, 0.85) }" & ASCII.LF
     & "camera perspective { position (0, 2.2, 5.2)  look_at (0, -0.6, 0)"
     & "  fov 40 }" & ASCII.LF
     & "material water glass { ior 1.33  absorption (0.3, 0.08, 0.03) }"
     & ASCII.LF
     & "plane { normal (0, 1, 0)  distance -1  material matte { color "
     & "checker { even (0.85, 0.84, 0.8)  odd (0.2, 0.22, 0.28)  size 0.4 "
     & "} } }" & ASCII.LF
     & "light point { position (-4, 6, 5)  intensity 120 }" & ASCII.LF
     & "light ambient { intensity 0.1 }";

   function Drops (Hierarchy : Boolean) return Objects.Object_Access is
      Parts : Component_Array (1 .. Count);
      Gen   : Random.Generator := Random.Create (Seed => 15);
      function U (Lo, Hi : LARGE_FLOAT) return LARGE_FLOAT is
         X : LARGE_FLOAT;
      begin
         Random.Next_Float (Gen, X);
         return Lo + (Hi - Lo) * X;
      end U;
   begin
      --  Drops in a disk of radius 2.2 on the floor (y = -1), smaller the
      --  more there are, so that the puddle keeps its size.
      for I in Parts'Range loop
         declare
            Size  : constant LARGE_FLOAT :=
              U (0.6, 1.4) * 2.2 / LARGE_FLOAT'Max
                (3.0, Sqrt (LARGE_FLOAT (Count)));
            Angle : constant LARGE_FLOAT := U (0.0, 2.0 * MyPI);
            Reach : constant LARGE_FLOAT := 2.2 * Sqrt (U (0.0, 1.0));
         begin
            Parts (I) := Make_Ball
              (ConstructPoint3D (Reach * Cos (Angle),
                                 -1.0 + 0.3 * Size,
                                 Reach * Sin (Angle)),
               Radius => 1.6 * Size, Strength => 1.0);
         end;
      end loop;
      return Create (Parts, Threshold => 0.6, Hierarchy => Hierarchy);
   end Drops;

   Height  : constant Positive := Positive'Max (1, Width * 2 / 3);
   Pictures : array (Boolean) of Graphics.Image_Canvases.Image_Canvas;
   Times   : array (Boolean) of Duration;
begin
   for Hierarchy in reverse Boolean loop
      declare
         W     : Scenes.World;
         Stats : Rendering.Statistics;
         Blob  : constant Objects.Object_Access := Drops (Hierarchy);
      begin
         Scene_Files.Load_String (Stage, "stage", W);
         Blob.Material := 1;   --  the first material defined: water
         W.Root.Add (Blob);
         W.Root.Accelerate (Acceleration.BVH);
         Graphics.Image_Canvases.Initialize
           (Pictures (Hierarchy), Width, Height);
         Rendering.Render (W, Pictures (Hierarchy), Stats);
         Times (Hierarchy) := Stats.Seconds;
         Put_Line ((if Hierarchy then "with the hierarchy:   "
                    else "every component tested:")
                   & Duration'Image (Stats.Seconds) & " s,"
                   & Count'Image & " components," & Width'Image & " x"
                   & Height'Image & ", 1 spp");
      end;
   end loop;
   declare
      Different : Natural := 0;
      Out_File  : Graphics.File_Canvases.File_Canvas;
      Fast      : constant Images.Image :=
        Graphics.Image_Canvases.Picture (Pictures (True));
      Slow      : constant Images.Image :=
        Graphics.Image_Canvases.Picture (Pictures (False));
   begin
      Graphics.File_Canvases.Initialize (Out_File, Width, Height,
                                         "ch15_blobs.png");
      for Y in 0 .. Height - 1 loop
         for X in 0 .. Width - 1 loop
            declare
               A : constant RGB_Color := Fast.Get (X, Y);
            begin
               if A /= Slow.Get (X, Y) then
                  Different := Different + 1;
               end if;
               Out_File.Set_Pixel (X, Y, A);
            end;
         end loop;
      end loop;
      Out_File.Finish;
      Put_Line ("speed-up:" & Duration'Image (Times (False) / Times (True))
                & "; pixels that differ:" & Different'Image
                & "; wrote ch15_blobs.png");
   end;
end Ch15_Blobs;
