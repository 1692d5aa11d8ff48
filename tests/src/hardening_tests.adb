with Ada.Directories;
with Ada.Exceptions;
with Ada.Streams;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with Ada.Text_IO;
with AUnit.Test_Cases;   use AUnit.Test_Cases;
with GNAT.OS_Lib;
with M_Dart.Colors;
with M_Dart.Images;
with M_Dart.Images.PFM;
with M_Dart.Mesh_Files;
with M_Dart.Objects.Meshes;
with M_Dart.Scene_Files;
with M_Dart.Scenes;
with Test_Support;       use Test_Support;
with Tool_Runs;          use Tool_Runs;

package body Hardening_Tests is

   use AUnit.Test_Cases.Registration;
   use type Ada.Streams.Stream_Element_Offset;
   use type Ada.Directories.File_Kind;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Hardening"));

   subtype Run_Result is Tool_Runs.Run_Result;

   function Run (Arguments : String) return Run_Result is
     (Tool_Runs.Run (Arguments, Scratch ("hardening-output.txt")));

   function Bytes (Text : String) return M_Dart.Images.Byte_Array;

   procedure Write_Text (Path, Text : String) is
   begin
      M_Dart.Images.Write_File_Atomically (Path, Bytes (Text));
   end Write_Text;

   function Read_Text (Path : String) return String
     renames Tool_Runs.Read_Bytes;

   function Bytes (Text : String) return M_Dart.Images.Byte_Array is
      Result : M_Dart.Images.Byte_Array
        (1 .. Ada.Streams.Stream_Element_Offset (Text'Length));
   begin
      for I in Result'Range loop
         Result (I) := Ada.Streams.Stream_Element
           (Character'Pos (Text (Text'First + Integer (I) - 1)));
      end loop;
      return Result;
   end Bytes;

   function Part_Files (Folder : String) return Natural is
      use Ada.Directories;
      Search : Search_Type;
      Item   : Directory_Entry_Type;
      Count  : Natural := 0;
   begin
      Start_Search (Search, Folder, "*.part*");
      while More_Entries (Search) loop
         Get_Next_Entry (Search, Item);
         Count := Count + 1;
      end loop;
      End_Search (Search);
      return Count;
   end Part_Files;
   --  The temporary files of Write_File_Atomically left in Folder.

   Scene_Text : constant String :=
     "settings { resolution 4 4 samples 1 integrator raycast }" & ASCII.LF
     & "sphere { }" & ASCII.LF & "light point { }" & ASCII.LF;

   procedure Test_Output_Refusals (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene  : constant String := Scratch ("hardening_scene.mdart");
      Folder : constant String := Scratch ("hardening_folder");
      R      : Run_Result;
   begin
      Write_Text (Scene, Scene_Text);
      R := Run ("render " & Scene & " -q -o " & Scene);
      Assert (R.Status = 2, "-o naming the scene exits 2, not"
              & R.Status'Image & ": " & To_String (R.Output));
      Assert (Contains (To_String (R.Output), "is the scene file itself"),
              "the message says why: " & To_String (R.Output));
      Assert (Read_Text (Scene) = Scene_Text, "the scene is untouched");
      --  The same file by another name.
      R := Run ("render " & Scene & " -q -o "
                & Ada.Directories.Containing_Directory (Scene) & "/./"
                & Ada.Directories.Simple_Name (Scene));
      Assert (R.Status = 2 and then Read_Text (Scene) = Scene_Text,
              "-o DIR/./SCENE is the scene too: " & To_String (R.Output));
      if not Ada.Directories.Exists (Folder) then
         Ada.Directories.Create_Directory (Folder);
      end if;
      R := Run ("render " & Scene & " -q -o " & Folder);
      Assert (R.Status = 2 and then
                Contains (To_String (R.Output), "is a folder"),
              "-o naming a folder exits 2 with a message:" & R.Status'Image
              & " " & To_String (R.Output));
      Assert (Ada.Directories.Kind (Folder) = Ada.Directories.Directory,
              "the folder is still a folder");
   end Test_Output_Refusals;

   procedure Test_Failed_Write_Keeps_File (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Plain : constant String := Scratch ("hardening_plain.txt");
      Raised : Boolean := False;
   begin
      --  A file where a folder is expected: the write cannot be created.
      Write_Text (Plain, "earlier");
      begin
         M_Dart.Images.Write_File_Atomically
           (Plain & "/x.png", Bytes ("new"));
      exception
         when E : M_Dart.Images.Output_Error =>
            Raised := True;
            Assert (Contains (Ada.Exceptions.Exception_Message (E),
                              "cannot create"),
                    "the message says so: "
                    & Ada.Exceptions.Exception_Message (E));
      end;
      Assert (Raised, "writing under a plain file raises Output_Error");
      Assert (Read_Text (Plain) = "earlier", "the plain file is untouched");
      --  A folder as the output.
      Raised := False;
      begin
         M_Dart.Images.Write_File_Atomically
           (Ada.Directories.Containing_Directory (Plain), Bytes ("x"));
      exception
         when M_Dart.Images.Output_Error => Raised := True;
      end;
      Assert (Raised, "a folder as the output raises Output_Error");
      --  Under /proc nothing can be created.
      Raised := False;
      begin
         M_Dart.Images.Write_File_Atomically ("/proc/mdart.png", Bytes ("x"));
      exception
         when M_Dart.Images.Output_Error => Raised := True;
      end;
      Assert (Raised, "/proc/mdart.png raises Output_Error");
   end Test_Failed_Write_Keeps_File;

   procedure Test_Full_Disk (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Mount_Point : constant String := Scratch ("hardening_tmpfs");
      Target      : constant String := Mount_Point & "/picture.png";
      Success     : Boolean;
      Code        : Integer;
      Raised      : Boolean := False;
      Null_Log    : constant String := "/dev/null";
      function Command (Line : String) return Integer is
         Args : GNAT.OS_Lib.Argument_List_Access :=
           GNAT.OS_Lib.Argument_String_To_List (Line);
      begin
         GNAT.OS_Lib.Spawn (Args (Args'First).all,
                            Args (Args'First + 1 .. Args'Last), Null_Log,
                            Success, Code, Err_To_Out => True);
         GNAT.OS_Lib.Free (Args);
         return (if Success then Code else -1);
      end Command;
   begin
      if not Ada.Directories.Exists (Mount_Point) then
         Ada.Directories.Create_Directory (Mount_Point);
      end if;
      if Command ("/bin/mount -t tmpfs -o size=64k mdart-full "
                  & Mount_Point) /= 0
      then
         Ada.Text_IO.Put_Line
           ("Hardening: full disk: skipped (mount -t tmpfs not permitted)");
         return;
      end if;
      begin
         Write_Text (Target, "earlier picture");
         --  200 KB on a 64 KB file system: the write fails part way.
         M_Dart.Images.Write_File_Atomically
           (Target, Bytes ([1 .. 200_000 => 'x']));
      exception
         when E : M_Dart.Images.Output_Error =>
            Raised := True;
            Assert (Contains (Ada.Exceptions.Exception_Message (E),
                              "write failed"),
                    "the message says the write failed: "
                    & Ada.Exceptions.Exception_Message (E));
      end;
      declare
         Kept : constant String := Read_Text (Target);
         Left : constant Natural := Part_Files (Mount_Point);
      begin
         Code := Command ("/bin/umount " & Mount_Point);
         Assert (Raised, "a full disk raises Output_Error");
         Assert (Kept = "earlier picture",
                 "the earlier file is untouched, got" & Kept'Length'Image
                 & " bytes");
         Assert (Left = 0, "no temporary file is left:" & Left'Image);
      end;
   exception
      when others =>
         Code := Command ("/bin/umount " & Mount_Point);
         raise;
   end Test_Full_Disk;

   procedure Test_Render_Full_Disk (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Mount_Point : constant String := Scratch ("hardening_render_tmpfs");
      Target      : constant String := Mount_Point & "/picture.pfm";
      Scene       : constant String := Scratch ("hardening_big.mdart");
      Success     : Boolean;
      Code        : Integer;
      function Command (Line : String) return Integer is
         Args : GNAT.OS_Lib.Argument_List_Access :=
           GNAT.OS_Lib.Argument_String_To_List (Line);
      begin
         GNAT.OS_Lib.Spawn (Args (Args'First).all,
                            Args (Args'First + 1 .. Args'Last), "/dev/null",
                            Success, Code, Err_To_Out => True);
         GNAT.OS_Lib.Free (Args);
         return (if Success then Code else -1);
      end Command;
   begin
      if not Ada.Directories.Exists (Mount_Point) then
         Ada.Directories.Create_Directory (Mount_Point);
      end if;
      if Command ("/bin/mount -t tmpfs -o size=64k mdart-render-full "
                  & Mount_Point) /= 0
      then
         Ada.Text_IO.Put_Line ("Hardening: render on a full disk: skipped"
                               & " (mount -t tmpfs not permitted)");
         return;
      end if;
      --  A 128 x 128 PFM is 196 KB: more than the 64 KB file system.
      Write_Text (Scene, "settings { resolution 128 128 samples 1"
                  & " integrator raycast }" & ASCII.LF & "sphere { }"
                  & ASCII.LF & "light point { }" & ASCII.LF);
      Write_Text (Target, "earlier picture");
      declare
         Full : constant Run_Result :=
           Run ("render " & Scene & " -q -o " & Target);
         Kept : constant String := Read_Text (Target);
         Left : constant Natural := Part_Files (Mount_Point);
         Read_Only : Run_Result;
      begin
         Code := Command ("/bin/mount -o remount,ro " & Mount_Point);
         Read_Only := Run ("render " & Scene & " -q --resolution 4x4 -o "
                           & Target);
         declare
            Still : constant String := Read_Text (Target);
         begin
            Code := Command ("/bin/umount " & Mount_Point);
            Assert (Full.Status = 1
                    and then Contains (To_String (Full.Output),
                                       "error: " & Target & ": write failed:"
                                       & " No space left on device")
                    and then Contains (To_String (Full.Output), "untouched"),
                    "a render into a full disk exits 1 with one clear"
                    & " message:" & Full.Status'Image & " "
                    & To_String (Full.Output));
            Assert (Kept = "earlier picture" and then Left = 0,
                    "the earlier picture is whole and no temporary file is"
                    & " left:" & Kept'Length'Image & Left'Image);
            Assert (Read_Only.Status = 1
                    and then Contains (To_String (Read_Only.Output),
                                       "Read-only file system")
                    and then Still = "earlier picture",
                    "a read-only folder: exit 1, the earlier file kept:"
                    & Read_Only.Status'Image & " "
                    & To_String (Read_Only.Output));
         end;
      end;
   exception
      when others =>
         Code := Command ("/bin/umount " & Mount_Point);
         raise;
   end Test_Render_Full_Disk;

   procedure Test_Radiosity_Huge_Corner (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  Found by AFL++ (fuzz_radiosity): a solution whose first patch has
      --  a corner at x = 1e300 overflowed the corner averaging (and a
      --  patch's lengths), a solve time of 1e300 overflowed Duration.
      Scene    : constant String := Scratch ("hardening_rad.mdart");
      Solution : constant String := Scratch ("hardening_rad.mdrad");
      Picture  : constant String := Scratch ("hardening_rad.pfm");
      R        : Run_Result;

      procedure Solve_And_Spoil (Value_At : Natural);
      --  Solve Scene into Solution, then overwrite the 64-bit value
      --  Value_At places after the magic line, the hash and the patch
      --  count with 1e300.

      procedure Solve_And_Spoil (Value_At : Natural) is
      begin
         R := Run ("render " & Scene & " -q -o " & Picture
                   & " --save-radiosity " & Solution);
         Assert (R.Status = 0, "the solve: " & To_String (R.Output));
         declare
            Data : constant String := Read_Text (Solution);
            Huge : constant String :=
              --  1e300, a little-endian IEEE 754 double (7E37E43C8800759C)
              Character'Val (16#9C#) & Character'Val (16#75#)
              & Character'Val (16#00#) & Character'Val (16#88#)
              & Character'Val (16#3C#) & Character'Val (16#E4#)
              & Character'Val (16#37#) & Character'Val (16#7E#);
            First : constant Positive :=
              Data'First + 19 + 8 + 8 + Value_At * 8;
         begin
            Write_Text (Solution, Data (Data'First .. First - 1) & Huge
                        & Data (First + 8 .. Data'Last));
         end;
      end Solve_And_Spoil;
   begin
      Write_Text (Scene, "settings { resolution 6 4 samples 1 integrator"
                  & " radiosity radiosity { patch_size 2 iterations 4"
                  & " final_gather false } }" & ASCII.LF
                  & "rectangle { corner (-1, 0, -1) edge1 (2, 0, 0) edge2"
                  & " (0, 0, 2) }" & ASCII.LF
                  & "rectangle { corner (-0.3, 1.9, -0.3) edge1 (0.6, 0, 0)"
                  & " edge2 (0, 0, 0.6) material emissive { color (1, 1, 1)"
                  & " } }" & ASCII.LF);
      Solve_And_Spoil (Value_At => 7);
      --  The magic line, the hash, the patch count, 7 header values: the
      --  first patch's first corner's x.
      R := Run ("render " & Scene & " -q -o " & Picture
                & " --load-radiosity " & Solution);
      Assert (R.Status = 1
              and then Contains (To_String (R.Output), "out of range")
              and then not Contains (To_String (R.Output), "ERROR"),
              "a corner at 1e300: refused, no exception:"
              & R.Status'Image & " " & To_String (R.Output));
      --  The same for the solve's time, the 7th header value (it
      --  overflowed Duration).
      Solve_And_Spoil (Value_At => 6);
      R := Run ("render " & Scene & " -q -o " & Picture
                & " --load-radiosity " & Solution);
      Assert (R.Status = 1
              and then Contains (To_String (R.Output), "time is out of range"),
              "a solve time of 1e300: refused:" & R.Status'Image & " "
              & To_String (R.Output));
   end Test_Radiosity_Huge_Corner;

   procedure Test_Picture_Size_Limit (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene  : constant String := Scratch ("hardening_size.mdart");
      Output : constant String := Scratch ("hardening_size.png");
      R      : Run_Result;
   begin
      --  65536 x 65536 is what the scene syntax allows: 4.3e9 pixels.
      Write_Text (Scene, "settings { resolution 65536 65536 }"
                  & ASCII.LF & "sphere { }" & ASCII.LF);
      if Ada.Directories.Exists (Output) then
         Ada.Directories.Delete_File (Output);
      end if;
      R := Run ("render " & Scene & " -q -o " & Output);
      Assert (R.Status = 1, "a 65536x65536 picture exits 1, not"
              & R.Status'Image & ": " & To_String (R.Output));
      Assert (Contains (To_String (R.Output), "larger than the limit")
              and then Contains (To_String (R.Output), "M_DART_MAX_PIXELS")
              and then Contains (To_String (R.Output), "320 GB"),
              "the message gives the memory (2^32 x 80 bytes / 2^30) and"
              & " the way out: " & To_String (R.Output));
      Assert (not Ada.Directories.Exists (Output), "no picture is written");
      --  The setting lowers (or raises) it.
      Write_Text (Scene, Scene_Text);
      GNAT.OS_Lib.Setenv ("M_DART_MAX_PIXELS", "15");
      R := Run ("render " & Scene & " -q -o " & Output);
      GNAT.OS_Lib.Setenv ("M_DART_MAX_PIXELS", "");
      Assert (R.Status = 1 and then Contains (To_String (R.Output),
                                              "limit of 15 pixels"),
              "M_DART_MAX_PIXELS=15 refuses 4x4: " & To_String (R.Output));
      R := Run ("render " & Scene & " -q -o " & Output);
      Assert (R.Status = 0 and then Ada.Directories.Exists (Output),
              "4x4 renders within the default limit: "
              & To_String (R.Output));
   end Test_Picture_Size_Limit;

   procedure Test_Nesting_Limit (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W     : M_Dart.Scenes.World;
      Depth : constant := 100_000;
   begin
      M_Dart.Scene_Files.Load_String
        ("let x = " & [1 .. Depth => '('] & "1" & [1 .. Depth => ')'],
         "deep.mdart", W);
      Assert (False, "100000 nested parentheses are accepted");
   exception
      when E : M_Dart.Scene_Files.Scene_Error =>
         Assert (Contains (Ada.Exceptions.Exception_Message (E),
                           "deep.mdart:1:")
                 and then Contains (Ada.Exceptions.Exception_Message (E),
                                    "nested too deeply"),
                 "the nesting limit, with its position: "
                 & Ada.Exceptions.Exception_Message (E));
   end Test_Nesting_Limit;

   procedure Test_PLY_Count_Against_Size (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Path      : constant String := Scratch ("hardening_big.ply");
      Data      : M_Dart.Objects.Meshes.Mesh_Data;
      Materials : M_Dart.Mesh_Files.Material_Vectors.Vector;
      Stats     : M_Dart.Mesh_Files.Load_Statistics;
   begin
      --  500 million vertices announced, three given.
      Write_Text (Path, "ply" & ASCII.LF & "format ascii 1.0" & ASCII.LF
                  & "element vertex 500000000" & ASCII.LF
                  & "property float x" & ASCII.LF & "property float y"
                  & ASCII.LF & "property float z" & ASCII.LF
                  & "element face 1" & ASCII.LF
                  & "property list uchar int vertex_indices" & ASCII.LF
                  & "end_header" & ASCII.LF & "0 0 0" & ASCII.LF & "1 0 0"
                  & ASCII.LF & "0 1 0" & ASCII.LF & "3 0 1 2" & ASCII.LF);
      M_Dart.Mesh_Files.Load (Path, Data, Materials, Stats);
      Assert (False, "a PLY file announcing 5e8 vertices is accepted");
   exception
      when E : M_Dart.Mesh_Files.Mesh_Error =>
         Assert (Contains (Ada.Exceptions.Exception_Message (E),
                           "hardening_big.ply"),
                 "a Mesh_Error naming the file (not Storage_Error): "
                 & Ada.Exceptions.Exception_Message (E));
   end Test_PLY_Count_Against_Size;

   procedure Test_Degenerate_Warning (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : M_Dart.Scenes.World;
   begin
      --  Two triangles with area and two without (a repeated corner, three
      --  points on a line).
      M_Dart.Scene_Files.Load_String
        ("mesh { points [(0, 0, 0), (1, 0, 0), (0, 1, 0), (2, 0, 0)]"
         & " faces [(0, 1, 2), (0, 1, 1), (0, 1, 3), (2, 1, 0)] }",
         "degenerate.mdart", W);
      Assert (Natural (W.Warnings.Length) = 1,
              "one warning, got" & W.Warnings.Length'Image);
      Assert (Contains (To_String (W.Warnings.First_Element),
                        "degenerate.mdart:1:")
              and then Contains (To_String (W.Warnings.First_Element),
                        "warning: the mesh has 2"
                        & " degenerate triangles (no area), dropped; 2 kept"),
              "the warning counts them: "
              & To_String (W.Warnings.First_Element));
   end Test_Degenerate_Warning;

   procedure Test_No_NaN_Output (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Scene   : constant String := Scratch ("hardening_nan.mdart");
      Picture : constant String := Scratch ("hardening_nan.pfm");
      Stats   : constant String := Scratch ("hardening_nan.json");
      R       : Run_Result;
   begin
      --  A light of 1e308 W/sr on a Phong surface of color 1e300: the
      --  Whitted integrator's products overflow to infinities (and
      --  infinity times zero to NaN) where the light shines.
      Write_Text (Scene, "settings { resolution 8 8 samples 1 integrator"
                  & " whitted }" & ASCII.LF
                  & "sphere { material phong { color (1e300, 1e300, 1e300)"
                  & " } }" & ASCII.LF
                  & "light point { position (0, 0, 1.5) intensity 1e308 }"
                  & ASCII.LF);
      R := Run ("render " & Scene & " -q -o " & Picture & " --stats "
                & Stats);
      Assert (R.Status = 0, "the render: " & To_String (R.Output));
      declare
         Img : constant M_Dart.Images.Image :=
           M_Dart.Images.PFM.Read (Picture);
         Bad : Natural := 0;
      begin
         for Y in 0 .. M_Dart.Images.Height (Img) - 1 loop
            for X in 0 .. M_Dart.Images.Width (Img) - 1 loop
               if not M_Dart.Colors.Is_Finite (M_Dart.Images.Get (Img, X, Y))
               then
                  Bad := Bad + 1;
               end if;
            end loop;
         end loop;
         Assert (Bad = 0, "no NaN or infinity in the PFM:" & Bad'Image
                 & " pixels are");
      end;
      Assert (not Contains (Read_Text (Stats), """discarded_samples"":0")
              and then Contains (Read_Text (Stats), """discarded_samples"":"),
              "the discarded samples are counted in the statistics: "
              & Read_Text (Stats));
   end Test_No_NaN_Output;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Output_Refusals'Access,
                        "-o naming the scene or a folder is refused");
      Register_Routine (T, Test_Failed_Write_Keeps_File'Access,
                        "an uncreatable output leaves the earlier file");
      Register_Routine (T, Test_Full_Disk'Access,
                        "a full disk leaves the earlier file (tmpfs)");
      Register_Routine (T, Test_Render_Full_Disk'Access,
                        "mdart render on a full or read-only tmpfs");
      Register_Routine (T, Test_Radiosity_Huge_Corner'Access,
                        "a radiosity file with a corner at 1e300");
      Register_Routine (T, Test_Picture_Size_Limit'Access,
                        "picture size limit, M_DART_MAX_PIXELS");
      Register_Routine (T, Test_Nesting_Limit'Access,
                        "expression nesting limit");
      Register_Routine (T, Test_PLY_Count_Against_Size'Access,
                        "PLY count beyond the file size");
      Register_Routine (T, Test_Degenerate_Warning'Access,
                        "degenerate triangles dropped with a warning");
      Register_Routine (T, Test_No_NaN_Output'Access,
                        "no NaN reaches a picture, counted");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end Hardening_Tests;
