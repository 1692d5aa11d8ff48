with Ada.Calendar;
with Ada.Strings.Unbounded;
with Ada.Text_IO;
with Ada.Unchecked_Deallocation;
with System.Multiprocessors;
with M_Dart.Lights;
with M_Dart.Integrators.Ray_Cast;
with M_Dart.Radiosity.Meshing;
with M_Dart.Radiosity.Files;

package body M_Dart.Radiosity.Solvers is

   use type Lights.Light_Kind;
   use type Scenes.Radiosity_Solution_Access;
   use type Scenes.Radiosity_Holder_Access;
   use type Scenes.Form_Factor_Method;
   use type Scenes.Radiosity_Solver;

   procedure Say (Report : Reporter; Line : String) is
   begin
      if Report /= null then
         Report (Line);
      end if;
   end Say;

   function Image (X : LARGE_FLOAT) return String is
      package IO is new Ada.Text_IO.Float_IO (LARGE_FLOAT);
      Text : String (1 .. 16);
   begin
      IO.Put (Text, X, Aft => 2, Exp => 2);
      for K in Text'Range loop
         if Text (K) /= ' ' then
            return Text (K .. Text'Last);
         end if;
      end loop;
      return Text;
   end Image;

   function Largest_Magnitude (C : RGB_Color) return LARGE_FLOAT is
     (LARGE_FLOAT'Max (abs C.R, LARGE_FLOAT'Max (abs C.G, abs C.B)));

   function Seconds (D : Duration) return String is
     (Image (LARGE_FLOAT (D)) & " s");

   -------------------
   -- Initial_Light --
   -------------------

   procedure Initial_Light
     (W      : Scenes.World;
      S      : Solution;
      E      : out Color_Array;
      Traced : in out Long_Long_Integer)
   is
      Points : constant array (1 .. 4, 1 .. 2) of LARGE_FLOAT :=
        [[0.25, 0.25], [0.75, 0.25], [0.25, 0.75], [0.75, 0.75]];
   begin
      for I in E'Range loop
         declare
            P      : Patch renames S.Patches (I);
            Direct : RGB_Color := Black;
            Open   : array (Points'Range (1)) of Boolean := [others => True];
            Start  : array (Points'Range (1)) of Point3D;
            Normal : array (Points'Range (1)) of Vector3D;
            Seen   : Natural := 0;
         begin
            if not W.Lights.Is_Empty then
               --  The points on the true surface (Form_Factors.
               --  Surface_Point); those a box standing on the patch covers
               --  do not count (as in Form_Factors.Compute_Row).
               for K in Points'Range (1) loop
                  Form_Factors.Surface_Point
                    (W, S, P, Point_On (P, Points (K, 1), Points (K, 2)),
                     Start (K), Normal (K), Traced);
                  declare
                     Q : constant Point3D := Start (K);
                  begin
                     Traced := Traced + 1;
                     Open (K) := not W.Root.Occluded
                       (Make_Ray (Q + Normal (K)
                                    * Integrators.Ray_Cast.Offset (Q),
                                  Normal (K)),
                        0.0, Form_Factors.Cover_Offsets
                               * Integrators.Ray_Cast.Offset (Q));
                     if Open (K) then
                        Seen := Seen + 1;
                     end if;
                  end;
               end loop;
            end if;
            for L in 1 .. Natural (W.Lights.Length) loop
               declare
                  Light : constant Lights.Light := W.Lights.Element (L);
               begin
                  if Light.Kind /= Lights.Ambient then
                     for K in Points'Range (1) loop
                        declare
                           Q  : constant Point3D := Start (K);
                           Used : constant Boolean := Open (K);
                           In_Light : constant Lights.Incident_Light :=
                             Lights.Illuminate (Light, Q);
                           Cos : constant LARGE_FLOAT :=
                             P.Normal * In_Light.Direction;
                        begin
                           if Used and then Cos > 0.0 and then not Is_Black
                             (In_Light.Irradiance)
                           then
                              Traced := Traced + 1;
                              if not W.Root.Occluded
                                (Make_Ray
                                   (Q + Normal (K)
                                      * Integrators.Ray_Cast.Offset (Q),
                                    In_Light.Direction),
                                 0.0,
                                 (if In_Light.Distance = LARGE_FLOAT'Last
                                  then Infinity
                                  else In_Light.Distance * (1.0 - 1.0E-9)))
                              then
                                 Direct := Direct
                                   + In_Light.Irradiance
                                     * (Cos / LARGE_FLOAT (Seen));
                              end if;
                           end if;
                        end;
                     end loop;
                  end if;
               end;
            end loop;
            E (I) := P.Emission
              + P.Reflectance * (S.Sky (I) + Direct * MyPI_Inv);
         end;
      end loop;
   end Initial_Light;

   -----------------
   -- Progressive --
   -----------------

   procedure Progressive
     (S          : in out Solution;
      E          : Color_Array;
      Iterations : Positive;
      Tolerance  : LARGE_FLOAT;
      Report     : Reporter := null)
   is
      N        : constant Natural := Patch_Count (S);
      Unshot   : Color_Array (1 .. N) := E;
      Power    : array (1 .. N) of LARGE_FLOAT;
      Emitted  : LARGE_FLOAT := 0.0;
      Left     : LARGE_FLOAT;
      Shots    : Natural := 0;
      Max_Shots : constant Long_Long_Integer :=
        Long_Long_Integer (Iterations) * Long_Long_Integer (N);
   begin
      S.Radiance.all := E;
      for I in 1 .. N loop
         Power (I) := Luminance (Unshot (I)) * S.Patches (I).Area;
         Emitted := Emitted + Power (I);
      end loop;
      Left := Emitted;
      while Emitted > 0.0 and then Left > Tolerance * Emitted
        and then Long_Long_Integer (Shots) < Max_Shots
      loop
         declare
            Best : Positive := 1;
         begin
            for I in 2 .. N loop
               if Power (I) > Power (Best) then
                  Best := I;
               end if;
            end loop;
            declare
               Shot : constant RGB_Color := Unshot (Best);
               A_I  : constant LARGE_FLOAT := S.Patches (Best).Area;
               Row  : constant Row_Access := S.Rows (Best);
            begin
               Unshot (Best) := Black;
               Power (Best) := 0.0;
               for K in Row'Range loop
                  declare
                     J  : constant Positive := Positive (Row (K).Target);
                     PJ : Patch renames S.Patches (J);
                     Gain : constant RGB_Color :=
                       PJ.Reflectance * Shot
                       * (LARGE_FLOAT (Row (K).Factor) * A_I / PJ.Area);
                  begin
                     S.Radiance (J) := S.Radiance (J) + Gain;
                     Unshot (J) := Unshot (J) + Gain;
                     Power (J) := Luminance (Unshot (J)) * PJ.Area;
                  end;
               end loop;
            end;
         end;
         Shots := Shots + 1;
         if Shots mod Positive'Max (N, 1) = 0 or else Shots mod 4096 = 0
         then
            Left := 0.0;
            for I in 1 .. N loop
               Left := Left + Power (I);
            end loop;
            if Shots mod Positive'Max (N, 1) = 0 then
               Say (Report, "radiosity: iteration"
                    & Natural'Image (Shots / Positive'Max (N, 1)) & ","
                    & Shots'Image & " shots, unshot "
                    & Image (Left / Emitted) & " of the emitted power");
            end if;
         end if;
      end loop;
      Left := 0.0;
      for I in 1 .. N loop
         Left := Left + Power (I);
      end loop;
      S.Iterations := Shots;
      S.Residual := (if Emitted > 0.0 then Left / Emitted else 0.0);
      --  The ambient correction of what is left unshot.
      declare
         Area     : LARGE_FLOAT := 0.0;
         Rest, Rho : RGB_Color := Black;
      begin
         for I in 1 .. N loop
            Area := Area + S.Patches (I).Area;
            Rest := Rest + Unshot (I) * S.Patches (I).Area;
            Rho := Rho + S.Patches (I).Reflectance * S.Patches (I).Area;
         end loop;
         if Area > 0.0 then
            Rest := Rest / Area;
            Rho := Rho / Area;
            S.Ambient :=
              (Rest.R / (1.0 - LARGE_FLOAT'Min (Rho.R, 0.99)),
               Rest.G / (1.0 - LARGE_FLOAT'Min (Rho.G, 0.99)),
               Rest.B / (1.0 - LARGE_FLOAT'Min (Rho.B, 0.99)));
         else
            S.Ambient := Black;
         end if;
      end;
   end Progressive;

   ------------------
   -- Gauss_Seidel --
   ------------------

   procedure Gauss_Seidel
     (S          : in out Solution;
      E          : Color_Array;
      Iterations : Positive;
      Tolerance  : LARGE_FLOAT;
      Report     : Reporter := null)
   is
      N      : constant Natural := Patch_Count (S);
      Change : LARGE_FLOAT := 0.0;
      Sweeps : Natural := 0;
   begin
      S.Radiance.all := E;
      S.Ambient := Black;
      for Sweep in 1 .. Iterations loop
         declare
            Largest : LARGE_FLOAT := 0.0;
         begin
            Change := 0.0;
            for I in 1 .. N loop
               declare
                  Row    : constant Row_Access := S.Rows (I);
                  Gather : RGB_Color := Black;
                  Old    : constant RGB_Color := S.Radiance (I);
               begin
                  for K in Row'Range loop
                     Gather := Gather + S.Radiance (Positive (Row (K).Target))
                       * LARGE_FLOAT (Row (K).Factor);
                  end loop;
                  S.Radiance (I) := E (I)
                    + S.Patches (I).Reflectance * Gather;
                  Change := LARGE_FLOAT'Max
                    (Change, Largest_Magnitude (S.Radiance (I) - Old));
                  Largest := LARGE_FLOAT'Max
                    (Largest, Max_Component (S.Radiance (I)));
               end;
            end loop;
            Sweeps := Sweep;
            Change := (if Largest > 0.0 then Change / Largest else 0.0);
            Say (Report, "radiosity: sweep" & Sweep'Image
                 & ", largest change " & Image (Change));
            exit when Change <= Tolerance;
         end;
      end loop;
      S.Iterations := Sweeps;
      S.Residual := Change;
   end Gauss_Seidel;

   -------------
   -- Refined --
   -------------

   function To_Split (S : Solution; Max_Depth : Natural)
     return Form_Factors.Flag_Array
   is
      Result : Form_Factors.Flag_Array (1 .. Patch_Count (S)) :=
        [others => False];
      Mean   : LARGE_FLOAT := 0.0;
      Area   : LARGE_FLOAT := 0.0;
   begin
      for I in 1 .. Patch_Count (S) loop
         Mean := Mean + Luminance (S.Radiance (I)) * S.Patches (I).Area;
         Area := Area + S.Patches (I).Area;
      end loop;
      Mean := (if Area > 0.0 then Mean / Area else 0.0);
      for I in 1 .. Patch_Count (S) loop
         declare
            P    : Patch renames S.Patches (I);
            Low  : LARGE_FLOAT := LARGE_FLOAT'Last;
            High : LARGE_FLOAT := 0.0;
            Sum  : LARGE_FLOAT := 0.0;
         begin
            for K in 1 .. Corner_Index (P.Sides) loop
               declare
                  Y : constant LARGE_FLOAT := Luminance (S.Corners (I) (K));
               begin
                  Low := LARGE_FLOAT'Min (Low, Y);
                  High := LARGE_FLOAT'Max (High, Y);
                  Sum := Sum + Y;
               end;
            end loop;
            Result (I) := P.Depth < Max_Depth and then Is_Black (P.Emission)
              and then P.Area > 0.0
              and then High - Low > Split_Contrast
                 * LARGE_FLOAT'Max (Sum / LARGE_FLOAT (P.Sides), 0.05 * Mean);
         end;
      end loop;
      return Result;
   end To_Split;
   --  Which patches of S Refined splits.

   function Refined (S : Solution; Max_Depth : Natural)
     return Patch_Vectors.Vector
   is
      Result : Patch_Vectors.Vector;
      Split_Them : constant Form_Factors.Flag_Array :=
        To_Split (S, Max_Depth);
   begin
      for I in 1 .. Patch_Count (S) loop
         declare
            P : Patch renames S.Patches (I);
         begin
            if Split_Them (I) then
               declare
                  Children : Four_Patches;
               begin
                  Split (P, Children);
                  for C of Children loop
                     Result.Append (C);
                  end loop;
               end;
            else
               Result.Append (P);
            end if;
         end;
      end loop;
      return Result;
   end Refined;

   procedure Free is new Ada.Unchecked_Deallocation
     (Row_Entry_Array, Row_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Row_Array, Row_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Color_Array, Color_Array_Access);

   ---------------
   -- Subdivide --
   ---------------

   procedure Subdivide
     (W          : Scenes.World;
      S          : in out Solution;
      Max_Depth  : Natural;
      Rays       : Positive;
      Threads    : Positive;
      Split_Count : out Natural)
   is
      N         : constant Natural := Patch_Count (S);
      Split_Them : constant Form_Factors.Flag_Array :=
        To_Split (S, Max_Depth);
      New_Index : array (1 .. N) of Positive;
      --  An unsplit patch's index in the new mesh; a split one's first
      --  child's (its four children follow each other).
      Patches   : Patch_Vectors.Vector;
      Old_Rows  : Row_Array_Access := S.Rows;
      Old_Sky   : Color_Array_Access := S.Sky;
      Method    : constant Scenes.Form_Factor_Method :=
        W.Settings.Form_Factor;
   begin
      Split_Count := 0;
      for I in 1 .. N loop
         New_Index (I) := Natural (Patches.Length) + 1;
         if Split_Them (I) then
            declare
               Children : Four_Patches;
            begin
               Split (S.Patches (I), Children);
               for C of Children loop
                  Patches.Append (C);
               end loop;
               Split_Count := Split_Count + 1;
            end;
         else
            Patches.Append (S.Patches (I));
         end if;
      end loop;
      if Split_Count = 0 then
         return;
      end if;
      Set_Patches (S, Patches);
      declare
         M     : constant Natural := Patch_Count (S);
         Which : Form_Factors.Flag_Array (1 .. M) := [others => False];
      begin
         S.Rows := new Row_Array'(1 .. M => null);
         S.Sky := new Color_Array'(1 .. M => Black);
         for I in 1 .. N loop
            if Split_Them (I) then
               Which (New_Index (I) .. New_Index (I) + 3) := [others => True];
            else
               S.Sky (New_Index (I)) := Old_Sky (I);
            end if;
         end loop;
         Form_Factors.Compute_Some
           (W, S, Which, Method,
            (if Method = Scenes.Hemicube
             then Form_Factors.Hemicube_Resolution else Rays),
            W.Settings.Seed, Threads, S.Rays_Traced);
         --  The rows of the patches kept: their factor to a split patch
         --  shared among its children in proportion to the children's
         --  factors back to them times their areas (reciprocity, A_c F_ci
         --  = A_i F_ic, the visibility detail coming from the children's
         --  new rows), so that the row keeps its sum; by area when no
         --  child sees the patch back.
         for I in 1 .. N loop
            if not Split_Them (I) then
               declare
                  Old   : Row_Access := Old_Rows (I);
                  Me    : constant Positive := New_Index (I);
                  Count : Natural := 0;
               begin
                  for K in Old'Range loop
                     Count := Count
                       + (if Split_Them (Positive (Old (K).Target)) then 4
                          else 1);
                  end loop;
                  S.Rows (Me) := new Row_Entry_Array (1 .. Count);
                  Count := 0;
                  for K in Old'Range loop
                     declare
                        J : constant Positive := Positive (Old (K).Target);
                        F : constant LARGE_FLOAT :=
                          LARGE_FLOAT (Old (K).Factor);
                     begin
                        if Split_Them (J) then
                           declare
                              Back, Areas : LARGE_FLOAT := 0.0;
                              Share : array (0 .. 3) of LARGE_FLOAT;
                           begin
                              for C in 0 .. 3 loop
                                 Share (C) := S.Patches (New_Index (J) + C).Area
                                   * Form_Factors.Factor (S, New_Index (J) + C,
                                                          Me);
                                 Back := Back + Share (C);
                                 Areas := Areas
                                   + S.Patches (New_Index (J) + C).Area;
                              end loop;
                              for C in 0 .. 3 loop
                                 Count := Count + 1;
                                 S.Rows (Me) (Count) :=
                                   (Integer_32 (New_Index (J) + C),
                                    SMALL_FLOAT
                                      (if Back > 0.0
                                       then F * Share (C) / Back
                                       else F * S.Patches (New_Index (J) + C)
                                                  .Area / Areas));
                              end loop;
                           end;
                        else
                           Count := Count + 1;
                           S.Rows (Me) (Count) :=
                             (Integer_32 (New_Index (J)), Old (K).Factor);
                        end if;
                     end;
                  end loop;
                  Free (Old);
               end;
            else
               Free (Old_Rows (I));
            end if;
         end loop;
      end;
      Free (Old_Rows);
      Free (Old_Sky);
   end Subdivide;

   -----------
   -- Solve --
   -----------


   procedure Solve
     (W       : Scenes.World;
      Result  : out Solution_Access;
      Report  : Reporter := null;
      Threads : Natural := 0;
      Rays    : Positive := Form_Factors.Default_Rays)
   is
      Start    : constant Ada.Calendar.Time := Ada.Calendar.Clock;
      Set      : Scenes.Settings_Record renames W.Settings;
      Patches  : Patch_Vectors.Vector;
      Warnings : Scenes.String_Vectors.Vector;
      S        : constant Solution_Access := new Solution;
      Tasks    : constant Positive :=
        (if Threads = 0 then Positive (System.Multiprocessors.Number_Of_CPUs)
         else Threads);
      Count    : Natural;
   begin
      Meshing.Mesh_World (W, Set.Patch_Size, Patches, Warnings);
      for I in 1 .. Natural (Warnings.Length) loop
         Say (Report, Ada.Strings.Unbounded.To_String (Warnings.Element (I)));
      end loop;
      S.Hash := Files.Scene_Hash (W, Patches);
      S.Initial_Patches := Natural (Patches.Length);
      Set_Patches (S.all, Patches);
      declare
         Stage : constant Ada.Calendar.Time := Ada.Calendar.Clock;
         use type Ada.Calendar.Time;
      begin
         Form_Factors.Compute_All
           (W, S.all, Set.Form_Factor,
            (if Set.Form_Factor = Scenes.Hemicube
             then Form_Factors.Hemicube_Resolution else Rays),
            Set.Seed, Tasks, S.Rays_Traced);
         Say (Report, "radiosity:" & Patch_Count (S.all)'Image
              & " patches, form factors in "
              & Seconds (Ada.Calendar.Clock - Stage));
      end;
      for Pass in 0 .. Set.Subdivide loop
         declare
            E     : Color_Array (1 .. Patch_Count (S.all));
         begin
            Initial_Light (W, S.all, E, S.Rays_Traced);
            if Set.Solver = Scenes.Progressive then
               Progressive (S.all, E, Set.Iterations, Set.Tolerance, Report);
            else
               Gauss_Seidel (S.all, E, Set.Iterations, Set.Tolerance, Report);
            end if;
            Average_Corners (S.all);
         end;
         exit when Pass = Set.Subdivide;
         declare
            Stage : constant Ada.Calendar.Time := Ada.Calendar.Clock;
            use type Ada.Calendar.Time;
         begin
            Subdivide (W, S.all, Set.Subdivide, Rays, Tasks, Count);
            exit when Count = 0;
            Say (Report, "radiosity: subdivision pass" & Natural'Image (Pass + 1)
                 & ":" & Count'Image & " patches split, their"
                 & Natural'Image (4 * Count) & " rows in "
                 & Seconds (Ada.Calendar.Clock - Stage));
         end;
      end loop;
      for I in S.Rows'Range loop
         Free (S.Rows (I));
      end loop;
      Free (S.Rows);
      Free (S.Sky);
      declare
         use type Ada.Calendar.Time;
      begin
         S.Solve_Seconds := Ada.Calendar.Clock - Start;
      end;
      Say (Report, "radiosity: solved in " & Seconds (S.Solve_Seconds)
           & "," & Patch_Count (S.all)'Image & " patches,"
           & S.Iterations'Image
           & (if Set.Solver = Scenes.Progressive then " shots" else " sweeps")
           & ", residual " & Image (S.Residual));
      Result := S;
   end Solve;

   -------------------
   -- Ensure_Solved --
   -------------------

   procedure Ensure_Solved
     (W       : Scenes.World;
      Report  : Reporter := null;
      Threads : Natural := 0)
   is
      S : Solution_Access;
   begin
      if W.Radiosity.Solution = null then
         Solve (W, S, Report, Threads);
         W.Radiosity.Solution := Scenes.Radiosity_Solution_Access (S);
      end if;
   end Ensure_Solved;

   procedure To_Standard_Error (Line : String) is
   begin
      Ada.Text_IO.Put_Line (Ada.Text_IO.Standard_Error, Line);
   end To_Standard_Error;

   function Solution_Of (W : Scenes.World) return Solution_Access is
     (if W.Radiosity = null or else W.Radiosity.Solution = null then null
      elsif W.Radiosity.Solution.all in Solution'Class
      then Solution_Access (W.Radiosity.Solution) else null);

end M_Dart.Radiosity.Solvers;
