with Ada.Exceptions;
with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Unchecked_Deallocation;
with Interfaces;
with M_Dart.Frames;
with M_Dart.Samplers.Mappings;
with M_Dart.Integrators.Ray_Cast;

package body M_Dart.Radiosity.Form_Factors is

   package EF is new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use type Interfaces.Unsigned_64;
   use type Scenes.Form_Factor_Method;
   use type Ada.Exceptions.Exception_Occurrence_Access;

   procedure Free is new Ada.Unchecked_Deallocation
     (Row_Entry_Array, Row_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Row_Array, Row_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Color_Array, Color_Array_Access);

   -------------------
   -- Surface_Point --
   -------------------

   procedure Surface_Point
     (W      : Scenes.World;
      S      : Solution;
      P      : Patch;
      From   : Point3D;
      Start  : out Point3D;
      Normal : out Vector3D;
      Traced : in out Long_Long_Integer)
   is
      Hit : Hit_Record;
      H   : constant LARGE_FLOAT := S.Lookup_Height;
   begin
      Start := From;
      Normal := P.Normal;
      if P.Sag > 0.0 then
         Traced := Traced + 1;
         if W.Root.Intersect (Make_Ray (From + P.Normal * H, -P.Normal),
                              0.0, 3.0 * H, Hit)
         then
            Start := Hit.Point;
            Normal := To_Vector (Integrators.Ray_Cast.Leaving_Side
                                   (Hit.Geometric_Normal, P.Normal));
         else
            Start := From + P.Normal * H;
         end if;
      end if;
   end Surface_Point;

   -----------------
   -- Compute_Row --
   -----------------

   procedure Compute_Row
     (W        : Scenes.World;
      S        : Solution;
      I        : Positive;
      Method   : Scenes.Form_Factor_Method;
      Rays     : Positive;
      Seed     : Random.Unsigned_64;
      Weights  : in out Weight_Array;
      Touched  : in out Index_Array;
      Row      : out Row_Access;
      Sky      : out RGB_Color;
      Visible  : out LARGE_FLOAT;
      Traced   : in out Long_Long_Integer)
   is
      P       : Patch renames S.Patches (I);
      F       : constant Frames.Frame := Frames.From_Normal (P.Normal);
      Count   : Natural := 0;
      Total   : LARGE_FLOAT := 0.0;
      Hidden  : LARGE_FLOAT := 0.0;
      Sky_Sum : RGB_Color := Black;

      procedure Shoot (From : Point3D; Direction : Vector3D;
                       Weight : LARGE_FLOAT)
      is
         Start  : Point3D;
         Normal : Vector3D;
         Hit    : Hit_Record;
      begin
         Surface_Point (W, S, P, From, Start, Normal, Traced);
         declare
            Lift : constant LARGE_FLOAT := Integrators.Ray_Cast.Offset (Start);
            R    : constant Ray := Make_Ray (Start + Normal * Lift, Direction);
         begin
            Traced := Traced + 1;
            if not W.Root.Intersect (R, 0.0, Infinity, Hit) then
               Total := Total + Weight;
               if W.Environment.Present then
                  Sky_Sum := Sky_Sum
                    + Integrators.Ray_Cast.Escaped (W, Direction) * Weight;
               end if;
               return;
            elsif Hit.T < Cover_Offsets * Lift then
               --  The point is covered (a box standing on a floor): it is
               --  not part of the visible patch.
               Hidden := Hidden + Weight;
               return;
            end if;
            Total := Total + Weight;
            declare
               Facing : constant Vector3D :=
                 To_Vector (Integrators.Ray_Cast.Leaving_Side
                              (Hit.Geometric_Normal, -Direction));
               Found  : Boolean;
               J      : Positive;
               T, B1, B2 : LARGE_FLOAT;
               Tri    : Natural;
            begin
               --  The patch under the true hit, on the side the ray came
               --  from (none: a plane beyond its clipped square; the
               --  light is lost).
               Trace (S, Make_Ray (Hit.Point + Facing * S.Lookup_Height,
                                   -Facing),
                      0.0, 3.0 * S.Lookup_Height, Found, J, T, Tri, B1, B2);
               if Found and then J /= I then
                  if Weights (J) = 0.0 then
                     Count := Count + 1;
                     Touched (Count) := J;
                  end if;
                  Weights (J) := Weights (J) + Weight;
               end if;
            end;
         end;
      end Shoot;

   begin
      if Method = Scenes.Ray_Cast_Form_Factors then
         declare
            Side : constant Positive :=
              Positive (LARGE_FLOAT'Ceiling
                          (EF.Sqrt (LARGE_FLOAT (Rays)) - 1.0E-9));
            K    : constant Positive := Side * Side;
            G    : Random.Generator :=
              Random.Create (Random.Mix (Seed) + Random.Unsigned_64 (I),
                             Random.Unsigned_64 (I));
            U1, V1, U2, V2 : LARGE_FLOAT;
            type Permutation is array (Natural range <>) of Natural;
            type Permutation_Access is access Permutation;
            procedure Free is new Ada.Unchecked_Deallocation
              (Permutation, Permutation_Access);
            Order : Permutation_Access := new Permutation (0 .. K - 1);
         begin
            --  The direction strata paired with the origin strata by a
            --  random permutation (Fisher-Yates).
            for N in Order'Range loop
               Order (N) := N;
            end loop;
            for N in reverse 1 .. K - 1 loop
               declare
                  Pick : Natural;
                  Swap : Natural;
               begin
                  Random.Next_Below (G, N + 1, Pick);
                  Swap := Order (N);
                  Order (N) := Order (Pick);
                  Order (Pick) := Swap;
               end;
            end loop;
            for N in 0 .. K - 1 loop
               declare
                  D : constant Natural := Order (N);
               begin
                  Random.Next_Float (G, U1);
                  Random.Next_Float (G, V1);
                  Random.Next_Float (G, U2);
                  Random.Next_Float (G, V2);
                  U1 := (LARGE_FLOAT (N mod Side) + U1) / LARGE_FLOAT (Side);
                  V1 := (LARGE_FLOAT (N / Side) + V1) / LARGE_FLOAT (Side);
                  U2 := (LARGE_FLOAT (D mod Side) + U2) / LARGE_FLOAT (Side);
                  V2 := (LARGE_FLOAT (D / Side) + V2) / LARGE_FLOAT (Side);
                  Shoot (Point_On (P, LARGE_FLOAT'Min (U1, 1.0),
                                   LARGE_FLOAT'Min (V1, 1.0)),
                         Frames.To_World
                           (F, Samplers.Mappings.Cosine_Hemisphere
                              (LARGE_FLOAT'Min (U2, 1.0),
                               LARGE_FLOAT'Min (V2, 1.0))),
                         1.0);
               end;
            end loop;
            Free (Order);
         end;
      else
         declare
            Res  : constant Positive := Rays + Rays mod 2;
            Cell : constant LARGE_FLOAT := 2.0 / LARGE_FLOAT (Res);
            DA   : constant LARGE_FLOAT := Cell * Cell;
         begin
            --  The top face z = 1.
            for A in 0 .. Res - 1 loop
               for B in 0 .. Res - 1 loop
                  declare
                     X : constant LARGE_FLOAT :=
                       -1.0 + (LARGE_FLOAT (A) + 0.5) * Cell;
                     Y : constant LARGE_FLOAT :=
                       -1.0 + (LARGE_FLOAT (B) + 0.5) * Cell;
                     Q : constant LARGE_FLOAT := X * X + Y * Y + 1.0;
                  begin
                     Shoot (P.Centre,
                            Frames.To_World
                              (F, Normalize (ConstructVector3D (X, Y, 1.0))),
                            DA / (MyPI * Q * Q));
                  end;
               end loop;
            end loop;
            --  The four sides, each Res × Res/2 cells above the horizon.
            for Face in 1 .. 4 loop
               for A in 0 .. Res - 1 loop
                  for B in 0 .. Res / 2 - 1 loop
                     declare
                        Y : constant LARGE_FLOAT :=
                          -1.0 + (LARGE_FLOAT (A) + 0.5) * Cell;
                        Z : constant LARGE_FLOAT :=
                          (LARGE_FLOAT (B) + 0.5) * Cell;
                        Q : constant LARGE_FLOAT := Y * Y + Z * Z + 1.0;
                        L : constant Vector3D :=
                          (case Face is
                              when 1 => ConstructVector3D (1.0, Y, Z),
                              when 2 => ConstructVector3D (-1.0, -Y, Z),
                              when 3 => ConstructVector3D (-Y, 1.0, Z),
                              when others => ConstructVector3D (Y, -1.0, Z));
                     begin
                        Shoot (P.Centre,
                               Frames.To_World (F, Normalize (L)),
                               Z * DA / (MyPI * Q * Q));
                     end;
                  end loop;
               end loop;
            end loop;
         end;
      end if;
      --  Sorted targets, so that the row is the same whatever the order
      --  the rays found them in (insertion sort: rows are short).
      for A in 2 .. Count loop
         declare
            V : constant Positive := Touched (A);
            B : Natural := A - 1;
         begin
            while B >= 1 and then Touched (B) > V loop
               Touched (B + 1) := Touched (B);
               B := B - 1;
            end loop;
            Touched (B + 1) := V;
         end;
      end loop;
      Row := new Row_Entry_Array (1 .. Count);
      for A in 1 .. Count loop
         Row (A) := (Integer_32 (Touched (A)),
                     SMALL_FLOAT (Weights (Touched (A)) / Total));
         Weights (Touched (A)) := 0.0;
      end loop;
      Sky := (if Total > 0.0 then Sky_Sum / Total else Black);
      Visible := Total / (Total + Hidden);
   end Compute_Row;

   function Corner_Area (P : Patch) return LARGE_FLOAT is
     (Make_Patch (P.Corners, P.Sides, P.Normal, P.Reflectance, P.Emission,
                  P.Surface, P.Depth, P.Sag).Area);
   --  P's area from its corners (its Area may be a visible area).

   ------------------
   -- Compute_Some --
   ------------------

   procedure Compute_Some
     (W       : Scenes.World;
      S       : in out Solution;
      Which   : Flag_Array;
      Method  : Scenes.Form_Factor_Method;
      Rays    : Positive;
      Seed    : Random.Unsigned_64;
      Threads : Positive;
      Traced  : in out Long_Long_Integer)
   is
      N : constant Natural := Patch_Count (S);
      Wanted : Natural := 0;

      protected Work is
         procedure Take (I : out Natural);
         procedure Done (Rays : Long_Long_Integer);
         procedure Failed (E : Ada.Exceptions.Exception_Occurrence);
         function Rays_Total return Long_Long_Integer;
         function Failure return Ada.Exceptions.Exception_Occurrence_Access;
      private
         Next    : Natural := 1;
         Sum     : Long_Long_Integer := 0;
         Problem : Ada.Exceptions.Exception_Occurrence_Access;
      end Work;

      protected body Work is
         procedure Take (I : out Natural) is
         begin
            while Next <= N and then not Which (Next) loop
               Next := Next + 1;
            end loop;
            if Next > N or else Problem /= null then
               I := 0;
            else
               I := Next;
               Next := Next + 1;
            end if;
         end Take;
         procedure Done (Rays : Long_Long_Integer) is
         begin
            Sum := Sum + Rays;
         end Done;
         procedure Failed (E : Ada.Exceptions.Exception_Occurrence) is
         begin
            if Problem = null then
               Problem := Ada.Exceptions.Save_Occurrence (E);
            end if;
         end Failed;
         function Rays_Total return Long_Long_Integer is (Sum);
         function Failure return Ada.Exceptions.Exception_Occurrence_Access
         is (Problem);
      end Work;

      Rows : Row_Array renames S.Rows.all;
      Sky  : Color_Array renames S.Sky.all;

      type Weight_Access is access Weight_Array;
      type Index_Access is access Index_Array;
      procedure Free is new Ada.Unchecked_Deallocation
        (Weight_Array, Weight_Access);
      procedure Free is new Ada.Unchecked_Deallocation
        (Index_Array, Index_Access);

      task type Worker;
      task body Worker is
         Weights : Weight_Access := new Weight_Array'(1 .. N => 0.0);
         Touched : Index_Access := new Index_Array'(1 .. N => 1);
         Mine    : Long_Long_Integer := 0;
         I       : Natural;
         Row     : Row_Access;
         Visible : LARGE_FLOAT;
      begin
         loop
            Work.Take (I);
            exit when I = 0;
            Compute_Row
              (W, S, I, Method,
               (if Method = Scenes.Ray_Cast_Form_Factors
                  and then not Is_Black (S.Patches (I).Emission)
                then Rays * Emitter_Boost else Rays),
               Seed, Weights.all, Touched.all, Row, Sky (I), Visible,
               Mine);
            Free (Rows (I));
            Rows (I) := Row;
            S.Patches (I).Area := Corner_Area (S.Patches (I))
              * LARGE_FLOAT'Max (Visible, Least_Visible);
         end loop;
         Work.Done (Mine);
         Free (Weights);
         Free (Touched);
      exception
         when E : others =>
            Work.Failed (E);
            Free (Weights);
            Free (Touched);
      end Worker;

   begin
      for I in Which'Range loop
         if Which (I) then
            Wanted := Wanted + 1;
         end if;
      end loop;
      if Wanted = 0 then
         return;
      end if;
      declare
         Pool : array (1 .. Positive'Min (Threads, Wanted)) of Worker;
         pragma Unreferenced (Pool);
      begin
         null;
      end;
      if Work.Failure /= null then
         Ada.Exceptions.Reraise_Occurrence (Work.Failure.all);
      end if;
      Traced := Traced + Work.Rays_Total;
   end Compute_Some;

   -----------------
   -- Compute_All --
   -----------------

   procedure Compute_All
     (W       : Scenes.World;
      S       : in out Solution;
      Method  : Scenes.Form_Factor_Method;
      Rays    : Positive;
      Seed    : Random.Unsigned_64;
      Threads : Positive;
      Traced  : in out Long_Long_Integer)
   is
      N : constant Natural := Patch_Count (S);
   begin
      if S.Rows /= null then
         for I in S.Rows'Range loop
            Free (S.Rows (I));
         end loop;
         Free (S.Rows);
      end if;
      Free (S.Sky);
      S.Rows := new Row_Array'(1 .. N => null);
      S.Sky := new Color_Array'(1 .. N => Black);
      Compute_Some (W, S, [1 .. N => True], Method, Rays, Seed, Threads,
                    Traced);
   end Compute_All;

   ------------
   -- Factor --
   ------------

   function Factor (S : Solution; I, J : Positive) return LARGE_FLOAT is
      Row : constant Row_Access := S.Rows (I);
   begin
      for K in Row'Range loop
         if Natural (Row (K).Target) = J then
            return LARGE_FLOAT (Row (K).Factor);
         end if;
      end loop;
      return 0.0;
   end Factor;

   function Row_Sum (S : Solution; I : Positive) return LARGE_FLOAT is
      Row : constant Row_Access := S.Rows (I);
      Sum : LARGE_FLOAT := 0.0;
   begin
      for K in Row'Range loop
         Sum := Sum + LARGE_FLOAT (Row (K).Factor);
      end loop;
      return Sum;
   end Row_Sum;

end M_Dart.Radiosity.Form_Factors;
