with Ada.Containers.Generic_Array_Sort;
with Ada.Exceptions;
with Ada.Unchecked_Deallocation;
with M_Dart.Math3D; use M_Dart.Math3D;

package body M_Dart.Acceleration.Flat_BVH is

   function Min (A, B : SMALL_FLOAT) return SMALL_FLOAT is
     (if B < A then B else A) with Inline;
   function Max (A, B : SMALL_FLOAT) return SMALL_FLOAT is
     (if B > A then B else A) with Inline;
   --  Without the NaN handling of 'Min and 'Max (there is no NaN here):
   --  one instruction each.

   -----------
   -- Boxes --
   -----------

   function Union (A, B : Box3) return Box3 is
     ((Lo => [Min (A.Lo (0), B.Lo (0)), Min (A.Lo (1), B.Lo (1)),
              Min (A.Lo (2), B.Lo (2))],
       Hi => [Max (A.Hi (0), B.Hi (0)), Max (A.Hi (1), B.Hi (1)),
              Max (A.Hi (2), B.Hi (2))]));

   function Union (A : Box3; P : Coordinates) return Box3 is
     ((Lo => [Min (A.Lo (0), P (0)), Min (A.Lo (1), P (1)),
              Min (A.Lo (2), P (2))],
       Hi => [Max (A.Hi (0), P (0)), Max (A.Hi (1), P (1)),
              Max (A.Hi (2), P (2))]));

   function Surface_Area (B : Box3) return LARGE_FLOAT is
     (if B.Lo (0) > B.Hi (0) or else B.Lo (1) > B.Hi (1)
        or else B.Lo (2) > B.Hi (2)
      then 0.0
      else
        (declare
            DX : constant LARGE_FLOAT :=
              LARGE_FLOAT (B.Hi (0)) - LARGE_FLOAT (B.Lo (0));
            DY : constant LARGE_FLOAT :=
              LARGE_FLOAT (B.Hi (1)) - LARGE_FLOAT (B.Lo (1));
            DZ : constant LARGE_FLOAT :=
              LARGE_FLOAT (B.Hi (2)) - LARGE_FLOAT (B.Lo (2));
         begin 2.0 * (DX * DY + DY * DZ + DZ * DX)));

   function Inside (Inner, Outer : Box3) return Boolean is
     (for all A in 0 .. 2 =>
        Inner.Lo (A) >= Outer.Lo (A) and then Inner.Hi (A) <= Outer.Hi (A));

   Float_Limit : constant LARGE_FLOAT := 1.0E30;

   function Representable (Box : Bounding_Box) return Boolean is
     (Is_Finite (Box)
      and then (for all A in Axis =>
                  abs Get (Box.Min, A) < Float_Limit
                  and then abs Get (Box.Max, A) < Float_Limit));

   function Down (X : LARGE_FLOAT) return SMALL_FLOAT is
     (declare
         F : constant SMALL_FLOAT := SMALL_FLOAT (X);
      begin (if LARGE_FLOAT (F) > X then SMALL_FLOAT'Pred (F) else F));
   --  The largest float at most X.

   function Up (X : LARGE_FLOAT) return SMALL_FLOAT is
     (declare
         F : constant SMALL_FLOAT := SMALL_FLOAT (X);
      begin (if LARGE_FLOAT (F) < X then SMALL_FLOAT'Succ (F) else F));
   --  The smallest float at least X.

   function Enclosing
     (Box : Bounding_Box; Margin : LARGE_FLOAT := 0.0) return Box3 is
     ((Lo => [Down (GetX (Box.Min) - Margin), Down (GetY (Box.Min) - Margin),
              Down (GetZ (Box.Min) - Margin)],
       Hi => [Up (GetX (Box.Max) + Margin), Up (GetY (Box.Max) + Margin),
              Up (GetZ (Box.Max) + Margin)]));

   -----------------------
   -- Splitting a node  --
   -----------------------

   type Split_Result is record
      Leaf          : Boolean := True;
      --  Keep the node as a leaf; the rest is then meaningless.
      Mid           : Natural := 0;
      --  The second child's first item.
      Axis          : Natural range 0 .. 2 := 0;
      Left_Box      : Box3 := Empty_Box3;
      Left_Centres  : Box3 := Empty_Box3;
      Right_Box     : Box3 := Empty_Box3;
      Right_Centres : Box3 := Empty_Box3;
      --  The bounds of the children's items and of their centroids.
   end record;

   procedure Split
     (Items   : in out Build_Item_Array;
      First   : Natural;
      Last    : Natural;
      Depth   : Natural;
      Box     : Box3;
      Centres : Box3;
      Options : Build_Options;
      Result  : out Split_Result)
     with Pre => First <= Last;
   --  Decide whether the node of Items (First .. Last), of bounds Box and
   --  centroid bounds Centres, at Depth, is a leaf; if not, partition its
   --  items into the two children and give their bounds.  Kept apart from
   --  the recursion (and not inlined) so that the bins live only while a
   --  node is split, not on the stack of every level.

   pragma No_Inline (Split);

   procedure Split
     (Items   : in out Build_Item_Array;
      First   : Natural;
      Last    : Natural;
      Depth   : Natural;
      Box     : Box3;
      Centres : Box3;
      Options : Build_Options;
      Result  : out Split_Result)
   is
      Count     : constant Positive := Last - First + 1;
      Bins_Here : constant Positive :=
        Natural'Max (2, Natural'Min (Options.Bins, Count));
      --  Small nodes get fewer bins: about one per item.

      type Axis_Values is array (0 .. 2) of LARGE_FLOAT;
      Low, Scale : Axis_Values := [others => 0.0];
      Spread     : array (0 .. 2) of Boolean;

      function Bin_Of (C : SMALL_FLOAT; A : Natural) return Natural is
        (Integer'Max
           (0, Integer'Min
              (Bins_Here - 1,
               Integer ((LARGE_FLOAT (C) - Low (A)) * Scale (A) - 0.5))))
        with Inline;
      --  The bin of a centroid coordinate, floor ((c - Low) Scale) clamped
      --  to the bins: for x >= 0, rounding x - 0.5 to the nearest integer
      --  (ties away from zero) gives floor (x), but -1 for x = 0.  One
      --  expression for binning and partitioning, so that both agree.

      type Bin is record
         Box   : Box3;
         Count : Natural;
      end record;
      type Bin_Row is array (0 .. Max_Bins - 1) of Bin;
      type Bin_Rows is array (0 .. 2) of Bin_Row;
      Best_Cost : LARGE_FLOAT := LARGE_FLOAT'Last;
      Best_Axis : Natural range 0 .. 2 := 0;
      Best_Bin  : Natural := 0;
      Node_Area : constant LARGE_FLOAT := Surface_Area (Box);

      procedure Recount (Mid : Natural);
      --  The bounds of both children from their items (after a median
      --  split).

      procedure Recount (Mid : Natural) is
      begin
         for I in First .. Mid - 1 loop
            Result.Left_Box := Union (Result.Left_Box, Items (I).Box);
            Result.Left_Centres :=
              Union (Result.Left_Centres, Items (I).Centre);
         end loop;
         for I in Mid .. Last loop
            Result.Right_Box := Union (Result.Right_Box, Items (I).Box);
            Result.Right_Centres :=
              Union (Result.Right_Centres, Items (I).Centre);
         end loop;
      end Recount;
   begin
      Result := (others => <>);
      if Count = 1 then
         return;
      end if;
      for A in 0 .. 2 loop
         Spread (A) := Centres.Hi (A) > Centres.Lo (A);
         if Spread (A) then
            Low (A) := LARGE_FLOAT (Centres.Lo (A));
            Scale (A) := LARGE_FLOAT (Bins_Here)
              / (LARGE_FLOAT (Centres.Hi (A)) - Low (A));
         end if;
      end loop;

      --  Binned SAH over the three axes, in one pass over the items.
      if Depth < SAH_Depth and then (Spread (0) or Spread (1) or Spread (2))
      then
         declare
            Bins        : Bin_Rows;
            --  Only the Bins_Here first of each spread axis are used (and
            --  set: small nodes, the most numerous, must not pay for all).
            Right_Box   : array (1 .. Max_Bins - 1) of Box3;
            Right_Count : array (1 .. Max_Bins - 1) of Natural;
            Acc         : Box3;
            N           : Natural;
            Cost        : LARGE_FLOAT;
            B           : Natural;
         begin
            for A in 0 .. 2 loop
               if Spread (A) then
                  for K in 0 .. Bins_Here - 1 loop
                     Bins (A) (K) := (Empty_Box3, 0);
                  end loop;
               end if;
            end loop;
            for I in First .. Last loop
               declare
                  It : Build_Item renames Items (I);
               begin
                  for A in 0 .. 2 loop
                     if Spread (A) then
                        B := Bin_Of (It.Centre (A), A);
                        Bins (A) (B).Box := Union (Bins (A) (B).Box, It.Box);
                        Bins (A) (B).Count := Bins (A) (B).Count + 1;
                     end if;
                  end loop;
               end;
            end loop;
            for A in 0 .. 2 loop
               if Spread (A) then
                  --  The right side of split S: bins S .. Bins_Here - 1.
                  Acc := Empty_Box3;
                  N := 0;
                  for S in reverse 1 .. Bins_Here - 1 loop
                     Acc := Union (Acc, Bins (A) (S).Box);
                     N := N + Bins (A) (S).Count;
                     Right_Box (S) := Acc;
                     Right_Count (S) := N;
                  end loop;
                  Acc := Empty_Box3;
                  N := 0;
                  for S in 1 .. Bins_Here - 1 loop
                     Acc := Union (Acc, Bins (A) (S - 1).Box);
                     N := N + Bins (A) (S - 1).Count;
                     if N > 0 and then Right_Count (S) > 0 then
                        Cost := LARGE_FLOAT (N) * Surface_Area (Acc)
                          + LARGE_FLOAT (Right_Count (S))
                            * Surface_Area (Right_Box (S));
                        if Cost < Best_Cost then
                           Best_Cost := Cost;
                           Best_Axis := A;
                           Best_Bin := S;
                           Result.Left_Box := Acc;
                           Result.Right_Box := Right_Box (S);
                        end if;
                     end if;
                  end loop;
               end if;
            end loop;
         end;
      end if;

      if Best_Cost < LARGE_FLOAT'Last then
         --  The SAH cost of the split, in units of one item test.
         Best_Cost := Options.Traversal_Cost
           + (if Node_Area > 0.0 then Best_Cost / Node_Area
              else LARGE_FLOAT (Count));
         if Count <= Options.Max_Leaf and then Best_Cost >= LARGE_FLOAT (Count)
         then
            return;
         end if;
         declare
            A    : constant Natural := Best_Axis;
            I    : Natural := First;
            J    : Natural := Last;
            Swap : Build_Item;
         begin
            --  Items (First .. I - 1): below the split; (J + 1 .. Last): at
            --  or above it.  Each item is looked at once.
            while I <= J loop
               if Bin_Of (Items (I).Centre (A), A) < Best_Bin then
                  Result.Left_Centres :=
                    Union (Result.Left_Centres, Items (I).Centre);
                  I := I + 1;
               else
                  Result.Right_Centres :=
                    Union (Result.Right_Centres, Items (I).Centre);
                  Swap := Items (I);
                  Items (I) := Items (J);
                  Items (J) := Swap;
                  exit when J = First;
                  J := J - 1;
               end if;
            end loop;
            Result.Leaf := False;
            Result.Mid := I;
            Result.Axis := A;
         end;
      elsif Count <= Options.Max_Leaf then
         return;
      else
         --  Too deep for the SAH, or every centroid at one place: the
         --  median along the widest extent of the centroids.
         declare
            A : Natural range 0 .. 2 := 0;
         begin
            for B in 1 .. 2 loop
               if LARGE_FLOAT (Centres.Hi (B)) - LARGE_FLOAT (Centres.Lo (B))
                 > LARGE_FLOAT (Centres.Hi (A)) - LARGE_FLOAT (Centres.Lo (A))
               then
                  A := B;
               end if;
            end loop;
            if Spread (A) then
               declare
                  function Before (Left, Right : Build_Item) return Boolean is
                    (Left.Centre (A) < Right.Centre (A));
                  procedure Sort is new Ada.Containers.Generic_Array_Sort
                    (Natural, Build_Item, Build_Item_Array, Before);
               begin
                  Sort (Items (First .. Last));
               end;
            end if;
            Result.Leaf := False;
            Result.Mid := First + Count / 2;
            Result.Axis := A;
            Recount (Result.Mid);
         end;
      end if;
      pragma Assert (Result.Mid > First and then Result.Mid <= Last,
                     "a BVH split left one side empty");
   end Split;

   procedure Set_Node
     (Nodes : in out Node_Array; Index : Natural; Box : Box3;
      Offset, Count, Split_Axis : Natural) with Inline;

   procedure Set_Node
     (Nodes : in out Node_Array; Index : Natural; Box : Box3;
      Offset, Count, Split_Axis : Natural) is
   begin
      Nodes (Index) :=
        (Box    => Box,
         Offset => Integer_32 (Offset),
         Count  => Integer_16 (Count),
         Axis   => Integer_16 (Split_Axis));
   end Set_Node;

   procedure Build_Subtree
     (Items   : in out Build_Item_Array;
      First   : Natural;
      Last    : Natural;
      Depth   : Natural;
      Box     : Box3;
      Centres : Box3;
      Options : Build_Options;
      Nodes   : in out Node_Array;
      Next    : in out Natural);
   --  The node of Items (First .. Last) at Nodes (Next) and its
   --  descendants after it, depth-first; Next is moved past them.  Offsets
   --  of interior nodes are indices of Nodes; those of leaves, of Items.

   procedure Build_Subtree
     (Items   : in out Build_Item_Array;
      First   : Natural;
      Last    : Natural;
      Depth   : Natural;
      Box     : Box3;
      Centres : Box3;
      Options : Build_Options;
      Nodes   : in out Node_Array;
      Next    : in out Natural)
   is
      Index : constant Natural := Next;
      S     : Split_Result;
   begin
      Next := Next + 1;
      Split (Items, First, Last, Depth, Box, Centres, Options, S);
      if S.Leaf then
         Set_Node (Nodes, Index, Box, First, Last - First + 1, 0);
         return;
      end if;
      Build_Subtree (Items, First, S.Mid - 1, Depth + 1, S.Left_Box,
                     S.Left_Centres, Options, Nodes, Next);
      Set_Node (Nodes, Index, Box, Next, 0, S.Axis);
      Build_Subtree (Items, S.Mid, Last, Depth + 1, S.Right_Box,
                     S.Right_Centres, Options, Nodes, Next);
   end Build_Subtree;

   -----------
   -- Build --
   -----------

   type Node_Array_Access is access Node_Array;
   procedure Free is new Ada.Unchecked_Deallocation
     (Node_Array, Node_Array_Access);

   Top_Depth : constant := 10;
   --  The parallel build splits at most this deep before it hands subtrees
   --  to the tasks: at most 2 ** Top_Depth jobs.

   type Job is record
      First, Last, Depth : Natural := 0;
      Box, Centres       : Box3 := Empty_Box3;
      Nodes              : Node_Array_Access;
      Node_Count         : Natural := 0;
   end record;
   --  A subtree built by one task into its own node array.

   type Job_Array is array (Positive range <>) of Job;
   type Job_Array_Access is access Job_Array;
   procedure Free is new Ada.Unchecked_Deallocation
     (Job_Array, Job_Array_Access);

   type Top_Node is record
      Is_Job      : Boolean := False;
      Job_Index   : Natural := 0;
      Box         : Box3 := Empty_Box3;
      Axis        : Natural range 0 .. 2 := 0;
      Left, Right : Natural := 0;
   end record;
   --  A node of the top of the tree (split by the calling task): an
   --  interior node and its two children, or a job.

   type Top_Array is array (Positive range <>) of Top_Node;
   type Top_Array_Access is access Top_Array;
   procedure Free is new Ada.Unchecked_Deallocation
     (Top_Array, Top_Array_Access);

   protected type Job_Queue is
      procedure Add;
      --  One more job is ready (they are numbered 1, 2, ... in order).
      procedure Close;
      --  No more jobs will come.
      entry Take (Index : out Natural);
      --  The next job, or 0 when there is none and none will come.
      procedure Fail (Occurrence : Ada.Exceptions.Exception_Occurrence);
      --  A task's build failed: keep the first error, hand out no more.
      procedure Raise_Failure;
      --  Raise again the error kept, if any.
   private
      Ready, Taken : Natural := 0;
      Closed       : Boolean := False;
      Failed       : Boolean := False;
      Failure      : Ada.Exceptions.Exception_Occurrence;
   end Job_Queue;

   protected body Job_Queue is
      procedure Add is
      begin
         Ready := Ready + 1;
      end Add;

      procedure Close is
      begin
         Closed := True;
      end Close;

      entry Take (Index : out Natural)
        when Taken < Ready or else Closed or else Failed is
      begin
         if Failed or else Taken = Ready then
            Index := 0;
         else
            Taken := Taken + 1;
            Index := Taken;
         end if;
      end Take;

      procedure Fail (Occurrence : Ada.Exceptions.Exception_Occurrence) is
      begin
         if not Failed then
            Failed := True;
            Ada.Exceptions.Save_Occurrence (Failure, Occurrence);
         end if;
      end Fail;

      procedure Raise_Failure is
      begin
         if Failed then
            Ada.Exceptions.Reraise_Occurrence (Failure);
         end if;
      end Raise_Failure;
   end Job_Queue;

   procedure Build
     (Items      : in out Build_Item_Array;
      Nodes      : out Node_Array;
      Node_Count : out Natural;
      Options    : Build_Options := (others => <>))
   is
      Box, Centres : Box3 := Empty_Box3;
   begin
      Node_Count := 0;
      if Items'Length = 0 then
         return;
      end if;
      for It of Items loop
         Box := Union (Box, It.Box);
         Centres := Union (Centres, It.Centre);
      end loop;
      if Options.Threads = 1 or else Items'Length < Options.Parallel_Items
      then
         Build_Subtree (Items, 0, Items'Last, 0, Box, Centres, Options,
                        Nodes, Node_Count);
         return;
      end if;

      declare
         Job_Size   : constant Positive :=
           Positive'Max (1, Items'Length / (8 * Options.Threads));
         --  Subtrees of at most this many items are jobs.
         Jobs       : Job_Array_Access := new Job_Array (1 .. 2 ** Top_Depth);
         Job_Count  : Natural := 0;
         Tops       : Top_Array_Access :=
           new Top_Array (1 .. 2 ** (Top_Depth + 1));
         Top_Count  : Natural := 0;
         Queue      : Job_Queue;

         procedure Run_Jobs;
         --  Take jobs from Queue and build them until there are no more.

         procedure Run_Jobs is
            Index : Natural;
         begin
            loop
               Queue.Take (Index);
               exit when Index = 0;
               declare
                  J    : Job renames Jobs (Index);
                  Next : Natural := 0;
               begin
                  J.Nodes := new Node_Array
                    (0 .. Node_Capacity (J.Last - J.First + 1) - 1);
                  Build_Subtree (Items, J.First, J.Last, J.Depth, J.Box,
                                 J.Centres, Options, J.Nodes.all, Next);
                  J.Node_Count := Next;
               end;
            end loop;
         exception
            when E : others =>
               Queue.Fail (E);
         end Run_Jobs;

         task type Worker with Storage_Size => 16 * 2 ** 20;
         --  One more builder beside the calling task.

         task body Worker is
         begin
            Run_Jobs;
         end Worker;

         function Plan
           (First, Last, Depth : Natural; Box, Centres : Box3)
            return Positive;
         --  Split the top of the tree over Items (First .. Last), handing
         --  out the subtrees small enough as jobs; the index of its node in
         --  Tops.

         function Plan
           (First, Last, Depth : Natural; Box, Centres : Box3)
            return Positive
         is
            Index : Positive;
            S     : Split_Result;
         begin
            Top_Count := Top_Count + 1;
            Index := Top_Count;
            if Last - First + 1 > Job_Size and then Depth < Top_Depth then
               Split (Items, First, Last, Depth, Box, Centres, Options, S);
               if not S.Leaf then
                  Tops (Index) :=
                    (Is_Job    => False,
                     Job_Index => 0,
                     Box       => Box,
                     Axis      => S.Axis,
                     Left      => Plan (First, S.Mid - 1, Depth + 1,
                                        S.Left_Box, S.Left_Centres),
                     Right     => 0);
                  Tops (Index).Right :=
                    Plan (S.Mid, Last, Depth + 1, S.Right_Box,
                          S.Right_Centres);
                  return Index;
               end if;
            end if;
            --  A job (its root makes the same decision again, the same
            --  way: the tree is the one-task tree).
            Job_Count := Job_Count + 1;
            Jobs (Job_Count) :=
              (First => First, Last => Last, Depth => Depth, Box => Box,
               Centres => Centres, Nodes => null, Node_Count => 0);
            Tops (Index) := (Is_Job => True, Job_Index => Job_Count,
                             Box => Box, others => <>);
            Queue.Add;
            return Index;
         end Plan;

         procedure Emit (Top : Positive);
         --  Nodes of the top node Top and its descendants at
         --  Nodes (Node_Count ..), depth-first.

         procedure Emit (Top : Positive) is
            T : constant Top_Node := Tops (Top);
         begin
            if T.Is_Job then
               declare
                  J    : Job renames Jobs (T.Job_Index);
                  Base : constant Natural := Node_Count;
               begin
                  for K in 0 .. J.Node_Count - 1 loop
                     Nodes (Base + K) := J.Nodes (K);
                     if Nodes (Base + K).Count = 0 then
                        Nodes (Base + K).Offset :=
                          Nodes (Base + K).Offset + Integer_32 (Base);
                     end if;
                  end loop;
                  Node_Count := Base + J.Node_Count;
                  Free (J.Nodes);
               end;
            else
               declare
                  Index : constant Natural := Node_Count;
               begin
                  Node_Count := Node_Count + 1;
                  Emit (T.Left);
                  Set_Node (Nodes, Index, T.Box, Node_Count, 0, T.Axis);
                  Emit (T.Right);
               end;
            end if;
         end Emit;

         Root : Positive := 1;
      begin
         declare
            Helpers : array (2 .. Options.Threads) of Worker;
            pragma Unreferenced (Helpers);
         begin
            begin
               Root := Plan (0, Items'Last, 0, Box, Centres);
            exception
               when E : others =>
                  Queue.Fail (E);
            end;
            Queue.Close;
            Run_Jobs;
         end;
         --  Every helper has finished here.
         begin
            Queue.Raise_Failure;
         exception
            when others =>
               for J of Jobs (1 .. Job_Count) loop
                  Free (J.Nodes);
               end loop;
               Free (Jobs);
               Free (Tops);
               raise;
         end;
         Emit (Root);
         Free (Jobs);
         Free (Tops);
      end;
   end Build;

   --------------
   -- Traverse --
   --------------

   Robust_Far : constant LARGE_FLOAT := 1.0 + 4.0 * LARGE_FLOAT'Model_Epsilon;
   --  The far end of a slab interval is widened by this factor, so that
   --  rounding never culls a box a primitive on its face is hit in
   --  (pbrt's 1 + 2 gamma (3)).

   procedure Traverse
     (Nodes : Node_Array; R : Ray; T_Min, T_Max : LARGE_FLOAT)
   is
      O     : constant array (0 .. 2) of LARGE_FLOAT :=
        [GetX (R.Origin), GetY (R.Origin), GetZ (R.Origin)];
      Inv   : constant array (0 .. 2) of LARGE_FLOAT :=
        [1.0 / GetX (R.Direction), 1.0 / GetY (R.Direction),
         1.0 / GetZ (R.Direction)];
      --  +-infinity along an axis the ray is parallel to.
      Negative : constant array (Integer_16 range 0 .. 2) of Boolean :=
        [Inv (0) < 0.0, Inv (1) < 0.0, Inv (2) < 0.0];
      Stack : array (1 .. Stack_Size) of Natural;
      Top   : Natural := 0;
      Index : Natural := 0;
      T_Far : LARGE_FLOAT := T_Max;
      Stop  : Boolean := False;

      function Enters (B : Box3) return Boolean with Inline;
      --  The slab test of B against (T_Min, T_Far).  NaN (0 times an
      --  infinity: the origin on a slab plane of a parallel ray) fails
      --  every comparison and leaves the interval as it is.

      function Enters (B : Box3) return Boolean is
         Near   : LARGE_FLOAT := T_Min;
         Far    : LARGE_FLOAT := T_Far;
         T0, T1 : LARGE_FLOAT;
      begin
         for A in 0 .. 2 loop
            if Negative (Integer_16 (A)) then
               T0 := (LARGE_FLOAT (B.Hi (A)) - O (A)) * Inv (A);
               T1 := (LARGE_FLOAT (B.Lo (A)) - O (A)) * Inv (A);
            else
               T0 := (LARGE_FLOAT (B.Lo (A)) - O (A)) * Inv (A);
               T1 := (LARGE_FLOAT (B.Hi (A)) - O (A)) * Inv (A);
            end if;
            if T0 > Near then
               Near := T0;
            end if;
            if T1 * Robust_Far < Far then
               Far := T1 * Robust_Far;
            end if;
         end loop;
         return Near <= Far;
      end Enters;
   begin
      if Nodes'Length = 0 then
         return;
      end if;
      loop
         declare
            N       : Node renames Nodes (Index);
            Descend : Boolean := False;
         begin
            if Enters (N.Box) then
               if N.Count > 0 then
                  Visit_Leaf
                    (Natural (N.Offset), Natural (N.Count), T_Far, Stop);
                  if Stop then
                     return;
                  end if;
               else
                  --  Visit first the child on the side the ray comes from.
                  Top := Top + 1;
                  Descend := True;
                  if Negative (N.Axis) then
                     Stack (Top) := Index + 1;
                     Index := Natural (N.Offset);
                  else
                     Stack (Top) := Natural (N.Offset);
                     Index := Index + 1;
                  end if;
               end if;
            end if;
            if not Descend then
               exit when Top = 0;
               Index := Stack (Top);
               Top := Top - 1;
            end if;
         end;
      end loop;
   end Traverse;

   -----------
   -- Check --
   -----------

   function Check
     (Nodes    : Node_Array;
      Items    : Build_Item_Array;
      Max_Leaf : Positive) return String
   is
      Seen : array (Items'Range) of Boolean := [others => False];
      Next : Natural := 0;
      --  The index the depth-first walk expects for the next node.

      function Check (Index, Depth : Natural) return String;

      function Check (Index, Depth : Natural) return String is
         N : Node renames Nodes (Index);
      begin
         if Index /= Next then
            return "node" & Index'Image & " out of depth-first order";
         elsif Depth >= Stack_Size then
            return "node" & Index'Image & " too deep";
         end if;
         Next := Next + 1;
         if N.Count > 0 then
            if Natural (N.Count) > Max_Leaf then
               return "leaf" & Index'Image & " has" & N.Count'Image
                 & " items";
            elsif N.Axis /= 0 then
               return "leaf" & Index'Image & " has an axis";
            end if;
            for K in Natural (N.Offset)
              .. Natural (N.Offset) + Natural (N.Count) - 1
            loop
               if K > Items'Last or else Seen (K) then
                  return "item" & K'Image & " in two leaves or none";
               end if;
               Seen (K) := True;
               if not Inside (Items (K).Box, N.Box) then
                  return "leaf" & Index'Image & " does not hold item"
                    & K'Image;
               end if;
            end loop;
            return "";
         elsif N.Count < 0 or else N.Axis not in 0 .. 2 then
            return "node" & Index'Image & " has a bad count or axis";
         elsif N.Offset < 0 or else Natural (N.Offset) > Nodes'Last
           or else Natural (N.Offset) <= Index + 1
         then
            return "node" & Index'Image & " has a bad second child";
         elsif not Inside (Nodes (Index + 1).Box, N.Box)
           or else not Inside (Nodes (Natural (N.Offset)).Box, N.Box)
         then
            return "node" & Index'Image & " does not hold its children";
         end if;
         declare
            Left : constant String := Check (Index + 1, Depth + 1);
         begin
            if Left /= "" then
               return Left;
            end if;
         end;
         return Check (Natural (N.Offset), Depth + 1);
      end Check;
   begin
      if Nodes'Length = 0 then
         return (if Items'Length = 0 then "" else "no nodes");
      end if;
      declare
         Result : constant String := Check (0, 0);
      begin
         if Result /= "" then
            return Result;
         elsif Next /= Nodes'Length then
            return "unreachable nodes";
         end if;
      end;
      for K in Seen'Range loop
         if not Seen (K) then
            return "item" & K'Image & " in no leaf";
         end if;
      end loop;
      return "";
   end Check;

   -----------
   -- Depth --
   -----------

   function Depth (Nodes : Node_Array) return Natural is
      function Below (Index : Natural) return Positive is
        (if Nodes (Index).Count > 0 then 1
         else 1 + Natural'Max (Below (Index + 1),
                               Below (Natural (Nodes (Index).Offset))));
   begin
      return (if Nodes'Length = 0 then 0 else Below (0));
   end Depth;

end M_Dart.Acceleration.Flat_BVH;
