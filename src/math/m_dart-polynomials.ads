with M_Dart.StdTypes; use M_Dart.StdTypes;

--  The real roots of low-degree polynomials, for ray-surface intersections:
--  quadratics for spheres and other quadrics (chapter 7), and later cubics
--  and quartics (the torus).  Every solver returns the real roots sorted in
--  ascending order, in the first Count entries of a Root_Array.

package M_Dart.Polynomials is

   type Root_Array is array (1 .. 4) of LARGE_FLOAT;
   --  Room for the real roots of up to a quartic.

   procedure Solve_Quadratic
     (A, B, C : LARGE_FLOAT; Roots : out Root_Array; Count : out Natural);
   --  The real roots t of A·t² + B·t + C = 0, ascending, in
   --  Roots (1 .. Count); the other entries are 0.0.
   --
   --  * Discriminant D = B² - 4·A·C > 0: Count 2, computed stably without
   --    subtracting nearly equal numbers: q = -(B + sign (B)·√D) / 2 (with
   --    sign (0) = +1), then the roots q / A and C / q.
   --  * D = 0 exactly: the double root -B / (2·A), returned ONCE: Count 1.
   --  * D < 0: no real root, Count 0.
   --  * A = 0: the linear equation B·t + C = 0, Count 1 with t = -C / B;
   --    when B = 0 as well the equation is degenerate (no root, or every t
   --    when C = 0) and Count is 0.
   --
   --  B² overflows for |B| beyond about 1.3E154; ray tracing never comes
   --  near that.

end M_Dart.Polynomials;
