with Ada.Directories;
with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Strings.Fixed;
with Ada.Text_IO;
with AUnit.Test_Cases;   use AUnit.Test_Cases;
with GNAT.OS_Lib;
with M_Dart.Images;      use M_Dart.Images;
with M_Dart.Images.PNG;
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

   function Noisy_Scene return String is
      Path : constant String := Scratch ("live_noisy.mdart");
   begin
      Write_Text (Path,
        "settings { resolution 64 48  samples 2  integrator path"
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
   --  A path-traced scene whose every pass differs (noise).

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
      return Read_File (A) = Read_File (B);
   end Same_Bytes;

   ------------------------------------------------------------------------

   procedure Test_Interrupt_And_Resume (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene   : constant String := Noisy_Scene;
      A       : constant String := Scratch ("live_resumed.png");
      B       : constant String := Scratch ("live_straight.png");
      C       : constant String := Scratch ("live_foreign.png");
      Options : constant String :=
        " --passes 150 --threads 2 --sampler random";
      Out_Put : constant String := Run_Script
        ("set -m; cd " & Ada.Directories.Current_Directory & LF
         & "rm -f " & A & " " & A & ".mdstate " & C & ".mdstate" & LF
         & Tool & " render " & Scene & " -o " & A & Options
         & " --checkpoint 100 -q &" & LF
         & "p=$!; sleep 0.5; kill -INT $p; wait $p; echo interrupted=$?"
         & LF
         & "test -f " & A & ".mdstate && echo state=kept" & LF
         & "cp " & A & ".mdstate " & C & ".mdstate" & LF
         & Tool & " render " & Scene & " -o " & A & Options
         & " --checkpoint 100 -q --resume; echo resumed=$?" & LF
         & "test -f " & A & ".mdstate || echo state=removed" & LF
         & Tool & " render " & Scene & " -o " & B & Options
         & " -q; echo straight=$?" & LF
         & Tool & " render " & Scene & " -o " & C & Options
         & " --seed 7 --resume -q; echo foreign=$?" & LF
         & "echo junk > " & C & ".mdstate" & LF
         & Tool & " render " & Scene & " -o " & C & Options
         & " --resume -q; echo junk=$?" & LF
         & "rm -f " & C & " " & C & ".mdstate" & LF
         & Tool & " render " & Scene & " -o " & C
         & " --spp 3000 --passes 2 --checkpoint 100 -q & p=$!" & LF
         & "sleep 0.4; kill -INT $p; sleep 0.2; kill -INT $p; wait $p;"
         & " echo twice=$?" & LF
         & "ls " & C & " " & C & ".mdstate 2>/dev/null || echo nothing=ok"
         & LF);
   begin
      Assert (Has (Out_Put, "interrupted=130"),
              "SIGINT after 0.5 s: exit status 130 (did the render end"
              & " before?): " & Out_Put);
      Assert (Has (Out_Put, "state=kept"),
              "the interrupted render leaves its state file: " & Out_Put);
      Assert (Has (Out_Put, "resumed=0") and then Has (Out_Put,
              "state=removed"),
              "--resume completes and removes the state file: " & Out_Put);
      Assert (Has (Out_Put, "straight=0"), "the straight render: "
              & Out_Put);
      Assert (Same_Bytes (A, B),
              "interrupted + resumed gives the uninterrupted render's bytes"
              & " (each pixel's sums are saved exactly and continued with"
              & " the next pass)");
      Assert (Has (Out_Put, "foreign=1")
              and then Has (Out_Put, "another render"),
              "a state file of other settings (--seed) is refused: "
              & Out_Put);
      Assert (Has (Out_Put, "twice=130") and then Has (Out_Put, "nothing=ok")
              and then Has (Out_Put, "interrupted again"),
              "a second SIGINT while the tiles under way finish exits at"
              & " once (130), writing nothing: " & Out_Put);
      Assert (Has (Out_Put, "junk=1")
              and then Has (Out_Put, "not an M-DART state file"),
              "a file that is no state file is refused: " & Out_Put);
   end Test_Interrupt_And_Resume;

   procedure Test_Checkpoints_Valid (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene   : constant String := Noisy_Scene;
      P       : constant String := Scratch ("live_checkpoint.png");
      Out_Put : constant String := Run_Script
        ("set -m; rm -f " & P & LF
         & Tool & " render " & Scene & " -o " & P
         & " --passes 1000 --time-limit 1.0 --checkpoint 0.1 -q &" & LF
         & "p=$!" & LF
         & "python3 - " & P & " $p <<'EOF'" & LF
         & "import os, sys, zlib, struct, time" & LF
         & "path, pid = sys.argv[1], int(sys.argv[2])" & LF
         & "reads = bad = 0; seen = set()" & LF
         & "def alive():" & LF
         & "    try: os.kill(pid, 0); return True" & LF
         & "    except OSError: return False" & LF
         & "while alive():" & LF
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
         & LF & "EOF" & LF
         & "wait $p; echo status=$?" & LF);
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
            & "sleep 0.5; DISPLAY=:$d import -window root PNG24:" & Shot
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
            & "sleep 1" & LF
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
      return Result;
   end Suite;

end Mdart_Live_Tests;
