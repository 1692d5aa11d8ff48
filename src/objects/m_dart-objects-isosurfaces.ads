--  Book chapter 15, "Dripping Objects": isosurfaces, the general implicit
--  surface f (x, y, z) = threshold within a bounding box (POV-Ray's
--  isosurface).
--
--  The function is a small program for a stack machine (Program), compiled
--  once from the scene's expression (M_Dart.Scene_Files) and evaluated
--  with a fixed stack of Max_Stack values: no allocation, no dispatching
--  per evaluation.  The solid is where f < threshold (POV-Ray's
--  convention), the surface where f = threshold.
--
--  Intersection is sphere tracing with the Lipschitz bound λ of f over
--  the box (|f (p) − f (q)| <= λ |p − q|): from a point where
--  g = f − threshold is not zero the ray can go |g| / λ without meeting
--  the surface, so the march never steps over it.  Steps are never shorter
--  than Min_Step times the box's diagonal (a stall at grazing rays would
--  take forever; features thinner than that can be missed), and a ray
--  takes at most Max_Steps of them.  A change of sign of g between two
--  steps is refined by bisection to 1E-10 (1 + s) of the distance s
--  along the ray.  The normal is the normalized gradient of f by central
--  differences (outward: f grows out of the solid).  If λ is smaller than
--  the true bound, the march may step over parts of the surface (holes);
--  a larger one only costs time.
--
--  Outside their domains the functions are made total so that a march
--  never fails: sqrt and log of negative numbers take their absolute
--  value (log 0 is −1E300), asin and acos clamp their argument to
--  [-1, 1], a negative number to a fractional power is 0, a division by
--  zero and an overflow give ±infinity (which only shortens steps to
--  Min_Step).

package M_Dart.Objects.Isosurfaces is

   type Opcode is
     (Push_Constant, Push_X, Push_Y, Push_Z,
      Add, Subtract, Multiply, Divide, Negate,
      Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Sqrt, Abs_Value, Min, Max,
      Pow, Exp, Log, Floor, Ceil);
   --  The operations of the stack machine: push a constant or a coordinate;
   --  replace the top (Negate, Sin .. Ceil but Atan2, Min, Max, Pow) or the
   --  two top values (the binary ones: Left below Right) by the result.

   type Instruction is record
      Op    : Opcode := Push_Constant;
      Value : LARGE_FLOAT := 0.0;
      --  Push_Constant: the constant.
   end record;

   type Program is array (Positive range <>) of Instruction;
   --  Instructions in order of execution (postfix).

   Max_Stack : constant := 64;
   --  The deepest stack a program may need.

   function Stack_Need (Code : Program) return Integer;
   --  The most values Code has on the stack at once, or -1 when Code
   --  takes a value from an empty stack or does not end with exactly one.

   function Well_Formed (Code : Program) return Boolean is
     (Code'Length > 0 and then Stack_Need (Code) in 1 .. Max_Stack);
   --  A program Evaluate can run.

   function Evaluate (Code : Program; P : Point3D) return LARGE_FLOAT;
   --  The value of Code at P = (x, y, z).  Code must be Well_Formed (not
   --  checked: this is the hot path; Create checks it).

   type Isosurface (<>) is new Object with private;

   Min_Step  : constant := 1.0E-6;
   --  The shortest step of the march, relative to the box's diagonal.
   Max_Steps : constant := 20_000;
   --  The most steps along one ray.

   function Create
     (Code      : Program;
      Threshold : LARGE_FLOAT;
      Box       : Bounding_Box;
      Lipschitz : LARGE_FLOAT) return Object_Access
     with Pre => Well_Formed (Code) and then Lipschitz > 0.0
                 and then Is_Finite (Box) and then not Is_Empty (Box);
   --  The surface Code (p) = Threshold within Box, marched with the
   --  Lipschitz bound.

   function Value (Obj : Isosurface; P : Point3D) return LARGE_FLOAT;
   --  f (P), the program's value.

   function Threshold (Obj : Isosurface) return LARGE_FLOAT;
   --  The threshold of the surface f = threshold.

   overriding function Intersect
     (Obj : Isosurface; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   overriding function Bounds (Obj : Isosurface) return Bounding_Box;
   --  The box given.
   overriding function Is_Closed (Obj : Isosurface) return Boolean is
     (True);
   --  The solid is {p in the box : f (p) < threshold}: where it reaches
   --  the box, the box's faces are part of its surface (hits and
   --  crossings there have the face's normal), as in POV-Ray without
   --  `open`.
   overriding procedure Crossings
     (Obj : Isosurface; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List);
   overriding function Contains (Obj : Isosurface; P : Point3D)
     return Boolean;
   --  P in the box and f (P) < threshold.
   overriding function Kind_Name (Obj : Isosurface) return String is
     ("isosurface");

private

   type Isosurface (Length : Positive) is new Object with record
      Code      : Program (1 .. Length);
      Threshold : LARGE_FLOAT;
      Box       : Bounding_Box;
      Lipschitz : LARGE_FLOAT;
      Diagonal  : LARGE_FLOAT;
   end record;

   function Threshold (Obj : Isosurface) return LARGE_FLOAT is
     (Obj.Threshold);

end M_Dart.Objects.Isosurfaces;
