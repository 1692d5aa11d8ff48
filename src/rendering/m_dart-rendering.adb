with Ada.Calendar;
with Ada.Exceptions;
with Ada.Unchecked_Deallocation;
with System.Multiprocessors;
with M_Dart.StdTypes;   use M_Dart.StdTypes;
with M_Dart.Colors;     use M_Dart.Colors;
with M_Dart.Math3D;     use M_Dart.Math3D;
with M_Dart.Rays;       use M_Dart.Rays;
with M_Dart.BRDFs;
with M_Dart.Frames;
with M_Dart.Cameras;
with M_Dart.Samplers;
with M_Dart.Filters;
with M_Dart.Integrators.Dispatch;
with M_Dart.Integrators.Ray_Cast;
with M_Dart.Scenes.Lighting;
with M_Dart.Radiosity.Solvers;
with M_Dart.Rendering.Control;

package body M_Dart.Rendering is

   use type Ada.Exceptions.Exception_Occurrence_Access;

   function Clamp_Negative (C : RGB_Color) return RGB_Color is
     ((LARGE_FLOAT'Max (C.R, 0.0), LARGE_FLOAT'Max (C.G, 0.0),
       LARGE_FLOAT'Max (C.B, 0.0)));

   protected type Tile_Queue (Count : Natural) is
      procedure Take (Tile : out Integer);
      --  The next tile to render, or -1 when there is none left.
      procedure Finished (Rays : Integrators.Ray_Counters);
      --  A task has finished a tile and traced Rays since its last call.
      procedure Failed (Error : Ada.Exceptions.Exception_Occurrence);
      --  A task stopped with Error: stop handing out rows.
      entry Wait (Done : out Natural);
      --  Block until the count of finished tiles has changed since the
      --  last Wait, then return it.
      function Error return Ada.Exceptions.Exception_Occurrence_Access;
      function Rays return Integrators.Ray_Counters;
      --  The sum of every task's rays.
   private
      Next_Tile : Natural := 0;
      Total     : Integrators.Ray_Counters;
      Completed : Natural := 0;
      Reported  : Natural := 0;
      Stopped   : Boolean := False;
      Failure   : Ada.Exceptions.Exception_Occurrence_Access;
   end Tile_Queue;

   protected body Tile_Queue is
      procedure Take (Tile : out Integer) is
      begin
         if not Stopped and then Control.Stop_Requested then
            --  Interrupted: hand out no more tiles, and let the waiting
            --  task go on (it then waits for the tiles being rendered).
            Stopped := True;
            Completed := Natural'Max (Completed, Count);
         end if;
         if Stopped or else Next_Tile >= Count then
            Tile := -1;
         else
            Tile := Next_Tile;
            Next_Tile := Next_Tile + 1;
         end if;
      end Take;

      procedure Finished (Rays : Integrators.Ray_Counters) is
         use type Integrators.Ray_Counters;
      begin
         Completed := Completed + 1;
         Total := Total + Rays;
      end Finished;

      function Rays return Integrators.Ray_Counters is (Total);

      procedure Failed (Error : Ada.Exceptions.Exception_Occurrence) is
      begin
         if Failure = null then
            Failure := Ada.Exceptions.Save_Occurrence (Error);
         end if;
         Stopped := True;
         --  Wake the waiting task: nothing more will come.
         Completed := Count;
      end Failed;

      entry Wait (Done : out Natural)
        when Completed /= Reported is
      begin
         Reported := Completed;
         Done := Completed;
      end Wait;

      function Error return Ada.Exceptions.Exception_Occurrence_Access is
        (Failure);
   end Tile_Queue;

   function Pass_Seed
     (Seed : Random.Unsigned_64; Pass : Natural) return Random.Unsigned_64
   is
      use type Random.Unsigned_64;
   begin
      if Pass = 0 then
         return Seed;
      end if;
      return Random.Mix
        (Seed xor Random.Mix (Random.Unsigned_64 (Pass) * 16#9E37_79B9#));
   end Pass_Seed;

   type Pixel_Sums is record
      Sum, Plain      : RGB_Color := Black;
      --  Σ w·L and Σ L.
      Weights, Spread : LARGE_FLOAT := 0.0;
      --  Σ w and Σ |w|.
   end record;
   --  What a pixel's samples add up to so far.

   type AOV_Sums is record
      Albedo, Albedo_Plain, Normal, Normal_Plain : RGB_Color := Black;
      Depth, Depth_Plain : LARGE_FLOAT := 0.0;
   end record;
   --  The same for the auxiliary outputs (a normal's x, y, z as R, G, B).

   type Pass_Counts is array (Natural range <>) of Natural;
   type Pass_Counts_Access is access Pass_Counts;
   procedure Free is
     new Ada.Unchecked_Deallocation (Pass_Counts, Pass_Counts_Access);
   --  The passes each pixel has had.

   type Sums_Array is array (Natural range <>) of Pixel_Sums;
   type Sums_Access is access Sums_Array;
   type AOV_Sums_Array is array (Natural range <>) of AOV_Sums;
   type AOV_Sums_Access is access AOV_Sums_Array;
   procedure Free is new Ada.Unchecked_Deallocation (Sums_Array, Sums_Access);
   procedure Free is
     new Ada.Unchecked_Deallocation (AOV_Sums_Array, AOV_Sums_Access);

   function Resolve (S : Pixel_Sums; Count : Positive) return RGB_Color is
     (Clamp_Negative
        (if S.Weights > 1.0E-3 * S.Spread then S.Sum / S.Weights
         else S.Plain / LARGE_FLOAT (Count)));
   --  Σ w·L / Σ w; when negative lobes (Mitchell) cancel nearly all the
   --  weight, the plain mean.  A negative lobe may undershoot: no negative
   --  radiance is kept.

   function Clamp_Unit (X : LARGE_FLOAT) return LARGE_FLOAT is
     (LARGE_FLOAT'Min (1.0, LARGE_FLOAT'Max (-1.0, X)));

   procedure Resolve
     (S : AOV_Sums; P : Pixel_Sums; Count : Positive;
      Albedo, Normal, Depth : out RGB_Color)
   is
      Filtered : constant Boolean := P.Weights > 1.0E-3 * P.Spread;
      N        : RGB_Color;
      D        : LARGE_FLOAT;
   begin
      if Filtered then
         Albedo := Clamp_Negative (S.Albedo / P.Weights);
         N := S.Normal / P.Weights;
         D := S.Depth / P.Weights;
      else
         Albedo := Clamp_Negative (S.Albedo_Plain / LARGE_FLOAT (Count));
         N := S.Normal_Plain / LARGE_FLOAT (Count);
         D := S.Depth_Plain / LARGE_FLOAT (Count);
      end if;
      Normal := (Clamp_Unit (N.R), Clamp_Unit (N.G), Clamp_Unit (N.B));
      D := LARGE_FLOAT'Max (D, 0.0);
      Depth := (D, D, D);
   end Resolve;
   --  The auxiliary outputs of a pixel, with the picture's weights P.

   procedure Render
     (W         : Scenes.World;
      Target    : in out Graphics.Canvas'Class;
      Stats     : out Statistics;
      Threads   : Natural := 0;
      Tile_Size : Positive := Default_Tile_Size)
   is
      Unused : AOV_Pictures;
   begin
      Render (W, Target, Stats, Single_Pass, No_AOVs, Unused, Threads,
              Tile_Size);
   end Render;

   procedure Render
     (W         : Scenes.World;
      Target    : in out Graphics.Canvas'Class;
      Stats     : out Statistics;
      Plan      : Pass_Plan;
      Wanted    : AOV_Selection;
      Auxiliary : out AOV_Pictures;
      Threads   : Natural := 0;
      Tile_Size : Positive := Default_Tile_Size;
      Region    : Pixel_Region := Whole_Image)
   is
      use type Ada.Calendar.Time;
      Width   : constant Positive := Target.Width;
      Height  : constant Positive := Target.Height;
      Per_Pass : constant Positive := W.Settings.Samples;
      Progressive : constant Boolean := Is_Progressive (Plan);
      Any_AOV : constant Boolean := (for some A of Wanted => A);
      Part    : constant Pixel_Region :=
        (if Is_Whole (Region) then (0, 0, Target.Width, Target.Height)
         else Region);
      --  The pixels rendered; tiles stay those of the whole image, each
      --  rendering its pixels inside Part.
      Continuing : constant Boolean :=
        W.Settings.Sampler in Samplers.Random_Sampler | Samplers.Sobol;
      --  Whether the values of a sample do not depend on the sampler's
      --  count, so that passes continue one sequence.
      Centre  : constant Boolean :=
        Per_Pass = 1 and then (not Progressive or else Plan.Passes = 1);
      --  One sample per pixel in all: the pixel's centre (a progressive
      --  render of one pass of one sample included, so that it gives the
      --  single-pass picture).
      Camera  : constant Cameras.Camera :=
        Scenes.Make_Camera
          (W.Camera, LARGE_FLOAT (Width) / LARGE_FLOAT (Height));
      Has_Lens : constant Boolean := Cameras.Aperture (Camera) > 0.0;
      Filter  : constant Filters.Filter :=
        Filters.Create (W.Settings.Filter, W.Settings.Filter_Radius);
      Count   : constant Positive :=
        (if Threads > 0 then Threads
         else Positive (System.Multiprocessors.Number_Of_CPUs));
      Across  : constant Positive := (Width + Tile_Size - 1) / Tile_Size;
      Down    : constant Positive := (Height + Tile_Size - 1) / Tile_Size;
      Tiles   : constant Positive := Across * Down;
      Max_Passes : constant Positive := Max_Samples_Per_Pixel / Per_Pass;
      Resumable : constant Boolean := Progressive and then Control.Is_Resumable;
      --  The sums are saved for a later render to continue (Control).
      Picture : Images.Image := Images.Create (Width, Height);
      Sums    : Sums_Access :=
        (if Progressive then new Sums_Array (0 .. Width * Height - 1)
         else null);
      Extra   : AOV_Sums_Access :=
        (if Progressive and then Any_AOV
         then new AOV_Sums_Array (0 .. Width * Height - 1) else null);
      Passes_Of : Pass_Counts_Access :=
        (if Progressive
         then new Pass_Counts'(0 .. Width * Height - 1 => 0) else null);
      --  The passes each pixel has had (progressive renders): all the same
      --  but when a render was stopped (or resumed) in the middle of a
      --  pass.  Distinct tasks write distinct pixels'.
      Start   : constant Ada.Calendar.Time := Ada.Calendar.Clock;
      Prepared : Ada.Calendar.Time := Start;
      Lit      : Ada.Calendar.Time := Start;
      --  When the light set is ready and the first pass starts.
      Rays    : Integrators.Ray_Counters;
      Passes_Done : Natural := 0;
      Before  : Control.Time_Spent;
      --  The time of the earlier runs of a resumed render (else 0).
      Carried : Duration := 0.0;
      --  The time the earlier runs spent on the pass under way.
      Last_Pass : Duration := 0.0;
      --  How long the last whole pass took.
      Limit_Ms : constant Natural :=
        (if Plan.Time_Limit > 0.0
         then Natural'Max
                (1, Natural (Duration'Min (Plan.Time_Limit, 1.0E6) * 1000.0))
         else 0);
      --  Progress against a time limit is counted in milliseconds.

      procedure First_Hit
        (R : Ray; Albedo, Normal : out RGB_Color; Depth : out LARGE_FLOAT)
      is
         Hit     : Hit_Record;
         Current : Ray := R;
         Tint    : RGB_Color := White;
      begin
         Albedo := Black;
         Normal := Black;
         Depth := 0.0;
         if not W.Root.Intersect (R, 0.0, Infinity, Hit) then
            return;
         end if;
         Depth := Hit.T * Length (R.Direction);
         declare
            N : constant Normal3D :=
              Face_Forward (Hit.Normal, -R.Direction);
         begin
            Normal := (GetX (N), GetY (N), GetZ (N));
         end;
         for Surface in 1 .. Max_Delta_Follow loop
            declare
               Towards : constant Vector3D := -Normalize (Current.Direction);
               B       : constant BRDFs.BSDF :=
                 BRDFs.For_Material (Scenes.Material_At (W, Hit));
               Frame   : constant Frames.Frame :=
                 Integrators.Ray_Cast.Shading_Frame (Hit, B, Towards);
               Wo      : constant Vector3D := Frames.To_Local (Frame, Towards);
               A       : constant RGB_Color := BRDFs.Albedo (B, Wo);
               Reflected, Transmitted : BRDFs.Delta_Ray;
            begin
               if not BRDFs.Is_Specular_Only (B) or else BRDFs.Is_Black (B)
                 or else Surface = Max_Delta_Follow
               then
                  Albedo := Tint * A;
                  return;
               end if;
               Tint := Tint * A;
               BRDFs.Delta_Rays (B, Wo, Reflected, Transmitted);
               declare
                  Follow : constant BRDFs.Delta_Ray :=
                    (if Transmitted.Present then Transmitted else Reflected);
               begin
                  if not Follow.Present then
                     Albedo := Tint;
                     return;
                  end if;
                  declare
                     Wi : constant Vector3D :=
                       Frames.To_World (Frame, Follow.Wi);
                     Ng : constant Normal3D :=
                       (if Hit.Geometric_Normal * Wi >= 0.0
                        then Hit.Geometric_Normal
                        else -Hit.Geometric_Normal);
                  begin
                     Current := Make_Ray
                       (Hit.Point
                          + Ng * Integrators.Ray_Cast.Offset (Hit.Point),
                        Wi);
                  end;
               end;
               if not W.Root.Intersect (Current, 0.0, Infinity, Hit) then
                  Albedo := Tint;
                  return;
               end if;
            end;
         end loop;
      end First_Hit;
      --  The auxiliary values of the camera ray R (the package comment).

      procedure Render_Pixel
        (X, Y     : Natural;
         First    : Natural;
         Sampler  : in out Samplers.Pixel_Sampler;
         Counters : in out Integrators.Ray_Counters;
         S        : in out Pixel_Sums;
         A        : in out AOV_Sums;
         Whole    : out Boolean)
      is
         PU, PV, DX, DY, Weight, LU, LV, U, V, D : LARGE_FLOAT;
         L, Albedo, Normal : RGB_Color;
         R       : Ray;
      begin
         Whole := False;
         for K in First .. First + Per_Pass - 1 loop
            if Control.Stop_Requested then
               --  Interrupted: S and A hold part of the pass, for nothing.
               return;
            end if;
            Samplers.Start_Pixel_Sample (Sampler, X, Y, K);
            Samplers.Get_Pixel_2D (Sampler, PU, PV);
            if Has_Lens then
               Samplers.Get_2D (Sampler, LU, LV);
            else
               --  A pinhole: the lens pair is not used, only passed over.
               Samplers.Skip (Sampler, 2);
               LU := 0.5;
               LV := 0.5;
            end if;
            if Centre then
               --  One sample: the pixel's centre, as the book does it (the
               --  midpoint rule; a single sample cannot be filtered).
               DX := 0.0;
               DY := 0.0;
               Weight := 1.0;
            else
               Filters.Sample (Filter, PU, PV, DX, DY, Weight);
            end if;
            U := (LARGE_FLOAT (X) + 0.5 + DX) / LARGE_FLOAT (Width);
            V := (LARGE_FLOAT (Y) + 0.5 + DY) / LARGE_FLOAT (Height);
            if Cameras.Sees (Camera, U, V) then
               R := Cameras.Generate_Ray (Camera, U, V, LU, LV);
               L := Integrators.Dispatch.Radiance (W, R, Sampler, Counters);
               if Any_AOV then
                  First_Hit (R, Albedo, Normal, D);
               end if;
            else
               L := Black;
               Albedo := Black;
               Normal := Black;
               D := 0.0;
            end if;
            S.Sum := S.Sum + L * Weight;
            S.Plain := S.Plain + L;
            S.Weights := S.Weights + Weight;
            S.Spread := S.Spread + abs Weight;
            if Any_AOV then
               A.Albedo := A.Albedo + Albedo * Weight;
               A.Albedo_Plain := A.Albedo_Plain + Albedo;
               A.Normal := A.Normal + Normal * Weight;
               A.Normal_Plain := A.Normal_Plain + Normal;
               A.Depth := A.Depth + D * Weight;
               A.Depth_Plain := A.Depth_Plain + D;
            end if;
         end loop;
         Whole := True;
      end Render_Pixel;
      --  Add the samples First .. First + Per_Pass - 1 of pixel (X, Y) to
      --  S (and A): the same sums in the same order whether they are kept
      --  between passes or not.  Whole is False when the render was
      --  stopped before the last of them (the stop flag is read before
      --  each sample); S and A are then to be dropped.

      procedure Store (X, Y : Natural; S : Pixel_Sums; A : AOV_Sums;
                       Samples : Positive) is
         Albedo, Normal, Depth : RGB_Color;
      begin
         --  Distinct tasks write distinct pixels.
         Picture.Set (X, Y, Resolve (S, Samples));
         if Any_AOV then
            Resolve (A, S, Samples, Albedo, Normal, Depth);
            if Wanted (Rendering.Albedo) then
               Auxiliary (Rendering.Albedo).Set (X, Y, Albedo);
            end if;
            if Wanted (Rendering.Normal) then
               Auxiliary (Rendering.Normal).Set (X, Y, Normal);
            end if;
            if Wanted (Rendering.Depth) then
               Auxiliary (Rendering.Depth).Set (X, Y, Depth);
            end if;
         end if;
      end Store;

      procedure Show_Tile (Tile : Natural) is
         X0 : constant Natural := (Tile mod Across) * Tile_Size;
         Y0 : constant Natural := (Tile / Across) * Tile_Size;
         X1 : constant Natural := Natural'Min (X0 + Tile_Size, Width) - 1;
         Y1 : constant Natural := Natural'Min (Y0 + Tile_Size, Height) - 1;
      begin
         if Progressive then
            for Y in Y0 .. Y1 loop
               for X in X0 .. X1 loop
                  if Passes_Of (Y * Width + X) > 0 then
                     Picture.Set
                       (X, Y, Resolve (Sums (Y * Width + X),
                                       Passes_Of (Y * Width + X) * Per_Pass));
                  end if;
               end loop;
            end loop;
         end if;
         Target.Show_Tile (Picture, X0, Y0, X1, Y1);
      end Show_Tile;
      --  Give the canvas tile Tile as it is now (Canvas.Show_Tile).

      function Elapsed return Duration is
        ((Ada.Calendar.Clock - Start) + Before.Total);
      --  The rendering time counted against Plan.Time_Limit: since Start,
      --  and in the earlier runs of a resumed render.

      procedure Save_State (Current_Pass : Duration) is
      begin
         for I in Sums.all'Range loop
            Control.Put_Sums (I, Sums (I).Sum, Sums (I).Plain,
                              Sums (I).Weights, Sums (I).Spread);
            Control.Put_Pixel_Passes (I, Passes_Of (I));
         end loop;
         Control.Put_Spent ((Total        => Elapsed,
                             Current_Pass => Current_Pass,
                             Last_Pass    => Last_Pass));
         Control.Save;
      end Save_State;
      --  Write the sums, pixels' passes and time to the state file
      --  (Control), Current_Pass seconds spent on the pass under way;
      --  only when no worker runs.

      function Fewest_Passes return Natural is
         Fewest : Natural := Natural'Last;
      begin
         for Y in Part.Y0 .. Part.Y1 - 1 loop
            for X in Part.X0 .. Part.X1 - 1 loop
               Fewest := Natural'Min (Fewest, Passes_Of (Y * Width + X));
            end loop;
         end loop;
         return Fewest;
      end Fewest_Passes;
      --  The passes every pixel rendered has had (progressive renders).

      function Elapsed_Ms return Natural is
        (Natural (Duration'Min (Elapsed, 2.0E6) * 1000.0));

      procedure Run_Pass (Pass : Natural) is
         Queue : Tile_Queue (Tiles);

         task type Worker with Storage_Size => 64 * 2 ** 20;
         --  A deep stack: a CSG level keeps tens of kilobytes of crossings
         --  per ray, and CSG and instances nest.
         task body Worker is
            Tile     : Integer;
            Counters : Integrators.Ray_Counters;
            Sampler  : Samplers.Pixel_Sampler :=
              (if not Progressive
               then Samplers.Create
                      (W.Settings.Sampler, Per_Pass, W.Settings.Seed)
               elsif Continuing
               then Samplers.Create
                      (W.Settings.Sampler, Max_Samples_Per_Pixel,
                       W.Settings.Seed)
               else Samplers.Create
                      (W.Settings.Sampler, Per_Pass,
                       Pass_Seed (W.Settings.Seed, Pass)));
            First    : constant Natural :=
              (if Progressive and then Continuing then Pass * Per_Pass
               else 0);
            Local    : Pixel_Sums;
            Local_A  : AOV_Sums;
            Whole    : Boolean;
         begin
            loop
               Queue.Take (Tile);
               exit when Tile < 0;
               declare
                  X0 : constant Natural := (Tile mod Across) * Tile_Size;
                  Y0 : constant Natural := (Tile / Across) * Tile_Size;
               begin
                  Rows :
                  for Y in Natural'Max (Y0, Part.Y0)
                    .. Natural'Min (Y0 + Tile_Size, Part.Y1) - 1
                  loop
                     for X in Natural'Max (X0, Part.X0)
                       .. Natural'Min (X0 + Tile_Size, Part.X1) - 1
                     loop
                        Whole := True;
                        if not Progressive then
                           Local := (others => <>);
                           Local_A := (others => <>);
                           Render_Pixel
                             (X, Y, First, Sampler, Counters, Local,
                              Local_A, Whole);
                           if Whole then
                              Store (X, Y, Local, Local_A, Per_Pass);
                           end if;
                        elsif Passes_Of (Y * Width + X) <= Pass then
                           --  (Resumed: a pixel may have had this pass.)
                           --  On copies, kept only when the pass is whole
                           --  for the pixel; distinct tasks touch distinct
                           --  pixels.
                           Local := Sums (Y * Width + X);
                           if Any_AOV then
                              Local_A := Extra (Y * Width + X);
                           end if;
                           Render_Pixel
                             (X, Y, First, Sampler, Counters, Local,
                              Local_A, Whole);
                           if Whole then
                              Sums (Y * Width + X) := Local;
                              if Any_AOV then
                                 Extra (Y * Width + X) := Local_A;
                              end if;
                              Passes_Of (Y * Width + X) := Pass + 1;
                           end if;
                        end if;
                        exit Rows when not Whole;
                        --  Stopped: no more pixels.
                     end loop;
                  end loop Rows;
               end;
               Show_Tile (Tile);
               Queue.Finished (Counters);
               Counters := (others => 0);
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
            while Done < Tiles loop
               Queue.Wait (Done);
               if Limit_Ms > 0 then
                  Target.Report_Progress
                    (Natural'Min (Elapsed_Ms, Limit_Ms), Limit_Ms);
               elsif Plan.Passes > 0 then
                  --  In thousandths of all the passes' tiles.
                  Target.Report_Progress
                    (Natural
                       (Long_Long_Integer'Min
                          (1000,
                           (Long_Long_Integer (Pass) * Long_Long_Integer (Tiles)
                            + Long_Long_Integer (Natural'Min (Done, Tiles)))
                           * 1000
                           / (Long_Long_Integer
                                (Natural'Min (Plan.Passes, Max_Passes))
                              * Long_Long_Integer (Tiles)))),
                     1000);
               else
                  Target.Report_Progress (Natural'Min (Done, Tiles), Tiles);
               end if;
            end loop;
         end;
         --  Every worker has ended here.
         if Queue.Error /= null then
            Ada.Exceptions.Reraise_Occurrence (Queue.Error.all);
         end if;
         declare
            use type Integrators.Ray_Counters;
         begin
            Rays := Rays + Queue.Rays;
         end;
      end Run_Pass;

   begin
      for A in AOV_Kind loop
         Auxiliary (A) :=
           (if Wanted (A) then Images.Create (Width, Height)
            else Images.Create (0, 0));
      end loop;
      --  The lights as the integrators sample them, before any task runs;
      --  the render is timed from the end of this.
      Scenes.Lighting.Prepare (W);
      Lit := Ada.Calendar.Clock;
      if Scenes."=" (W.Settings.Integrator, Scenes.Radiosity) then
         M_Dart.Radiosity.Solvers.Ensure_Solved (W, Threads => Count);
      end if;
      Prepared := Ada.Calendar.Clock;
      if Resumable then
         --  Continue a stopped render from its state, if one is loaded.
         Control.Start (Width, Height, Per_Pass);
         if Control.Is_Loaded then
            for I in Sums.all'Range loop
               Passes_Of (I) := Control.Pixel_Passes (I);
               Control.Get_Sums (I, Sums (I).Sum, Sums (I).Plain,
                                 Sums (I).Weights, Sums (I).Spread);
            end loop;
            Passes_Done := Fewest_Passes;
            Before := Control.Spent;
            Carried := Before.Current_Pass;
            Last_Pass := Before.Last_Pass;
            for T in 0 .. Tiles - 1 loop
               Show_Tile (T);
            end loop;
         end if;
      end if;
      loop
         exit when Plan.Passes > 0 and then Passes_Done >= Plan.Passes;
         --  (A resumed render may have had all its passes.)
         exit when Passes_Done > 0 and then Carried = 0.0
           and then Plan.Time_Limit > 0.0
           and then Elapsed + Last_Pass > Plan.Time_Limit;
         --  (Or all the passes its time allows, when it was saved at the
         --  end of one.)
         declare
            Pass_Start : constant Ada.Calendar.Time := Ada.Calendar.Clock;
            Pass_Time  : Duration;
         begin
            Run_Pass (Passes_Done);
            Pass_Time := (Ada.Calendar.Clock - Pass_Start) + Carried;
            Carried := 0.0;
            if not Progressive or else Fewest_Passes > Passes_Done then
               Passes_Done := Passes_Done + 1;
               Last_Pass := Pass_Time;
               Pass_Time := 0.0;
               --  (Now the time spent on the next pass.)
            end if;
            --  Else stopped in the middle of the pass.
            if Resumable
              and then (Control.Stop_Requested or else Control.Save_Due)
            then
               Save_State (Current_Pass => Pass_Time);
            end if;
            exit when Control.Stop_Requested
              or else not Progressive
              or else Passes_Done >= Max_Passes
              or else (Plan.Passes > 0 and then Passes_Done >= Plan.Passes)
              or else (Plan.Time_Limit > 0.0
                       and then Elapsed + Last_Pass > Plan.Time_Limit);
         end;
      end loop;
      if Progressive then
         if Limit_Ms > 0 then
            Target.Report_Progress (Limit_Ms, Limit_Ms);
         end if;
         declare
            No_A : constant AOV_Sums := (others => <>);
         begin
            for Y in 0 .. Height - 1 loop
               for X in 0 .. Width - 1 loop
                  declare
                     Passes : constant Natural := Passes_Of (Y * Width + X);
                     --  Passes_Done, unless the render was stopped.
                  begin
                     if Passes > 0 then
                        Store (X, Y, Sums (Y * Width + X),
                               (if Any_AOV then Extra (Y * Width + X)
                                else No_A),
                               Passes * Per_Pass);
                     end if;
                  end;
               end loop;
            end loop;
         end;
      end if;
      if Resumable and then not Control.Stop_Requested then
         Control.Completed;
      end if;
      Free (Sums);
      Free (Extra);
      Free (Passes_Of);
      for Y in 0 .. Height - 1 loop
         for X in 0 .. Width - 1 loop
            Target.Set_Pixel (X, Y, Picture.Get (X, Y));
         end loop;
      end loop;
      Stats := (Seconds => Ada.Calendar.Clock - Prepared,
                Preparation => Lit - Start,
                Radiosity_Solve => Prepared - Lit,
                Rays    => Rays,
                Threads => Count,
                Tiles   => Tiles,
                Samples_Per_Pixel => Natural'Max (1, Passes_Done) * Per_Pass,
                Passes  => Natural'Max (1, Passes_Done));
   exception
      when others =>
         Free (Sums);
         Free (Extra);
         Free (Passes_Of);
         raise;
   end Render;

end M_Dart.Rendering;
