with Ada.Directories;
with Ada.Exceptions;
with Ada.Streams;
with Ada.Strings;
with Ada.Strings.Fixed;
with AUnit.Test_Cases;   use AUnit.Test_Cases;
with GNAT.OS_Lib;
with M_Dart.Images;
with M_Dart.Images.Files;
with M_Dart.Mesh_Files;
with M_Dart.Objects.Meshes;
with M_Dart.Scene_Files;
with M_Dart.Scenes;
with Test_Support;       use Test_Support;
with Tool_Runs;

package body M_Dart.Limits.Tests is

   use AUnit.Test_Cases.Registration;
   use type Ada.Streams.Stream_Element_Offset;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Limits"));

   LF : constant Character := ASCII.LF;

   function Contains (Where, Part : String) return Boolean
     renames Tool_Runs.Contains;

   procedure Set (L : Limit; Value : String) is
   begin
      GNAT.OS_Lib.Setenv (Variable (L), Value);
      Reload;
   end Set;
   --  The variable of L set to Value ("" unsets it), and read.

   procedure Unset_All is
   begin
      for L in Limit loop
         GNAT.OS_Lib.Setenv (Variable (L), "");
      end loop;
      Reload;
   end Unset_All;

   procedure Write_Text (Path, Text : String) is
      Data : M_Dart.Images.Byte_Array
        (1 .. Ada.Streams.Stream_Element_Offset (Text'Length));
   begin
      for I in Data'Range loop
         Data (I) := Character'Pos (Text (Text'First + Integer (I) - 1));
      end loop;
      M_Dart.Images.Write_File_Atomically (Path, Data);
   end Write_Text;

   function Folder return String is
     (Ada.Directories.Containing_Directory (Scratch ("limits_probe")));
   --  The tests' scratch folder.

   function Scene_Refusal (Text : String) return String is
      W : M_Dart.Scenes.World;
   begin
      M_Dart.Scene_Files.Load_String (Text, "limits.mdart", W, Folder);
      return "";
   exception
      when E : M_Dart.Scene_Files.Scene_Error =>
         return Ada.Exceptions.Exception_Message (E);
   end Scene_Refusal;
   --  "" when the scene Text loads, else the message (the scene is
   --  "limits.mdart" in the scratch folder).

   function Mesh_Refusal (Path : String) return String is
      Data      : M_Dart.Objects.Meshes.Mesh_Data;
      Materials : M_Dart.Mesh_Files.Material_Vectors.Vector;
      Stats     : M_Dart.Mesh_Files.Load_Statistics;
   begin
      M_Dart.Mesh_Files.Load (Path, Data, Materials, Stats);
      return "";
   exception
      when E : M_Dart.Mesh_Files.Mesh_Error =>
         return Ada.Exceptions.Exception_Message (E);
   end Mesh_Refusal;

   procedure Check_Limit
     (L : Limit; Text, Low, High, Expected : String;
      Where : String := "limits.mdart:")
   is
      Message : constant String := (if Low = "" then Scene_Refusal (Text)
                                    else "");
   begin
      --  (Low = "": the default is the one that refuses.)
      if Low /= "" then
         Set (L, Low);
      end if;
      declare
         Refused : constant String :=
           (if Low = "" then Message else Scene_Refusal (Text));
      begin
         Set (L, High);
         declare
            Raised : constant String := Scene_Refusal (Text);
         begin
            Unset_All;
            Assert (Contains (Refused, Where)
                    and then Contains (Refused, Expected)
                    and then Contains (Refused, "set " & Variable (L)
                                       & " to raise it"),
                    Variable (L) & ": the refusal has its position, '"
                    & Expected & "' and the variable: " & Refused);
            Assert (Raised = "", Variable (L) & "=" & High
                    & " lets the scene through: " & Raised);
         end;
      end;
   exception
      when others =>
         Unset_All;
         raise;
   end Check_Limit;
   --  The scene Text is refused with L at Low (or at its default when Low
   --  is ""), with a message containing Where (the position) and
   --  Expected, and accepted with L at High.

   ------------------------------------------------------------------------

   procedure Test_Values (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Unset_All;
      for L in Limit loop
         Assert (Value (L) = Default (L), Variable (L) & " unset: default");
      end loop;
      Assert (Problem = "", "no problem when nothing is set");
      Set (Nesting_Depth, "7");
      Assert (Value (Nesting_Depth) = 7, "M_DART_MAX_NESTING=7 read");
      Set (Nesting_Depth, "lots");
      Assert (Value (Nesting_Depth) = Default (Nesting_Depth)
              and then Contains (Problem, "M_DART_MAX_NESTING=lots is not"
                                 & " a whole number"),
              "a bad value keeps the default and is reported: " & Problem);
      Set (Nesting_Depth, "0");
      Assert (Value (Nesting_Depth) = Default (Nesting_Depth)
              and then Problem /= "", "0 is no limit: refused");
      Unset_All;
   exception
      when others =>
         Unset_All;
         raise;
   end Test_Values;

   procedure Test_Expression_Nesting (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Depth : constant := 300;
   begin
      Check_Limit
        (Nesting_Depth,
         "let x = " & [1 .. Depth => '('] & "1" & [1 .. Depth => ')'] & LF,
         "", "1000", "nested too deeply (more than 200 levels");
   end Test_Expression_Nesting;

   procedure Test_CSG_Nesting (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Depth : constant := 60;
      function Nest (N : Natural) return String is
        (if N = 0 then "sphere { } sphere { }"
         else "union { " & Nest (N - 1) & " sphere { } }");
   begin
      Check_Limit (Nesting_Depth, Nest (Depth) & LF, "50", "100",
                   "nested too deeply (more than 50 levels");
   end Test_CSG_Nesting;

   procedure Test_Include_Depth (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Files : constant := 70;
      function Name (K : Positive) return String is
        ("limits_inc_" & Ada.Strings.Fixed.Trim (K'Image, Ada.Strings.Left)
         & ".mdart");
   begin
      for K in 1 .. Files loop
         Write_Text (Folder & "/" & Name (K),
                     (if K < Files then "include """ & Name (K + 1) & """"
                      else "sphere { }") & LF);
      end loop;
      Check_Limit (Include_Depth, "include """ & Name (1) & """" & LF,
                   "", "100", "includes are nested too deeply (more than"
                   & " 64 levels", Name (Files - 7) & ":1:9:");
   end Test_Include_Depth;

   procedure Test_Include_Count (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Leaf : constant String := "limits_leaf.mdart";
      Text : constant String :=
        "include """ & Leaf & """" & LF & "include """ & Leaf & """" & LF
        & "include """ & Leaf & """" & LF & "include """ & Leaf & """" & LF
        & "include """ & Leaf & """" & LF & "include """ & Leaf & """" & LF
        & "sphere { }" & LF;
   begin
      Write_Text (Folder & "/" & Leaf, "// nothing" & LF);
      Check_Limit (Include_Count, Text, "5", "6",
                   "too many includes (more than 5 in the scene");
   end Test_Include_Count;

   procedure Test_Loop_Passes (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      Check_Limit (Loop_Passes,
                   "for i in 0 .. 149 { sphere { radius 0.1 } }" & LF,
                   "100", "150", "this loop would make 150 passes");
      Check_Limit (Loop_Passes, "for i in 0 .. 1999999 { }" & LF, "",
                   "2000000", "this loop would make 2000000 passes");
   end Test_Loop_Passes;

   procedure Test_Mesh_Elements (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      PLY : constant String := Scratch ("limits_small.ply");
      OBJ : constant String := Scratch ("limits_small.obj");
   begin
      Write_Text (PLY, "ply" & LF & "format ascii 1.0" & LF
                  & "element vertex 4" & LF & "property float x" & LF
                  & "property float y" & LF & "property float z" & LF
                  & "element face 2" & LF
                  & "property list uchar int vertex_indices" & LF
                  & "end_header" & LF & "0 0 0" & LF & "1 0 0" & LF
                  & "0 1 0" & LF & "1 1 0" & LF & "3 0 1 2" & LF
                  & "3 1 3 2" & LF);
      Write_Text (OBJ, "v 0 0 0" & LF & "v 1 0 0" & LF & "v 0 1 0" & LF
                  & "v 1 1 0" & LF & "f 1 2 3" & LF & "f 2 4 3" & LF);
      Set (Mesh_Elements, "3");
      declare
         Ply_Refused : constant String := Mesh_Refusal (PLY);
         Obj_Refused : constant String := Mesh_Refusal (OBJ);
      begin
         Set (Mesh_Elements, "4");
         declare
            Ply_Raised : constant String := Mesh_Refusal (PLY);
            Obj_Raised : constant String := Mesh_Refusal (OBJ);
         begin
            Unset_All;
            Assert (Contains (Ply_Refused, "limits_small.ply:3:")
                    and then Contains (Ply_Refused, "element 'vertex'"
                                       & " declares 4 items, more than the"
                                       & " limit of 3")
                    and then Contains (Ply_Refused, "M_DART_MAX_MESH_ELEMENTS"),
                    "PLY over the limit: " & Ply_Refused);
            Assert (Contains (Obj_Refused, "limits_small.obj:4:")
                    and then Contains (Obj_Refused, "more than 3 vertices")
                    and then Contains (Obj_Refused, "M_DART_MAX_MESH_ELEMENTS"),
                    "OBJ over the limit: " & Obj_Refused);
            Assert (Ply_Raised = "" and then Obj_Raised = "",
                    "raised to 4, both load: " & Ply_Raised & Obj_Raised);
         end;
      end;
   exception
      when others =>
         Unset_All;
         raise;
   end Test_Mesh_Elements;

   procedure Test_Memory (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Picture : constant String := Scratch ("limits_64.pfm");
      Header  : constant String := "PF" & LF & "64 64" & LF & "-1.0" & LF;
      Data    : M_Dart.Images.Byte_Array
        (1 .. Header'Length + 64 * 64 * 12) := [others => 0];
      Scene   : constant String := Scratch ("limits_memory.mdart");
      Output  : constant String := Scratch ("limits_memory.pfm");

      function Picture_Refusal return String is
         Img : M_Dart.Images.Image;
      begin
         Img := M_Dart.Images.Files.Read (Picture);
         return (if M_Dart.Images.Width (Img) = 64 then "" else "size");
      exception
         when E : M_Dart.Images.Format_Error =>
            return Ada.Exceptions.Exception_Message (E);
      end Picture_Refusal;

      function Run (Arguments : String) return Tool_Runs.Run_Result is
        (Tool_Runs.Run (Arguments, Scratch ("limits-output.txt")));
   begin
      for I in 1 .. Header'Length loop
         Data (Ada.Streams.Stream_Element_Offset (I)) :=
           Character'Pos (Header (I));
      end loop;
      M_Dart.Images.Write_File_Atomically (Picture, Data);
      Write_Text (Scene, "settings { resolution 4 4 samples 1 integrator"
                  & " raycast }" & LF & "sphere { }" & LF
                  & "light point { }" & LF);
      if Ada.Directories.Exists (Output) then
         Ada.Directories.Delete_File (Output);
      end if;
      --  64 x 64 x 12 bytes = 49152; a 4 x 4 render, 16 x 80 = 1280.
      Set (Memory_Bytes, "1000");
      declare
         Refused : constant String := Picture_Refusal;
         R       : constant Tool_Runs.Run_Result :=
           Run ("render " & Scene & " -q -o " & Output);
         Written : constant Boolean := Ada.Directories.Exists (Output);
      begin
         Set (Memory_Bytes, "49152");
         declare
            Raised : constant String := Picture_Refusal;
            R2     : constant Tool_Runs.Run_Result :=
              Run ("render " & Scene & " -q -o " & Output);
         begin
            Unset_All;
            Assert (Contains (Refused, "limits_64.pfm")
                    and then Contains (Refused, "a 64 x 64 image needs 49152"
                                       & " bytes of memory, more than the"
                                       & " limit of 1000")
                    and then Contains (Refused, "set M_DART_MAX_MEMORY to"
                                       & " raise it"),
                    "the picture over the memory limit: " & Refused);
            Assert (Raised = "", "raised, it loads: " & Raised);
            Assert (R.Status = 1 and then not Written
                    and then Tool_Runs.Contains (R, "M_DART_MAX_MEMORY"),
                    "a render over the memory limit exits 1, writing"
                    & " nothing:" & R.Status'Image & " "
                    & Tool_Runs.Text (R));
            Assert (R2.Status = 0 and then Ada.Directories.Exists (Output),
                    "raised, it renders: " & Tool_Runs.Text (R2));
         end;
      end;
   exception
      when others =>
         Unset_All;
         raise;
   end Test_Memory;

   procedure Test_PLY_Declared_Beyond_File (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Ascii  : constant String := Scratch ("limits_billion.ply");
      Binary : constant String := Scratch ("limits_billion_le.ply");
   begin
      Unset_All;
      Write_Text (Ascii, "ply" & LF & "format ascii 1.0" & LF
                  & "element vertex 1000000000" & LF
                  & "property float x" & LF & "property float y" & LF
                  & "property float z" & LF & "end_header" & LF
                  & "0 0 0" & LF & "1 0 0" & LF & "0 1 0" & LF);
      Write_Text (Binary, "ply" & LF & "format binary_little_endian 1.0"
                  & LF & "comment 10^9 vertices of 12 bytes" & LF
                  & "element vertex 1000000000" & LF
                  & "property float x" & LF & "property float y" & LF
                  & "property float z" & LF & "end_header" & LF
                  & String'(1 .. 36 => Character'Val (0)));
      declare
         A : constant String := Mesh_Refusal (Ascii);
         B : constant String := Mesh_Refusal (Binary);
      begin
         Assert (Contains (A, "limits_billion.ply:3: element 'vertex'"
                           & " declares 1000000000 items, which need at"
                           & " least 6000000000 bytes")
                 and then Contains (A, "the file has 18 bytes after its"
                                    & " header"),
                 "ascii: 2 bytes a property at least: " & A);
         Assert (Contains (B, "limits_billion_le.ply:4: element 'vertex'"
                           & " declares 1000000000 items, which need at"
                           & " least 12000000000 bytes")
                 and then Contains (B, "the file has 36 bytes"),
                 "binary: 12 bytes a vertex: " & B);
      end;
   end Test_PLY_Declared_Beyond_File;

   procedure Test_Settings_Output (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Self      : constant String := Scratch ("limits_self.ppm");
      Text      : constant String :=
        "settings { resolution 4 4 samples 1 output ""limits_self.ppm"" }"
        & LF & "sphere { }" & LF;
      Directory : constant String := Scratch ("limits_out.png");
      W         : M_Dart.Scenes.World;
   begin
      Write_Text (Self, Text);
      if not Ada.Directories.Exists (Directory) then
         Ada.Directories.Create_Directory (Directory);
      end if;
      begin
         M_Dart.Scene_Files.Load (Self, W);
         Assert (False, "output naming the scene file is accepted");
      exception
         when E : M_Dart.Scene_Files.Scene_Error =>
            Assert (Contains (Ada.Exceptions.Exception_Message (E),
                              "limits_self.ppm:1:")
                    and then Contains (Ada.Exceptions.Exception_Message (E),
                                       "is the scene file itself"),
                    "settings output = the scene: "
                    & Ada.Exceptions.Exception_Message (E));
      end;
      declare
         Refused : constant String := Scene_Refusal
           ("settings { output ""limits_out.png"" }" & LF);
      begin
         Assert (Contains (Refused, "limits.mdart:1:")
                 and then Contains (Refused, "is a folder"),
                 "settings output = a folder: " & Refused);
      end;
      declare
         R : constant Tool_Runs.Run_Result :=
           Tool_Runs.Run ("render " & Self & " -q",
                          Scratch ("limits-output.txt"));
      begin
         Assert (R.Status = 1
                 and then Tool_Runs.Contains (R, "is the scene file itself"),
                 "mdart render exits 1:" & R.Status'Image & " "
                 & Tool_Runs.Text (R));
      end;
      declare
         use Ada.Directories;
      begin
         Assert (Size (Self) = File_Size (Text'Length)
                 and then Kind (Directory) = Ada.Directories.Directory,
                 "the scene and the folder are untouched");
      end;
   end Test_Settings_Output;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Values'Access,
                        "Limits: variables, defaults, bad values");
      Register_Routine (T, Test_Expression_Nesting'Access,
                        "Limits: expression nesting, M_DART_MAX_NESTING");
      Register_Routine (T, Test_CSG_Nesting'Access,
                        "Limits: CSG nesting, M_DART_MAX_NESTING");
      Register_Routine (T, Test_Include_Depth'Access,
                        "Limits: include depth, M_DART_MAX_INCLUDE_DEPTH");
      Register_Routine (T, Test_Include_Count'Access,
                        "Limits: include count, M_DART_MAX_INCLUDES");
      Register_Routine (T, Test_Loop_Passes'Access,
                        "Limits: loop passes, M_DART_MAX_LOOP_PASSES");
      Register_Routine (T, Test_Mesh_Elements'Access,
                        "Limits: PLY/OBJ counts, M_DART_MAX_MESH_ELEMENTS");
      Register_Routine (T, Test_Memory'Access,
                        "Limits: memory estimate, M_DART_MAX_MEMORY");
      Register_Routine (T, Test_PLY_Declared_Beyond_File'Access,
                        "Limits: PLY declaring 10^9 vertices");
      Register_Routine (T, Test_Settings_Output'Access,
                        "Limits: settings output naming the scene/folder");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Limits.Tests;
