with Ada.Calendar;
with Ada.Directories;
with Ada.Exceptions;
with Ada.Streams;
with Ada.Strings.Fixed;
with AUnit.Test_Cases;         use AUnit.Test_Cases;
with M_Dart.Graphics.Image_Canvases;
with M_Dart.Images;
with M_Dart.Samplers;
with M_Dart.Scene_Files;
with M_Dart.Scenes;
with Test_Support;             use Test_Support;

package body M_Dart.Rendering.Control.Tests is

   use AUnit.Test_Cases.Registration;
   use type Ada.Calendar.Time;
   use type Ada.Streams.Stream_Element_Offset;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Live: stop and resume in the renderer"));

   Scene_Text : constant String :=
     "settings { resolution 24 16  samples 2  integrator path"
     & "  filter mitchell 2 }" & ASCII.LF
     & "camera perspective { position (0, 1, 4)  look_at (0, 0.5, 0)"
     & "  fov 40  aperture 0.1  focus_distance 4 }" & ASCII.LF
     & "material white matte { color 0.7 }" & ASCII.LF
     & "material lamp emissive { color (1, 0.9, 0.8)  strength 6 }"
     & ASCII.LF
     & "plane { normal (0, 1, 0)  distance 0  material white }" & ASCII.LF
     & "sphere { center (0, 0.5, 0)  radius 0.5  material white }"
     & ASCII.LF
     & "sphere { center (1, 2, 1)  radius 0.3  material lamp }" & ASCII.LF;
   --  A path-traced room (noise in every pass), a thin lens and a Mitchell
   --  filter (negative lobes).

   Key : constant State_Key := [others => 'k'];

   function State_File return String is (Scratch ("control_test.mdstate"));

   protected Shown is
      procedure Start (Stop_After : Natural; Stop_At : Duration);
      procedure Tile_Shown;
      --  A tile has been shown: request the stop after Stop_After tiles
      --  (0: never) or once Stop_At seconds have passed since Start (0:
      --  never).
   private
      Count : Natural := 0;
      After : Natural := 0;
      Since : Ada.Calendar.Time := Ada.Calendar.Clock;
      Limit : Duration := 0.0;
   end Shown;

   protected body Shown is
      procedure Start (Stop_After : Natural; Stop_At : Duration) is
      begin
         Count := 0;
         After := Stop_After;
         Limit := Stop_At;
         Since := Ada.Calendar.Clock;
      end Start;

      procedure Tile_Shown is
      begin
         Count := Count + 1;
         if (After > 0 and then Count = After)
           or else (Limit > 0.0 and then Ada.Calendar.Clock - Since >= Limit)
         then
            Request_Stop;
         end if;
      end Tile_Shown;
   end Shown;

   type Stopping_Canvas is new Graphics.Image_Canvases.Image_Canvas
     with null record;
   --  A canvas that requests the stop from the worker that shows a tile
   --  (Shown says when): the other workers are then in the middle of
   --  theirs.

   overriding procedure Show_Tile
     (Target  : in out Stopping_Canvas;
      Picture : Images.Image;
      X0, Y0  : Natural;
      X1, Y1  : Natural);

   overriding procedure Show_Tile
     (Target  : in out Stopping_Canvas;
      Picture : Images.Image;
      X0, Y0  : Natural;
      X1, Y1  : Natural)
   is
      pragma Unreferenced (Target, Picture, X0, Y0, X1, Y1);
   begin
      Shown.Tile_Shown;
   end Show_Tile;

   function Load_World return Scenes.World is
   begin
      return W : Scenes.World do
         Scene_Files.Load_String (Scene_Text, "control.mdart", W);
      end return;
   end Load_World;

   function Same (A, B : Images.Image) return Boolean is
   begin
      for Y in 0 .. A.Height - 1 loop
         for X in 0 .. A.Width - 1 loop
            if A.Get (X, Y) /= B.Get (X, Y) then
               return False;
            end if;
         end loop;
      end loop;
      return True;
   end Same;

   procedure Start_Resumable (Resume : Boolean) is
   begin
      Reset;
      Make_Resumable (State_File, Key, 0.0);
      if Resume then
         Load (State_File, Key);
      end if;
   end Start_Resumable;

   procedure Test_Stop_And_Resume (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      type Kind_List is array (Positive range <>) of Samplers.Sampler_Kind;
      type Count_List is array (Positive range <>) of Positive;
      Unused : AOV_Pictures;
      Stats  : Statistics;
      Plan   : constant Pass_Plan := (Passes => 3, others => <>);
      Partial_Seen : Boolean := False;
   begin
      for Kind of Kind_List'[Samplers.Random_Sampler,
                             Samplers.Multi_Jittered]
      loop
         for After of Count_List'[5, 33] loop
            --  24 tiles of 4 × 4 a pass: stopped in the first pass, and in
            --  the second.
            declare
               W : Scenes.World := Load_World;
               Straight, Resumed : Graphics.Image_Canvases.Image_Canvas;
               Stopped : Stopping_Canvas;
               What    : constant String :=
                 Kind'Image & ", stopped after" & After'Image & " tiles";
               Fewest, Most : Natural := Natural'Last;
            begin
               W.Settings.Sampler := Kind;
               Reset;
               Straight.Initialize (24, 16);
               Render (W, Straight, Stats, Plan, No_AOVs, Unused,
                       Threads => 2, Tile_Size => 4);
               Assert (Stats.Passes = 3, What & ": the straight render");

               Start_Resumable (Resume => False);
               Stopped.Initialize (24, 16);
               Shown.Start (Stop_After => After, Stop_At => 0.0);
               Render (W, Stopped, Stats, Plan, No_AOVs, Unused,
                       Threads => 2, Tile_Size => 4);
               Assert (Stop_Requested and then Saved
                       and then Ada.Directories.Exists (State_File),
                       What & ": stopped, its state saved");
               Assert (not Same (Straight.Picture, Stopped.Picture),
                       What & ": the stopped picture is not the whole one");

               Start_Resumable (Resume => True);
               Most := 0;
               for I in 0 .. 24 * 16 - 1 loop
                  Fewest := Natural'Min (Fewest, Pixel_Passes (I));
                  Most := Natural'Max (Most, Pixel_Passes (I));
               end loop;
               Assert (Most <= Fewest + 1
                       and then Fewest = (if After < 24 then 0 else 1),
                       What & ": the pixels had" & Fewest'Image & " to"
                       & Most'Image & " passes");
               Partial_Seen := Partial_Seen or else Most > Fewest;
               Resumed.Initialize (24, 16);
               Render (W, Resumed, Stats, Plan, No_AOVs, Unused,
                       Threads => 1, Tile_Size => 7);
               Assert (not Ada.Directories.Exists (State_File),
                       What & ": the state file is removed once complete");
               Assert (Stats.Passes = 3, What & ": resumed to 3 passes");
               Assert (Same (Straight.Picture, Resumed.Picture),
                       What & ": stopped + resumed (1 thread, 7 × 7 tiles)"
                       & " = the straight render, bit for bit");
            end;
         end loop;
      end loop;
      Assert (Partial_Seen, "a stop left some pixels with a pass more"
              & " than others (a pass stopped in its middle)");
      Reset;
   end Test_Stop_And_Resume;

   procedure Test_Time_Limit_Resumed (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Limit  : constant Duration := 0.5;
      W      : Scenes.World := Load_World;
      Unused : AOV_Pictures;
      Stats  : Statistics;
      Plan   : constant Pass_Plan := (Time_Limit => Limit, others => <>);
      Stopped : Stopping_Canvas;
      Resumed : Graphics.Image_Canvases.Image_Canvas;
      Before  : Time_Spent;
      First_Passes : Natural;
   begin
      W.Settings.Samples := 1;
      W.Settings.Width := 8;
      W.Settings.Height := 6;
      Start_Resumable (Resume => False);
      Stopped.Initialize (8, 6);
      Shown.Start (Stop_After => 0, Stop_At => 0.25);
      Render (W, Stopped, Stats, Plan, No_AOVs, Unused, Threads => 2,
              Tile_Size => 4);
      First_Passes := Stats.Passes;
      Assert (Stop_Requested and then Saved, "stopped after 0.25 s");
      Start_Resumable (Resume => True);
      Before := Spent;
      Assert (Before.Total >= 0.2 and then Before.Total < Limit,
              "the state holds the 0.25 s spent:" & Before.Total'Image);
      Assert (Before.Last_Pass > 0.0 and then Before.Last_Pass < Limit,
              "and how long a pass takes:" & Before.Last_Pass'Image);
      Resumed.Initialize (8, 6);
      Render (W, Resumed, Stats, Plan, No_AOVs, Unused, Threads => 2,
              Tile_Size => 4);
      Assert (Stats.Seconds < Limit - Before.Total + 0.15
              and then Stats.Seconds > Limit - Before.Total - 0.15,
              "the resumed render takes the rest of the" & Limit'Image
              & " s limit:" & Stats.Seconds'Image & " s after"
              & Before.Total'Image);
      Assert (Stats.Passes > First_Passes,
              "the resumed render goes on with more passes");
      Reset;
   end Test_Time_Limit_Resumed;

   procedure Test_Bad_Values (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W       : constant Scenes.World := Load_World;
      Unused  : AOV_Pictures;
      Stats   : Statistics;
      Stopped : Stopping_Canvas;

      procedure Refused (Data : Images.Byte_Array; Why : String) is
      begin
         Images.Write_File_Atomically (State_File, Data);
         Start_Resumable (Resume => True);
         Assert (False, "a state file with " & Why & " was loaded");
      exception
         when E : State_Error =>
            Assert (Ada.Strings.Fixed.Index
                      (Ada.Exceptions.Exception_Message (E), "malformed")
                    > 0,
                    Why & ": " & Ada.Exceptions.Exception_Message (E));
      end Refused;
   begin
      Start_Resumable (Resume => False);
      Stopped.Initialize (24, 16);
      Shown.Start (Stop_After => 3, Stop_At => 0.0);
      Render (W, Stopped, Stats, (Passes => 2, others => <>), No_AOVs,
              Unused, Threads => 1, Tile_Size => 4);
      declare
         Data   : constant Images.Byte_Array := Images.Read_File (State_File);
         Header : constant Ada.Streams.Stream_Element_Offset :=
           Data'First + 14 + 65;
         --  After "MDART-STATE 2" LF and the key's line.
         Passes : constant Ada.Streams.Stream_Element_Offset :=
           Header + 12 + 24;
         Sums   : constant Ada.Streams.Stream_Element_Offset :=
           Passes + 4 * 24 * 16;
         Bad    : Images.Byte_Array := Data;
      begin
         Assert (Data'Length = 14 + 65 + 12 + 24 + (4 + 64) * 24 * 16,
                 "the state file's length:" & Data'Length'Image);
         Start_Resumable (Resume => True);
         --  (The file as saved is read back.)
         Bad (Sums .. Sums + 7) := [0, 0, 0, 0, 0, 0, 16#F8#, 16#7F#];
         Refused (Bad, "a NaN sum");
         Bad := Data;
         Bad (Sums + 8 .. Sums + 15) := [0, 0, 0, 0, 0, 0, 16#F0#, 16#7F#];
         Refused (Bad, "an infinite sum");
         Bad := Data;
         Bad (Passes .. Passes + 3) := [0, 0, 0, 16#40#];
         Refused (Bad, "a pixel of 2**30 passes");
         Bad := Data;
         Bad (Header + 12 .. Header + 19) :=
           [0, 0, 0, 0, 0, 0, 16#F0#, 16#BF#];
         Refused (Bad, "a negative time spent");
      end;
      Reset;
      if Ada.Directories.Exists (State_File) then
         Ada.Directories.Delete_File (State_File);
      end if;
   end Test_Bad_Values;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Stop_And_Resume'Access,
                        "stopped mid-pass and resumed: bit for bit");
      Register_Routine (T, Test_Time_Limit_Resumed'Access,
                        "a resumed time limit counts the time spent");
      Register_Routine (T, Test_Bad_Values'Access,
                        "NaN sums, too many passes: refused");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Rendering.Control.Tests;
