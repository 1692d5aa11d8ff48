with Ada.Unchecked_Deallocation;
with Ada.Numerics.Generic_Elementary_Functions;
with M_Dart.Polynomials;           use M_Dart.Polynomials;
with M_Dart.Objects.Shape_Support; use M_Dart.Objects.Shape_Support;

package body M_Dart.Objects.Blobs is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   package BVH renames M_Dart.Acceleration.Flat_BVH;

   type Blob_Access is access all Blob;
   type Item_Array_Access is access BVH.Build_Item_Array;
   procedure Free is new Ada.Unchecked_Deallocation
     (BVH.Build_Item_Array, Item_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (BVH.Node_Array, Node_Array_Access);

   Eps : constant LARGE_FLOAT := LARGE_FLOAT'Model_Epsilon;

   -----------
   -- Parts --
   -----------

   function To_Part (C : Component) return Part is
      Len : constant LARGE_FLOAT :=
        (if C.Kind = Capsule then Distance (C.Base, C.Top) else 0.0);
   begin
      return (Kind     => C.Kind,
              Base     => C.Base,
              Top      => (if C.Kind = Capsule then C.Top else C.Base),
              Axis     => (if C.Kind = Capsule then (C.Top - C.Base) / Len
                           else ConstructVector3D (0.0, 1.0, 0.0)),
              Length   => Len,
              Radius   => C.Radius,
              Inv_R2   => 1.0 / (C.Radius * C.Radius),
              Strength => C.Strength);
   end To_Part;

   function Nearest_Point (Q : Part; P : Point3D) return Point3D is
   begin
      if Q.Kind = Ball then
         return Q.Base;
      end if;
      declare
         H : constant LARGE_FLOAT :=
           LARGE_FLOAT'Max (0.0, LARGE_FLOAT'Min
                              (Q.Length, (P - Q.Base) * Q.Axis));
      begin
         return Q.Base + Q.Axis * H;
      end;
   end Nearest_Point;
   --  The point of the centre (or segment) nearest P.

   function Part_Field (Q : Part; P : Point3D) return LARGE_FLOAT is
      D2 : constant LARGE_FLOAT := Distance_Squared (P, Nearest_Point (Q, P));
      F  : constant LARGE_FLOAT := 1.0 - D2 * Q.Inv_R2;
   begin
      return (if F > 0.0 then Q.Strength * F * F else 0.0);
   end Part_Field;

   function Part_Gradient (Q : Part; P : Point3D) return Vector3D is
      W  : constant Vector3D := P - Nearest_Point (Q, P);
      F  : constant LARGE_FLOAT := 1.0 - Length_Squared (W) * Q.Inv_R2;
   begin
      --  d/dP of S (1 − |W|²/R²)² = −4 S (1 − |W|²/R²) W / R².
      return (if F > 0.0 then W * (-4.0 * Q.Strength * F * Q.Inv_R2)
              else Zero_Vector);
   end Part_Gradient;

   function Part_Box (Q : Part) return Bounding_Box is
      Reach : constant Vector3D :=
        ConstructVector3D (Q.Radius, Q.Radius, Q.Radius);
   begin
      return Union (Make (Q.Base - Reach, Q.Base + Reach),
                    Make (Q.Top - Reach, Q.Top + Reach));
   end Part_Box;

   function Component_Field (C : Component; P : Point3D) return LARGE_FLOAT
   is (Part_Field (To_Part (C), P));

   ------------
   -- Create --
   ------------

   function Create
     (Components : Component_Array;
      Threshold  : LARGE_FLOAT;
      Hierarchy  : Boolean := True) return Object_Access
   is
      Result : constant Blob_Access := new Blob;
      N      : constant Natural := Components'Length;
      Items  : Item_Array_Access := new BVH.Build_Item_Array (0 .. N - 1);
      Nodes  : Node_Array_Access :=
        new BVH.Node_Array (0 .. BVH.Node_Capacity (N) - 1);
      --  On the heap: a blob may have very many components.
      Count  : Natural;
      Box    : Bounding_Box := Empty;
   begin
      for I in Items'Range loop
         declare
            Q     : constant Part :=
              To_Part (Components (Components'First + I));
            B     : constant Bounding_Box := Part_Box (Q);
            Scale : LARGE_FLOAT := 0.0;
         begin
            for A in Axis loop
               Scale := LARGE_FLOAT'Max
                 (Scale, LARGE_FLOAT'Max (abs Get (B.Min, A),
                                          abs Get (B.Max, A)));
            end loop;
            Items (I) := (Box   => BVH.Enclosing (B, 1.0E-7 * Scale),
                          Index => Integer_32 (I));
            if Q.Strength > 0.0 then
               Box := Union (Box, B);
               Result.Positive_Sum := Result.Positive_Sum + Q.Strength;
            end if;
         end;
      end loop;
      BVH.Build (Items.all, Nodes.all, Count,
                 (Max_Leaf => 2, Traversal_Cost => 0.5, others => <>));
      Result.Nodes := new BVH.Node_Array'(Nodes (0 .. Count - 1));
      Free (Nodes);
      Result.Parts := new Part_Array (0 .. N - 1);
      for I in Items'Range loop
         Result.Parts (I) :=
           To_Part (Components (Components'First
                                + Natural (Items (I).Index)));
      end loop;
      Free (Items);
      Result.Threshold := Threshold;
      Result.Use_Hierarchy := Hierarchy;
      Result.Box := Box;
      return Object_Access (Result);
   end Create;

   function Threshold (Obj : Blob) return LARGE_FLOAT is (Obj.Threshold);

   function Component_Count (Obj : Blob) return Positive is
     (Obj.Parts'Length);

   -------------------------
   -- Point queries       --
   -------------------------

   generic
      with procedure Visit (Q : Part);
   procedure For_Parts_Near (Obj : Blob; P : Point3D);
   --  Visit every component whose box holds P (all of them without the
   --  hierarchy).

   procedure For_Parts_Near (Obj : Blob; P : Point3D) is
      procedure Visit_Leaf
        (First, Count : Natural;
         T_Far        : in out LARGE_FLOAT;
         Stop         : out Boolean);

      procedure Visit_Leaf
        (First, Count : Natural;
         T_Far        : in out LARGE_FLOAT;
         Stop         : out Boolean)
      is
         pragma Unreferenced (T_Far);
      begin
         Stop := False;
         for K in First .. First + Count - 1 loop
            Visit (Obj.Parts (K));
         end loop;
      end Visit_Leaf;

      procedure Walk is new BVH.Traverse (Visit_Leaf);
   begin
      if Obj.Use_Hierarchy then
         --  A ray of zero length at P meets exactly the boxes holding P.
         Walk (Obj.Nodes.all,
               Make_Ray (P, ConstructVector3D (1.0, 0.0, 0.0)),
               -1.0E-12, 1.0E-12);
      else
         for Q of Obj.Parts.all loop
            Visit (Q);
         end loop;
      end if;
   end For_Parts_Near;

   function Field (Obj : Blob; P : Point3D) return LARGE_FLOAT is
      Sum : LARGE_FLOAT := 0.0;

      procedure Add (Q : Part) is
      begin
         Sum := Sum + Part_Field (Q, P);
      end Add;

      procedure Sum_Fields is new For_Parts_Near (Add);
   begin
      Sum_Fields (Obj, P);
      return Sum;
   end Field;

   function Gradient (Obj : Blob; P : Point3D) return Vector3D is
      Sum : Vector3D := Zero_Vector;

      procedure Add (Q : Part) is
      begin
         Sum := Sum + Part_Gradient (Q, P);
      end Add;

      procedure Sum_Gradients is new For_Parts_Near (Add);
   begin
      Sum_Gradients (Obj, P);
      return Sum;
   end Gradient;

   overriding function Bounds (Obj : Blob) return Bounding_Box is (Obj.Box);

   overriding function Contains (Obj : Blob; P : Point3D) return Boolean is
     (Field (Obj, P) > Obj.Threshold);

   -------------------------------------
   -- Pieces of components along a ray --
   -------------------------------------

   type Piece_Kind is (Round, Tube);
   --  Round: the field of the distance to a point (a ball, or a capsule's
   --  end); Tube: of the distance to a capsule's axis (beside its segment).

   type Piece is record
      S0, S1   : LARGE_FLOAT;
      --  Where the ray is inside the piece's region, in s (the distance
      --  along the ray from its origin).
      Kind     : Piece_Kind;
      Center   : Point3D;
      --  Round: the point; Tube: the capsule's base.
      Axis     : Vector3D;
      --  Tube: the capsule's unit axis.
      Inv_R2   : LARGE_FLOAT;
      Strength : LARGE_FLOAT;
   end record;

   type Piece_Array is array (1 .. Max_Pieces_Per_Ray) of Piece;

   type Piece_Set is record
      Count : Natural range 0 .. Max_Pieces_Per_Ray := 0;
      Items : Piece_Array;
      Limit : LARGE_FLOAT;
      --  Pieces that begin at or after Limit were put off (the array was
      --  full): the set is complete for s < Limit only.
   end record;

   procedure Add_Piece (Set : in out Piece_Set; P : Piece) is
   begin
      if P.S0 >= Set.Limit or else not (P.S1 > P.S0) then
         return;
      end if;
      if Set.Count < Max_Pieces_Per_Ray then
         Set.Count := Set.Count + 1;
         Set.Items (Set.Count) := P;
         return;
      end if;
      --  Full: put off the piece that begins last (this one or a kept
      --  one); the set is then complete up to where that one begins.
      declare
         Latest : Positive := 1;
      begin
         for I in 2 .. Set.Count loop
            if Set.Items (I).S0 > Set.Items (Latest).S0 then
               Latest := I;
            end if;
         end loop;
         if Set.Items (Latest).S0 > P.S0 then
            Set.Limit := Set.Items (Latest).S0;
            Set.Items (Latest) := P;
         else
            Set.Limit := P.S0;
         end if;
      end;
   end Add_Piece;

   procedure Ball_Span
     (O : Point3D; D : Vector3D; C : Point3D; R : LARGE_FLOAT;
      S0, S1 : out LARGE_FLOAT; Found : out Boolean)
   is
      W    : constant Vector3D := O - C;
      B    : constant LARGE_FLOAT := W * D;
      Perp : constant Vector3D := W - D * B;
      Disc : constant LARGE_FLOAT := R * R - Length_Squared (Perp);
      Root : LARGE_FLOAT;
   begin
      Found := Disc > 0.0;
      if Found then
         Root := Sqrt (Disc);
         S0 := -B - Root;
         S1 := -B + Root;
      else
         S0 := 0.0;
         S1 := 0.0;
      end if;
   end Ball_Span;
   --  Where the line O + s D (|D| = 1) is within R of C, from the point of
   --  the line nearest C (accurate for distant origins).

   procedure Add_Component
     (Set    : in out Piece_Set;
      Q      : Part;
      O      : Point3D;
      D      : Vector3D;
      Lo, Hi : LARGE_FLOAT)
   is
      S0, S1 : LARGE_FLOAT;
      Found  : Boolean;

      procedure Add (Kind : Piece_Kind; Center : Point3D;
                     A, B : LARGE_FLOAT) is
         First : constant LARGE_FLOAT := LARGE_FLOAT'Max (A, Lo);
         Last  : constant LARGE_FLOAT := LARGE_FLOAT'Min (B, Hi);
      begin
         if Last > First then
            Add_Piece (Set, (S0 => First, S1 => Last, Kind => Kind,
                             Center => Center, Axis => Q.Axis,
                             Inv_R2 => Q.Inv_R2, Strength => Q.Strength));
         end if;
      end Add;
   begin
      if Q.Kind = Ball then
         Ball_Span (O, D, Q.Base, Q.Radius, S0, S1, Found);
         if Found then
            Add (Round, Q.Base, S0, S1);
         end if;
         return;
      end if;
      declare
         W      : constant Vector3D := O - Q.Base;
         WA     : constant LARGE_FLOAT := W * Q.Axis;
         DA     : constant LARGE_FLOAT := D * Q.Axis;
         --  The axial coordinate along the ray: WA + DA s.
         Big    : constant LARGE_FLOAT := LARGE_FLOAT'Last;
         H0, H1 : LARGE_FLOAT;
         --  Where the axial coordinate is 0 and Length (DA /= 0).
         Below_From, Below_To, Above_From, Above_To : LARGE_FLOAT;
         Side_From, Side_To : LARGE_FLOAT;
      begin
         if DA /= 0.0 then
            H0 := -WA / DA;
            H1 := (Q.Length - WA) / DA;
            if DA > 0.0 then
               Below_From := -Big;
               Below_To := H0;
               Side_From := H0;
               Side_To := H1;
               Above_From := H1;
               Above_To := Big;
            else
               Above_From := -Big;
               Above_To := H1;
               Side_From := H1;
               Side_To := H0;
               Below_From := H0;
               Below_To := Big;
            end if;
         else
            --  Parallel to the end planes: in one region all along.
            Below_From := Big;
            Below_To := -Big;
            Side_From := Big;
            Side_To := -Big;
            Above_From := Big;
            Above_To := -Big;
            if WA <= 0.0 then
               Below_From := -Big;
               Below_To := Big;
            elsif WA >= Q.Length then
               Above_From := -Big;
               Above_To := Big;
            else
               Side_From := -Big;
               Side_To := Big;
            end if;
         end if;
         if Below_To > Below_From then
            Ball_Span (O, D, Q.Base, Q.Radius, S0, S1, Found);
            if Found then
               Add (Round, Q.Base, LARGE_FLOAT'Max (S0, Below_From),
                    LARGE_FLOAT'Min (S1, Below_To));
            end if;
         end if;
         if Above_To > Above_From then
            Ball_Span (O, D, Q.Top, Q.Radius, S0, S1, Found);
            if Found then
               Add (Round, Q.Top, LARGE_FLOAT'Max (S0, Above_From),
                    LARGE_FLOAT'Min (S1, Above_To));
            end if;
         end if;
         if Side_To > Side_From then
            declare
               W_Perp : constant Vector3D := W - Q.Axis * WA;
               D_Perp : constant Vector3D := D - Q.Axis * DA;
               A      : constant LARGE_FLOAT := Length_Squared (D_Perp);
               R2     : constant LARGE_FLOAT := Q.Radius * Q.Radius;
            begin
               if A < 1.0E-24 then
                  --  Along the axis: at a constant distance from it.
                  if Length_Squared (W_Perp) < R2 then
                     Add (Tube, Q.Base, Side_From, Side_To);
                  end if;
               else
                  declare
                     S_Near : constant LARGE_FLOAT := -(W_Perp * D_Perp) / A;
                     Near   : constant Vector3D := W_Perp + D_Perp * S_Near;
                     Disc   : constant LARGE_FLOAT :=
                       (R2 - Length_Squared (Near)) / A;
                  begin
                     if Disc > 0.0 then
                        Add (Tube, Q.Base,
                             LARGE_FLOAT'Max (S_Near - Sqrt (Disc),
                                              Side_From),
                             LARGE_FLOAT'Min (S_Near + Sqrt (Disc),
                                              Side_To));
                     end if;
                  end;
               end if;
            end;
         end if;
      end;
   end Add_Component;
   --  Add the pieces of Q that the line O + s D (|D| = 1) passes, clipped
   --  to (Lo, Hi).

   procedure Collect
     (Obj    : Blob;
      R      : Ray;
      L      : LARGE_FLOAT;
      D      : Vector3D;
      Lo, Hi : LARGE_FLOAT;
      Set    : out Piece_Set)
   is
      procedure Visit_Leaf
        (First, Count : Natural;
         T_Far        : in out LARGE_FLOAT;
         Stop         : out Boolean);

      procedure Visit_Leaf
        (First, Count : Natural;
         T_Far        : in out LARGE_FLOAT;
         Stop         : out Boolean)
      is
      begin
         Stop := False;
         for K in First .. First + Count - 1 loop
            Add_Component (Set, Obj.Parts (K), R.Origin, D, Lo, Hi);
         end loop;
         if Set.Limit < Hi then
            T_Far := LARGE_FLOAT'Min (T_Far, Set.Limit / L * (1.0 + 1.0E-9));
         end if;
      end Visit_Leaf;

      procedure Walk is new BVH.Traverse (Visit_Leaf);
   begin
      Set.Count := 0;
      Set.Limit := Hi;
      if Obj.Use_Hierarchy then
         Walk (Obj.Nodes.all, R, Lo / L, Hi / L);
      else
         for Q of Obj.Parts.all loop
            Add_Component (Set, Q, R.Origin, D, Lo, Hi);
         end loop;
      end if;
   end Collect;
   --  The pieces of the components along R (direction D = R.Direction /
   --  L) for s in (Lo, Hi).

   ---------------
   -- Solving   --
   ---------------

   type Root_Record is record
      T        : LARGE_FLOAT;
      Point    : Point3D;
      Gradient : Vector3D;
      Crossing : Boolean;
   end record;

   type Root_Record_Array is array (1 .. Max_Crossings) of Root_Record;

   type Blob_Roots is record
      Count : Natural range 0 .. Max_Crossings := 0;
      Items : Root_Record_Array;
   end record;

   type Boundary_Array is array (1 .. 2 * Max_Pieces_Per_Ray) of LARGE_FLOAT;

   procedure Piece_Quadratic
     (P : Piece; Start : Point3D; D : Vector3D;
      C0, C1, C2 : out LARGE_FLOAT; M0, M1 : out LARGE_FLOAT)
   is
      W : constant Vector3D := Start - P.Center;
   begin
      case P.Kind is
         when Round =>
            C2 := 1.0;
            C1 := 2.0 * (W * D);
            C0 := Length_Squared (W);
            M0 := C0;
            M1 := 2.0 * Sqrt (C0);
         when Tube =>
            declare
               WA : constant LARGE_FLOAT := W * P.Axis;
               DA : constant LARGE_FLOAT := D * P.Axis;
            begin
               C2 := 1.0 - DA * DA;
               C1 := 2.0 * (W * D - WA * DA);
               C0 := Length_Squared (W) - WA * WA;
               M0 := Length_Squared (W) + WA * WA;
               M1 := 4.0 * Sqrt (Length_Squared (W));
            end;
      end case;
   end Piece_Quadratic;
   --  d² along Start + u D as C0 + C1 u + C2 u², with bounds M0, M1 on the
   --  magnitudes of the terms that make C0 and C1.

   function Piece_Gradient (P : Piece; X : Point3D) return Vector3D is
      W : Vector3D := X - P.Center;
   begin
      if P.Kind = Tube then
         W := W - P.Axis * (W * P.Axis);
      end if;
      declare
         F : constant LARGE_FLOAT := 1.0 - Length_Squared (W) * P.Inv_R2;
      begin
         return (if F > 0.0 then W * (-4.0 * P.Strength * F * P.Inv_R2)
                 else Zero_Vector);
      end;
   end Piece_Gradient;

   procedure Solve
     (Obj    : Blob;
      R      : Ray;
      T_Min  : LARGE_FLOAT;
      T_Max  : LARGE_FLOAT;
      First  : Boolean;
      Roots  : out Blob_Roots)
   is
      L       : constant LARGE_FLOAT := Length (R.Direction);
      Set     : Piece_Set;
      Ends    : Boundary_Array := [others => 0.0];
      Lo      : LARGE_FLOAT;
      Hi      : LARGE_FLOAT;
      T0, T1  : LARGE_FLOAT;
   begin
      Roots.Count := 0;
      if not (L > 0.0) or else Obj.Positive_Sum <= Obj.Threshold
        or else not Hit (Obj.Box, R, T_Min, T_Max, T0, T1)
      then
         return;
      end if;
      declare
         D : constant Vector3D := R.Direction / L;
      begin
         --  In s = t·L, the distance along the ray; a little beyond the
         --  box's ends (the box is not widened for rounding).
         Lo := LARGE_FLOAT'Max (T_Min * L, T0 * L - 1.0E-9 * (1.0 + abs T0));
         Hi := LARGE_FLOAT'Min (T_Max * L, T1 * L + 1.0E-9 * (1.0 + abs T1));
         while Lo < Hi loop
            Collect (Obj, R, L, D, Lo, Hi, Set);
            declare
               Stretch_End : LARGE_FLOAT := Set.Limit;
               N_Ends      : Natural := 0;
            begin
               if Stretch_End <= Lo then
                  --  More than Max_Pieces_Per_Ray pieces overlap at Lo:
                  --  solve with those kept up to where the first of them
                  --  ends (the others are left out there), then go on.
                  Stretch_End := Hi;
                  for I in 1 .. Set.Count loop
                     Stretch_End :=
                       LARGE_FLOAT'Min (Stretch_End, Set.Items (I).S1);
                  end loop;
               end if;
               for I in 1 .. Set.Count loop
                  for Side in 1 .. 2 loop
                     declare
                        S : constant LARGE_FLOAT :=
                          (if Side = 1 then Set.Items (I).S0
                           else Set.Items (I).S1);
                     begin
                     if S < Stretch_End then
                        --  Insertion in order.
                        declare
                           J : Natural := N_Ends;
                        begin
                           while J >= 1 and then Ends (J) > S loop
                              Ends (J + 1) := Ends (J);
                              J := J - 1;
                           end loop;
                           Ends (J + 1) := S;
                           N_Ends := N_Ends + 1;
                        end;
                     end if;
                     end;
                  end loop;
               end loop;
               if Stretch_End < Hi then
                  N_Ends := N_Ends + 1;
                  Ends (N_Ends) := Stretch_End;
               end if;

               for K in 1 .. N_Ends - 1 loop
                  declare
                     A    : constant LARGE_FLOAT := Ends (K);
                     B    : constant LARGE_FLOAT := Ends (K + 1);
                     Mid  : constant LARGE_FLOAT := 0.5 * (A + B);
                     Most : LARGE_FLOAT := 0.0;
                  begin
                     if B > A then
                        for I in 1 .. Set.Count loop
                           if Set.Items (I).S0 < Mid
                             and then Set.Items (I).S1 > Mid
                             and then Set.Items (I).Strength > 0.0
                           then
                              Most := Most + Set.Items (I).Strength;
                           end if;
                        end loop;
                     end if;
                     --  The field on (A, B) is below the sum of the
                     --  active positive strengths: skip if that cannot
                     --  reach the threshold.
                     if B > A and then Most > Obj.Threshold then
                        declare
                           Start : constant Point3D := R.Origin + D * A;
                           P     : Polynomial :=
                             [0 => -Obj.Threshold, others => 0.0];
                           U     : Polynomial :=
                             [0 => Obj.Threshold, others => 0.0];
                           Found : Root_Array;
                           Count : Natural;
                           Cross : Root_Flags;
                        begin
                           for I in 1 .. Set.Count loop
                              declare
                                 Q  : Piece renames Set.Items (I);
                                 C0, C1, C2, M0, M1 : LARGE_FLOAT;
                                 Q0, Q1, Q2 : LARGE_FLOAT;
                                 A0, A1, A2 : LARGE_FLOAT;
                                 S  : constant LARGE_FLOAT := Q.Strength;
                              begin
                                 if Q.S0 < Mid and then Q.S1 > Mid then
                                    Piece_Quadratic
                                      (Q, Start, D, C0, C1, C2, M0, M1);
                                    --  (1 − d²/R²) = Q0 + Q1 u + Q2 u².
                                    Q0 := 1.0 - C0 * Q.Inv_R2;
                                    Q1 := -C1 * Q.Inv_R2;
                                    Q2 := -C2 * Q.Inv_R2;
                                    A0 := 1.0 + M0 * Q.Inv_R2;
                                    A1 := M1 * Q.Inv_R2;
                                    A2 := abs Q2;
                                    P (0) := P (0) + S * Q0 * Q0;
                                    P (1) := P (1) + S * 2.0 * Q0 * Q1;
                                    P (2) := P (2)
                                      + S * (Q1 * Q1 + 2.0 * Q0 * Q2);
                                    P (3) := P (3) + S * 2.0 * Q1 * Q2;
                                    P (4) := P (4) + S * Q2 * Q2;
                                    U (0) := U (0) + abs S * A0 * A0;
                                    U (1) := U (1) + abs S * 2.0 * A0 * A1;
                                    U (2) := U (2)
                                      + abs S * (A1 * A1 + 2.0 * A0 * A2);
                                    U (3) := U (3) + abs S * 2.0 * A1 * A2;
                                    U (4) := U (4) + abs S * A2 * A2;
                                 end if;
                              end;
                           end loop;
                           for I in U'Range loop
                              U (I) := 16.0 * Eps * U (I);
                           end loop;
                           Roots_Between
                             (P, 0.0, B - A, Found, Count, Cross, U);
                           for J in 1 .. Count loop
                              declare
                                 X : constant Point3D :=
                                   Start + D * Found (J);
                                 G : Vector3D := Zero_Vector;
                                 T : constant LARGE_FLOAT :=
                                   (A + Found (J)) / L;
                              begin
                                 if T > T_Min and then T < T_Max
                                   and then Roots.Count < Max_Crossings
                                 then
                                    for I in 1 .. Set.Count loop
                                       if Set.Items (I).S0 < Mid
                                         and then Set.Items (I).S1 > Mid
                                       then
                                          G := G + Piece_Gradient
                                            (Set.Items (I), X);
                                       end if;
                                    end loop;
                                    Roots.Count := Roots.Count + 1;
                                    Roots.Items (Roots.Count) :=
                                      (T => T, Point => X, Gradient => G,
                                       Crossing => Cross (J));
                                    if First then
                                       return;
                                    end if;
                                 end if;
                              end;
                           end loop;
                        end;
                     end if;
                  end;
               end loop;
               Lo := Stretch_End;
            end;
         end loop;
      end;
   end Solve;
   --  The points of R on the surface for t in (T_Min, T_Max), by
   --  increasing t (only the first when First), each with the field's
   --  gradient there and whether the ray crosses the surface (False: it
   --  touches it).

   function Surface_Hit (Root : Root_Record; R : Ray) return Hit_Record is
      G   : constant LARGE_FLOAT := Length (Root.Gradient);
      N   : constant Normal3D :=
        (if G > 0.0 then To_Normal (-(Root.Gradient / G))
         else To_Normal (-Normalize (R.Direction)));
      NX  : constant LARGE_FLOAT := GetX (N);
      NY  : constant LARGE_FLOAT := GetY (N);
      NZ  : constant LARGE_FLOAT := GetZ (N);
      Hit : Hit_Record;
   begin
      Hit.T := Root.T;
      Hit.Point := Root.Point;
      Hit.Object_Point := Root.Point;
      Hit.Placement := null;
      Hit.Normal := N;
      Hit.Geometric_Normal := N;
      Hit.UV := ConstructPoint2D
        (Longitude (NX, NZ),
         Clamp_Unit (Arccos (LARGE_FLOAT'Max
           (-1.0, LARGE_FLOAT'Min (1.0, -NY))) * MyPI_Inv));
      Hit.DPDU :=
        (if NX = 0.0 and then NZ = 0.0
         then ConstructVector3D (MyPI2, 0.0, 0.0)
         else ConstructVector3D (MyPI2 * NZ, 0.0, -MyPI2 * NX));
      return Hit;
   end Surface_Hit;

   overriding function Intersect
     (Obj : Blob; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Roots : Blob_Roots;
   begin
      Solve (Obj, R, T_Min, T_Max, True, Roots);
      if Roots.Count = 0 then
         return False;
      end if;
      Hit := Surface_Hit (Roots.Items (1), R);
      Set_Object_Properties (Obj, Hit);
      return True;
   end Intersect;

   overriding procedure Crossings
     (Obj : Blob; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      Roots : Blob_Roots;
      Hit   : Hit_Record;
   begin
      Solve (Obj, R, T_Min, T_Max, False, Roots);
      for I in 1 .. Roots.Count loop
         if Roots.Items (I).Crossing then
            Hit := Surface_Hit (Roots.Items (I), R);
            Set_Object_Properties (Obj, Hit);
            Add (List, Hit);
         end if;
      end loop;
   end Crossings;

end M_Dart.Objects.Blobs;
