with Ada.Real_Time;
with Ada.Unchecked_Conversion;
with Ada.Unchecked_Deallocation;
with Interfaces;
with System.Multiprocessors;
with M_Dart.Acceleration.Flat_BVH;
with M_Dart.Acceleration.Mapped_Pools;

package body M_Dart.Objects.Meshes is

   use type Interfaces.Unsigned_32;
   use type Interfaces.Unsigned_64;

   package Flat_BVH renames M_Dart.Acceleration.Flat_BVH;
   package Mapped_Pools renames M_Dart.Acceleration.Mapped_Pools;

   ---------------------------------
   -- The flat data of one mesh   --
   ---------------------------------

   type Float3 is record
      X, Y, Z : SMALL_FLOAT;
   end record;
   --  A vertex position or normal, as stored (12 bytes).

   type Float3_Array is array (Natural range <>) of Float3;

   type Float2 is record
      U, V : SMALL_FLOAT;
   end record;
   --  A vertex uv, as stored.

   type Float2_Array is array (Natural range <>) of Float2;

   type Corners is record
      A, B, C : Natural;
   end record;
   --  The vertex indices of one triangle, in the order of the file (12
   --  bytes: Natural is 32 bits).

   type Corners_Array is array (Natural range <>) of Corners;

   type Material_Array is array (Natural range <>) of Material_Id;

   type Float3_Array_Access is access Float3_Array
     with Storage_Pool => Mapped_Pools.Large_Arrays;
   type Float2_Array_Access is access Float2_Array
     with Storage_Pool => Mapped_Pools.Large_Arrays;
   type Corners_Array_Access is access Corners_Array
     with Storage_Pool => Mapped_Pools.Large_Arrays;
   type Material_Array_Access is access Material_Array
     with Storage_Pool => Mapped_Pools.Large_Arrays;
   type Node_Array_Access is access Flat_BVH.Node_Array
     with Storage_Pool => Mapped_Pools.Large_Arrays;

   pragma Compile_Time_Error
     (Stack_Size /= Flat_BVH.Stack_Size or else Max_Leaf > 64,
      "the mesh's BVH limits must be those of Flat_BVH");

   type Closedness is (Unknown, Open, Closed) with Atomic;
   --  Whether the mesh is closed, found the first time it is asked.

   type Mesh_State is record
      Positions : Float3_Array_Access;
      --  Every vertex (never null).
      Normals   : Float3_Array_Access;
      --  Unit vertex normals when smooth, else null.  A zero normal (a
      --  vertex where opposite faces cancel) falls back to the face's.
      UVs       : Float2_Array_Access;
      --  Null when the data has none.
      Triangles : Corners_Array_Access;
      --  In BVH order: every leaf holds a consecutive run.
      Materials : Material_Array_Access;
      --  The scene material of each triangle (No_Material: the mesh's),
      --  or null when all have Material (one material for the mesh: no
      --  memory per triangle).
      Material  : Material_Id := No_Material;
      --  The material of every triangle when Materials is null.
      Nodes     : Node_Array_Access;
      --  The BVH, root first, depth-first.
      Box       : Bounding_Box;
      Closed    : Closedness := Unknown;
   end record;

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
      --  By index and Element, not by `of` or indexing: those make a
      --  controlled reference per element, far slower on a million.
      for I in 0 .. Natural (Data.Triangles.Length) - 1 loop
         if Data.Triangles.Element (I) >= Vertices then
            return False;
         end if;
      end loop;
      for I in 0 .. Natural (Data.Positions.Length) - 1 loop
         if not Finite (Data.Positions.Element (I)) then
            return False;
         end if;
      end loop;
      for I in 0 .. Natural (Data.Normals.Length) - 1 loop
         if not Finite (Data.Normals.Element (I)) then
            return False;
         end if;
      end loop;
      for I in 0 .. Natural (Data.UVs.Length) - 1 loop
         if not Finite (Data.UVs.Element (I)) then
            return False;
         end if;
      end loop;
      return True;
   end Is_Valid;

   ----------------------------------
   -- Temporaries of construction  --
   ----------------------------------

   type Natural_Array is array (Natural range <>) of Natural;
   type Natural_Array_Access is access Natural_Array
     with Storage_Pool => Mapped_Pools.Large_Arrays;
   type Key_Array is array (Natural range <>) of Interfaces.Unsigned_64;
   type Key_Array_Access is access Key_Array
     with Storage_Pool => Mapped_Pools.Large_Arrays;

   procedure Free is new Ada.Unchecked_Deallocation
     (Corners_Array, Corners_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Material_Array, Material_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Natural_Array, Natural_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Key_Array, Key_Array_Access);

   procedure Radix_Sort (Keys : in out Key_Array; Key_Bits : Positive)
     with Pre => Keys'First = 0;
   --  Sort Keys, whose values are below 2 ** Key_Bits, into increasing
   --  order: least significant digit first, 16 bits a pass.

   procedure Radix_Sort (Keys : in out Key_Array; Key_Bits : Positive) is
      type Count_Array is array (0 .. 2 ** 16 - 1) of Natural;
      type Count_Array_Access is access Count_Array;
      procedure Free is new Ada.Unchecked_Deallocation
        (Count_Array, Count_Array_Access);
      Counts  : Count_Array_Access := new Count_Array;
      Scratch : Key_Array_Access := new Key_Array (Keys'Range);
      Shift   : Natural := 0;
      Digit   : Natural;
      Sum, Next : Natural;
   begin
      while Shift < Key_Bits loop
         Counts.all := [others => 0];
         for K of Keys loop
            Digit := Natural (Interfaces.Shift_Right (K, Shift) and 16#FFFF#);
            Counts (Digit) := Counts (Digit) + 1;
         end loop;
         Sum := 0;
         for C of Counts.all loop
            Next := Sum + C;
            C := Sum;
            Sum := Next;
         end loop;
         for K of Keys loop
            Digit := Natural (Interfaces.Shift_Right (K, Shift) and 16#FFFF#);
            Scratch (Counts (Digit)) := K;
            Counts (Digit) := Counts (Digit) + 1;
         end loop;
         Keys := Scratch.all;
         Shift := Shift + 16;
      end loop;
      Free (Counts);
      Free (Scratch);
   end Radix_Sort;

   function Bits_Of is new Ada.Unchecked_Conversion
     (SMALL_FLOAT, Interfaces.Unsigned_32);

   function Weld_Map (Points : Float3_Array) return Natural_Array_Access
     with Pre => Points'First = 0;
   --  Weld (V): the smallest index of a vertex at the position of V (by
   --  "=", so that 0.0 and -0.0 are one place), found with a hash table:
   --  each vertex is looked at once.

   function Weld_Map (Points : Float3_Array) return Natural_Array_Access is
      Weld : constant Natural_Array_Access :=
        new Natural_Array (0 .. Points'Length - 1);
      Size : Positive := 16;
   begin
      while Size < 2 * Points'Length loop
         Size := 2 * Size;
      end loop;
      declare
         Empty : constant Natural := Natural'Last;
         Table : Natural_Array_Access :=
           new Natural_Array'(0 .. Size - 1 => Empty);
         Mask  : constant Interfaces.Unsigned_32 :=
           Interfaces.Unsigned_32 (Size - 1);

         function Hash (F : Float3) return Interfaces.Unsigned_32 is
           (((Bits_Of (F.X + 0.0) * 16#9E37_79B1#)
             xor (Bits_Of (F.Y + 0.0) * 16#85EB_CA77#)
             xor (Bits_Of (F.Z + 0.0) * 16#C2B2_AE3D#))
            xor Interfaces.Shift_Right
                  (Bits_Of (F.X + 0.0) xor Bits_Of (F.Z + 0.0), 15));
         --  Adding 0.0 turns -0.0 into 0.0, so that equal positions hash
         --  alike.

         Slot : Interfaces.Unsigned_32;
      begin
         for V in Points'Range loop
            Slot := Hash (Points (V)) and Mask;
            loop
               declare
                  Here : constant Natural := Table (Natural (Slot));
               begin
                  if Here = Empty then
                     Table (Natural (Slot)) := V;
                     Weld (V) := V;
                     exit;
                  elsif Points (Here) = Points (V) then
                     Weld (V) := Here;
                     exit;
                  end if;
               end;
               Slot := (Slot + 1) and Mask;
            end loop;
         end loop;
         Free (Table);
      end;
      return Weld;
   end Weld_Map;

   function Face_Vector (Points : Float3_Array; T : Corners) return Vector3D
   is ((To_Point (Points (T.B)) - To_Point (Points (T.A)))
       ** (To_Point (Points (T.C)) - To_Point (Points (T.A))))
     with Inline;
   --  The face normal times twice the area.

   function Compute_Closed (S : Mesh_State) return Boolean;
   --  Whether every edge between welded vertices is in exactly two of the
   --  triangles of S.

   function Compute_Closed (S : Mesh_State) return Boolean is
      Vertex_Total : constant Natural := S.Positions'Length;
      Count        : constant Natural := S.Triangles'Length;
      Weld         : Natural_Array_Access := Weld_Map (S.Positions.all);
      Keys         : Key_Array_Access := new Key_Array (0 .. 3 * Count - 1);
      Run          : Natural := 1;
      Closed       : Boolean := True;

      Bits : Positive := 1;
      --  Bits per welded vertex index.

      function Key (P, Q : Natural) return Interfaces.Unsigned_64 is
        (Interfaces.Shift_Left
           (Interfaces.Unsigned_64 (Natural'Min (Weld (P), Weld (Q))), Bits)
         + Interfaces.Unsigned_64 (Natural'Max (Weld (P), Weld (Q))));
      --  The undirected edge P Q.
   begin
      while 2 ** Bits < Vertex_Total loop
         Bits := Bits + 1;
      end loop;
      for T in 0 .. Count - 1 loop
         declare
            C : constant Corners := S.Triangles (T);
         begin
            Keys (3 * T) := Key (C.A, C.B);
            Keys (3 * T + 1) := Key (C.B, C.C);
            Keys (3 * T + 2) := Key (C.C, C.A);
         end;
      end loop;
      Free (Weld);
      Radix_Sort (Keys.all, 2 * Bits);
      for I in 1 .. Keys'Last loop
         if Keys (I) = Keys (I - 1) then
            Run := Run + 1;
         else
            Closed := Closed and then Run = 2;
            Run := 1;
         end if;
      end loop;
      Closed := Closed and then Run = 2 and then Count > 0;
      Free (Keys);
      return Closed;
   end Compute_Closed;

   subtype Build_Item_Array is Flat_BVH.Build_Item_Array;
   type Build_Item_Array_Access is access Flat_BVH.Build_Item_Array
     with Storage_Pool => Mapped_Pools.Large_Arrays;
   type Vector_Array is array (Natural range <>) of Vector3D;
   type Vector_Array_Access is access Vector_Array
     with Storage_Pool => Mapped_Pools.Large_Arrays;
   procedure Free is new Ada.Unchecked_Deallocation
     (Flat_BVH.Build_Item_Array, Build_Item_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Vector_Array, Vector_Array_Access);

   function Triangle_Box (A, B, C : Float3) return Flat_BVH.Box3 is
     ((Lo => [SMALL_FLOAT'Min (A.X, SMALL_FLOAT'Min (B.X, C.X)),
              SMALL_FLOAT'Min (A.Y, SMALL_FLOAT'Min (B.Y, C.Y)),
              SMALL_FLOAT'Min (A.Z, SMALL_FLOAT'Min (B.Z, C.Z))],
       Hi => [SMALL_FLOAT'Max (A.X, SMALL_FLOAT'Max (B.X, C.X)),
              SMALL_FLOAT'Max (A.Y, SMALL_FLOAT'Max (B.Y, C.Y)),
              SMALL_FLOAT'Max (A.Z, SMALL_FLOAT'Max (B.Z, C.Z))]))
     with Inline;
   --  The bounds of a triangle, in single precision (exact: the corners
   --  are the vertices' own coordinates).

   BVH_Options : constant Flat_BVH.Build_Options :=
     (Max_Leaf       => Max_Leaf,
      Bins           => 16,
      All_Axes       => False,
      Traversal_Cost => Traversal_Cost,
      Threads        =>
        Positive (System.Multiprocessors.Number_Of_CPUs),
      Parallel_Items => 100_000);
   --  16 bins, leaves of at most Max_Leaf triangles; meshes of 100 000
   --  triangles or more are built in pieces on every core (the same tree
   --  as on one).

   ------------
   -- Timing --
   ------------

   protected Timing is
      procedure Add (Preparation, BVH : Duration);
      function Totals return Creation_Times;
   private
      Sum : Creation_Times;
   end Timing;

   protected body Timing is
      procedure Add (Preparation, BVH : Duration) is
      begin
         Sum := (Preparation => Sum.Preparation + Preparation,
                 BVH         => Sum.BVH + BVH);
      end Add;

      function Totals return Creation_Times is (Sum);
   end Timing;

   function Total_Creation_Times return Creation_Times is (Timing.Totals);

   ------------
   -- Create --
   ------------

   type Mesh_Access is access all Mesh;

   function Create_Consuming
     (Data           : in out Mesh_Data;
      Smooth         : Boolean;
      Slot_Materials : Material_Id_Array := [1 .. 0 => No_Material])
      return Object_Access
   is
      use type Ada.Real_Time.Time;
      use type Ada.Real_Time.Time_Span;
      Started      : constant Ada.Real_Time.Time := Ada.Real_Time.Clock;
      Build_Start, Build_End : Ada.Real_Time.Time;
      Vertex_Total : constant Natural := Vertex_Count (Data);
      Input_Total  : constant Natural := Triangle_Count (Data);
      Has_Slots    : constant Boolean := not Data.Slots.Is_Empty;

      Points     : Float3_Array_Access;
      Kept       : Corners_Array_Access;
      Kept_Count : Natural := 0;
      Materials  : Material_Array_Access;
      Uniform    : Boolean := True;
      --  Every kept triangle has the material of the first.
      First_Material : Material_Id := No_Material;
      Normals    : Float3_Array_Access;
      UVs        : Float2_Array_Access;
      Nodes      : Node_Array_Access;
      Result     : constant Mesh_Access := new Mesh;

      function Normalized (V : Vector3D) return Float3 is
        (if Length_Squared (V) > 0.0 and then Is_Finite (V) then
           (declare
               U : constant Vector3D := Normalize (V);
            begin
              (SMALL_FLOAT (GetX (U)), SMALL_FLOAT (GetY (U)),
               SMALL_FLOAT (GetZ (U))))
         else (0.0, 0.0, 0.0));
      --  The unit vector of V, or zero.

      function Slot_Material (Slot : Natural) return Material_Id is
        (if Slot in Slot_Materials'Range then Slot_Materials (Slot)
         else No_Material);
   begin
      --  Each part of Data is freed as soon as it has been converted, so
      --  that the data and the mesh are never both held in full.
      Points := new Float3_Array (0 .. Vertex_Total - 1);
      for V in 0 .. Vertex_Total - 1 loop
         Points (V) := (Data.Positions.Element (3 * V),
                        Data.Positions.Element (3 * V + 1),
                        Data.Positions.Element (3 * V + 2));
      end loop;
      Data.Positions := Float_Vectors.Empty_Vector;

      --  The triangles, less the degenerate ones; their materials, kept
      --  only when they differ.
      Kept := new Corners_Array (0 .. Input_Total - 1);
      if Has_Slots then
         Materials := new Material_Array (0 .. Input_Total - 1);
      end if;
      for T in 0 .. Input_Total - 1 loop
         declare
            C : constant Corners :=
              (Data.Triangles.Element (3 * T),
               Data.Triangles.Element (3 * T + 1),
               Data.Triangles.Element (3 * T + 2));
         begin
            if Length_Squared (Face_Vector (Points.all, C)) > 0.0 then
               Kept (Kept_Count) := C;
               if Has_Slots then
                  Materials (Kept_Count) :=
                    Slot_Material (Data.Slots.Element (T));
                  if Kept_Count = 0 then
                     First_Material := Materials (0);
                  elsif Materials (Kept_Count) /= First_Material then
                     Uniform := False;
                  end if;
               end if;
               Kept_Count := Kept_Count + 1;
            end if;
         end;
      end loop;
      Data.Triangles := Index_Vectors.Empty_Vector;
      Data.Slots := Index_Vectors.Empty_Vector;
      if Uniform then
         Free (Materials);
      end if;
      if Kept_Count < Input_Total then
         declare
            Shorter : constant Corners_Array_Access :=
              new Corners_Array'(Kept (0 .. Kept_Count - 1));
         begin
            Free (Kept);
            Kept := Shorter;
         end;
         if Materials /= null then
            declare
               Shorter : constant Material_Array_Access :=
                 new Material_Array'(Materials (0 .. Kept_Count - 1));
            begin
               Free (Materials);
               Materials := Shorter;
            end;
         end if;
      end if;

      --  Vertex normals: the data's, else area-weighted face normals summed
      --  over the triangles at each (welded) position.
      if Smooth then
         Normals := new Float3_Array (0 .. Vertex_Total - 1);
         declare
            Missing : Boolean := True;
         begin
            if not Data.Normals.Is_Empty then
               Missing := False;
               for V in 0 .. Vertex_Total - 1 loop
                  Normals (V) := Normalized
                    (ConstructVector3D
                       (LARGE_FLOAT (Data.Normals.Element (3 * V)),
                        LARGE_FLOAT (Data.Normals.Element (3 * V + 1)),
                        LARGE_FLOAT (Data.Normals.Element (3 * V + 2))));
                  Missing := Missing or else Normals (V) = (0.0, 0.0, 0.0);
               end loop;
            end if;
            if Missing then
               declare
                  Weld : Natural_Array_Access := Weld_Map (Points.all);
                  Sums : Vector_Array_Access :=
                    new Vector_Array'(0 .. Vertex_Total - 1 => Zero_Vector);
                  Face : Vector3D;
               begin
                  for T in 0 .. Kept_Count - 1 loop
                     Face := Face_Vector (Points.all, Kept (T));
                     for V of Natural_Array'[Kept (T).A, Kept (T).B,
                                             Kept (T).C]
                     loop
                        Sums (Weld (V)) := Sums (Weld (V)) + Face;
                     end loop;
                  end loop;
                  for V in 0 .. Vertex_Total - 1 loop
                     if Data.Normals.Is_Empty
                       or else Normals (V) = (0.0, 0.0, 0.0)
                     then
                        Normals (V) := Normalized (Sums (Weld (V)));
                     end if;
                  end loop;
                  Free (Sums);
                  Free (Weld);
               end;
            end if;
         end;
      end if;
      Data.Normals := Float_Vectors.Empty_Vector;
      if not Data.UVs.Is_Empty then
         UVs := new Float2_Array (0 .. Vertex_Total - 1);
         for V in 0 .. Vertex_Total - 1 loop
            UVs (V) :=
              (Data.UVs.Element (2 * V), Data.UVs.Element (2 * V + 1));
         end loop;
         Data.UVs := Float_Vectors.Empty_Vector;
      end if;

      --  The BVH.  The triangles are put in leaf order and the items freed
      --  before the pieces of the tree are put together.
      Build_Start := Ada.Real_Time.Clock;
      declare
         Items  : Build_Item_Array_Access :=
           new Build_Item_Array (0 .. Kept_Count - 1);
         Pieces : Flat_BVH.Tree_Pieces;
      begin
         for T in 0 .. Kept_Count - 1 loop
            declare
               C : constant Corners := Kept (T);
            begin
               Items (T) :=
                 (Box   => Triangle_Box (Points (C.A), Points (C.B),
                                         Points (C.C)),
                  Index => Integer_32 (T));
            end;
         end loop;
         Flat_BVH.Build_In_Pieces (Items.all, Pieces, BVH_Options);

         --  Leaf order: triangle K is the one of item K.  (Gathered into
         --  new arrays: the reads are independent of each other, which a
         --  processor overlaps, unlike a permutation in place.)
         --  The items are freed first: only their indices are needed.
         declare
            Order   : Natural_Array_Access :=
              new Natural_Array (0 .. Kept_Count - 1);
            Ordered : Corners_Array_Access;
         begin
            for K in Order'Range loop
               Order (K) := Natural (Items (K).Index);
            end loop;
            Free (Items);
            Ordered := new Corners_Array (0 .. Kept_Count - 1);
            for K in Ordered'Range loop
               Ordered (K) := Kept (Order (K));
            end loop;
            Free (Kept);
            Kept := Ordered;
            if Materials /= null then
               declare
                  Ordered : constant Material_Array_Access :=
                    new Material_Array (0 .. Kept_Count - 1);
               begin
                  for K in Ordered'Range loop
                     Ordered (K) := Materials (Order (K));
                  end loop;
                  Free (Materials);
                  Materials := Ordered;
               end;
            end if;
            Free (Order);
         end;
         Nodes := new Flat_BVH.Node_Array
           (0 .. Flat_BVH.Node_Count (Pieces) - 1);
         Flat_BVH.Assemble (Pieces, Nodes.all);
      end;
      Build_End := Ada.Real_Time.Clock;

      Result.State := new Mesh_State'
        (Positions => Points,
         Normals   => Normals,
         UVs       => UVs,
         Triangles => Kept,
         Materials => Materials,
         Material  => (if Has_Slots and then Uniform then First_Material
                       else No_Material),
         Nodes     => Nodes,
         Box       =>
           (if Nodes'Length = 0 then Empty
            else Make (ConstructPoint3D (LARGE_FLOAT (Nodes (0).Box.Lo (0)),
                                         LARGE_FLOAT (Nodes (0).Box.Lo (1)),
                                         LARGE_FLOAT (Nodes (0).Box.Lo (2))),
                       ConstructPoint3D (LARGE_FLOAT (Nodes (0).Box.Hi (0)),
                                         LARGE_FLOAT (Nodes (0).Box.Hi (1)),
                                         LARGE_FLOAT (Nodes (0).Box.Hi (2))))),
         Closed    => (if Kept_Count = 0 then Open else Unknown));
      Timing.Add
        (Preparation => Ada.Real_Time.To_Duration
                          ((Build_Start - Started)
                           + (Ada.Real_Time.Clock - Build_End)),
         BVH         => Ada.Real_Time.To_Duration (Build_End - Build_Start));
      return Object_Access (Result);
   end Create_Consuming;

   function Create
     (Data           : Mesh_Data;
      Smooth         : Boolean;
      Slot_Materials : Material_Id_Array := [1 .. 0 => No_Material])
      return Object_Access
   is
      Copy : Mesh_Data := Data;
   begin
      return Create_Consuming (Copy, Smooth, Slot_Materials);
   end Create;

   --------------------
   -- Triangle tests --
   --------------------

   Edge_Slack : constant := 1.0E-12;
   --  In barycentric units, far above the rounding error of the test
   --  (about 1e-16 for rays that start near the mesh) and far below
   --  anything visible.

   procedure Hit_Triangle
     (Positions : Float3_Array;
      Triangles : Corners_Array;
      Index     : Natural;
      O         : Point3D;
      D         : Vector3D;
      T_Min     : LARGE_FLOAT;
      T_Max     : LARGE_FLOAT;
      T, B1, B2 : out LARGE_FLOAT;
      Hit       : out Boolean)
     with Inline;
   --  Möller–Trumbore in double precision: whether the ray O + t D meets
   --  triangle Index for t in (T_Min, T_Max), at T with the barycentric
   --  coordinates B1 and B2 of its second and third corners.  The tests
   --  are written so that NaN (a ray in the triangle's plane) misses.
   --  They accept Edge_Slack outside the edges, so that a ray through a
   --  shared edge meets at least one of its two triangles whatever the
   --  rounding: no cracks.  (It may then meet both: Crossings removes the
   --  duplicate.)

   procedure Hit_Triangle
     (Positions : Float3_Array;
      Triangles : Corners_Array;
      Index     : Natural;
      O         : Point3D;
      D         : Vector3D;
      T_Min     : LARGE_FLOAT;
      T_Max     : LARGE_FLOAT;
      T, B1, B2 : out LARGE_FLOAT;
      Hit       : out Boolean)
   is
      C   : Corners renames Triangles (Index);
      P0  : constant Point3D := To_Point (Positions (C.A));
      E1  : constant Vector3D := To_Point (Positions (C.B)) - P0;
      E2  : constant Vector3D := To_Point (Positions (C.C)) - P0;
      PV  : constant Vector3D := D ** E2;
      Det : constant LARGE_FLOAT := E1 * PV;
      Inv : LARGE_FLOAT;
      TV  : Vector3D;
      QV  : Vector3D;
   begin
      T := 0.0;
      B1 := 0.0;
      B2 := 0.0;
      Hit := False;
      if Det = 0.0 then
         return;
      end if;
      Inv := 1.0 / Det;
      TV := O - P0;
      B1 := (TV * PV) * Inv;
      if not (B1 >= -Edge_Slack and then B1 <= 1.0 + Edge_Slack) then
         return;
      end if;
      QV := TV ** E1;
      B2 := (D * QV) * Inv;
      if not (B2 >= -Edge_Slack and then B1 + B2 <= 1.0 + Edge_Slack) then
         return;
      end if;
      T := (E2 * QV) * Inv;
      Hit := T > T_Min and then T < T_Max;
   end Hit_Triangle;

   --------------
   -- Traverse --
   --------------

   generic
      with procedure Found
        (Index     : Natural;
         T, B1, B2 : LARGE_FLOAT;
         T_Far     : in out LARGE_FLOAT;
         Stop      : out Boolean);
      --  Called for each triangle hit in (T_Min, T_Far); it may shorten
      --  T_Far (nearest-hit search) or Stop the walk (any-hit search).
   procedure Traverse (S : Mesh_State; R : Ray; T_Min, T_Max : LARGE_FLOAT);
   --  Walk the BVH of S along R, near child first, with a fixed stack.

   procedure Traverse (S : Mesh_State; R : Ray; T_Min, T_Max : LARGE_FLOAT)
   is
      O         : constant Point3D := R.Origin;
      D         : constant Vector3D := R.Direction;
      Positions : Float3_Array renames S.Positions.all;
      Triangles : Corners_Array renames S.Triangles.all;

      procedure Visit_Leaf
        (First, Count : Natural;
         T_Far        : in out LARGE_FLOAT;
         Stop         : out Boolean) with Inline;
      --  Test the triangles of one leaf.

      procedure Visit_Leaf
        (First, Count : Natural;
         T_Far        : in out LARGE_FLOAT;
         Stop         : out Boolean)
      is
         T, B1, B2 : LARGE_FLOAT;
         Hit       : Boolean;
      begin
         Stop := False;
         for K in First .. First + Count - 1 loop
            Hit_Triangle (Positions, Triangles, K, O, D, T_Min, T_Far,
                          T, B1, B2, Hit);
            if Hit then
               Found (K, T, B1, B2, T_Far, Stop);
               if Stop then
                  return;
               end if;
            end if;
         end loop;
      end Visit_Leaf;

      procedure Walk is new Flat_BVH.Traverse (Visit_Leaf);
   begin
      Walk (S.Nodes.all, R, T_Min, T_Max);
   end Traverse;

   -----------------
   -- Surface_Hit --
   -----------------

   function Surface_Hit
     (S : Mesh_State; Index : Natural; T, Bary_1, Bary_2 : LARGE_FLOAT)
      return Hit_Record
   is
      --  The barycentric coordinates, brought back inside the triangle
      --  from the slack of Hit_Triangle.
      B1   : constant LARGE_FLOAT :=
        LARGE_FLOAT'Min (1.0, LARGE_FLOAT'Max (0.0, Bary_1));
      B2   : constant LARGE_FLOAT :=
        LARGE_FLOAT'Min (1.0 - B1, LARGE_FLOAT'Max (0.0, Bary_2));
      C    : Corners renames S.Triangles (Index);
      B0   : constant LARGE_FLOAT := 1.0 - B1 - B2;
      P0   : constant Point3D := To_Point (S.Positions (C.A));
      E1   : constant Vector3D := To_Point (S.Positions (C.B)) - P0;
      E2   : constant Vector3D := To_Point (S.Positions (C.C)) - P0;
      NG   : constant Normal3D := Normalize (To_Normal (E1 ** E2));
      N    : Normal3D := NG;
      UV   : Point2D := ConstructPoint2D (B1, B2);
      DPDU : Vector3D := E1;
      DPDV : Vector3D := E2;
      Bend : LARGE_FLOAT := 0.0;
   begin
      if S.Normals /= null then
         declare
            Sum : constant Vector3D :=
              B0 * To_Vector (S.Normals (C.A))
              + B1 * To_Vector (S.Normals (C.B))
              + B2 * To_Vector (S.Normals (C.C));
         begin
            if Length_Squared (Sum) > 0.0 then
               N := Face_Forward (Normalize (To_Normal (Sum)), To_Vector (NG));
            end if;
            --  The curvature the vertex normals stand for: the largest
            --  turn of the normal per unit of length along an edge.
            declare
               NA : constant Vector3D := To_Vector (S.Normals (C.A));
               NB : constant Vector3D := To_Vector (S.Normals (C.B));
               NC : constant Vector3D := To_Vector (S.Normals (C.C));
               L1 : constant LARGE_FLOAT := Length (E1);
               L2 : constant LARGE_FLOAT := Length (E2);
               L3 : constant LARGE_FLOAT := Length (E2 - E1);
            begin
               if L1 > 0.0 and then L2 > 0.0 and then L3 > 0.0 then
                  Bend := LARGE_FLOAT'Max
                    (Length (NB - NA) / L1,
                     LARGE_FLOAT'Max (Length (NC - NA) / L2,
                                      Length (NC - NB) / L3));
               end if;
            end;
         end;
      end if;
      if S.UVs /= null then
         declare
            UV0 : constant Float2 := S.UVs (C.A);
            UV1 : constant Float2 := S.UVs (C.B);
            UV2 : constant Float2 := S.UVs (C.C);
            DU1 : constant LARGE_FLOAT := LARGE_FLOAT (UV1.U - UV0.U);
            DV1 : constant LARGE_FLOAT := LARGE_FLOAT (UV1.V - UV0.V);
            DU2 : constant LARGE_FLOAT := LARGE_FLOAT (UV2.U - UV0.U);
            DV2 : constant LARGE_FLOAT := LARGE_FLOAT (UV2.V - UV0.V);
            Det : constant LARGE_FLOAT := DU1 * DV2 - DV1 * DU2;
         begin
            UV := ConstructPoint2D
              (B0 * LARGE_FLOAT (UV0.U) + B1 * LARGE_FLOAT (UV1.U)
                 + B2 * LARGE_FLOAT (UV2.U),
               B0 * LARGE_FLOAT (UV0.V) + B1 * LARGE_FLOAT (UV1.V)
                 + B2 * LARGE_FLOAT (UV2.V));
            --  P − P0 = (u − u0) dP/du + (v − v0) dP/dv: with E1 and E2 at
            --  (DU1, DV1) and (DU2, DV2), dP/du = (DV2 E1 − DV1 E2) / Det.
            if abs Det > 1.0E-12 * (abs (DU1 * DV2) + abs (DV1 * DU2)) then
               declare
                  D : constant Vector3D := (DV2 * E1 - DV1 * E2) / Det;
               begin
                  if Length_Squared (D) > 0.0 and then Is_Finite (D) then
                     DPDU := D;
                  end if;
               end;
               declare
                  D : constant Vector3D := (DU1 * E2 - DU2 * E1) / Det;
               begin
                  DPDV := (if Length_Squared (D) > 0.0 and then Is_Finite (D)
                           then D else Zero_Vector);
               end;
            end if;
         end;
      end if;
      return (T                => T,
              Point            => P0 + (B1 * E1 + B2 * E2),
              Object_Point     => P0 + (B1 * E1 + B2 * E2),
              Placement        => null,
              Normal           => N,
              Geometric_Normal => NG,
              UV               => UV,
              DPDU             => DPDU,
              DPDV             => DPDV,
              Curvature        => Bend,
              Material         =>
                (if S.Materials = null then S.Material
                 else S.Materials (Index)),
              Casts_Shadows    => True,
              Emitter          => No_Emitter);
   end Surface_Hit;

   ---------------
   -- Intersect --
   ---------------

   overriding function Intersect
     (Obj : Mesh; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      S          : Mesh_State renames Obj.State.all;
      Best       : Natural := 0;
      Best_T     : LARGE_FLOAT := 0.0;
      Best_B1    : LARGE_FLOAT := 0.0;
      Best_B2    : LARGE_FLOAT := 0.0;
      Found_One  : Boolean := False;

      procedure Keep
        (Index : Natural; T, B1, B2 : LARGE_FLOAT;
         T_Far : in out LARGE_FLOAT; Stop : out Boolean) with Inline;

      procedure Keep
        (Index : Natural; T, B1, B2 : LARGE_FLOAT;
         T_Far : in out LARGE_FLOAT; Stop : out Boolean) is
      begin
         Best := Index;
         Best_T := T;
         Best_B1 := B1;
         Best_B2 := B2;
         Found_One := True;
         T_Far := T;
         Stop := False;
      end Keep;

      procedure Search is new Traverse (Keep);
   begin
      Search (S, R, T_Min, T_Max);
      if not Found_One then
         return False;
      end if;
      Hit := Surface_Hit (S, Best, Best_T, Best_B1, Best_B2);
      Set_Object_Properties (Obj, Hit);
      return True;
   end Intersect;

   --------------
   -- Occluded --
   --------------

   overriding function Occluded
     (Obj : Mesh; R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean
   is
      Any : Boolean := False;

      procedure Stop_At_First
        (Index : Natural; T, B1, B2 : LARGE_FLOAT;
         T_Far : in out LARGE_FLOAT; Stop : out Boolean) with Inline;

      procedure Stop_At_First
        (Index : Natural; T, B1, B2 : LARGE_FLOAT;
         T_Far : in out LARGE_FLOAT; Stop : out Boolean)
      is
         pragma Unreferenced (Index, T, B1, B2, T_Far);
      begin
         Any := True;
         Stop := True;
      end Stop_At_First;

      procedure Search is new Traverse (Stop_At_First);
   begin
      if not Obj.Casts_Shadows then
         return False;
      end if;
      Search (Obj.State.all, R, T_Min, T_Max);
      return Any;
   end Occluded;

   ------------
   -- Bounds --
   ------------

   overriding function Bounds (Obj : Mesh) return Bounding_Box is
     (Obj.State.Box);

   overriding function Is_Closed (Obj : Mesh) return Boolean is
      S : Mesh_State renames Obj.State.all;
   begin
      if S.Closed = Unknown then
         --  Two tasks asking at once would both find the same answer.
         S.Closed := (if Compute_Closed (S) then Closed else Open);
      end if;
      return S.Closed = Closed;
   end Is_Closed;

   function Triangle_Count (Obj : Mesh) return Natural is
     (Obj.State.Triangles'Length);

   procedure Get_Triangle
     (Obj : Mesh; Index : Positive; P1, P2, P3 : out Point3D;
      Material : out Material_Id)
   is
      S : Mesh_State renames Obj.State.all;
      C : Corners renames S.Triangles (Index - 1);
   begin
      P1 := To_Point (S.Positions (C.A));
      P2 := To_Point (S.Positions (C.B));
      P3 := To_Point (S.Positions (C.C));
      Material := (if S.Materials = null then S.Material
                   else S.Materials (Index - 1));
   end Get_Triangle;

   ---------------
   -- Crossings --
   ---------------

   Edge_Margin : constant := 1.0E-9;
   --  A hit with a barycentric coordinate closer than this to 0 or 1 is
   --  near an edge, where the neighbouring triangle may report it too.

   function Near_Edge (B1, B2 : LARGE_FLOAT) return Boolean is
     (B1 < Edge_Margin or else B2 < Edge_Margin
      or else B1 + B2 > 1.0 - Edge_Margin)
     with Inline;

   overriding procedure Crossings
     (Obj : Mesh; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      S : Mesh_State renames Obj.State.all;

      Max_Near   : constant := 16;
      Near_T     : array (1 .. Max_Near) of LARGE_FLOAT;
      Near_Enter : array (1 .. Max_Near) of Boolean;
      Near_Count : Natural := 0;
      --  The crossings found near an edge or vertex so far: the same
      --  crossing found again in a neighbouring triangle (at the same t,
      --  the same way in or out) is not added twice.

      procedure Collect
        (Index : Natural; T, B1, B2 : LARGE_FLOAT;
         T_Far : in out LARGE_FLOAT; Stop : out Boolean);

      procedure Collect
        (Index : Natural; T, B1, B2 : LARGE_FLOAT;
         T_Far : in out LARGE_FLOAT; Stop : out Boolean)
      is
         pragma Unreferenced (T_Far);
         Hit   : Hit_Record := Surface_Hit (S, Index, T, B1, B2);
         Enter : constant Boolean := Entering (Hit, R);
      begin
         Stop := False;
         if Near_Edge (B1, B2) then
            for I in 1 .. Near_Count loop
               if Near_Enter (I) = Enter
                 and then abs (Near_T (I) - T)
                          <= 1.0E-9 * LARGE_FLOAT'Max (1.0, abs T)
               then
                  return;
               end if;
            end loop;
            if Near_Count < Max_Near then
               Near_Count := Near_Count + 1;
               Near_T (Near_Count) := T;
               Near_Enter (Near_Count) := Enter;
            end if;
         end if;
         Set_Object_Properties (Obj, Hit);
         Add (List, Hit);
      end Collect;

      procedure Search is new Traverse (Collect);
   begin
      Search (S, R, T_Min, T_Max);
   end Crossings;

   --------------
   -- Contains --
   --------------

   Parity_Directions : constant array (1 .. 3) of Vector3D :=
     [ConstructVector3D (0.5772156649015329, 0.6180339887498949,
                         0.5334375193),
      ConstructVector3D (-0.6931471805599453, 0.3183098861837907,
                         0.6458799768),
      ConstructVector3D (0.2718281828459045, -0.7071067811865476,
                         -0.6529186404)];
   --  Fixed directions with no simple ratios between their components, so
   --  that a ray along one is unlikely to run through an edge or vertex of
   --  a mesh made by hand or by a modelling tool.

   overriding function Contains (Obj : Mesh; P : Point3D) return Boolean is
      S         : Mesh_State renames Obj.State.all;
      Count     : Natural := 0;
      Ambiguous : Boolean := False;

      procedure Count_Crossing
        (Index : Natural; T, B1, B2 : LARGE_FLOAT;
         T_Far : in out LARGE_FLOAT; Stop : out Boolean);

      procedure Count_Crossing
        (Index : Natural; T, B1, B2 : LARGE_FLOAT;
         T_Far : in out LARGE_FLOAT; Stop : out Boolean)
      is
         pragma Unreferenced (Index, T, T_Far);
      begin
         Count := Count + 1;
         Ambiguous := Ambiguous or else Near_Edge (B1, B2);
         Stop := False;
      end Count_Crossing;

      procedure Search is new Traverse (Count_Crossing);
   begin
      if not Contains (S.Box, P) then
         return False;
      end if;
      for D of Parity_Directions loop
         Count := 0;
         Ambiguous := False;
         Search (S, Make_Ray (P, D), 0.0, Infinity);
         exit when not Ambiguous;
      end loop;
      return Count mod 2 = 1;
   end Contains;

   ----------------------
   -- Count_Primitives --
   ----------------------

   overriding procedure Count_Primitives
     (Obj : Mesh; Objects : in out Natural; Triangles : in out Natural) is
   begin
      Objects := Objects + 1;
      Triangles := Triangles + Triangle_Count (Obj);
   end Count_Primitives;

   ----------------------------
   -- Checks for the tests   --
   ----------------------------

   function Node_Count (Obj : Mesh) return Natural is
     (Obj.State.Nodes'Length);

   function Has_Triangle_Materials (Obj : Mesh) return Boolean is
     (Obj.State.Materials /= null);

   function Check_Structure (Obj : Mesh) return String is
      S : Mesh_State renames Obj.State.all;
   begin
      if S.Nodes'Length = 0 then
         return (if S.Triangles'Length = 0 then "" else "no nodes");
      end if;
      declare
         --  The triangles are stored in leaf order, so triangle K is the
         --  K-th item of the tree.
         Items : Build_Item_Array (0 .. S.Triangles'Length - 1);
      begin
         for K in Items'Range loop
            Items (K).Index := Integer_32 (K);
            Items (K).Box := Triangle_Box
              (S.Positions (S.Triangles (K).A),
               S.Positions (S.Triangles (K).B),
               S.Positions (S.Triangles (K).C));
         end loop;
         return Flat_BVH.Check (S.Nodes.all, Items, Max_Leaf);
      end;
   end Check_Structure;

end M_Dart.Objects.Meshes;
