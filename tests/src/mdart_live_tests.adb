with Ada.Directories;
with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded;
with Ada.Text_IO;
with AUnit.Test_Cases;   use AUnit.Test_Cases;
with GNAT.OS_Lib;
with M_Dart.Images;      use M_Dart.Images;
with M_Dart.Images.PNG;
with M_Dart.Rendering.Control.Tests;
with Test_Support;       use Test_Support;
with Tool_Runs;          use Tool_Runs;

package body Mdart_Live_Tests is

   use AUnit.Test_Cases.Registration;
   use type GNAT.OS_Lib.String_Access;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Live"));

   LF : constant Character := ASCII.LF;

   Scripts : Natural := 0;

   function Run_Script (Script : String) return String is
      Log     : constant String :=
        Scratch ("live-script-" & Ada.Strings.Fixed.Trim
                                    (Scripts'Image, Ada.Strings.Left)
                 & ".txt");
      Args    : GNAT.OS_Lib.Argument_List :=
        [new String'("-c"), new String'(Script)];
   begin
      Scripts := Scripts + 1;
      --  A log of its own per script, emptied first.
      if Ada.Directories.Exists (Log) then
         Ada.Directories.Delete_File (Log);
      end if;
      return Output : constant String :=
        Text (Run_Program ("/bin/bash", Args, Log))
      do
         for A of Args loop
            GNAT.OS_Lib.Free (A);
         end loop;
      end return;
   end Run_Script;
   --  Everything a bash script printed (standard output and error).

   function Has (Text, Part : String) return Boolean renames Contains;

   function Have (Command : String) return Boolean is
     (GNAT.OS_Lib.Locate_Exec_On_Path (Command) /= null);
   --  (Leaks a path: tests only.)

   function Tool return String is
     (if GNAT.OS_Lib.Is_Absolute_Path (Tool_Path) then Tool_Path
      else Ada.Directories.Full_Name (Tool_Path));

   function Noisy_Scene
     (Width : Positive := 64; Height : Positive := 48;
      Samples : Positive := 2; Name : String := "live_noisy")
      return String
   is
      Path : constant String := Scratch (Name & ".mdart");
   begin
      Write_Text (Path,
        "settings { resolution" & Width'Image & Height'Image
        & "  samples" & Samples'Image & "  integrator path"
        & "  tone_map clamp }" & LF
        & "camera perspective { position (0, 1, 4)  look_at (0, 0.5, 0)"
        & "  fov 40 }" & LF
        & "material white matte { color 0.7 }" & LF
        & "material lamp emissive { color (1, 0.9, 0.8)  strength 6 }" & LF
        & "plane { normal (0, 1, 0)  distance 0  material white }" & LF
        & "sphere { center (0, 0.5, 0)  radius 0.5  material white }" & LF
        & "sphere { center (1, 2, 1)  radius 0.3  material lamp }" & LF);
      return Path;
   end Noisy_Scene;
   --  A path-traced scene whose every pass differs (noise), Width ×
   --  Height pixels, Samples per pixel (in a pass).

   Sky    : constant array (1 .. 3) of Float := [0.2, 0.5, 0.8];
   Ground : constant array (1 .. 3) of Float := [0.8, 0.2, 0.1];

   function Two_Colors_Scene return String is
      Path : constant String := Scratch ("live_two_colors.mdart");
   begin
      Write_Text (Path,
        "settings { resolution 64 48  samples 1  integrator raycast"
        & "  tone_map clamp  background (0.2, 0.5, 0.8) }" & LF
        & "camera perspective { position (0, 0, 0)  look_at (0, 0, -1)"
        & "  fov 40 }" & LF
        & "material glow emissive { color (0.8, 0.2, 0.1) }" & LF
        & "plane { normal (0, 1, 0)  distance -0.5  material glow }" & LF);
      return Path;
   end Two_Colors_Scene;
   --  The upper half of the picture the background Sky, the lower half an
   --  emissive floor of radiance Ground: two known colors.

   function Encoded (Linear : Float) return Natural is
      package F is new Ada.Numerics.Generic_Elementary_Functions (Float);
      V : constant Float :=
        (if Linear <= 0.003_130_8 then 12.92 * Linear
         else 1.055 * F."**" (Linear, 1.0 / 2.4) - 0.055);
   begin
      return Natural (Float'Rounding (255.0 * V));
   end Encoded;
   --  The sRGB byte of a linear value in [0, 1] (IEC 61966-2-1), computed
   --  here from the standard's formula.

   function Image (N : Natural) return String is
     (Ada.Strings.Fixed.Trim (N'Image, Ada.Strings.Left));

   function Code (Layer : String; R, G, B : Float) return String is
     (Layer & ";2;" & Image (Encoded (R)) & ";" & Image (Encoded (G)) & ";"
      & Image (Encoded (B)));
   --  "38;2;R;G;B" (Layer "38": foreground) or "48;..." (background).

   function Same_Bytes (A, B : String) return Boolean is
      use type Byte_Array;
   begin
      return Ada.Directories.Exists (A) and then Ada.Directories.Exists (B)
        and then Read_File (A) = Read_File (B);
   end Same_Bytes;

   function Wait_For (Path : String; Seconds : Positive := 10) return String
   is ("for i in $(seq" & Positive'Image (100 * Seconds) & "); do test -f "
       & Path & " && break; sleep 0.01; done" & LF);
   --  A line of script that waits until Path exists (at most Seconds).

   function Value_After (Text, Name : String) return Integer is
      At_Name : constant Natural := Ada.Strings.Fixed.Index (Text, Name);
      Last    : Natural;
   begin
      if At_Name = 0 then
         return -1;
      end if;
      Last := At_Name + Name'Length - 1;
      while Last < Text'Last
        and then Text (Last + 1) in '0' .. '9'
      loop
         Last := Last + 1;
      end loop;
      if Last < At_Name + Name'Length then
         return -1;
      end if;
      return Integer'Value (Text (At_Name + Name'Length .. Last));
   end Value_After;
   --  The number written after the first Name in Text; -1 if none.

   function State_Passes (State : String) return String is
     ("python3 - " & State & " <<'EOF'" & LF
      & "import struct, sys" & LF
      & "d = open(sys.argv[1], 'rb').read()" & LF
      & "head = len(b'MDART-STATE 2\n') + 65" & LF
      & "w, h, per = struct.unpack('<3I', d[head:head + 12])" & LF
      & "spent = struct.unpack('<3d', d[head + 12:head + 36])" & LF
      & "p = struct.unpack('<%dI' % (w * h), d[head + 36:head + 36 + 4 * w * h])"
      & LF
      & "print('magic=%d pixels0=%d pixels1=%d others=%d spent_ms=%d'"
      & " % (d.startswith(b'MDART-STATE 2\n'), p.count(0), p.count(1),"
      & " len(p) - p.count(0) - p.count(1), int(1000 * spent[0])))" & LF
      & "EOF" & LF);
   --  A script that prints how many pixels of the state file State have
   --  had 0 passes, 1 pass, more, and the time it has spent (the format
   --  of Rendering.Control, read independently).

   ------------------------------------------------------------------------

   procedure Test_Interrupt_And_Resume (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene   : constant String := Noisy_Scene (32, 24);
      A       : constant String := Scratch ("live_resumed.png");
      B       : constant String := Scratch ("live_straight.png");
      C       : constant String := Scratch ("live_foreign.png");
      D       : constant String := Scratch ("live_junk.png");
      E       : constant String := Scratch ("live_twice.png");
      Options : constant String :=
        " --passes 100 --sampler random";
      Out_Put : constant String := Run_Script
        ("set -m; cd " & Ada.Directories.Current_Directory & LF
         & "rm -f " & A & " " & A & ".mdstate " & C & " " & C & ".mdstate"
         & " " & D & " " & D & ".mdstate " & E & " " & E & ".mdstate" & LF
         --  Three groups at once (the machine's waits overlap): the
         --  straight render, ...
         & "(" & Tool & " render " & Scene & " -o " & B & Options
         & " -q; echo straight=$?) &" & LF
         --  ... a second signal right after the first, ...
         & "(" & Tool & " render " & Scene & " -o " & E
         & " --spp 3000 --passes 2 --checkpoint 0.05 -q & p=$!" & LF
         & Wait_For (E)
         --  Rendering (a checkpoint written): the handlers are there.
         & "kill -INT $p; kill -TERM $p; wait $p; echo twice=$?" & LF
         & "test -f " & E & ".mdstate || echo nothing=ok) &" & LF
         --  ... and the interrupted render, resumed.
         & Tool & " render " & Scene & " -o " & A & Options
         & " --threads 2 --checkpoint 0.05 -q &" & LF
         & "p=$!" & LF
         & Wait_For (A & ".mdstate")
         --  A pass has ended and a checkpoint's state been saved.
         & "kill -INT $p; wait $p; echo interrupted=$?" & LF
         & "test -f " & A & ".mdstate && echo state=kept" & LF
         & "cp " & A & ".mdstate " & C & ".mdstate" & LF
         & "echo junk > " & D & ".mdstate" & LF
         & "(" & Tool & " render " & Scene & " -o " & C & Options
         & " --seed 7 --resume -q; echo foreign=$?) &" & LF
         & "(" & Tool & " render " & Scene & " -o " & D & Options
         & " --resume -q; echo junk=$?) &" & LF
         & Tool & " render " & Scene & " -o " & A & Options
         & " --threads 1 --checkpoint 100 -q --resume; echo resumed=$?" & LF
         & "test -f " & A & ".mdstate || echo state=removed" & LF
         & "wait" & LF);
   begin
      Assert (Has (Out_Put, "interrupted=130"),
              "SIGINT after the first checkpoint: exit status 130 (did the"
              & " render end before?): " & Out_Put);
      Assert (Has (Out_Put, "state=kept"),
              "the interrupted render leaves its state file: " & Out_Put);
      Assert (Has (Out_Put, "resumed=0") and then Has (Out_Put,
              "state=removed"),
              "--resume completes and removes the state file: " & Out_Put);
      Assert (Has (Out_Put, "straight=0"), "the straight render: "
              & Out_Put);
      Assert (Same_Bytes (A, B),
              "interrupted (2 threads) + resumed (1 thread) gives the"
              & " uninterrupted render's bytes (each pixel's sums are saved"
              & " exactly and continued with the next pass)");
      Assert (Has (Out_Put, "foreign=1")
              and then Has (Out_Put, "another render"),
              "a state file of other settings (--seed) is refused: "
              & Out_Put);
      Assert (Has (Out_Put, "twice=130") and then Has (Out_Put, "nothing=ok")
              and then Has (Out_Put, "interrupted again")
              and then not Has (Out_Put, "wrote the picture so far to " & E),
              "a second signal (SIGTERM right after SIGINT) exits at once"
              & " (130), writing no state: " & Out_Put);
      Assert (Has (Out_Put, "junk=1")
              and then Has (Out_Put, "not an M-DART state file"),
              "a file that is no state file is refused: " & Out_Put);
   end Test_Interrupt_And_Resume;

   procedure Test_Stop_Mid_Pass (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  One tile (16 × 12 pixels), one pass of many samples: SIGINT lands
      --  in the middle of the tile's only pass.
      Scene   : constant String :=
        Noisy_Scene (16, 12, 500, Name => "live_one_tile");
      R       : constant String := Scratch ("live_one_tile_straight.pfm");
      S       : constant String := Scratch ("live_one_tile.pfm");
      Out_Put : constant String := Run_Script
        ("set -m; rm -f " & R & " " & S & " " & S & ".mdstate" & LF
         & "(" & Tool & " render " & Scene & " -o " & R & " --threads 2 -q;"
         & " echo straight=$?) &" & LF
         --  At the same time as the others.
         & Tool & " render " & Scene & " -o " & S
         & " --threads 2 --checkpoint 0.02 -q & p=$!" & LF
         & Wait_For (S)
         --  The first checkpoint: 0.02 s into a pass of 0.25 s (checked
         --  build, one core).
         & "t0=$(date +%s%N); kill -INT $p; wait $p; echo stopped=$?" & LF
         & "echo delay_ms=$((($(date +%s%N) - t0) / 1000000))" & LF
         & State_Passes (S & ".mdstate")
         & Tool & " render " & Scene & " -o " & S
         & " --threads 1 --checkpoint 100 -q --resume; echo resumed=$?"
         & LF & "wait" & LF);
   begin
      Assert (Has (Out_Put, "straight=0") and then Has (Out_Put, "stopped=130")
              and then Has (Out_Put, "resumed=0"),
              "the straight, stopped and resumed renders: " & Out_Put);
      Assert (Has (Out_Put, "magic=1")
              and then Value_After (Out_Put, "pixels0=") > 0
              and then Value_After (Out_Put, "pixels1=") > 0
              and then Value_After (Out_Put, "others=") = 0,
              "stopped in the middle of the tile's pass: the state has"
              & " pixels with that pass and pixels without (the stop is"
              & " read per sample, not per tile): " & Out_Put);
      Assert (Value_After (Out_Put, "spent_ms=") > 0,
              "the state holds the time spent: " & Out_Put);
      Assert (Same_Bytes (R, S),
              "stopped mid-pass + resumed (on another thread count) = the"
              & " straight render without --checkpoint, PFM bytes: "
              & Out_Put);
   end Test_Stop_Mid_Pass;

   procedure Test_Checkpoint_Changes_Nothing (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  --checkpoint makes a render resumable (progressive, one pass):
      --  the picture must not change, whatever the sampler, at 1 sample
      --  per pixel (the pixel's centre) too.
      Scene : constant String := Noisy_Scene (16, 12, 1, Name => "live_tiny");

      type Variant is record
         Options, Added : access constant String;
      end record;
      Spp_1   : aliased constant String := " --spp 1";
      Random  : aliased constant String := " --spp 4 --sampler random";
      Sobol   : aliased constant String := " --spp 4 --sampler sobol";
      Jitter  : aliased constant String :=
        " --spp 4 --sampler multijittered";
      Kept    : aliased constant String := " --checkpoint 100";
      Pass    : aliased constant String := " --passes 1";
      Variants : constant array (1 .. 5) of Variant :=
        [(Spp_1'Access, Kept'Access), (Random'Access, Kept'Access),
         (Sobol'Access, Kept'Access), (Jitter'Access, Kept'Access),
         (Spp_1'Access, Pass'Access)];

      function Plain (I : Positive) return String is
        (Scratch ("live_plain_" & Image (I) & ".pfm"));
      function Other (I : Positive) return String is
        (Scratch ("live_other_" & Image (I) & ".pfm"));

      function Script return String is
         Text : Ada.Strings.Unbounded.Unbounded_String;
      begin
         for I in Variants'Range loop
            Ada.Strings.Unbounded.Append
              (Text,
               "rm -f " & Plain (I) & " " & Other (I) & LF
               & "(" & Tool & " render " & Scene & " -o " & Plain (I)
               & Variants (I).Options.all & " -q; echo plain" & Image (I)
               & "=$?) &" & LF
               & "(" & Tool & " render " & Scene & " -o " & Other (I)
               & Variants (I).Options.all & Variants (I).Added.all
               & " --threads 1 -q; echo other" & Image (I) & "=$?;"
               & " test -f " & Other (I) & ".mdstate || echo removed"
               & Image (I) & "=yes) &" & LF);
         end loop;
         return Ada.Strings.Unbounded.To_String (Text) & "wait" & LF;
      end Script;
      --  Every render at once (the machine's waits overlap).

      Out_Put : constant String := Run_Script (Script);
   begin
      for I in Variants'Range loop
         Assert (Has (Out_Put, "plain" & Image (I) & "=0")
                 and then Has (Out_Put, "other" & Image (I) & "=0")
                 and then Has (Out_Put, "removed" & Image (I) & "=yes"),
                 "the renders" & Variants (I).Options.all
                 & Variants (I).Added.all & ": " & Out_Put);
         Assert (Same_Bytes (Plain (I), Other (I)),
                 "the same picture (PFM bytes) with and without"
                 & Variants (I).Added.all & ":" & Variants (I).Options.all);
      end loop;
   end Test_Checkpoint_Changes_Nothing;

   procedure Test_Checkpoints_Valid (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene   : constant String := Noisy_Scene;
      P       : constant String := Scratch ("live_checkpoint.png");
      Out_Put : constant String := Run_Script
        ("rm -f " & P & LF
         & "python3 - " & P & " " & Tool & " " & Scene & " <<'EOF'" & LF
         & "import os, sys, zlib, struct, time, subprocess" & LF
         & "path, tool, scene = sys.argv[1:4]" & LF
         & "render = subprocess.Popen([tool, 'render', scene, '-o', path,"
         & " '--passes', '1000', '--time-limit', '0.5',"
         & " '--checkpoint', '0.05', '-q'])" & LF
         --  Started from here: python's start-up is not in the render's
         --  time.
         & "reads = bad = 0; seen = set()" & LF
         & "while render.poll() is None:" & LF
         & "    try: data = open(path, 'rb').read()" & LF
         & "    except FileNotFoundError: time.sleep(0.01); continue" & LF
         & "    reads += 1; ok = data[:8] == b'\x89PNG\r\n\x1a\n'" & LF
         & "    i, idat, end = 8, b'', False" & LF
         & "    while ok and i + 8 <= len(data):" & LF
         & "        n, kind = struct.unpack('>I4s', data[i:i+8])" & LF
         & "        body = data[i+8:i+8+n]" & LF
         & "        crc = data[i+8+n:i+12+n]" & LF
         & "        ok = len(crc) == 4 and struct.unpack('>I', crc)[0] =="
         & " zlib.crc32(kind + body)" & LF
         & "        if kind == b'IDAT': idat += body" & LF
         & "        if kind == b'IEND': end = True; break" & LF
         & "        i += 12 + n" & LF
         & "    try: ok = ok and end and len(zlib.decompress(idat)) > 0" & LF
         & "    except zlib.error: ok = False" & LF
         & "    bad += not ok; seen.add(hash(data))" & LF
         & "    time.sleep(0.02)" & LF
         & "print('reads=%d bad=%d versions=%d' % (reads, bad, len(seen)))"
         & LF & "print('status=%d' % render.returncode)" & LF
         & "EOF" & LF);
   begin
      Assert (Has (Out_Put, "status=0"), "the render: " & Out_Put);
      Assert (Has (Out_Put, " bad=0 "),
              "every read of the checkpoint file while it was rewritten"
              & " found a whole PNG (CRCs, IEND, zlib): " & Out_Put);
      declare
         V : constant Natural := Ada.Strings.Fixed.Index (Out_Put, "versions=");
         Versions : constant Natural :=
           (if V = 0 then 0
            else Natural'Value
                   (Out_Put (V + 9 .. Ada.Strings.Fixed.Index
                                        (Out_Put, "" & LF, V) - 1)));
      begin
         Assert (Versions >= 3,
                 "the checkpoint was rewritten during the render (3 or"
                 & " more different contents seen): " & Out_Put);
      end;
   end Test_Checkpoints_Valid;

   procedure Test_No_Display (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene   : constant String := Two_Colors_Scene;
      P       : constant String := Scratch ("live_no_display.png");
      Out_Put : constant String := Run_Script
        ("rm -f " & P & LF
         & "DISPLAY=:99 " & Tool & " render " & Scene & " -o " & P
         & " --preview -q 2> " & Scratch ("live_no_display.err")
         & "; echo status=$?" & LF
         & "echo lines=$(wc -l < " & Scratch ("live_no_display.err") & ")"
         & LF & "cat " & Scratch ("live_no_display.err") & LF
         & "env -u DISPLAY " & Tool & " render " & Scene & " -o " & P
         & " --preview -q; echo unset=$?" & LF);
   begin
      Assert (Has (Out_Put, "status=0"),
              "--preview with DISPLAY=:99 (nothing there) still renders,"
              & " exit 0: " & Out_Put);
      Assert (Has (Out_Put, "lines=1" & LF),
              "one line on standard error: " & Out_Put);
      Assert (Has (Out_Put, "window") or else Has (Out_Put, "GtkAda"),
              "the line says there is no window: " & Out_Put);
      Assert (Has (Out_Put, "unset=0"), "DISPLAY unset: " & Out_Put);
      Assert (Ada.Directories.Exists (P), "the picture is written");
   end Test_No_Display;

   procedure Test_Window (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene : constant String := Noisy_Scene;
      P     : constant String := Scratch ("live_window.png");
      Shot  : constant String := Scratch ("live_window_shot.png");
   begin
      if not Have ("Xvfb") or else not Have ("import") then
         Ada.Text_IO.Put_Line
           ("Live: window test skipped: Xvfb or ImageMagick's import is"
            & " not installed (apt-get install xvfb imagemagick)");
         return;
      end if;
      declare
         Out_Put : constant String := Run_Script
           ("rm -f " & P & " " & Shot & LF
            & "d=$((200 + $$ % 50)); Xvfb :$d -screen 0 640x480x24"
            & " -nolisten tcp >/dev/null 2>&1 & x=$!" & LF
            & "for i in $(seq 50); do xdpyinfo -display :$d >/dev/null"
            & " 2>&1 && break; sleep 0.1; done" & LF
            & "DISPLAY=:$d " & Tool & " render " & Scene & " -o " & P
            & " --spp 8 --preview --preview-hold 30 -q & p=$!" & LF
            & "for i in $(seq 100); do test -f " & P & " && break;"
            & " sleep 0.1; done" & LF
            & "sleep 0.3; DISPLAY=:$d import -window root PNG24:" & Shot
            & LF
            & "echo windows=$(DISPLAY=:$d xwininfo -root -children"
            & " | grep -c 'mdart:')" & LF
            & "kill -TERM $p; wait $p; echo status=$?" & LF
            & "echo after=$(DISPLAY=:$d xwininfo -root -children"
            & " | grep -c 'mdart:')" & LF
            & "kill $x; wait $x 2>/dev/null" & LF);
      begin
         if Has (Out_Put, "not available in this build") then
            Ada.Text_IO.Put_Line
              ("Live: window test skipped: the tool was built without"
               & " GtkAda (app/mdart.gpr; app/mdart_gtk.gpr has it)");
            return;
         end if;
         Assert (Has (Out_Put, "windows=1"),
                 "one mdart window while it shows the picture: " & Out_Put);
         Assert (Has (Out_Put, "status=0"),
                 "closed after the render (SIGTERM during --preview-hold):"
                 & " exit 0: " & Out_Put);
         Assert (Has (Out_Put, "after=0"), "no window left: " & Out_Put);
         declare
            Picture : constant Byte_Raster := PNG.Read (P);
            Screen  : constant Byte_Raster := PNG.Read (Shot);
            Zoom    : constant Positive := 512 / Picture.Width;
            --  The window shows a 64-pixel-wide picture 8 times larger.
            Worst   : Natural := 0;
         begin
            Assert (Screen.Width >= Zoom * Picture.Width
                    and then Screen.Height >= Zoom * Picture.Height,
                    "the screenshot is the whole screen");
            for Y in 0 .. Picture.Height - 1 loop
               for X in 0 .. Picture.Width - 1 loop
                  for C in 1 .. 3 loop
                     Worst := Natural'Max
                       (Worst,
                        abs (Integer (Picture.Sample (X, Y, C))
                             - Integer (Screen.Sample
                                  (Zoom * X + Zoom / 2, Zoom * Y + Zoom / 2,
                                   C))));
                  end loop;
               end loop;
            end loop;
            Assert (Worst <= 2,
                    "the window (at the top-left of the screen, the picture"
                    & " scaled" & Zoom'Image & " times) shows the output"
                    & " picture's pixels; worst difference" & Worst'Image);
         end;
      end;
   end Test_Window;

   procedure Test_Terminal (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene : constant String := Two_Colors_Scene;
      P     : constant String := Scratch ("live_terminal.png");
   begin
      if not Have ("tmux") then
         Ada.Text_IO.Put_Line
           ("Live: terminal test skipped: tmux is not installed");
         return;
      end if;
      declare
         Sock    : constant String := "mdart-live-test";
         Out_Put : constant String := Run_Script
           ("rm -f " & P & LF
            & "tm='tmux -L " & Sock & " -f /dev/null'" & LF
            & "$tm kill-server 2>/dev/null" & LF
            & "rm -f " & P & ".status" & LF
            & "$tm new-session -d -x 80 -y 24 ""bash -c 'trap : INT; "
            & Tool & " render " & Scene & " -o " & P
            & " --preview terminal --passes 100000 --checkpoint 100"
            & " --threads 1; echo status=\$? > " & P & ".status;"
            & " sleep 20'""" & LF
            --  bash traps SIGINT (to go on after mdart), mdart gets it.
            & "for i in $(seq 100); do $tm capture-pane -e -p | grep -q"
            & " '48;2;' && break; sleep 0.05; done; sleep 0.3" & LF
            --  Drawn once; then a refresh more (4 a second).
            & "echo ---running; $tm capture-pane -e -p" & LF
            & "echo cursor-running=$($tm display -p '#{cursor_flag}')" & LF
            & "$tm send-keys C-c" & LF
            & "for i in $(seq 100); do test -f " & P & ".status && break;"
            & " sleep 0.1; done; sleep 0.3" & LF
            & "cat " & P & ".status" & LF
            & "echo cursor-after=$($tm display -p '#{cursor_flag}')" & LF
            & "$tm kill-server" & LF);
         Running : constant String :=
           Out_Put (Ada.Strings.Fixed.Index (Out_Put, "---running")
                    .. Ada.Strings.Fixed.Index (Out_Put, "cursor-running"));
         First_Line : constant String :=
           Running (Running'First
                    .. Ada.Strings.Fixed.Index
                         (Running, "" & LF, Running'First + 12));
      begin
         Assert (Has (Running, Code ("38", Sky (1), Sky (2), Sky (3)))
                 and then Has (Running, Code ("48", Sky (1), Sky (2), Sky (3))),
                 "the sky's sRGB color " & Code ("38", Sky (1), Sky (2),
                 Sky (3)) & " drawn in half blocks (foreground and"
                 & " background): " & Running);
         Assert (Has (Running, Code ("38", Ground (1), Ground (2), Ground (3)))
                 and then Has (Running,
                               Code ("48", Ground (1), Ground (2), Ground (3))),
                 "the floor's sRGB color " & Code ("48", Ground (1),
                 Ground (2), Ground (3)) & " drawn: " & Running);
         Assert (Has (First_Line, Code ("38", Sky (1), Sky (2), Sky (3)))
                 and then not Has (First_Line,
                                   Code ("38", Ground (1), Ground (2),
                                         Ground (3))),
                 "the top line is all sky (the picture is upright): "
                 & First_Line);
         Assert (Has (Out_Put, "cursor-running=0"),
                 "the cursor is hidden while it draws: " & Out_Put);
         Assert (Has (Out_Put, "status=130"),
                 "Ctrl-C ends the render with status 130: " & Out_Put);
         Assert (Has (Out_Put, "cursor-after=1"),
                 "the cursor is shown again after Ctrl-C: " & Out_Put);
         Assert (Ada.Directories.Exists (P)
                 and then Ada.Directories.Exists (P & ".mdstate"),
                 "the picture so far and the state are written");
      end;
   end Test_Terminal;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Interrupt_And_Resume'Access,
                        "SIGINT, --resume: the uninterrupted bytes;"
                        & " foreign state refused");
      Register_Routine (T, Test_Stop_Mid_Pass'Access,
                        "SIGINT in the middle of a pass: per-pixel state,"
                        & " resumed = straight");
      Register_Routine (T, Test_Checkpoint_Changes_Nothing'Access,
                        "--checkpoint, --passes 1: the same picture");
      Register_Routine (T, Test_Checkpoints_Valid'Access,
                        "--checkpoint: always a valid PNG");
      Register_Routine (T, Test_No_Display'Access,
                        "--preview without a display");
      Register_Routine (T, Test_Window'Access,
                        "--preview window under Xvfb");
      Register_Routine (T, Test_Terminal'Access,
                        "--preview terminal under tmux");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      Result.Add_Test (M_Dart.Rendering.Control.Tests.Suite);
      --  The same features inside one process.
      return Result;
   end Suite;

end Mdart_Live_Tests;
