with Ada.Command_Line;
with Ada.Containers.Vectors;
with Ada.Directories;
with Ada.Exceptions;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with Ada.Text_IO;
with Cli_Values;
with GNAT.Expect;
with GNAT.OS_Lib;
with GNATCOLL.Opt_Parse;    use GNATCOLL.Opt_Parse;
with GNATCOLL.Strings;
with M_Dart.Images;
with M_Dart.Images.Files;
with M_Dart.Rendering.Parts;

package body Mdart_Cluster is

   use Ada.Text_IO;
   use type GNAT.OS_Lib.String_Access;
   use type Ada.Directories.File_Kind;

   function Trim (N : Integer) return String is
     (Ada.Strings.Fixed.Trim (N'Image, Ada.Strings.Left));

   function Parse
     (Parser : in out Argument_Parser; Parsed : out Parsed_Arguments)
      return Boolean
   is (Cli_Values.Parse (Parser, Parsed));
   --  As Mdart_Commands does: a mistake is one line on standard error.

   -----------
   -- Merge --
   -----------

   package Merge_Options is
      Parser : Argument_Parser := Create_Argument_Parser
        (Help         => "Put partial renders (MDPART files of mdart"
                         & " render --tile or --region) together into the"
                         & " picture; they must come from the same scene"
                         & " and settings and cover it exactly once.",
         Command_Name => "mdart merge");

      package Parts is new Parse_Positional_Arg_List
        (Parser, "parts", "the partial renders (.mdpart)",
         Allow_Empty => True, Arg_Type => Unbounded_String);

      package Output is new Parse_Option
        (Parser, "-o", "--output", "the picture to write; its extension"
         & " picks the format: .png .ppm (tone-mapped sRGB), .pfm .hdr .exr"
         & " (linear)",
         Unbounded_String, Default_Val => Null_Unbounded_String);
   end Merge_Options;

   function Merge return Status is
      use Merge_Options;
      Parsed : Parsed_Arguments;
   begin
      if not Parse (Parser, Parsed) then
         return 2;
      end if;
      declare
         Given : constant Merge_Options.Parts.Result_Array :=
           Merge_Options.Parts.Get (Parsed);
         Paths : M_Dart.Rendering.Parts.Path_List (1 .. Given'Length);
         Picture : M_Dart.Images.Image;
         Header  : M_Dart.Rendering.Parts.Part_Header;
      begin
         if Length (Output.Get (Parsed)) = 0 then
            Put_Line (Standard_Error, "mdart merge: -o PICTURE is needed");
            return 2;
         elsif Given'Length = 0 then
            Put_Line (Standard_Error, "mdart merge: no parts given");
            return 2;
         end if;
         for I in Paths'Range loop
            Paths (I) := Given (Given'First + I - 1);
         end loop;
         M_Dart.Rendering.Parts.Merge (Paths, Picture, Header);
         M_Dart.Images.Files.Write
           (Picture, To_String (Output.Get (Parsed)), Header.Display);
         return 0;
      end;
   exception
      when E : M_Dart.Rendering.Parts.Part_Error =>
         Put_Line (Standard_Error, Ada.Exceptions.Exception_Message (E));
         return 1;
      when E : M_Dart.Images.Output_Error | M_Dart.Images.Format_Error =>
         Put_Line (Standard_Error,
                   "mdart: error: " & Ada.Exceptions.Exception_Message (E));
         return 1;
   end Merge;

   ------------
   -- Submit --
   ------------

   subtype Frame_Range is Cli_Values.Frame_Range;

   function To_Frames (Text : String) return Frame_Range
     renames Cli_Values.To_Frames;

   function To_Tasks (Text : String) return Natural is
      N : constant Positive := Positive'Value (Text);
   begin
      if N > 100_000 then
         raise Constraint_Error;
      end if;
      return N;
   exception
      when Constraint_Error =>
         raise Opt_Parse_Error with "expected a number of tasks from 1 to"
           & " 100000, got '" & Text & "'";
   end To_Tasks;

   function To_Time (Text : String) return Unbounded_String is
   begin
      --  [D-]HH:MM:SS, Slurm's form; digits and separators only.
      if Text'Length = 0 or else Text'Length > 16
        or else (for some C of Text => C not in '0' .. '9' | ':' | '-')
      then
         raise Opt_Parse_Error with "expected a time limit HH:MM:SS, got '"
           & Text & "'";
      end if;
      return To_Unbounded_String (Text);
   end To_Time;

   function Is_Safe (Text : String) return Boolean is
     (for all C of Text =>
        C in 'a' .. 'z' | 'A' .. 'Z' | '0' .. '9' | '.' | ',' | '_' | '-'
           | '/' | '+' | ':' | '%');
   --  Whether Text can stand in a shell script without quoting trouble.

   function To_Word (Text : String) return Unbounded_String is
   begin
      if Text'Length = 0 or else not Is_Safe (Text) then
         raise Opt_Parse_Error with "'" & Text & "': only letters, digits"
           & " and . , _ - / + : % are accepted here";
      end if;
      return To_Unbounded_String (Text);
   end To_Word;

   package Submit_Options is
      Parser : Argument_Parser := Create_Argument_Parser
        (Help         => "Render a scene on a cluster: write a job array"
                         & " script (one task per tile, or per frame and"
                         & " tile) and a merge script, and submit them"
                         & " (Slurm's sbatch).  Every other option (--spp,"
                         & " --integrator, --tone-map, ...) goes to each"
                         & " task's mdart render.",
         Command_Name => "mdart submit");

      package Scene is new Parse_Positional_Arg
        (Parser, "scene", "the scene file (.mdart)", Unbounded_String);

      package Engine is new Parse_Option
        (Parser, "", "--engine", "the batch system: slurm",
         Unbounded_String, Default_Val => Null_Unbounded_String);

      package Tasks is new Parse_Option
        (Parser, "", "--tasks", "tiles per picture: tasks of the array"
         & " (times the frames with --frames)",
         Natural, Convert => To_Tasks, Default_Val => 0);

      package Output is new Parse_Option
        (Parser, "-o", "--output", "the picture (with --frames: a pattern"
         & " with %0Nd, e.g. drip_%04d.png); default: render.png",
         Unbounded_String, Convert => To_Word,
         Default_Val => To_Unbounded_String ("render.png"));

      package Partition is new Parse_Option
        (Parser, "", "--partition", "the Slurm partition; default: the"
         & " cluster's default",
         Unbounded_String, Convert => To_Word,
         Default_Val => Null_Unbounded_String);

      package Time_Limit is new Parse_Option
        (Parser, "", "--time", "the time limit of each task, HH:MM:SS",
         Unbounded_String, Convert => To_Time,
         Default_Val => Null_Unbounded_String);

      package CPUs is new Parse_Option
        (Parser, "", "--cpus-per-task", "processors (render threads) per"
         & " task; default 1",
         Natural, Convert => To_Tasks, Default_Val => 1);

      package Job_Dir is new Parse_Option
        (Parser, "", "--dir", "the folder of the scripts, the parts and"
         & " the logs; default: mdart-job",
         Unbounded_String, Convert => To_Word,
         Default_Val => To_Unbounded_String ("mdart-job"));

      package Frames is new Parse_Option
        (Parser, "", "--frames", "an animation's frames A..B",
         Frame_Range, Convert => To_Frames, Default_Val => (others => <>));

      package Dry_Run is new Parse_Flag
        (Parser, "", "--dry-run", "only write the scripts");
   end Submit_Options;

   function Takes_Value (Name : String) return Boolean is
     (Name in "--engine" | "--tasks" | "-o" | "--output" | "--partition"
            | "--time" | "--cpus-per-task" | "--dir" | "--frames");
   --  The options of submit itself that take a value.

   function Is_Submit_Flag (Name : String) return Boolean is
     (Name in "--dry-run" | "-h" | "--help");

   function Is_Render_Flag (Name : String) return Boolean is
     (Name in "-q" | "--quiet" | "--resume");
   --  The render options that take no value.

   function Refusal (Name : String) return String is
     (if Name in "--tile" | "--region" | "--frame"
      then Name & " is what submit gives each task"
      elsif Name = "--threads"
      then "--threads is set from --cpus-per-task"
      elsif Name in "--time-limit" | "--aov"
      then "a partial render takes no " & Name
      elsif Name in "--preview" | "--preview-hold" | "--checkpoint"
                  | "--resume"
      then Name & " has no use in a batch task"
      elsif Name in "--save-radiosity" | "--stats"
      then "every task would write the " & Name & " file"
      else "");
   --  Why a render option cannot be passed to the tasks ("" when it can).

   package Word_Vectors is new Ada.Containers.Vectors
     (Positive, GNATCOLL.Strings.XString, GNATCOLL.Strings."=");

   function To_Array (V : Word_Vectors.Vector)
     return GNATCOLL.Strings.XString_Array
   is
      Result : GNATCOLL.Strings.XString_Array (1 .. Natural (V.Length));
   begin
      for I in Result'Range loop
         Result (I) := V.Element (I);
      end loop;
      return Result;
   end To_Array;

   procedure Split
     (Words          : GNATCOLL.Strings.XString_Array;
      Own, Forwarded : out Word_Vectors.Vector;
      Problem        : out Unbounded_String)
   is
      use GNATCOLL.Strings;
      I : Positive := Words'First;
   begin
      Own.Clear;
      Forwarded.Clear;
      Problem := Null_Unbounded_String;
      while I <= Words'Last loop
         declare
            Word  : constant String := To_String (Words (I));
            Equal : constant Natural := Ada.Strings.Fixed.Index (Word, "=");
            Name  : constant String :=
              (if Equal > 0 then Word (Word'First .. Equal - 1) else Word);
            Next  : constant Boolean := Equal = 0 and then I < Words'Last;
            --  Whether the next word is this option's value.
         begin
            if Word'Length < 2 or else Word (Word'First) /= '-' then
               Own.Append (Words (I));
            elsif Takes_Value (Name) then
               Own.Append (Words (I));
               if Next then
                  I := I + 1;
                  Own.Append (Words (I));
               end if;
            elsif Is_Submit_Flag (Name) then
               Own.Append (Words (I));
            elsif Refusal (Name) /= "" then
               Problem := To_Unbounded_String
                 ("mdart submit: " & Name & ": " & Refusal (Name));
               return;
            elsif Name in "-q" | "--quiet" then
               null;
               --  The tasks are quiet anyway.
            else
               Forwarded.Append (Words (I));
               if Next and then not Is_Render_Flag (Name) then
                  I := I + 1;
                  Forwarded.Append (Words (I));
               end if;
            end if;
         end;
         I := I + 1;
      end loop;
   end Split;
   --  Share the words after `submit` between submit's own options and
   --  positional argument (Own) and the render options for the tasks
   --  (Forwarded, with their values, in order); Problem: the line to print
   --  for a render option submit cannot forward.

   function Executable return String is
      Name : constant String := Ada.Command_Line.Command_Name;
   begin
      if Ada.Strings.Fixed.Index (Name, "/") > 0 then
         return Ada.Directories.Full_Name (Name);
      end if;
      declare
         Found : GNAT.OS_Lib.String_Access :=
           GNAT.OS_Lib.Locate_Exec_On_Path (Name);
      begin
         if Found = null then
            return Name;
         end if;
         return Result : constant String := Found.all do
            GNAT.OS_Lib.Free (Found);
         end return;
      end;
   end Executable;
   --  The absolute path of this mdart, for the scripts.

   function Quote (Text : String) return String is
      Result : Unbounded_String := To_Unbounded_String ("'");
   begin
      for C of Text loop
         if C = ''' then
            Append (Result, "'\''");
         else
            Append (Result, C);
         end if;
      end loop;
      return To_String (Result) & "'";
   end Quote;
   --  Text as one shell word.

   procedure Write_Script (Path, Text : String) is
      File : File_Type;
   begin
      Create (File, Out_File, Path);
      Put (File, Text);
      Close (File);
   end Write_Script;

   function Job_Id (Output : String) return String is
      Semicolon : constant Natural := Ada.Strings.Fixed.Index (Output, ";");
      Last : Natural :=
        (if Semicolon > 0 then Semicolon - 1 else Output'Last);
   begin
      while Last >= Output'First
        and then Output (Last) in ASCII.LF | ASCII.CR | ' '
      loop
         Last := Last - 1;
      end loop;
      return Output (Output'First .. Last);
   end Job_Id;
   --  "1234" of sbatch --parsable's "1234" or "1234;cluster".

   function Sbatch
     (Arguments : GNAT.OS_Lib.Argument_List; Id : out Unbounded_String)
      return Boolean
   is
      Code : aliased Integer := 0;
      Found : GNAT.OS_Lib.String_Access :=
        GNAT.OS_Lib.Locate_Exec_On_Path ("sbatch");
   begin
      if Found = null then
         Put_Line (Standard_Error, "mdart submit: error: sbatch not found on"
                   & " PATH (is Slurm installed? --dry-run writes the"
                   & " scripts only)");
         return False;
      end if;
      declare
         Output : constant String := GNAT.Expect.Get_Command_Output
           (Found.all, Arguments, "", Code'Access, Err_To_Out => True);
      begin
         GNAT.OS_Lib.Free (Found);
         if Code /= 0 or else Job_Id (Output) = ""
           or else (for some C of Job_Id (Output) => C not in '0' .. '9')
         then
            Put_Line (Standard_Error, "mdart submit: error: sbatch failed"
                      & " (exit status" & Code'Image & "): " & Output);
            return False;
         end if;
         Id := To_Unbounded_String (Job_Id (Output));
         return True;
      end;
   exception
      when E : GNAT.Expect.Invalid_Process | GNAT.Expect.Process_Died =>
         Put_Line (Standard_Error, "mdart submit: error: sbatch could not"
                   & " be run: " & Ada.Exceptions.Exception_Information (E));
         return False;
   end Sbatch;

   function Submit return Status is
      use Submit_Options;
      LF        : constant Character := ASCII.LF;
      Parsed    : Parsed_Arguments;
      Own, Forwarded : Word_Vectors.Vector;
      Problem   : Unbounded_String;
      Extra     : Unbounded_String;
      --  The forwarded words, each shell-quoted, separated by spaces.
   begin
      Split (Cli_Values.Arguments_After_Command, Own, Forwarded, Problem);
      if Length (Problem) > 0 then
         Put_Line (Standard_Error, To_String (Problem));
         return 2;
      elsif Own.Is_Empty then
         Put_Line (Standard_Error, "mdart submit: a scene file is needed");
         return 2;
      elsif not Cli_Values.Parse (Parser, To_Array (Own), Parsed) then
         return 2;
      elsif not Mdart_Commands.Valid_Render_Options (To_Array (Forwarded))
      then
         Put_Line (Standard_Error, "mdart submit: the options after the"
                   & " scene that are not submit's go to mdart render,"
                   & " which refuses them");
         return 2;
      end if;
      for W of Forwarded loop
         Append (Extra, (if Length (Extra) > 0 then " " else "")
                 & Quote (GNATCOLL.Strings.To_String (W)));
      end loop;
      if To_String (Engine.Get (Parsed)) /= "slurm" then
         Put_Line (Standard_Error, "mdart submit: --engine slurm is needed"
                   & " (the one engine there is; docs/partial-renders.md"
                   & " shows GNU parallel and Kubernetes by hand)");
         return 2;
      elsif Tasks.Get (Parsed) = 0 then
         Put_Line (Standard_Error, "mdart submit: --tasks N is needed");
         return 2;
      end if;
      declare
         F        : constant Frame_Range := Frames.Get (Parsed);
         N        : constant Positive := Tasks.Get (Parsed);
         Frame_Count : constant Positive :=
           (if F.Given then F.Last - F.First + 1 else 1);
         Array_Size : constant Long_Long_Integer :=
           Long_Long_Integer (N) * Long_Long_Integer (Frame_Count);
         Scene_Name : constant String := To_String (Scene.Get (Parsed));
         Out_Name : constant String := To_String (Output.Get (Parsed));
         Dir_Name : constant String := To_String (Job_Dir.Get (Parsed));
      begin
         if not Ada.Directories.Exists (Scene_Name)
           or else Ada.Directories.Kind (Scene_Name)
                   /= Ada.Directories.Ordinary_File
         then
            Put_Line (Standard_Error, Scene_Name & ": error: not found");
            return 1;
         elsif F.Given and then F.Last > F.First
           and then Ada.Strings.Fixed.Index (Out_Name, "%") = 0
         then
            Put_Line (Standard_Error, "mdart submit: --frames with more than"
                      & " one frame needs -o with a %0Nd for the frame"
                      & " number, e.g. -o drip_%04d.png");
            return 2;
         elsif Array_Size > 100_000 then
            Put_Line (Standard_Error, "mdart submit: tasks times frames is"
                      & Array_Size'Image & ", above 100000");
            return 2;
         end if;
         Ada.Directories.Create_Path (Dir_Name);
         Ada.Directories.Create_Path (Dir_Name & "/parts");
         Ada.Directories.Create_Path (Dir_Name & "/logs");
         declare
            Dir     : constant String := Ada.Directories.Full_Name (Dir_Name);
            Scene_Path : constant String :=
              Ada.Directories.Full_Name (Scene_Name);
            Out_Path : constant String :=
              (if Out_Name (Out_Name'First) = '/' then Out_Name
               else Ada.Directories.Current_Directory & "/" & Out_Name);
            Render_Script : constant String := Dir & "/render.sbatch";
            Merge_Script  : constant String := Dir & "/merge.sbatch";
            Options : constant String :=
              "#SBATCH --cpus-per-task=" & Trim (CPUs.Get (Parsed)) & LF
              & (if Length (Partition.Get (Parsed)) > 0
                 then "#SBATCH --partition="
                      & To_String (Partition.Get (Parsed)) & LF
                 else "")
              & (if Length (Time_Limit.Get (Parsed)) > 0
                 then "#SBATCH --time=" & To_String (Time_Limit.Get (Parsed))
                      & LF
                 else "");
            Settings : constant String :=
              "MDART=" & Quote (Executable) & LF
              & "SCENE=" & Quote (Scene_Path) & LF
              & "OUT=" & Quote (Out_Path) & LF
              & "PARTS=" & Quote (Dir & "/parts") & LF
              & "TILES=" & Trim (N) & LF
              & "# The options of mdart submit's command line that are not"
              & " its own," & LF
              & "# for every mdart render, one shell word each:" & LF
              & "RENDER_OPTIONS=(" & To_String (Extra) & ")" & LF
              & "# Relative file names in them are seen from the folder"
              & " submit ran in:" & LF
              & "cd " & Quote (Ada.Directories.Current_Directory) & LF
              & (if F.Given
                 then "FIRST=" & Trim (F.First) & LF
                      & "LAST=" & Trim (F.Last) & LF
                 else "");
            Header : constant String :=
              "#!/bin/bash" & LF
              & "# Written by `mdart submit` (M-DART " & M_Dart.Version
              & "): edit freely." & LF
              & "# Scene: " & Scene_Path & LF
              & "# How the parts fit together: docs/partial-renders.md."
              & LF;
            Render_Text : constant String :=
              Header
              & "#" & LF
              & "# The render job: a job array of "
              & Trim (Integer (Array_Size)) & " tasks."
              & (if F.Given
                 then " Task i renders tile i mod $TILES of frame"
                      & " $FIRST + i / $TILES of the animation"
                      & " $FIRST..$LAST."
                 else " Task i renders tile i of $TILES (a band of rows).")
              & LF
              & "# Submit it with:  sbatch --parsable " & Render_Script & LF
              & "#SBATCH --job-name=mdart-render" & LF
              & "#SBATCH --array=0-" & Trim (Integer (Array_Size - 1)) & LF
              & "#SBATCH --output=" & Dir & "/logs/render_%A_%a.out" & LF
              & Options
              & "set -eu" & LF
              & Settings
              & "ID=$SLURM_ARRAY_TASK_ID" & LF
              & "THREADS=${SLURM_CPUS_PER_TASK:-1}" & LF
              & (if F.Given
                 then "FRAME=$(( FIRST + ID / TILES ))" & LF
                      & "TILE=$(( ID % TILES ))" & LF
                      & "# The frame's clock is (FRAME - FIRST) / (LAST -"
                      & " FIRST), as in one render of --frames." & LF
                      & "exec ""$MDART"" render ""$SCENE"""
                      & " ${RENDER_OPTIONS[@]+""${RENDER_OPTIONS[@]}""}"
                      & " --quiet --threads ""$THREADS"""
                      & " --frames ""$FIRST..$LAST"" --frame ""$FRAME"""
                      & (if N = 1
                         then " -o ""$(printf ""$OUT"" ""$FRAME"")"""
                         else " --tile ""$TILE/$TILES"""
                              & " -o ""$PARTS/frame_${FRAME}_tile_$TILE"
                              & ".mdpart""")
                      & LF
                 else "exec ""$MDART"" render ""$SCENE"""
                      & " ${RENDER_OPTIONS[@]+""${RENDER_OPTIONS[@]}""}"
                      & " --quiet --threads ""$THREADS"""
                      & " --tile ""$ID/$TILES"""
                      & " -o ""$PARTS/tile_$ID.mdpart""" & LF);
            Merge_Text : constant String :=
              Header
              & "#" & LF
              & "# The merge job: run after every task of the render job"
              & " has succeeded:" & LF
              & "#   sbatch --parsable --dependency=afterok:RENDER_JOB_ID "
              & Merge_Script & LF
              & "# It checks that the parts come from the same scene and"
              & " settings and cover" & LF
              & "# each picture exactly once, then writes it." & LF
              & "#SBATCH --job-name=mdart-merge" & LF
              & "#SBATCH --output=" & Dir & "/logs/merge_%j.out" & LF
              & Options
              & "set -eu" & LF
              & Settings
              & (if F.Given
                 then "for (( FRAME = FIRST; FRAME <= LAST; FRAME++ )); do"
                      & LF
                      & "  PICTURE=$(printf ""$OUT"" ""$FRAME"")" & LF
                      & "  LIST=()" & LF
                      & "  for (( TILE = 0; TILE < TILES; TILE++ )); do"
                      & LF
                      & "    LIST+=(""$PARTS/frame_${FRAME}_tile_$TILE"
                      & ".mdpart"")" & LF
                      & "  done" & LF
                      & "  ""$MDART"" merge -o ""$PICTURE"" ""${LIST[@]}"""
                      & LF
                      & "  echo ""wrote $PICTURE""" & LF
                      & "done" & LF
                 else "LIST=()" & LF
                      & "for (( TILE = 0; TILE < TILES; TILE++ )); do" & LF
                      & "  LIST+=(""$PARTS/tile_$TILE.mdpart"")" & LF
                      & "done" & LF
                      & """$MDART"" merge -o ""$OUT"" ""${LIST[@]}""" & LF
                      & "echo ""wrote $OUT""" & LF);
            Needs_Merge : constant Boolean := not F.Given or else N > 1;
            Array_Id, Merge_Id : Unbounded_String;
         begin
            Write_Script (Render_Script, Render_Text);
            if Needs_Merge then
               Write_Script (Merge_Script, Merge_Text);
            end if;
            if Dry_Run.Get (Parsed) then
               Put_Line ("mdart submit: wrote " & Render_Script
                         & (if Needs_Merge then " and " & Merge_Script
                            else "") & " (dry run: nothing submitted)");
               return 0;
            end if;
            declare
               Parsable : aliased String := "--parsable";
               Script   : aliased String := Render_Script;
            begin
               if not Sbatch ([Parsable'Unchecked_Access,
                               Script'Unchecked_Access], Array_Id)
               then
                  return 1;
               end if;
            end;
            Put_Line ("render job " & To_String (Array_Id) & " ("
                      & Trim (Integer (Array_Size)) & " tasks)");
            if Needs_Merge then
               declare
                  Parsable   : aliased String := "--parsable";
                  Dependency : aliased String :=
                    "--dependency=afterok:" & To_String (Array_Id);
                  Script     : aliased String := Merge_Script;
               begin
                  if not Sbatch ([Parsable'Unchecked_Access,
                                  Dependency'Unchecked_Access,
                                  Script'Unchecked_Access], Merge_Id)
                  then
                     return 1;
                  end if;
               end;
               Put_Line ("merge job " & To_String (Merge_Id)
                         & " (after render job " & To_String (Array_Id)
                         & ") writes " & Out_Path);
            end if;
         end;
      end;
      return 0;
   exception
      when E : Ada.Directories.Name_Error | Ada.Directories.Use_Error
         | Ada.Text_IO.Name_Error | Ada.Text_IO.Use_Error =>
         Put_Line (Standard_Error, "mdart submit: error: "
                   & Ada.Exceptions.Exception_Message (E));
         return 1;
   end Submit;

end Mdart_Cluster;
