with Ada.Numerics.Generic_Elementary_Functions;

package body M_Dart.Polynomials is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   procedure Solve_Quadratic
     (A, B, C : LARGE_FLOAT; Roots : out Root_Array; Count : out Natural)
   is
      D : LARGE_FLOAT;
      Q, T1, T2 : LARGE_FLOAT;
   begin
      Roots := [others => 0.0];

      if A = 0.0 then
         if B = 0.0 then
            Count := 0;
         else
            Roots (1) := -C / B;
            Count := 1;
         end if;
         return;
      end if;

      D := B * B - 4.0 * A * C;

      if D < 0.0 then
         Count := 0;
      elsif D = 0.0 then
         Roots (1) := -B / (2.0 * A);
         Count := 1;
      else
         --  B and sign (B)·√D have the same sign, so their sum does not
         --  cancel; Q /= 0 because √D > 0.
         if B >= 0.0 then
            Q := -0.5 * (B + Elementary.Sqrt (D));
         else
            Q := -0.5 * (B - Elementary.Sqrt (D));
         end if;
         T1 := Q / A;
         T2 := C / Q;
         Roots (1) := LARGE_FLOAT'Min (T1, T2);
         Roots (2) := LARGE_FLOAT'Max (T1, T2);
         Count := 2;
      end if;
   end Solve_Quadratic;

   --------------------------------
   -- Isolation of the real roots --
   --------------------------------

   Eps : constant LARGE_FLOAT := LARGE_FLOAT'Model_Epsilon;
   --  2^-52, the spacing of the floats just above 1.

   Gamma : constant LARGE_FLOAT := 32.0 * Eps;
   --  A bound, relative to Σ |P (I)|·|x|^I, of the rounding error of
   --  Horner's rule on a quartic (about 8 eps) and of coefficients that were
   --  themselves rounded once (the product of known roots), with margin.

   Max_Iterations : constant := 600;
   --  Each bisection halves the bracket, so about 2 100 steps would reach
   --  adjacent floats from any finite bracket; Newton steps make it a few
   --  tens at most in practice.  The limit only guards against the
   --  unforeseen.

   function Evaluate (P : Polynomial; X : LARGE_FLOAT) return LARGE_FLOAT is
      Result : LARGE_FLOAT := P (4);
   begin
      for I in reverse 0 .. 3 loop
         Result := Result * X + P (I);
      end loop;
      return Result;
   end Evaluate;

   function Degree_Of (P : Polynomial) return Degree_Range is
   begin
      for I in reverse 1 .. 4 loop
         if P (I) /= 0.0 then
            return I;
         end if;
      end loop;
      return 0;
   end Degree_Of;
   --  The highest power with a non-zero coefficient (0 for a constant).

   subtype Sign_Type is Integer range -1 .. 1;

   function Sign_At (P, U : Polynomial; X : LARGE_FLOAT) return Sign_Type is
      Value     : constant LARGE_FLOAT := Evaluate (P, X);
      Abs_X     : constant LARGE_FLOAT := abs X;
      Rounding  : LARGE_FLOAT := abs P (4);
      Given     : LARGE_FLOAT := U (4);
   begin
      for I in reverse 0 .. 3 loop
         Rounding := Rounding * Abs_X + abs P (I);
         Given := Given * Abs_X + U (I);
      end loop;
      if abs Value <= Gamma * Rounding + Given then
         return 0;
      elsif Value > 0.0 then
         return 1;
      else
         return -1;
      end if;
   end Sign_At;
   --  The sign of P (X), or 0 when P (X) is zero within the error bound.

   function Middle (A, B : LARGE_FLOAT) return LARGE_FLOAT is
     (0.5 * A + 0.5 * B) with Inline;
   --  Halving first: A + B may overflow for huge brackets.

   function Bracketed
     (P : Polynomial; Degree : Degree_Range; Low, High : LARGE_FLOAT;
      Sign_Low : Sign_Type) return LARGE_FLOAT
   is
      --  Newton's method safeguarded by bisection ("rtsafe"): the bracket
      --  [Lo, Hi] always has P (Lo) of sign Sign_Low and P (Hi) of the
      --  other sign; a Newton step is taken only when it lands inside the
      --  bracket and at least halves the step before last, else the
      --  bracket is halved.
      Lo     : LARGE_FLOAT := Low;
      Hi     : LARGE_FLOAT := High;
      X      : LARGE_FLOAT := Middle (Low, High);
      Dx     : LARGE_FLOAT := abs (0.5 * High - 0.5 * Low);
      Dx_Old : LARGE_FLOAT := 2.0 * Dx;
      F, DF  : LARGE_FLOAT;
      Next   : LARGE_FLOAT;
   begin
      for Iteration in 1 .. Max_Iterations loop
         F := P (Degree);
         DF := 0.0;
         for I in reverse 0 .. Degree - 1 loop
            DF := DF * X + F;
            F := F * X + P (I);
         end loop;
         if F = 0.0 then
            return X;
         elsif (F > 0.0) = (Sign_Low > 0) then
            Lo := X;
         else
            Hi := X;
         end if;
         if DF /= 0.0
           and then abs (2.0 * F) <= abs (Dx_Old * DF)
           and then X - F / DF > Lo and then X - F / DF < Hi
         then
            Dx_Old := Dx;
            Dx := F / DF;
            Next := X - Dx;
            if Next = X or else abs Dx <= 2.0 * Eps * abs Next then
               return Next;
            end if;
         else
            Dx_Old := Dx;
            Next := Middle (Lo, Hi);
            Dx := abs (Next - Lo);
            if Next <= Lo or else Next >= Hi then
               --  Lo and Hi are adjacent floats: the root is found.
               return Next;
            end if;
         end if;
         X := Next;
      end loop;
      return X;
   end Bracketed;
   --  The single root of P in (Low, High), where P is monotone and changes
   --  sign.

   procedure Isolate
     (P, U      : Polynomial;
      Degree    : Degree_Range;
      Low, High : LARGE_FLOAT;
      Roots     : out Root_Array;
      Count     : out Natural;
      Crossing  : out Root_Flags)
   is
      procedure Add (X : LARGE_FLOAT; Crosses : Boolean) is
      begin
         --  At most Degree roots can be found (see below); the test only
         --  guards the array.
         if Count < Roots'Last then
            Count := Count + 1;
            Roots (Count) := X;
            Crossing (Count) := Crosses;
         end if;
      end Add;
   begin
      Roots := [others => 0.0];
      Count := 0;
      Crossing := [others => False];
      case Degree is
         when 0 =>
            null;
         when 1 =>
            declare
               X : constant LARGE_FLOAT := -P (0) / P (1);
            begin
               if X > Low and then X < High then
                  Add (X, True);
               end if;
            end;
         when 2 .. 4 =>
            declare
               Q, QU    : Polynomial := [others => 0.0];
               Critical : Root_Array;
               M        : Natural;
               Ignored  : Root_Flags;
               X        : array (0 .. 4) of LARGE_FLOAT := [others => 0.0];
               S        : array (0 .. 4) of Sign_Type := [others => 0];
            begin
               --  The derivative and the bound of its coefficients' errors.
               for I in 1 .. Degree loop
                  Q (I - 1) := LARGE_FLOAT (I) * P (I);
                  QU (I - 1) := LARGE_FLOAT (I) * U (I);
               end loop;
               Isolate (Q, QU, Degree - 1, Low, High, Critical, M, Ignored);
               --  Low, the critical points, High: P is monotone between
               --  two consecutive ones.
               X (0) := Low;
               for I in 1 .. M loop
                  X (I) := Critical (I);
               end loop;
               X (M + 1) := High;
               for I in 0 .. M + 1 loop
                  S (I) := Sign_At (P, U, X (I));
               end loop;
               --  A zero critical point is a root; a monotone piece whose
               --  ends have opposite signs holds one.  A zero point leaves
               --  neither piece next to it a sign change, so at most
               --  Degree roots come out.
               for I in 0 .. M loop
                  if I > 0 and then S (I) = 0 then
                     Add (X (I), S (I - 1) * S (I + 1) < 0);
                  end if;
                  if S (I) * S (I + 1) < 0 then
                     Add (Bracketed (P, Degree, X (I), X (I + 1), S (I)),
                          True);
                  end if;
               end loop;
            end;
      end case;
   end Isolate;
   --  The roots of P (of exactly this Degree) in (Low, High), ascending.

   function Root_Bound (P : Polynomial; Degree : Degree_Range)
      return LARGE_FLOAT
   is
      --  Fujiwara's bound: every complex root z has
      --  |z| <= 2 max (|a(n-1)/a(n)|, |a(n-2)/a(n)|^(1/2), ...,
      --  |a(0) / (2 a(n))|^(1/n)).
      Lead   : constant LARGE_FLOAT := abs P (Degree);
      Result : LARGE_FLOAT := 0.0;
      Ratio  : LARGE_FLOAT;
   begin
      for I in 0 .. Degree - 1 loop
         Ratio := abs P (I) / Lead;
         if I = 0 then
            Ratio := Ratio / 2.0;
         end if;
         if Ratio > 0.0 then
            Result := LARGE_FLOAT'Max
              (Result,
               Elementary."**" (Ratio, 1.0 / LARGE_FLOAT (Degree - I)));
         end if;
      end loop;
      return 2.0 * Result;
   end Root_Bound;

   procedure Solve_All
     (P : Polynomial; Roots : out Root_Array; Count : out Natural)
   is
      Degree  : constant Degree_Range := Degree_Of (P);
      Bound   : constant LARGE_FLOAT := Root_Bound (P, Degree);
      Ignored : Root_Flags;
   begin
      if Bound = 0.0 then
         --  P (Degree)·x^Degree: the only root is 0.
         Roots := [others => 0.0];
         Count := 1;
      else
         --  The margin keeps the roots strictly inside the interval.
         Isolate (P, No_Uncertainty, Degree, -1.01 * Bound, 1.01 * Bound,
                  Roots, Count, Ignored);
      end if;
   end Solve_All;
   --  Every real root of P, of degree 3 or 4.

   procedure Solve_Cubic
     (A, B, C, D : LARGE_FLOAT; Roots : out Root_Array; Count : out Natural)
   is
   begin
      if A = 0.0 then
         Solve_Quadratic (B, C, D, Roots, Count);
      else
         Solve_All ([D, C, B, A, 0.0], Roots, Count);
      end if;
   end Solve_Cubic;

   procedure Solve_Quartic
     (A, B, C, D, E : LARGE_FLOAT;
      Roots         : out Root_Array;
      Count         : out Natural) is
   begin
      if A = 0.0 then
         Solve_Cubic (B, C, D, E, Roots, Count);
      else
         Solve_All ([E, D, C, B, A], Roots, Count);
      end if;
   end Solve_Quartic;

   procedure Roots_Between
     (P           : Polynomial;
      Low, High   : LARGE_FLOAT;
      Roots       : out Root_Array;
      Count       : out Natural;
      Crossing    : out Root_Flags;
      Uncertainty : Polynomial := No_Uncertainty) is
   begin
      Isolate (P, Uncertainty, Degree_Of (P), Low, High, Roots, Count,
               Crossing);
   end Roots_Between;

end M_Dart.Polynomials;
