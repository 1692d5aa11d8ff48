with M_Dart.StdTypes; use M_Dart.StdTypes;

--  The real roots of low-degree polynomials, for ray-surface intersections:
--  quadratics for spheres and other quadrics (chapter 7), cubics and
--  quartics for the torus (chapter 8.6).  Every solver returns the real
--  roots sorted in ascending order, in the first Count entries of a
--  Root_Array.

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

   ------------------------------------------------
   -- Cubics and quartics: isolation of the roots --
   ------------------------------------------------
   --
   --  The cubic and quartic solvers do not use the closed formulas (Cardano,
   --  Ferrari), whose square and cube roots of nearly cancelling terms lose
   --  roots near double roots and make widely separated roots inaccurate.
   --  They isolate the roots instead: the real roots of the derivative
   --  (found the same way, recursively, down to a linear polynomial) cut the
   --  interval into pieces on which the polynomial is monotone; a piece
   --  whose ends have opposite signs holds exactly one root, found by Newton
   --  steps safeguarded by bisection to full precision.  A local extremum
   --  whose value is zero within the rounding error of the evaluation is a
   --  root where the polynomial touches zero (a double root, a tangent ray):
   --  it is returned once, as Solve_Quadratic returns a double root once.
   --  Every root is accurate to a few units in the last place relative to
   --  its own size, except roots of multiplicity m > 1, which any method
   --  only gets to about eps^(1/m) (1E-8 for a double root).

   subtype Degree_Range is Natural range 0 .. 4;
   --  The powers of x that a Polynomial holds.

   type Polynomial is array (Degree_Range) of LARGE_FLOAT;
   --  The polynomial P (0) + P (1)·x + ... + P (4)·x⁴: index I holds the
   --  coefficient of x^I, so a lower degree leaves zeros at the top.

   No_Uncertainty : constant Polynomial := [others => 0.0];
   --  Exact coefficients (see Roots_Between).

   type Root_Flags is array (Root_Array'Range) of Boolean;
   --  One flag per entry of a Root_Array.

   function Evaluate (P : Polynomial; X : LARGE_FLOAT) return LARGE_FLOAT
     with Inline;
   --  P (X) by Horner's rule.

   procedure Solve_Cubic
     (A, B, C, D : LARGE_FLOAT; Roots : out Root_Array; Count : out Natural);
   --  The real roots t of A·t³ + B·t² + C·t + D = 0, ascending, in
   --  Roots (1 .. Count); the other entries are 0.0.  A double root is
   --  returned once, a triple root once.  A = 0: Solve_Quadratic (B, C, D).

   procedure Solve_Quartic
     (A, B, C, D, E : LARGE_FLOAT;
      Roots         : out Root_Array;
      Count         : out Natural);
   --  The real roots t of A·t⁴ + B·t³ + C·t² + D·t + E = 0, ascending, in
   --  Roots (1 .. Count); the other entries are 0.0.  A root of even
   --  multiplicity (where the quartic touches zero) is returned once, one of
   --  odd multiplicity once.  A = 0: Solve_Cubic (B, C, D, E).

   procedure Roots_Between
     (P           : Polynomial;
      Low, High   : LARGE_FLOAT;
      Roots       : out Root_Array;
      Count       : out Natural;
      Crossing    : out Root_Flags;
      Uncertainty : Polynomial := No_Uncertainty)
     with Pre => Low < High;
   --  The real roots of P in the open interval (Low, High), ascending, in
   --  Roots (1 .. Count) (the other entries 0.0), found by isolation as
   --  above.  Crossing (I) is True where P changes sign at Roots (I) (a root
   --  of odd multiplicity: a ray crossing a surface), False where P only
   --  touches zero (a tangent ray).  Uncertainty (I) bounds the absolute
   --  error of P (I) when the coefficients are themselves computed (the
   --  torus computes them from the ray); a value of P within the combined
   --  rounding and coefficient error of zero counts as zero.  P of degree 0
   --  (a constant) has no roots, even when it is zero.  Used by the torus,
   --  which solves only on the part of the ray inside its bounding box.

end M_Dart.Polynomials;
