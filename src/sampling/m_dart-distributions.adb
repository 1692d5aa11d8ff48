with Ada.Unchecked_Deallocation;

package body M_Dart.Distributions is

   procedure Free is
     new Ada.Unchecked_Deallocation (Weight_Array, Weight_Array_Access);
   procedure Free is
     new Ada.Unchecked_Deallocation (Index_Array, Index_Array_Access);

   Below_One : constant LARGE_FLOAT := LARGE_FLOAT'Pred (1.0);
   --  The largest value a uniform number in [0, 1) may take.

   function Below_1 (X : LARGE_FLOAT) return LARGE_FLOAT is
     (LARGE_FLOAT'Min (LARGE_FLOAT'Max (X, 0.0), Below_One)) with Inline;
   --  X clamped into [0, 1): rounding may bring (K + F) / N to 1.

   -----------------
   -- Alias table --
   -----------------

   procedure Clear (Table : in out Alias_Table) is
   begin
      Free (Table.Threshold);
      Free (Table.Alias);
      Free (Table.Probability);
      Table.Count := 0;
      Table.Sum := 0.0;
   end Clear;

   procedure Build (Table : in out Alias_Table; Weights : Weight_Array) is
      N       : constant Natural := Weights'Length;
      Largest : LARGE_FLOAT := 0.0;
      Best    : Positive := 1;
      Scaled  : LARGE_FLOAT := 0.0;
      --  The sum of the weights divided by the largest, which cannot
      --  overflow.
   begin
      Clear (Table);
      Table.Count := N;
      if N = 0 then
         return;
      end if;
      for I in Weights'Range loop
         if Weights (I) > Largest then
            Largest := Weights (I);
            Best := I - Weights'First + 1;
         end if;
      end loop;
      Table.Threshold := new Weight_Array (1 .. N);
      Table.Alias := new Index_Array (1 .. N);
      Table.Probability := new Weight_Array'(1 .. N => 0.0);
      if Largest = 0.0 then
         Table.Threshold.all := [others => 1.0];
         for I in 1 .. N loop
            Table.Alias (I) := I;
         end loop;
         return;
      end if;
      for W of Weights loop
         Scaled := Scaled + W / Largest;
      end loop;
      Table.Sum := Scaled * Largest;
      for I in 1 .. N loop
         Table.Probability (I) := (Weights (Weights'First + I - 1) / Largest)
           / Scaled;
      end loop;

      --  Vose: each slot I holds its own index up to Threshold (I) and an
      --  alias, a "large" index (probability above 1 / N), for the rest.
      declare
         Small, Large : Index_Array_Access := new Index_Array (1 .. N);
         Small_Top, Large_Top : Natural := 0;
         P : Weight_Array renames Table.Threshold.all;
      begin
         for I in 1 .. N loop
            P (I) := Table.Probability (I) * LARGE_FLOAT (N);
            if P (I) < 1.0 then
               Small_Top := Small_Top + 1;
               Small (Small_Top) := I;
            else
               Large_Top := Large_Top + 1;
               Large (Large_Top) := I;
            end if;
         end loop;
         while Small_Top > 0 and then Large_Top > 0 loop
            declare
               S : constant Positive := Small (Small_Top);
               L : constant Positive := Large (Large_Top);
            begin
               Small_Top := Small_Top - 1;
               Table.Alias (S) := L;
               --  P (S) stays: slot S keeps S with that probability.
               P (L) := (P (L) + P (S)) - 1.0;
               if P (L) < 1.0 then
                  Large_Top := Large_Top - 1;
                  Small_Top := Small_Top + 1;
                  Small (Small_Top) := L;
               end if;
            end;
         end loop;
         --  What is left is 1 up to rounding; an index of weight zero left
         --  over (rounding only) must still never be drawn.
         for K in 1 .. Large_Top loop
            P (Large (K)) := 1.0;
            Table.Alias (Large (K)) := Large (K);
         end loop;
         for K in 1 .. Small_Top loop
            if Table.Probability (Small (K)) > 0.0 then
               P (Small (K)) := 1.0;
               Table.Alias (Small (K)) := Small (K);
            else
               P (Small (K)) := 0.0;
               Table.Alias (Small (K)) := Best;
            end if;
         end loop;
         Free (Small);
         Free (Large);
      end;
   end Build;

   function Length (Table : Alias_Table) return Natural is (Table.Count);

   function Total (Table : Alias_Table) return LARGE_FLOAT is (Table.Sum);

   function Probability (Table : Alias_Table; Index : Positive)
     return LARGE_FLOAT is (Table.Probability (Index));

   procedure Sample
     (Table : Alias_Table; U : LARGE_FLOAT; Index : out Positive;
      Probability : out LARGE_FLOAT)
   is
      X    : constant LARGE_FLOAT := U * LARGE_FLOAT (Table.Count);
      Near : constant Natural := Natural (X);
      --  X rounded (0 <= X < Count); floor (X) is Near or Near - 1.  Not
      --  'Floor, a call into the run-time library.
      Slot : constant Positive :=
        Positive'Min (Table.Count,
                      (if LARGE_FLOAT (Near) > X then Near else Near + 1));
      F    : constant LARGE_FLOAT := X - LARGE_FLOAT (Slot - 1);
   begin
      Index := (if F < Table.Threshold (Slot) then Slot
                else Table.Alias (Slot));
      Probability := Table.Probability (Index);
   end Sample;

   -------------------
   -- Find_Interval --
   -------------------

   procedure Find_Interval
     (CDF : Weight_Array; U : LARGE_FLOAT; Index : out Positive;
      Fraction : out LARGE_FLOAT)
   is
      Low  : Positive := CDF'First;
      High : Positive := CDF'Last;
      Mid  : Positive;
   begin
      --  The first I with U < CDF (I): CDF (CDF'Last) = 1 > U.
      while Low < High loop
         Mid := Low + (High - Low) / 2;
         if U < CDF (Mid) then
            High := Mid;
         else
            Low := Mid + 1;
         end if;
      end loop;
      Index := Low;
      declare
         Lower : constant LARGE_FLOAT :=
           (if Low = CDF'First then 0.0 else CDF (Low - 1));
      begin
         Fraction := Below_1 ((U - Lower) / (CDF (Low) - Lower));
      end;
   end Find_Interval;

   ---------------------
   -- Distribution_2D --
   ---------------------

   procedure Clear (D : in out Distribution_2D) is
   begin
      Free (D.Values);
      Free (D.Marginal);
      Free (D.Conditional);
      D.Width := 0;
      D.Height := 0;
      D.Total := 0.0;
   end Clear;

   procedure Build
     (D : in out Distribution_2D; Width, Height : Positive;
      Values : Weight_Array)
   is
      Sum : LARGE_FLOAT := 0.0;
   begin
      Clear (D);
      D.Width := Width;
      D.Height := Height;
      D.Values := new Weight_Array (1 .. Values'Length);
      D.Values.all := Values;
      D.Marginal := new Weight_Array (1 .. Height);
      D.Conditional := new Weight_Array (1 .. Width * Height);
      for Row in 0 .. Height - 1 loop
         declare
            Base     : constant Natural := Row * Width;
            Row_Sum  : LARGE_FLOAT := 0.0;
         begin
            for Col in 1 .. Width loop
               Row_Sum := Row_Sum + D.Values (Base + Col);
               D.Conditional (Base + Col) := Row_Sum;
            end loop;
            for Col in 1 .. Width loop
               D.Conditional (Base + Col) :=
                 (if Row_Sum > 0.0 then D.Conditional (Base + Col) / Row_Sum
                  else LARGE_FLOAT (Col) / LARGE_FLOAT (Width));
            end loop;
            D.Conditional (Base + Width) := 1.0;
            Sum := Sum + Row_Sum;
            D.Marginal (Row + 1) := Sum;
         end;
      end loop;
      for Row in 1 .. Height loop
         D.Marginal (Row) :=
           (if Sum > 0.0 then D.Marginal (Row) / Sum
            else LARGE_FLOAT (Row) / LARGE_FLOAT (Height));
      end loop;
      D.Marginal (Height) := 1.0;
      D.Total := Sum / (LARGE_FLOAT (Width) * LARGE_FLOAT (Height));
   end Build;

   function Integral (D : Distribution_2D) return LARGE_FLOAT is (D.Total);

   procedure Sample
     (D : Distribution_2D; U, V : LARGE_FLOAT; X, Y : out LARGE_FLOAT;
      Density : out LARGE_FLOAT)
   is
      Row, Col : Positive;
      FX, FY   : LARGE_FLOAT;
      Base     : Natural;
   begin
      Find_Interval (D.Marginal.all, V, Row, FY);
      Base := (Row - 1) * D.Width;
      Find_Interval (D.Conditional (Base + 1 .. Base + D.Width), U, Col, FX);
      Col := Col - Base;
      X := Below_1 ((LARGE_FLOAT (Col - 1) + FX) / LARGE_FLOAT (D.Width));
      Y := Below_1 ((LARGE_FLOAT (Row - 1) + FY) / LARGE_FLOAT (D.Height));
      Density := D.Values (Base + Col) / D.Total;
   end Sample;

   function Density (D : Distribution_2D; X, Y : LARGE_FLOAT)
     return LARGE_FLOAT
   is
      function Cell (T : LARGE_FLOAT; N : Positive) return Natural is
        (Natural'Min
           (N - 1, Natural (LARGE_FLOAT'Floor
                              (LARGE_FLOAT'Min (LARGE_FLOAT'Max (T, 0.0), 1.0)
                               * LARGE_FLOAT (N)))));
   begin
      return D.Values (Cell (Y, D.Height) * D.Width + Cell (X, D.Width) + 1)
        / D.Total;
   end Density;

end M_Dart.Distributions;
