with M_Dart.Scenes;
with M_Dart.Radiosity.Form_Factors;

--  Solving L = E + rho (S + F L) (book chapter 16), and the whole solve of
--  a world.
--
--  Progressive refinement (Cohen, Chen, Wallace and Greenberg 1988): every
--  patch starts with its E as unshot radiance; the patch with the most
--  unshot power (luminance of the unshot radiance times its area) shoots
--  it: each patch j its row reaches gains rho_j ΔL_i F_ij A_i / A_j
--  (reciprocity gives F_ji), as radiance and as unshot radiance, and i's
--  unshot radiance is 0.  Energy is conserved shot by shot whatever the
--  noise of the rows.  It stops when the unshot power is at most
--  Tolerance times the power first emitted, or after Iterations × N shots
--  (N patches: an iteration is as many shots as there are patches).  The
--  light not yet shot is shown by the ambient correction: the mean unshot
--  radiance over the area, times 1 / (1 - the mean reflectance).
--
--  Gauss–Seidel: sweeps L_i := E_i + rho_i Σ_j F_ij L_j over the patches in
--  order (each using the values already updated), until the largest
--  change of a sweep is at most Tolerance times the largest radiance, or
--  after Iterations sweeps.
--
--  Adaptive subdivision (`subdivide N`): after a solve, every patch whose
--  corner radiances (Average_Corners) differ by more than Split_Contrast
--  times their mean (shadow edges, light edges) is cut into four, and the
--  system is made and solved again; N passes at most, so the smallest
--  patches are patch_size / 2^N.  Only the rows of the new patches are
--  cast (Form_Factors.Compute_Some); a kept patch's row keeps its
--  factors, its factor to a split patch shared among the four children
--  in proportion to A_c F_ci (the children's new rows read back by
--  reciprocity), so that its sum is unchanged.

package M_Dart.Radiosity.Solvers is

   type Reporter is access procedure (Line : String);
   --  Where progress lines go (null: nowhere).

   procedure Initial_Light
     (W      : Scenes.World;
      S      : Solution;
      E      : out Color_Array;
      Traced : in out Long_Long_Integer)
     with Pre => S.Sky /= null and then E'First = 1
                 and then E'Last = Patch_Count (S);
   --  E_i = emission + rho_i (Sky_i + the direct light of W's point, spot
   --  and directional lights: their irradiance times cos theta / pi,
   --  averaged over four points of the patch (moved onto the true
   --  surface, Form_Factors.Surface_Point), each with a shadow ray into
   --  the scene's geometry (W.Root.Occluded); points covered by an object
   --  right above them are left out).

   procedure Progressive
     (S          : in out Solution;
      E          : Color_Array;
      Iterations : Positive;
      Tolerance  : LARGE_FLOAT;
      Report     : Reporter := null)
     with Pre => S.Rows /= null and then E'Length = Patch_Count (S);
   --  S.Radiance, S.Ambient, S.Iterations (the shots) and S.Residual by
   --  progressive refinement from E.

   procedure Gauss_Seidel
     (S          : in out Solution;
      E          : Color_Array;
      Iterations : Positive;
      Tolerance  : LARGE_FLOAT;
      Report     : Reporter := null)
     with Pre => S.Rows /= null and then E'Length = Patch_Count (S);
   --  S.Radiance (from E), S.Iterations (sweeps), S.Residual by
   --  Gauss–Seidel; S.Ambient black.

   Split_Contrast : constant := 0.4;

   function Refined (S : Solution; Max_Depth : Natural)
     return Patch_Vectors.Vector;
   --  S's patches with those of sharp change (see the package comment)
   --  and Depth below Max_Depth each replaced by its four children; the
   --  same patches when none is.

   procedure Subdivide
     (W           : Scenes.World;
      S           : in out Solution;
      Max_Depth   : Natural;
      Rays        : Positive;
      Threads     : Positive;
      Split_Count : out Natural)
     with Pre => S.Rows /= null and then S.Sky /= null;
   --  One pass of adaptive subdivision of a solved S (its corners
   --  averaged): the patches Refined splits replaced by their children
   --  (S's patches, index and rows made anew, radiance black), the rows
   --  of the children cast (Rays, or the hemicube, by W's form_factor;
   --  Threads tasks), the others carried over (see the package comment).
   --  Split_Count: the patches split (0: S is left as it was).

   procedure Solve
     (W       : Scenes.World;
      Result  : out Solution_Access;
      Report  : Reporter := null;
      Threads : Natural := 0;
      Rays    : Positive := Form_Factors.Default_Rays);
   --  The radiosity solution of W by its settings: mesh (Meshing), form
   --  factors by W.Settings.Form_Factor (Rays rays per patch, or the
   --  hemicube of Form_Factors.Hemicube_Resolution), initial light, the
   --  solver of W.Settings.Solver, Subdivide passes of refinement, corner
   --  averaging; the rows are freed at the end.  Threads = 0: one task per
   --  processor.  Meshing warnings and progress (a line per iteration, and
   --  one per stage) go to Report.  W's light set must be prepared
   --  (Scenes.Lighting.Prepare) when it has an environment.

   procedure Ensure_Solved
     (W       : Scenes.World;
      Report  : Reporter := null;
      Threads : Natural := 0);
   --  Solve W into W.Radiosity.Solution unless it holds one already (a
   --  loaded or earlier solution).

   procedure To_Standard_Error (Line : String);
   --  A Reporter: Line on standard error.

   function Solution_Of (W : Scenes.World) return Solution_Access;
   --  W's solution (null when there is none).

end M_Dart.Radiosity.Solvers;
