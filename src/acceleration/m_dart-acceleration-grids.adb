with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Unchecked_Deallocation;
with M_Dart.Math3D;                use M_Dart.Math3D;
with M_Dart.Acceleration.Flat_BVH;

package body M_Dart.Acceleration.Grids is

   use M_Dart.Bounding_Boxes;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   procedure Free is new Ada.Unchecked_Deallocation
     (Access_Array, Access_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Index_Array, Index_Array_Access);

   procedure Clear (G : in out Grid) is
   begin
      Free (G.Starts);
      Free (G.References);
      Free (G.Members);
      Free (G.Unbounded);
      G.N := [others => 0];
   end Clear;

   function Cell_Of (G : Grid; A : Natural; X : LARGE_FLOAT) return Natural
     with Inline;
   --  The cell along axis A holding coordinate X, clamped to the grid.

   function Cell_Of (G : Grid; A : Natural; X : LARGE_FLOAT) return Natural
   is
      V : constant LARGE_FLOAT := (X - G.Lo (A)) * G.Inv_Size (A);
   begin
      if not (V > 0.0) then
         return 0;
      elsif V >= LARGE_FLOAT (G.N (A)) then
         return G.N (A) - 1;
      else
         return Natural'Min (G.N (A) - 1,
                             Natural (LARGE_FLOAT'Floor (V)));
      end if;
   end Cell_Of;

   -----------
   -- Build --
   -----------

   procedure Build
     (G       : in out Grid;
      Members : Object_Array;
      Density : LARGE_FLOAT := Default_Density)
   is
      type Box_Array is array (Members'Range) of Bounding_Box;
      type Box_Array_Access is access Box_Array;
      procedure Free is new Ada.Unchecked_Deallocation
        (Box_Array, Box_Array_Access);
      type Flag_Array is array (Members'Range) of Boolean;
      type Flag_Array_Access is access Flag_Array;
      procedure Free is new Ada.Unchecked_Deallocation
        (Flag_Array, Flag_Array_Access);
      Boxes   : Box_Array_Access := new Box_Array;
      In_Grid : Flag_Array_Access := new Flag_Array;
      --  Whether a member is in the grid (else in the unbounded list).
      --  Both on the heap: a scene may have millions of members.
      Inside  : Natural := 0;
      Outside : Natural := 0;
      Whole   : Bounding_Box := Empty;
   begin
      Clear (G);
      for I in Members'Range loop
         Boxes (I) := Members (I).Bounds;
         In_Grid (I) := Flat_BVH.Representable (Boxes (I));
         if In_Grid (I) then
            declare
               B     : constant Bounding_Box := Boxes (I);
               Scale : LARGE_FLOAT := 0.0;
               Pad   : Vector3D;
            begin
               for A in Axis loop
                  Scale := LARGE_FLOAT'Max
                    (Scale, LARGE_FLOAT'Max (abs Get (B.Min, A),
                                             abs Get (B.Max, A)));
               end loop;
               Pad := ConstructVector3D (1.0, 1.0, 1.0) * (Box_Margin * Scale);
               Boxes (I) := (Min => B.Min - Pad, Max => B.Max + Pad);
               Whole := Union (Whole, Boxes (I));
            end;
            Inside := Inside + 1;
         else
            Outside := Outside + 1;
         end if;
      end loop;

      if Outside > 0 then
         G.Unbounded := new Access_Array (0 .. Outside - 1);
         Outside := 0;
         for I in Members'Range loop
            if not In_Grid (I) then
               G.Unbounded (Outside) := Members (I);
               Outside := Outside + 1;
            end if;
         end loop;
      end if;
      if Inside = 0 then
         Free (Boxes);
         Free (In_Grid);
         return;
      end if;

      G.Members := new Access_Array (0 .. Inside - 1);
      Inside := 0;
      for I in Members'Range loop
         if In_Grid (I) then
            G.Members (Inside) := Members (I);
            Inside := Inside + 1;
         end if;
      end loop;

      --  The box, with some thickness along every axis (a flat scene
      --  gets one cell across).
      declare
         Widest : LARGE_FLOAT := 0.0;
         Thin   : LARGE_FLOAT;
         Lo, Hi : Axis_Values;
      begin
         for A in Axis loop
            Widest := LARGE_FLOAT'Max
              (Widest, Get (Whole.Max, A) - Get (Whole.Min, A));
         end loop;
         Thin := LARGE_FLOAT'Max (1.0E-6 * Widest, 1.0E-20);
         for A in Axis loop
            Lo (Axis'Pos (A)) := Get (Whole.Min, A);
            Hi (Axis'Pos (A)) := Get (Whole.Max, A);
            if Hi (Axis'Pos (A)) - Lo (Axis'Pos (A)) < Thin then
               Lo (Axis'Pos (A)) := Lo (Axis'Pos (A)) - Thin;
               Hi (Axis'Pos (A)) := Hi (Axis'Pos (A)) + Thin;
            end if;
         end loop;
         G.Box := Make (ConstructPoint3D (Lo (0), Lo (1), Lo (2)),
                        ConstructPoint3D (Hi (0), Hi (1), Hi (2)));
         G.Lo := Lo;
      end;

      --  The resolution: about Density cells per object, within the
      --  limits.
      declare
         Width      : Axis_Values;
         Widest     : LARGE_FLOAT := 0.0;
         Flat       : array (0 .. 2) of Boolean;
         Dimensions : Natural := 0;
         Product    : LARGE_FLOAT := 1.0;
         Side       : LARGE_FLOAT;
         References : Integer_64;

         procedure Resolve;
         --  G.N, G.Size and G.Inv_Size for the cell side Side.

         procedure Resolve is
         begin
            for A in 0 .. 2 loop
               if Flat (A) then
                  G.N (A) := 1;
               else
                  G.N (A) := Natural
                    (LARGE_FLOAT'Min
                       (LARGE_FLOAT (Max_Cells_Per_Axis),
                        LARGE_FLOAT'Max
                          (1.0, LARGE_FLOAT'Ceiling (Width (A) / Side))));
               end if;
               G.Size (A) := Width (A) / LARGE_FLOAT (G.N (A));
               G.Inv_Size (A) := LARGE_FLOAT (G.N (A)) / Width (A);
            end loop;
         end Resolve;

         function Total return Integer_64 is
           (Integer_64 (G.N (0)) * Integer_64 (G.N (1))
            * Integer_64 (G.N (2)));

         function Count_References return Integer_64;
         --  The entries all the cells' lists would have.

         function Count_References return Integer_64 is
            Sum : Integer_64 := 0;
         begin
            for I in Members'Range loop
               if In_Grid (I) then
                  declare
                     B       : Bounding_Box renames Boxes (I);
                     Product : Integer_64 := 1;
                  begin
                     for A in Axis loop
                        Product := Product * Integer_64
                          (Cell_Of (G, Axis'Pos (A), Get (B.Max, A))
                           - Cell_Of (G, Axis'Pos (A), Get (B.Min, A)) + 1);
                     end loop;
                     Sum := Sum + Product;
                  end;
               end if;
            end loop;
            return Sum;
         end Count_References;
      begin
         for A in Axis loop
            Width (Axis'Pos (A)) := Get (G.Box.Max, A) - Get (G.Box.Min, A);
            Widest := LARGE_FLOAT'Max (Widest, Width (Axis'Pos (A)));
         end loop;
         for A in 0 .. 2 loop
            Flat (A) := Width (A) <= 1.0E-5 * Widest;
            if not Flat (A) then
               Dimensions := Dimensions + 1;
               Product := Product * (Width (A) / Widest);
            end if;
         end loop;
         --  Side relative to Widest, so that the product cannot overflow.
         Side := Widest * Elementary."**"
           (Product / (Density * LARGE_FLOAT (Inside)),
            1.0 / LARGE_FLOAT (Dimensions));
         loop
            Resolve;
            exit when Total <= Max_Cells;
            Side := Side * 1.26;
         end loop;
         loop
            References := Count_References;
            --  (With one cell, each object is listed once: no grid lists
            --  fewer.)
            exit when References <= Max_References or else Total = 1;
            Side := Side * 1.26;
            Resolve;
         end loop;

         --  The lists: counts, then starts, then the entries.
         G.Starts := new Index_Array (0 .. Natural (Total));
         G.Starts.all := [others => 0];
         G.References := new Index_Array (0 .. Natural (References) - 1);
      end;

      declare
         Starts : Index_Array renames G.Starts.all;
         Member : Natural := 0;
         Sum    : Integer_32 := 0;
         Next   : Integer_32;

         generic
            with procedure Visit (Cell : Natural);
         procedure For_Each_Cell (B : Bounding_Box);
         --  Visit every cell B overlaps.

         procedure For_Each_Cell (B : Bounding_Box) is
            Lo : constant Cell_Counts :=
              [Cell_Of (G, 0, GetX (B.Min)), Cell_Of (G, 1, GetY (B.Min)),
               Cell_Of (G, 2, GetZ (B.Min))];
            Hi : constant Cell_Counts :=
              [Cell_Of (G, 0, GetX (B.Max)), Cell_Of (G, 1, GetY (B.Max)),
               Cell_Of (G, 2, GetZ (B.Max))];
         begin
            for Z in Lo (2) .. Hi (2) loop
               for Y in Lo (1) .. Hi (1) loop
                  for X in Lo (0) .. Hi (0) loop
                     Visit (X + G.N (0) * (Y + G.N (1) * Z));
                  end loop;
               end loop;
            end loop;
         end For_Each_Cell;

         procedure Count (Cell : Natural);
         procedure Count (Cell : Natural) is
         begin
            Starts (Cell) := Starts (Cell) + 1;
         end Count;

         procedure Enter (Cell : Natural);
         procedure Enter (Cell : Natural) is
         begin
            --  Starts (Cell) is, meanwhile, the end of its list so far.
            G.References (Natural (Starts (Cell))) := Integer_32 (Member);
            Starts (Cell) := Starts (Cell) + 1;
         end Enter;

         procedure Count_All is new For_Each_Cell (Count);
         procedure Enter_All is new For_Each_Cell (Enter);
      begin
         for I in Members'Range loop
            if In_Grid (I) then
               Count_All (Boxes (I));
            end if;
         end loop;
         --  Starts (C): the start of list C; the sentinel, the total.
         for C in Starts'Range loop
            Next := Sum + Starts (C);
            Starts (C) := Sum;
            Sum := Next;
         end loop;
         for I in Members'Range loop
            if In_Grid (I) then
               Enter_All (Boxes (I));
               Member := Member + 1;
            end if;
         end loop;
         --  Each start has moved to the next list's start: shift back.
         for C in reverse Starts'First + 1 .. Starts'Last loop
            Starts (C) := Starts (C - 1);
         end loop;
         Starts (Starts'First) := 0;
         pragma Assert (Natural (Starts (Starts'Last)) = G.References'Length,
                        "the grid's lists do not add up");
      end;
      Free (Boxes);
      Free (In_Grid);
   end Build;

   -----------------
   -- The walk    --
   -----------------

   Recent_Size : constant := 8;
   --  How many of the last objects tested a walk remembers.

   generic
      with procedure Test
        (Member : Objects.Object_Access; Limit : in out LARGE_FLOAT;
         Stop   : out Boolean);
      --  Test one object for hits in (T_Min, Limit): shorten Limit to a
      --  hit found, or Stop the walk.
   procedure Walk
     (G : Grid; R : Ray; T_Min : LARGE_FLOAT; Limit : in out LARGE_FLOAT);
   --  Visit the cells R crosses in (T_Min, Limit) in order, testing their
   --  objects (each once while it stays among the Recent_Size last ones),
   --  until the cell where Limit falls.

   procedure Walk
     (G : Grid; R : Ray; T_Min : LARGE_FLOAT; Limit : in out LARGE_FLOAT)
   is
      O      : constant Axis_Values :=
        [GetX (R.Origin), GetY (R.Origin), GetZ (R.Origin)];
      D      : constant Axis_Values :=
        [GetX (R.Direction), GetY (R.Direction), GetZ (R.Direction)];
      Inv    : Axis_Values;
      Cell   : array (0 .. 2) of Integer;
      Step   : array (0 .. 2) of Integer;
      Next_T : Axis_Values;
      Recent : array (0 .. Recent_Size - 1) of Integer_32 := [others => -1];
      Oldest : Natural := 0;
      T0, T1 : LARGE_FLOAT;
      Stop   : Boolean := False;
      A      : Natural;

      function Boundary (A : Natural) return LARGE_FLOAT is
        ((G.Lo (A)
          + LARGE_FLOAT (Cell (A) + (if Step (A) > 0 then 1 else 0))
            * G.Size (A)
          - O (A)) * Inv (A))
        with Inline;
      --  The parameter where the ray leaves the current cell along A.
   begin
      if G.Starts = null
        or else not Hit (G.Box, R, T_Min, Limit, T0, T1)
      then
         return;
      end if;
      for K in 0 .. 2 loop
         Inv (K) := 1.0 / D (K);
         Cell (K) := Cell_Of (G, K, O (K) + T0 * D (K));
         if D (K) > 0.0 then
            Step (K) := 1;
            Next_T (K) := Boundary (K);
         elsif D (K) < 0.0 then
            Step (K) := -1;
            Next_T (K) := Boundary (K);
         else
            Step (K) := 0;
            Next_T (K) := Infinity;
         end if;
      end loop;

      loop
         declare
            C : constant Natural :=
              Cell (0) + G.N (0) * (Cell (1) + G.N (1) * Cell (2));
         begin
            for K in Natural (G.Starts (C)) .. Natural (G.Starts (C + 1)) - 1
            loop
               declare
                  Index : constant Integer_32 := G.References (K);
                  Seen  : Boolean := False;
               begin
                  for Q of Recent loop
                     Seen := Seen or else Q = Index;
                  end loop;
                  if not Seen then
                     Recent (Oldest) := Index;
                     Oldest := (Oldest + 1) mod Recent_Size;
                     Test (G.Members (Natural (Index)), Limit, Stop);
                     if Stop then
                        return;
                     end if;
                  end if;
               end;
            end loop;
         end;
         --  The next cell: across the nearest boundary.
         A := 0;
         if Next_T (1) < Next_T (A) then
            A := 1;
         end if;
         if Next_T (2) < Next_T (A) then
            A := 2;
         end if;
         --  Whatever lies before Limit is in the cells visited.
         exit when Limit <= Next_T (A);
         Cell (A) := Cell (A) + Step (A);
         exit when Cell (A) < 0 or else Cell (A) >= G.N (A);
         Next_T (A) := Boundary (A);
      end loop;
   end Walk;

   ---------------
   -- Intersect --
   ---------------

   function Intersect
     (G : Grid; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Found   : Boolean := False;
      Nearest : LARGE_FLOAT := T_Max;

      procedure Test
        (Member : Objects.Object_Access; Limit : in out LARGE_FLOAT;
         Stop   : out Boolean) with Inline;

      procedure Test
        (Member : Objects.Object_Access; Limit : in out LARGE_FLOAT;
         Stop   : out Boolean) is
      begin
         Stop := False;
         if Member.Intersect (R, T_Min, Limit, Hit) then
            Limit := Hit.T;
            Found := True;
         end if;
      end Test;

      procedure Search is new Walk (Test);
   begin
      if G.Unbounded /= null then
         for Obj of G.Unbounded.all loop
            if Obj.Intersect (R, T_Min, Nearest, Hit) then
               Nearest := Hit.T;
               Found := True;
            end if;
         end loop;
      end if;
      Search (G, R, T_Min, Nearest);
      return Found;
   end Intersect;

   --------------
   -- Occluded --
   --------------

   function Occluded
     (G : Grid; R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean
   is
      Any         : Boolean := False;
      Segment_End : LARGE_FLOAT := T_Max;

      procedure Test
        (Member : Objects.Object_Access; Limit : in out LARGE_FLOAT;
         Stop   : out Boolean) with Inline;

      procedure Test
        (Member : Objects.Object_Access; Limit : in out LARGE_FLOAT;
         Stop   : out Boolean) is
      begin
         Stop := Member.Occluded (R, T_Min, Limit);
         Any := Any or else Stop;
      end Test;

      procedure Search is new Walk (Test);
   begin
      if G.Unbounded /= null then
         for Obj of G.Unbounded.all loop
            if Obj.Occluded (R, T_Min, T_Max) then
               return True;
            end if;
         end loop;
      end if;
      Search (G, R, T_Min, Segment_End);
      return Any;
   end Occluded;

   function Cells (G : Grid) return Cell_Counts is
     (if G.Starts = null then [others => 0] else G.N);

   function Reference_Count (G : Grid) return Natural is
     (if G.References = null then 0 else G.References'Length);

   function Object_Count (G : Grid) return Natural is
     (if G.Members = null then 0 else G.Members'Length);

   function Unbounded_Count (G : Grid) return Natural is
     (if G.Unbounded = null then 0 else G.Unbounded'Length);

end M_Dart.Acceleration.Grids;
