with M_Dart.Scenes;

--  Form factors (book chapter 16): F_ij, the fraction of the light leaving
--  patch i (uniformly over it, diffusely) that arrives at patch j.  Both
--  methods find the rows of F by casting rays from patch i (from the true
--  surface under it, Surface_Point) into the scene's own geometry and
--  acceleration structure (W.Root.Intersect: visibility against the true,
--  curved objects, so a curved occluder shadows exactly); the patch that
--  receives is the one under the true hit, on the side the ray arrives
--  from (found in the patches' BVH by a short ray along the normal, as
--  Radiosity.Lookup does).  A row sums to 1 less the share of rays that
--  leave the scene (or hit a plane beyond its clipped square); those that
--  leave see the environment, which gives the patch's Sky (the background
--  lights nothing, as in the path tracer).
--
--  Ray_Cast_Form_Factors  area-to-hemisphere Monte Carlo: Rays rays, each
--     from a point of patch i (stratified over it) in a cosine-weighted
--     direction (stratified over the hemisphere, the two stratifications
--     paired by a multiplicative permutation); F_ij = the share that hits
--     j.  Unbiased; the error falls as 1/sqrt (Rays) or faster.
--  Hemicube  Cohen and Greenberg's hemicube at the centre of patch i: a
--     half cube of Resolution × Resolution cells on the top face and
--     Resolution × Resolution/2 on each of the four sides, each cell's
--     delta form factor (dA / (pi (x² + y² + 1)²) on the top, z dA /
--     (pi (y² + z² + 1)²) on a side) given to the patch seen through its
--     centre (the item buffer made by ray casting instead of a z-buffer),
--     normalized so that the cells sum to 1.  Deterministic, with the
--     method's aliasing and its point-to-area error for near patches.

package M_Dart.Radiosity.Form_Factors is

   Default_Rays : constant := 400;
   --  Rays per patch for the scene's solve (ray casting).
   Emitter_Boost : constant := 64;
   --  Emitting patches cast this many times more rays (ray casting), so
   --  that the direct light they shoot is spread with little noise.
   Hemicube_Resolution : constant := 40;
   --  Cells along the top face's side for the scene's solve.

   Cover_Offsets : constant := 10.0;
   Least_Visible : constant := 1.0E-3;
   --  Compute_All makes each patch's Area its visible area: the area
   --  times Visible, at least Least_Visible times the area.

   procedure Surface_Point
     (W      : Scenes.World;
      S      : Solution;
      P      : Patch;
      From   : Point3D;
      Start  : out Point3D;
      Normal : out Vector3D;
      Traced : in out Long_Long_Integer);
   --  Where rays leaving the point From of patch P start on the true
   --  surface: From itself and P.Normal for a flat patch (Sag 0); for a
   --  chord of a curved surface, the first point of W's geometry met by a
   --  ray from From + h P.Normal along -P.Normal within 3 h (h =
   --  S.Lookup_Height) and its geometric normal turned to P.Normal's side
   --  (one ray, counted in Traced), or From + h P.Normal and P.Normal when
   --  there is none.  The caller moves Start off along Normal by
   --  Ray_Cast.Offset.

   type Weight_Array is array (Positive range <>) of LARGE_FLOAT;
   type Index_Array is array (Positive range <>) of Positive;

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
     with Pre => I <= Patch_Count (S)
                 and then Weights'First = 1
                 and then Weights'Last = Patch_Count (S)
                 and then Touched'First = 1
                 and then Touched'Last = Patch_Count (S);
   --  Row I of F (a new array, entries by increasing target) and patch I's
   --  Sky, by Method (Rays: the rays of ray casting, rounded up to a
   --  square; the hemicube's resolution, rounded up to even).  A ray that
   --  meets a patch closer than Cover_Offsets times its origin's offset
   --  (Ray_Cast.Offset) starts from a covered point (a box standing on a floor): it is left out,
   --  and Visible is the share of the rays that are not (the visible part
   --  of the patch).  Weights must be all 0 and is left so; Touched is
   --  scratch.  Traced counts the rays cast.

   procedure Compute_All
     (W       : Scenes.World;
      S       : in out Solution;
      Method  : Scenes.Form_Factor_Method;
      Rays    : Positive;
      Seed    : Random.Unsigned_64;
      Threads : Positive;
      Traced  : in out Long_Long_Integer);
   --  Every row of S (S.Rows and S.Sky, replacing what they held; each
   --  patch's Area made its visible area, see Compute_Row), with
   --  Rays (times Emitter_Boost for emitting patches, by ray casting), by a
   --  pool of Threads tasks taking patches from a shared counter (each
   --  row drawn from its own random stream: the same for any Threads).
   --  An exception in a task is raised again here.

   type Flag_Array is array (Positive range <>) of Boolean;

   procedure Compute_Some
     (W       : Scenes.World;
      S       : in out Solution;
      Which   : Flag_Array;
      Method  : Scenes.Form_Factor_Method;
      Rays    : Positive;
      Seed    : Random.Unsigned_64;
      Threads : Positive;
      Traced  : in out Long_Long_Integer)
     with Pre => S.Rows /= null and then S.Sky /= null
                 and then S.Rows'Length = Patch_Count (S)
                 and then S.Sky'Length = Patch_Count (S)
                 and then Which'First = 1
                 and then Which'Last = Patch_Count (S);
   --  As Compute_All for the rows I with Which (I) only (each replacing
   --  the row there, its Sky and its patch's Area, made the visible part
   --  of the area of its corners); the other rows are left as they are.
   --  Adaptive subdivision computes the rows of the new patches so.

   function Factor (S : Solution; I, J : Positive) return LARGE_FLOAT
     with Pre => S.Rows /= null and then I <= Patch_Count (S)
                 and then J <= Patch_Count (S);
   --  F_ij from row I (0 when j is not in it).

   function Row_Sum (S : Solution; I : Positive) return LARGE_FLOAT
     with Pre => S.Rows /= null and then I <= Patch_Count (S);
   --  Sum over j of F_ij.

end M_Dart.Radiosity.Form_Factors;
