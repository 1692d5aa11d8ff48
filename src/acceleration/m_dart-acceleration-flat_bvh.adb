with Ada.Unchecked_Conversion;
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

   function Key (B : Box3; A : Natural) return SMALL_FLOAT is
     (B.Lo (A) + B.Hi (A)) with Inline;
   --  Twice the centre of B along axis A: the centroid coordinate that is
   --  binned (the factor 2 changes no decision, and saves a multiply).

   function Keys (B : Box3) return Coordinates is
     ([Key (B, 0), Key (B, 1), Key (B, 2)]) with Inline;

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
      --  The bounds of the children's items and of their keys.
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
   --  key bounds Centres, at Depth, is a leaf; if not, partition its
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
      Last_Bin  : constant Natural := Bins_Here - 1;
      Top       : constant SMALL_FLOAT := SMALL_FLOAT (Last_Bin);

      Widest    : Natural range 0 .. 2 := 0;
      --  The axis of the widest extent of the keys.
      Axis      : Natural range 0 .. 2 := 0;
      --  The axis split along: Widest, or the best of the three.
      Spread    : Boolean;
      Low       : SMALL_FLOAT := 0.0;
      Scale     : SMALL_FLOAT := 0.0;
      --  The bins of the axis being binned, then of Axis.
      Best_Low, Best_Scale : SMALL_FLOAT := 0.0;

      function Bin_Of (K : SMALL_FLOAT) return Natural is
        (declare
            X : constant SMALL_FLOAT := (K - Low) * Scale;
         begin
           (if X >= Top then Last_Bin
            elsif X >= 1.0 then Natural (SMALL_FLOAT'Truncation (X))
            else 0))
        with Inline;
      --  The bin of a key, floor ((k - Low) Scale) clamped to the bins (a
      --  NaN, from an infinite Scale, goes to bin 0).  One expression for
      --  binning and partitioning, so that both agree.

      Best_Cost : LARGE_FLOAT := LARGE_FLOAT'Last;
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
              Union (Result.Left_Centres, Keys (Items (I).Box));
         end loop;
         for I in Mid .. Last loop
            Result.Right_Box := Union (Result.Right_Box, Items (I).Box);
            Result.Right_Centres :=
              Union (Result.Right_Centres, Keys (Items (I).Box));
         end loop;
      end Recount;
   begin
      Result := (others => <>);
      if Count = 1 then
         return;
      end if;
      for A in 1 .. 2 loop
         if LARGE_FLOAT (Centres.Hi (A)) - LARGE_FLOAT (Centres.Lo (A))
           > LARGE_FLOAT (Centres.Hi (Widest))
             - LARGE_FLOAT (Centres.Lo (Widest))
         then
            Widest := A;
         end if;
      end loop;
      Axis := Widest;
      Spread := Centres.Hi (Widest) > Centres.Lo (Widest);

      --  Binned SAH along the widest axis (or each axis), one pass over
      --  the items an axis.
      for A in 0 .. 2 loop
         if Depth < SAH_Depth and then Spread
           and then (A = Widest or else Options.All_Axes)
           and then Centres.Hi (A) > Centres.Lo (A)
         then
            declare
               Bin_Box     : array (0 .. Max_Bins - 1) of Box3;
               Bin_Count   : array (0 .. Max_Bins - 1) of Natural;
               --  Only the Bins_Here first are used (and set: small nodes,
               --  the most numerous, must not pay for all).
               Right_Box   : array (1 .. Max_Bins - 1) of Box3;
               Right_Count : array (1 .. Max_Bins - 1) of Natural;
               Acc         : Box3;
               N           : Natural;
               Cost        : LARGE_FLOAT;
               B           : Natural;
            begin
               Low := Centres.Lo (A);
               Scale := SMALL_FLOAT (Bins_Here) / (Centres.Hi (A) - Low);
               for K in 0 .. Last_Bin loop
                  Bin_Box (K) := Empty_Box3;
                  Bin_Count (K) := 0;
               end loop;
               for I in First .. Last loop
                  declare
                     It : Box3 renames Items (I).Box;
                  begin
                     B := Bin_Of (Key (It, A));
                     Bin_Box (B) := Union (Bin_Box (B), It);
                     Bin_Count (B) := Bin_Count (B) + 1;
                  end;
               end loop;
               --  The right side of split S: bins S .. Last_Bin.
               Acc := Empty_Box3;
               N := 0;
               for S in reverse 1 .. Last_Bin loop
                  Acc := Union (Acc, Bin_Box (S));
                  N := N + Bin_Count (S);
                  Right_Box (S) := Acc;
                  Right_Count (S) := N;
               end loop;
               Acc := Empty_Box3;
               N := 0;
               for S in 1 .. Last_Bin loop
                  Acc := Union (Acc, Bin_Box (S - 1));
                  N := N + Bin_Count (S - 1);
                  if N > 0 and then Right_Count (S) > 0 then
                     Cost := LARGE_FLOAT (N) * Surface_Area (Acc)
                       + LARGE_FLOAT (Right_Count (S))
                         * Surface_Area (Right_Box (S));
                     if Cost < Best_Cost then
                        Best_Cost := Cost;
                        Best_Bin := S;
                        Axis := A;
                        Best_Low := Low;
                        Best_Scale := Scale;
                        Result.Left_Box := Acc;
                        Result.Right_Box := Right_Box (S);
                     end if;
                  end if;
               end loop;
            end;
         end if;
      end loop;
      --  The partition bins along Axis as its SAH did.
      Low := Best_Low;
      Scale := Best_Scale;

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
            A    : constant Natural := Axis;
            I    : Natural := First;
            J    : Natural := Last;
            Swap : Build_Item;
         begin
            --  Items (First .. I - 1): below the split; (J + 1 .. Last): at
            --  or above it.  Each item is looked at once.
            while I <= J loop
               if Bin_Of (Key (Items (I).Box, A)) < Best_Bin then
                  Result.Left_Centres :=
                    Union (Result.Left_Centres, Keys (Items (I).Box));
                  I := I + 1;
               else
                  Result.Right_Centres :=
                    Union (Result.Right_Centres, Keys (Items (I).Box));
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
         if Spread then
            declare
               function Before (Left, Right : Build_Item) return Boolean is
                 (Key (Left.Box, Axis) < Key (Right.Box, Axis));
               procedure Sort is new Ada.Containers.Generic_Array_Sort
                 (Natural, Build_Item, Build_Item_Array, Before);
            begin
               Sort (Items (First .. Last));
            end;
         end if;
         Result.Leaf := False;
         Result.Mid := First + Count / 2;
         Result.Axis := Axis;
         Recount (Result.Mid);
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

   -----------------------
   -- Build_In_Pieces   --
   -----------------------

   procedure Free is new Ada.Unchecked_Deallocation
     (Node_Array, Node_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Top_Array, Top_Array_Access);

   Top_Depth : constant := 10;
   --  A build in pieces splits at most this deep before it builds
   --  subtrees as pieces: at most 2 ** (Top_Depth + 1) - 1 top nodes.

   procedure Clear (Pieces : in out Tree_Pieces);
   --  Free everything Pieces holds.

   procedure Clear (Pieces : in out Tree_Pieces) is
   begin
      if Pieces.Tops /= null then
         for T of Pieces.Tops (1 .. Pieces.Top_Count) loop
            Free (T.Nodes);
         end loop;
      end if;
      Free (Pieces.Tops);
      Pieces.Top_Count := 0;
      Pieces.Node_Count := 0;
   end Clear;

   overriding procedure Finalize (Pieces : in out Tree_Pieces) is
   begin
      Clear (Pieces);
   end Finalize;

   function Node_Count (Pieces : Tree_Pieces) return Natural is
     (Pieces.Node_Count);

   type Index_Array is array (Positive range <>) of Natural;

   protected type Work_Queue (Capacity : Positive) is
      procedure Add (Top : Positive);
      --  Top node Top is ready to be split or built.
      procedure New_Tops (First : out Positive);
      --  Two fresh top nodes, First and First + 1.
      entry Take (Top : out Natural);
      --  A top node to work on, or 0 when all the work is done (or has
      --  failed).  Every top node taken must be Done.
      procedure Done;
      --  The node last taken by a task is split (its children added) or
      --  built.
      procedure Fail (Occurrence : Ada.Exceptions.Exception_Occurrence);
      --  A task's work failed: keep the first error, hand out no more.
      procedure Raise_Failure;
      --  Raise again the error kept, if any.
      function Top_Count return Natural;
      --  The top nodes made so far.
   private
      Ready        : Index_Array (1 .. Capacity);
      Ready_Count  : Natural := 0;
      Busy         : Natural := 0;
      --  Taken and not Done.
      Made         : Natural := 1;
      --  Top node 1 (the root) exists from the start.
      Failed       : Boolean := False;
      Failure      : Ada.Exceptions.Exception_Occurrence;
   end Work_Queue;
   --  The top nodes waiting for a task, as a stack (the last added is
   --  taken first: a task that splits a node takes one of its halves
   --  next, so the work stays deep rather than wide).

   protected body Work_Queue is
      procedure Add (Top : Positive) is
      begin
         Ready_Count := Ready_Count + 1;
         Ready (Ready_Count) := Top;
      end Add;

      procedure New_Tops (First : out Positive) is
      begin
         First := Made + 1;
         Made := Made + 2;
      end New_Tops;

      entry Take (Top : out Natural)
        when Ready_Count > 0 or else Busy = 0 or else Failed is
      begin
         if Failed or else Ready_Count = 0 then
            Top := 0;
         else
            Top := Ready (Ready_Count);
            Ready_Count := Ready_Count - 1;
            Busy := Busy + 1;
         end if;
      end Take;

      procedure Done is
      begin
         Busy := Busy - 1;
      end Done;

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

      function Top_Count return Natural is (Made);
   end Work_Queue;

   procedure Build_In_Pieces
     (Items   : in out Build_Item_Array;
      Pieces  : in out Tree_Pieces;
      Options : Build_Options := (others => <>))
   is
      Box, Centres : Box3 := Empty_Box3;
   begin
      Clear (Pieces);
      if Items'Length = 0 then
         return;
      end if;
      for It of Items loop
         Box := Union (Box, It.Box);
         Centres := Union (Centres, Keys (It.Box));
      end loop;

      declare
         Parallel   : constant Boolean :=
           Items'Length >= Options.Parallel_Items;
         Piece_Size : constant Positive :=
           (if Parallel
            then Positive'Max (1, Items'Length / (8 * Options.Threads))
            else Items'Length);
         --  Subtrees of at most this many items are built as pieces; a
         --  small build is one piece, built by the caller.
         Task_Count : constant Positive :=
           (if Parallel then Options.Threads else 1);
         Capacity   : constant Positive :=
           (if Parallel then 2 ** (Top_Depth + 1) else 1);
         Tops       : Top_Array_Access renames Pieces.Tops;
         Queue      : Work_Queue (Capacity);

         procedure Work (Top : Positive);
         --  Split top node Top into two more (added to Queue), or build it
         --  as a piece.

         procedure Work (Top : Positive) is
            T     : Top_Node renames Tops (Top);
            S     : Split_Result;
            First : Positive;
         begin
            if T.Last - T.First + 1 > Piece_Size and then T.Depth < Top_Depth
            then
               Split (Items, T.First, T.Last, T.Depth, T.Box, T.Centres,
                      Options, S);
               if not S.Leaf then
                  Queue.New_Tops (First);
                  Tops (First) :=
                    (First => T.First, Last => S.Mid - 1,
                     Depth => T.Depth + 1, Box => S.Left_Box,
                     Centres => S.Left_Centres, others => <>);
                  Tops (First + 1) :=
                    (First => S.Mid, Last => T.Last, Depth => T.Depth + 1,
                     Box => S.Right_Box, Centres => S.Right_Centres,
                     others => <>);
                  T.Axis := S.Axis;
                  T.Left := First;
                  T.Right := First + 1;
                  Queue.Add (First + 1);
                  Queue.Add (First);
                  return;
               end if;
            end if;
            --  A piece (its root makes the same decision again, the same
            --  way: the tree is the one-piece tree).
            T.Is_Piece := True;
            T.Nodes := new Node_Array
              (0 .. Node_Capacity (T.Last - T.First + 1) - 1);
            Build_Subtree (Items, T.First, T.Last, T.Depth, T.Box, T.Centres,
                           Options, T.Nodes.all, T.Node_Count);
         end Work;

         procedure Run;
         --  Take top nodes from Queue and work on them until all is done.

         procedure Run is
            Top : Natural;
         begin
            loop
               Queue.Take (Top);
               exit when Top = 0;
               begin
                  Work (Top);
               exception
                  when E : others =>
                     Queue.Fail (E);
               end;
               Queue.Done;
            end loop;
         end Run;

         task type Worker with Storage_Size => 16 * 2 ** 20;
         --  One more builder beside the calling task.

         task body Worker is
         begin
            Run;
         end Worker;
      begin
         Tops := new Top_Array (1 .. Capacity);
         Tops (1) := (First => 0, Last => Items'Last, Depth => 0, Box => Box,
                      Centres => Centres, others => <>);
         Queue.Add (1);
         declare
            Helpers : array (2 .. Task_Count) of Worker;
            pragma Unreferenced (Helpers);
         begin
            Run;
         end;
         --  Every helper has finished here.
         Pieces.Top_Count := Queue.Top_Count;
         begin
            Queue.Raise_Failure;
         exception
            when others =>
               Clear (Pieces);
               raise;
         end;
         Pieces.Node_Count := 0;
         for T of Tops (1 .. Pieces.Top_Count) loop
            Pieces.Node_Count := Pieces.Node_Count
              + (if T.Is_Piece then T.Node_Count else 1);
         end loop;
      end;
   end Build_In_Pieces;

   --------------
   -- Assemble --
   --------------

   procedure Assemble (Pieces : in out Tree_Pieces; Nodes : out Node_Array)
   is
      Next : Natural := 0;

      procedure Emit (Top : Positive);
      --  Nodes of the top node Top and its descendants at Nodes (Next ..),
      --  depth-first.

      procedure Emit (Top : Positive) is
         T : Top_Node renames Pieces.Tops (Top);
      begin
         if T.Is_Piece then
            declare
               Base : constant Natural := Next;
            begin
               for K in 0 .. T.Node_Count - 1 loop
                  Nodes (Base + K) := T.Nodes (K);
                  if Nodes (Base + K).Count = 0 then
                     Nodes (Base + K).Offset :=
                       Nodes (Base + K).Offset + Integer_32 (Base);
                  end if;
               end loop;
               Next := Base + T.Node_Count;
               Free (T.Nodes);
            end;
         else
            declare
               Index : constant Natural := Next;
            begin
               Next := Next + 1;
               Emit (T.Left);
               Set_Node (Nodes, Index, T.Box, Next, 0, T.Axis);
               Emit (T.Right);
            end;
         end if;
      end Emit;
   begin
      if Pieces.Top_Count > 0 then
         Emit (1);
      end if;
      pragma Assert (Next = Nodes'Length);
      Clear (Pieces);
   end Assemble;

   -----------
   -- Build --
   -----------

   procedure Build
     (Items      : in out Build_Item_Array;
      Nodes      : out Node_Array;
      Node_Count : out Natural;
      Options    : Build_Options := (others => <>))
   is
      Pieces : Tree_Pieces;
   begin
      Build_In_Pieces (Items, Pieces, Options);
      Node_Count := Flat_BVH.Node_Count (Pieces);
      Assemble (Pieces, Nodes (0 .. Node_Count - 1));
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
      pragma Suppress (All_Checks);
      O     : constant array (0 .. 2) of LARGE_FLOAT :=
        [GetX (R.Origin), GetY (R.Origin), GetZ (R.Origin)];
      Inv   : constant array (0 .. 2) of LARGE_FLOAT :=
        [1.0 / GetX (R.Direction), 1.0 / GetY (R.Direction),
         1.0 / GetZ (R.Direction)];
      --  +-infinity along an axis the ray is parallel to.
      Negative : constant array (Integer_16 range 0 .. 2) of Boolean :=
        [Inv (0) < 0.0, Inv (1) < 0.0, Inv (2) < 0.0];
      Near_Side : constant array (0 .. 2) of Natural :=
        [(if Negative (0) then 3 else 0), (if Negative (1) then 4 else 1),
         (if Negative (2) then 5 else 2)];
      --  Where a box's near plane along each axis is among its six
      --  coordinates (Lo (A) at A, Hi (A) at 3 + A): Lo for a ray going up
      --  the axis, Hi for one going down; the far plane is at (A + 3) mod 6
      --  of that.  Chosen once per ray, so the slab test has no branch.
      Far_Side : constant array (0 .. 2) of Natural :=
        [(Near_Side (0) + 3) mod 6, (Near_Side (1) + 3) mod 6,
         (Near_Side (2) + 3) mod 6];
      Stack : array (1 .. Stack_Size) of Natural;
      Top   : Natural := 0;
      Index : Natural := 0;
      T_Far : LARGE_FLOAT := T_Max;
      Stop  : Boolean := False;

      type Six is array (0 .. 5) of SMALL_FLOAT;
      function As_Six is new Ada.Unchecked_Conversion (Box3, Six);
      --  Lo (0 .. 2) then Hi (0 .. 2): the layout of Box3.

      function Enters (B : Box3) return Boolean with Inline;
      --  The slab test of B against (T_Min, T_Far).  NaN (0 times an
      --  infinity: the origin on a slab plane of a parallel ray) fails
      --  every comparison and leaves the interval as it is.

      function Enters (B : Box3) return Boolean is
         C    : constant Six := As_Six (B);
         Near : LARGE_FLOAT := T_Min;
         Far  : LARGE_FLOAT := T_Far;
         T0, T1 : LARGE_FLOAT;
      begin
         for A in 0 .. 2 loop
            T0 := (LARGE_FLOAT (C (Near_Side (A))) - O (A)) * Inv (A);
            T1 := (LARGE_FLOAT (C (Far_Side (A))) - O (A)) * Inv (A)
              * Robust_Far;
            Near := (if T0 > Near then T0 else Near);
            Far := (if T1 < Far then T1 else Far);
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
