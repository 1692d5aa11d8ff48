with Ada.Calendar;
with Ada.Exceptions;
with Ada.Numerics.Generic_Elementary_Functions;
with System.Multiprocessors;
with M_Dart.StdTypes;   use M_Dart.StdTypes;
with M_Dart.Colors;     use M_Dart.Colors;
with M_Dart.Rays;       use M_Dart.Rays;
with M_Dart.Cameras;
with M_Dart.Images;
with M_Dart.Random;
with M_Dart.Integrators.Ray_Cast;

package body M_Dart.Rendering is

   use type Ada.Exceptions.Exception_Occurrence_Access;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   protected type Row_Queue (Height : Natural) is
      procedure Take (Row : out Integer);
      --  The next row to render, or -1 when there is none left.
      procedure Finished;
      --  One more row is done.
      procedure Failed (Error : Ada.Exceptions.Exception_Occurrence);
      --  A task stopped with Error: stop handing out rows.
      entry Wait (Done : out Natural);
      --  Block until the count of finished rows has changed since the
      --  last Wait, then return it.
      function Error return Ada.Exceptions.Exception_Occurrence_Access;
   private
      Next_Row  : Natural := 0;
      Completed : Natural := 0;
      Reported  : Natural := 0;
      Stopped   : Boolean := False;
      Failure   : Ada.Exceptions.Exception_Occurrence_Access;
   end Row_Queue;

   protected body Row_Queue is
      procedure Take (Row : out Integer) is
      begin
         if Stopped or else Next_Row >= Height then
            Row := -1;
         else
            Row := Next_Row;
            Next_Row := Next_Row + 1;
         end if;
      end Take;

      procedure Finished is
      begin
         Completed := Completed + 1;
      end Finished;

      procedure Failed (Error : Ada.Exceptions.Exception_Occurrence) is
      begin
         if Failure = null then
            Failure := Ada.Exceptions.Save_Occurrence (Error);
         end if;
         Stopped := True;
         --  Wake the waiting task: nothing more will come.
         Completed := Height;
      end Failed;

      entry Wait (Done : out Natural)
        when Completed /= Reported is
      begin
         Reported := Completed;
         Done := Completed;
      end Wait;

      function Error return Ada.Exceptions.Exception_Occurrence_Access is
        (Failure);
   end Row_Queue;

   function Radiance (W : Scenes.World; R : Ray) return RGB_Color is
     (Integrators.Ray_Cast.Radiance (W, R));
   --  The integrator of W.Settings.Integrator: only ray casting exists yet.

   procedure Render
     (W       : Scenes.World;
      Target  : in out Graphics.Canvas'Class;
      Stats   : out Statistics;
      Threads : Natural := 0)
   is
      Width   : constant Positive := Target.Width;
      Height  : constant Positive := Target.Height;
      Samples : constant Positive := W.Settings.Samples;
      Side    : constant Natural :=
        Natural (LARGE_FLOAT'Floor
                   (Elementary.Sqrt (LARGE_FLOAT (Samples))));
      Grid    : constant Boolean := Side * Side = Samples;
      Camera  : constant Cameras.Perspective_Camera :=
        Scenes.Make_Camera
          (W.Camera, LARGE_FLOAT (Width) / LARGE_FLOAT (Height));
      Count   : constant Positive :=
        (if Threads > 0 then Threads
         else Positive (System.Multiprocessors.Number_Of_CPUs));
      Picture : Images.Image := Images.Create (Width, Height);
      Queue   : Row_Queue (Height);
      Start   : constant Ada.Calendar.Time := Ada.Calendar.Clock;

      procedure Render_Row (Y : Natural) is
      begin
         for X in 0 .. Width - 1 loop
            declare
               Sum : RGB_Color := Black;
            begin
               for K in 0 .. Samples - 1 loop
                  declare
                     G : Random.Generator :=
                       Random.Sample_Stream (W.Settings.Seed, X, Y, K);
                     JX, JY, LU, LV : LARGE_FLOAT := 0.5;
                     DX, DY : LARGE_FLOAT;
                  begin
                     if Samples > 1 then
                        Random.Next_Float (G, JX);
                        Random.Next_Float (G, JY);
                     end if;
                     if Grid and then Samples > 1 then
                        DX := (LARGE_FLOAT (K mod Side) + JX)
                          / LARGE_FLOAT (Side);
                        DY := (LARGE_FLOAT (K / Side) + JY)
                          / LARGE_FLOAT (Side);
                     else
                        DX := JX;
                        DY := JY;
                     end if;
                     if Cameras.Aperture (Camera) > 0.0 then
                        Random.Next_Float (G, LU);
                        Random.Next_Float (G, LV);
                     end if;
                     Sum := Sum + Radiance
                       (W, Cameras.Generate_Ray
                             (Camera,
                              (LARGE_FLOAT (X) + DX) / LARGE_FLOAT (Width),
                              (LARGE_FLOAT (Y) + DY) / LARGE_FLOAT (Height),
                              LU, LV));
                  end;
               end loop;
               --  Distinct tasks write distinct rows of Picture.
               Picture.Set (X, Y, Sum / LARGE_FLOAT (Samples));
            end;
         end loop;
      end Render_Row;

      task type Worker with Storage_Size => 64 * 2 ** 20;
      --  A deep stack: a CSG level keeps tens of kilobytes of crossings
      --  per ray, and CSG and instances nest.
      task body Worker is
         Row : Integer;
      begin
         loop
            Queue.Take (Row);
            exit when Row < 0;
            Render_Row (Row);
            Queue.Finished;
         end loop;
      exception
         when E : others =>
            Queue.Failed (E);
      end Worker;

      Done : Natural := 0;
   begin
      declare
         Pool : array (1 .. Count) of Worker;
         pragma Unreferenced (Pool);
      begin
         while Done < Height loop
            Queue.Wait (Done);
            Target.Report_Progress (Natural'Min (Done, Height), Height);
         end loop;
      end;
      --  Every worker has ended here.
      if Queue.Error /= null then
         Ada.Exceptions.Reraise_Occurrence (Queue.Error.all);
      end if;
      for Y in 0 .. Height - 1 loop
         for X in 0 .. Width - 1 loop
            Target.Set_Pixel (X, Y, Picture.Get (X, Y));
         end loop;
      end loop;
      Stats := (Seconds     => Ada.Calendar."-" (Ada.Calendar.Clock, Start),
                Camera_Rays => Long_Long_Integer (Width) * Long_Long_Integer
                                 (Height) * Long_Long_Integer (Samples),
                Threads     => Count);
   end Render;

end M_Dart.Rendering;
