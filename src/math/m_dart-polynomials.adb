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

end M_Dart.Polynomials;
