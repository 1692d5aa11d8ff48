with Ada.Containers.Generic_Array_Sort;
with Ada.Unchecked_Deallocation;
with Interfaces;

package body M_Dart.Objects.Meshes is

   use type Interfaces.Unsigned_64;

   ---------------------------------
   -- The flat data of one mesh   --
   ---------------------------------

   type Float3 is record
      X, Y, Z : SMALL_FLOAT;
   end record;
   --  A vertex position or normal, as stored.

   type Float3_Array is array (Natural range <>) of Float3;

   type Float2 is record
      U, V : SMALL_FLOAT;
   end record;
   --  A vertex uv, as stored.

   type Float2_Array is array (Natural range <>) of Float2;

   type Corners is record
      A, B, C : Natural;
   end record;
   --  The vertex indices of one triangle, in the order of the file.

   type Corners_Array is array (Natural range <>) of Corners;

   type Material_Array is array (Natural range <>) of Material_Id;

   type BVH_Node is record
      Min_X, Min_Y, Min_Z : SMALL_FLOAT;
      Max_X, Max_Y, Max_Z : SMALL_FLOAT;
      --  The box: exact, since it is made of the float vertex coordinates.
      Offset              : Integer_32;
      --  A leaf: its first triangle; an interior node: its second child
      --  (the first is the next node, the depth-first order).
      Count               : Integer_16;
      --  A leaf: its number of triangles (1 .. Max_Leaf); an interior
      --  node: 0.
      Axis                : Integer_16;
      --  An interior node: the axis it was split on (0 .. 2); the first
      --  child holds the smaller centroids along it.
   end record;

   for BVH_Node use record
      Min_X  at  0 range 0 .. 31;
      Min_Y  at  4 range 0 .. 31;
      Min_Z  at  8 range 0 .. 31;
      Max_X  at 12 range 0 .. 31;
      Max_Y  at 16 range 0 .. 31;
      Max_Z  at 20 range 0 .. 31;
      Offset at 24 range 0 .. 31;
      Count  at 28 range 0 .. 15;
      Axis   at 30 range 0 .. 15;
   end record;
   for BVH_Node'Size use 256;
   --  32 bytes: two nodes to a cache line.

   type Node_Array is array (Natural range <>) of BVH_Node;

   type Mesh_State
     (Last_Vertex, Last_Normal, Last_UV, Last_Triangle, Last_Node : Integer)
   is record
      Positions : Float3_Array (0 .. Last_Vertex);
      Normals   : Float3_Array (0 .. Last_Normal);
      --  Unit vertex normals, when smooth (else empty).  A zero normal
      --  (a vertex where opposite faces cancel) falls back to the face's.
      UVs       : Float2_Array (0 .. Last_UV);
      --  Empty when the data has none.
      Triangles : Corners_Array (0 .. Last_Triangle);
      --  In BVH order: every leaf holds a consecutive run.
      Materials : Material_Array (0 .. Last_Triangle);
      --  The scene material of each triangle (No_Material: the mesh's).
      Nodes     : Node_Array (0 .. Last_Node);
      --  The BVH, root first, depth-first.
      Box       : Bounding_Box;
      Closed    : Boolean;
   end record;

   Robust_Far : constant LARGE_FLOAT := 1.0 + 4.0 * LARGE_FLOAT'Model_Epsilon;
   --  The far end of a slab interval is widened by this factor, so that
   --  rounding never culls a box a triangle on its face is hit in (pbrt's
   --  1 + 2 gamma (3)).

   function To_Point (F : Float3) return Point3D is
     (ConstructPoint3D
        (LARGE_FLOAT (F.X), LARGE_FLOAT (F.Y), LARGE_FLOAT (F.Z)))
     with Inline;

   function To_Vector (F : Float3) return Vector3D is
     (ConstructVector3D
        (LARGE_FLOAT (F.X), LARGE_FLOAT (F.Y), LARGE_FLOAT (F.Z)))
     with Inline;

   function Finite (F : SMALL_FLOAT) return Boolean is
     (F = F and then abs F <= SMALL_FLOAT'Last);
   --  False for NaN and the infinities.

   --------------
   -- Is_Valid --
   --------------

   function Is_Valid (Data : Mesh_Data) return Boolean is
      Vertices : constant Natural := Vertex_Count (Data);
   begin
      if Natural (Data.Positions.Length) mod 3 /= 0
        or else Natural (Data.Triangles.Length) mod 3 /= 0
        or else Natural (Data.Normals.Length) not in 0 | 3 * Vertices
        or else Natural (Data.UVs.Length) not in 0 | 2 * Vertices
        or else Natural (Data.Slots.Length) not in 0 | Triangle_Count (Data)
      then
         return False;
      end if;
      for Index of Data.Triangles loop
         if Index >= Vertices then
            return False;
         end if;
      end loop;
      for F of Data.Positions loop
         if not Finite (F) then
            return False;
         end if;
      end loop;
      for F of Data.Normals loop
         if not Finite (F) then
            return False;
         end if;
      end loop;
      for F of Data.UVs loop
         if not Finite (F) then
            return False;
         end if;
      end loop;
      return True;
   end Is_Valid;

   ----------------------------------
   -- Temporaries of construction  --
   ----------------------------------

   type Float3_Array_Access is access Float3_Array;
   type Corners_Array_Access is access Corners_Array;
   type Natural_Array is array (Natural range <>) of Natural;
   type Natural_Array_Access is access Natural_Array;
   type Node_Array_Access is access Node_Array;
   type Key_Array is array (Natural range <>) of Interfaces.Unsigned_64;
   type Key_Array_Access is access Key_Array;

   type Box3 is record
      Lo, Hi : Float3;
   end record;
   --  A box of float coordinates (exact for float vertices).

   type Box3_Array is array (Natural range <>) of Box3;
   type Box3_Array_Access is access Box3_Array;

   Empty_Box3 : constant Box3 :=
     (Lo => (SMALL_FLOAT'Last, SMALL_FLOAT'Last, SMALL_FLOAT'Last),
      Hi => (SMALL_FLOAT'First, SMALL_FLOAT'First, SMALL_FLOAT'First));

   procedure Free is new Ada.Unchecked_Deallocation
     (Float3_Array, Float3_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Corners_Array, Corners_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Natural_Array, Natural_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Node_Array, Node_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Key_Array, Key_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Box3_Array, Box3_Array_Access);

   function Union (A, B : Box3) return Box3 is
     ((Lo => (SMALL_FLOAT'Min (A.Lo.X, B.Lo.X),
              SMALL_FLOAT'Min (A.Lo.Y, B.Lo.Y),
              SMALL_FLOAT'Min (A.Lo.Z, B.Lo.Z)),
       Hi => (SMALL_FLOAT'Max (A.Hi.X, B.Hi.X),
              SMALL_FLOAT'Max (A.Hi.Y, B.Hi.Y),
              SMALL_FLOAT'Max (A.Hi.Z, B.Hi.Z))))
     with Inline;

   function Area (B : Box3) return LARGE_FLOAT is
     (if B.Lo.X > B.Hi.X then 0.0
      else 2.0 * (LARGE_FLOAT (B.Hi.X - B.Lo.X) * LARGE_FLOAT (B.Hi.Y - B.Lo.Y)
                  + LARGE_FLOAT (B.Hi.Y - B.Lo.Y)
                    * LARGE_FLOAT (B.Hi.Z - B.Lo.Z)
                  + LARGE_FLOAT (B.Hi.Z - B.Lo.Z)
                    * LARGE_FLOAT (B.Hi.X - B.Lo.X)));
   --  The surface area (0 for an empty box).

