with Ada.Characters.Handling;
with Ada.Exceptions;
with Ada.Strings.Unbounded;
with M_Dart.Bounding_Boxes;
with M_Dart.Matrices;
with M_Dart.Materials;
with M_Dart.Mesh_Files;
with M_Dart.Objects.Blobs;
with M_Dart.Objects.Boxes;
with M_Dart.Objects.Cones;
with M_Dart.Objects.CSG;
with M_Dart.Objects.Cylinders;
with M_Dart.Objects.Disks;
with M_Dart.Objects.Groups;
with M_Dart.Objects.Instances;
with M_Dart.Objects.Isosurfaces;
with M_Dart.Objects.Meshes;
with M_Dart.Objects.Planes;
with M_Dart.Objects.Rectangles;
with M_Dart.Objects.Spheres;
with M_Dart.Objects.Tori;
with M_Dart.Objects.Triangles;
with M_Dart.Scene_Files.Parsing.Deferred;
with M_Dart.Scene_Files.Parsing.Looks;
with M_Dart.Scene_Files.Parsing.Statements;

package body M_Dart.Scene_Files.Parsing.Shapes is

   use type Objects.Object_Access;
   use type Ada.Containers.Count_Type;

   function Is_Object_Kind (Name : String) return Boolean is
     (Contains_Word (Object_Kinds, Name));

   function Article (Word : String) return String is
     ((if Word'Length > 0 and then Word (Word'First) in 'a' | 'e' | 'i' | 'o'
       | 'u' and then Word /= "union" then "an " else "a ") & Word);

   Common_Parameters : constant String :=
     "material shadows " & Transform_Parameters;

   --------------------
   -- Transformations --
   --------------------

   function Transform_Parameter
     (P : in out Parser; Name : String; Name_At : Positive;
      Placement : in out Transformation) return Boolean
   is
      procedure Then_Do (T : Transformation) is
      begin
         Placement := Then_Apply (Placement, T);
      end Then_Do;

      function Radians (Degrees : LARGE_FLOAT) return LARGE_FLOAT
        renames Degrees_To_Radians;
   begin
      if Name = "translate" then
         Then_Do (Translation (Vector (P, Name)));
      elsif Name = "scale" then
         declare
            Start : constant Positive := P.Pos;
            V     : constant Vector3D := Vector (P, Name);
         begin
            if GetX (V) = 0.0 or else GetY (V) = 0.0 or else GetZ (V) = 0.0
            then
               Fail (P, Start, "'scale' must not have a zero component "
                     & "(got " & Image (Value'(3, GetX (V), GetY (V),
                                                GetZ (V))) & ")");
            end if;
            Then_Do (Scaling (V));
         end;
      elsif Name = "rotate" then
         if Is_Word (P, "x") or else Is_Word (P, "y") or else Is_Word (P, "z")
         then
            declare
               Axis_Name : constant String := Current_Text (P);
               Angle     : LARGE_FLOAT;
            begin
               Advance (P);
               Angle := Radians (Number (P, "rotate " & Axis_Name));
               Then_Do (if Axis_Name = "x" then Rotation_X (Angle)
                        elsif Axis_Name = "y" then Rotation_Y (Angle)
                        else Rotation_Z (Angle));
            end;
         elsif Is_Word (P, "axis") then
            Advance (P);
            declare
               Axis  : constant Vector3D :=
                 Nonzero_Vector (P, "rotate axis", As_Term => True);
               Angle : constant LARGE_FLOAT :=
                 Radians (Number (P, "rotate axis"));
            begin
               Then_Do (Rotation (Axis, Angle));
            end;
         else
            if not Starts_Value (P) then
               Fail_Here (P, "expected x, y, z, axis or (ax, ay, az) after "
                          & "'rotate', got " & Describe (P, P.Pos));
            end if;
            declare
               Start : constant Positive := P.Pos;
               V     : constant Value := Expression (P);
            begin
               if V.Size /= 3 then
                  Fail (P, Start, "expected x, y, z, axis or a vector of "
                        & "three angles after 'rotate', got " & Image (V));
               end if;
               Then_Do (Rotation_X (Radians (V.X)));
               Then_Do (Rotation_Y (Radians (V.Y)));
               Then_Do (Rotation_Z (Radians (V.Z)));
            end;
         end if;
      elsif Name = "skew" then
         declare
            Axes : constant String :=
              Choice (P, "skew", "xy xz yx yz zx zy");
            N    : constant LARGE_FLOAT := Number (P, "skew " & Axes);
         begin
            Then_Do (if Axes = "xy" then Skewing (XY => N)
                     elsif Axes = "xz" then Skewing (XZ => N)
                     elsif Axes = "yx" then Skewing (YX => N)
                     elsif Axes = "yz" then Skewing (YZ => N)
                     elsif Axes = "zx" then Skewing (ZX => N)
                     else Skewing (ZY => N));
         end;
      elsif Name = "matrix" then
         declare
            Start : constant Positive := P.Pos;
            M     : Matrices.Matrix4 := Matrices.Zero;
            Count : Natural := 0;
            Bare  : Boolean := False;
            --  Some number follows the one before it without a comma.

            procedure Element (P : in out Parser; Number_Of : Positive) is
               After : constant Token_Kind :=
                 P.Stream.Tokens.Element (P.Pos - 1).Kind;
               X : constant LARGE_FLOAT := Number (P, "matrix");
            begin
               Bare := Bare or else After not in Comma | Left_Bracket;
               if Number_Of <= 16 then
                  M ((Number_Of - 1) / 4 + 1, (Number_Of - 1) mod 4 + 1) :=
                    X;
               end if;
               Count := Number_Of;
            end Element;

            procedure Elements is new List (Element);
         begin
            Elements (P, "matrix");
            if Count /= 16 then
               Fail (P, Start, "'matrix' needs 16 numbers (4 rows of 4), "
                     & "not" & Integer'Image (Count)
                     & (if Count < 16 and then Bare
                        then " (without commas, '0 -1' is one number, 0 - 1:"
                             & " separate the numbers with commas)"
                        else ""));
            end if;
            Then_Do (From_Matrix (M));
         exception
            when Matrices.Singular_Matrix =>
               Fail (P, Start, "singular matrix: it has no inverse");
         end;
      else
         return False;
      end if;
      pragma Unreferenced (Name_At);
      return True;
   end Transform_Parameter;

   function Point_Image (Q : Point3D) return String is
     (Image (Value'(3, GetX (Q), GetY (Q), GetZ (Q))));

   ------------------------
   -- Common parameters  --
   ------------------------

   type Common is record
      Placement : Transformation := Identity;
      Material  : Material_Id := No_Material;
      Shadows   : Boolean := True;
   end record;
   --  What every object accepts.

   function Common_Parameter
     (P : in out Parser; C : in out Common; Seen : in out Seen_Maps.Map;
      Name : String; Name_At : Positive) return Boolean is
   begin
      if Name = "material" then
         Once (P, Seen, Name, Name_At);
         C.Material := Looks.Material_Use (P);
         return True;
      elsif Name = "shadows" then
         Once (P, Seen, Name, Name_At);
         C.Shadows := Boolean_Value (P, Name);
         return True;
      else
         return Transform_Parameter (P, Name, Name_At, C.Placement);
      end if;
   end Common_Parameter;

   function Place
     (Shape : Objects.Object_Access; Placement : Transformation;
      C : Common; Always : Boolean := False) return Objects.Object_Access
   is
      Obj : constant Objects.Object_Access :=
        (if Always or else not Is_Identity (Placement)
         then Objects.Instances.Create (Shape, Placement) else Shape);
   begin
      Obj.Material := C.Material;
      Obj.Casts_Shadows := C.Shadows;
      return Obj;
   end Place;

   --  The skeleton every object's block follows: the kind, '{', then
   --  parameters until '}'.  Own (Name, Name_At) reads one of the kind's
   --  own parameters (one of Valid); the common ones are read here.

   generic
      What  : String;
      Valid : String;
      --  The kind's own parameters, separated by spaces.
      with procedure Own
        (P : in out Parser; Name : String; Name_At : Positive);
   procedure Read_Block
     (P : in out Parser; C : in out Common; Seen : in out Seen_Maps.Map;
      Opened : out Positive);

   procedure Read_Block
     (P : in out Parser; C : in out Common; Seen : in out Seen_Maps.Map;
      Opened : out Positive)
   is
      function Other (P : in out Parser; Name : String; Name_At : Positive)
        return Boolean is
      begin
         if Common_Parameter (P, C, Seen, Name, Name_At) then
            return True;
         elsif Is_Object_Kind (Name) then
            Fail (P, Name_At, Article (What) & " cannot contain objects: use "
                  & "a group or a union");
         end if;
         return False;
      end Other;

      procedure Read is new Parameters (Own, Other);
   begin
      Opened := Block_Open (P, What);
      Read (P, Opened, What, Article (What), Valid, Seen,
            Listed => Valid & " " & Common_Parameters);
   end Read_Block;

   ----------------------
   -- Parameter tables --
   ----------------------

   --  Most shapes take only numbers, points, vectors and flags, each with a
   --  default: a table of them, one Setting per parameter, is read by one
   --  loop (Tables.Read) instead of a reader per shape.

   type Reading is
     (A_Point, A_Vector, A_Nonzero_Vector, A_Number, A_Positive,
      A_Non_Negative, A_Flag);
   --  How a parameter's value is read: by Point, Vector, Nonzero_Vector,
   --  Number, Positive_Number, Non_Negative or Boolean_Value.

   type Setting is record
      Read     : Reading := A_Number;
      Vec      : Vector3D := Zero_Vector;
      --  A_Point (the point Origin + Vec), A_Vector, A_Nonzero_Vector.
      Num      : LARGE_FLOAT := 0.0;
      --  A_Number, A_Positive, A_Non_Negative.
      Flag     : Boolean := False;
      --  A_Flag.
      Given_At : Natural := 0;
      --  The first token of the value given; 0: not given (the default).
   end record;
   --  One parameter of a table: how it is read and its value.

   function Point_Setting (Default : Point3D) return Setting is
     ((Read => A_Point, Vec => To_Vector (Default), others => <>));
   function Vector_Setting (Read : Reading; Default : Vector3D)
     return Setting is ((Read => Read, Vec => Default, others => <>))
     with Pre => Read in A_Vector | A_Nonzero_Vector;
   function Number_Setting (Read : Reading; Default : LARGE_FLOAT)
     return Setting is ((Read => Read, Num => Default, others => <>))
     with Pre => Read in A_Number | A_Positive | A_Non_Negative;
   function Flag_Setting (Default : Boolean) return Setting is
     ((Read => A_Flag, Flag => Default, others => <>));
   --  Settings with their defaults, not given.

   function Point_Of (S : Setting) return Point3D is (To_Point (S.Vec));
   --  The value of an A_Point.

   function Last_Given (A, B : Setting; Opened : Positive) return Positive is
     (if Natural'Max (A.Given_At, B.Given_At) = 0 then Opened
      else Natural'Max (A.Given_At, B.Given_At));
   --  Where a fault of two parameters together is reported: the value of
   --  the later one given, else (both defaults) the block's kind.

   generic
      type Name is (<>);
      --  The kind's own parameters: the scene language's names in upper
      --  case (Open for `open`), in the order messages list them.
      What : String;
   package Tables is
      type Table is array (Name) of Setting;
      procedure Read
        (P : in out Parser; Values : in out Table; C : in out Common;
         Opened : out Positive);
      --  The block of the object What, from its kind through its '}':
      --  each parameter given is read as its Values entry says, into it;
      --  the common parameters go to C.  Opened: the kind's token.
   end Tables;

   package body Tables is

      function Names (From : Name) return String is
        (Ada.Characters.Handling.To_Lower (Name'Image (From))
         & (if From = Name'Last then "" else " " & Names (Name'Succ (From))));
      --  The names of From .. Name'Last, separated by spaces.

      procedure Read
        (P : in out Parser; Values : in out Table; C : in out Common;
         Opened : out Positive)
      is
         Seen : Seen_Maps.Map;

         procedure Own (P : in out Parser; Param : String; Name_At : Positive)
         is
            pragma Unreferenced (Name_At);
            S : Setting renames Values (Name'Value (Param));
         begin
            S.Given_At := P.Pos;
            case S.Read is
               when A_Point          => S.Vec := Vector (P, Param);
               when A_Vector         => S.Vec := Vector (P, Param);
               when A_Nonzero_Vector => S.Vec := Nonzero_Vector (P, Param);
               when A_Number         => S.Num := Number (P, Param);
               when A_Positive       => S.Num := Positive_Number (P, Param);
               when A_Non_Negative   => S.Num := Non_Negative (P, Param);
               when A_Flag           => S.Flag := Boolean_Value (P, Param);
            end case;
         end Own;

         procedure Read_All is new Read_Block (What, Names (Name'First), Own);
      begin
         Read_All (P, C, Seen, Opened);
      end Read;

   end Tables;

   -------------
   -- Shapes  --
   -------------

   function Sphere (P : in out Parser) return Objects.Object_Access is
      type Parameter is (Center, Radius);
      package Table is new Tables (Parameter, "sphere");
      S      : Table.Table :=
        [Center => Point_Setting (Origin),
         Radius => Number_Setting (A_Positive, 1.0)];
      C      : Common;
      Opened : Positive;
   begin
      Table.Read (P, S, C, Opened);
      return Place (Objects.Spheres.Create,
                    Then_Apply (Translation (S (Center).Vec)
                                * Scaling (S (Radius).Num), C.Placement),
                    C, Always => True);
   end Sphere;

   function Box (P : in out Parser) return Objects.Object_Access is
      type Parameter is (Min, Max);
      package Table is new Tables (Parameter, "box");
      S      : Table.Table :=
        [Min => Point_Setting (ConstructPoint3D (-1.0, -1.0, -1.0)),
         Max => Point_Setting (ConstructPoint3D (1.0, 1.0, 1.0))];
      C      : Common;
      Opened : Positive;
   begin
      Table.Read (P, S, C, Opened);
      declare
         Low  : constant Point3D := Point_Of (S (Min));
         High : constant Point3D := Point_Of (S (Max));
      begin
         if not (GetX (Low) < GetX (High) and then GetY (Low) < GetY (High)
                 and then GetZ (Low) < GetZ (High))
         then
            Fail (P, Last_Given (S (Min), S (Max), Opened),
                  "the box's 'min' " & Point_Image (Low)
                  & " must be below its 'max' " & Point_Image (High)
                  & " in every coordinate");
         end if;
         return Place (Objects.Boxes.Create (Low, High), C.Placement, C);
      end;
   end Box;

   procedure Check_Axis
     (P : Parser; What : String; Base, Top : Setting; Opened : Positive);
   --  Fail unless the Base and Top of the cylinder or cone What differ.

   procedure Check_Axis
     (P : Parser; What : String; Base, Top : Setting; Opened : Positive) is
   begin
      if not (Distance (Point_Of (Base), Point_Of (Top)) > 0.0) then
         Fail (P, Last_Given (Base, Top, Opened),
               "the " & What & "'s 'base' and 'top' are the same point "
               & Point_Image (Point_Of (Base)));
      end if;
   end Check_Axis;

   function Cylinder (P : in out Parser) return Objects.Object_Access is
      type Parameter is (Base, Top, Radius, Open);
      package Table is new Tables (Parameter, "cylinder");
      S      : Table.Table :=
        [Base   => Point_Setting (Origin),
         Top    => Point_Setting (ConstructPoint3D (0.0, 1.0, 0.0)),
         Radius => Number_Setting (A_Positive, 1.0),
         Open   => Flag_Setting (False)];
      C      : Common;
      Opened : Positive;
   begin
      Table.Read (P, S, C, Opened);
      Check_Axis (P, "cylinder", S (Base), S (Top), Opened);
      return Place (Objects.Cylinders.Create
                      (Point_Of (S (Base)), Point_Of (S (Top)),
                       S (Radius).Num, S (Open).Flag),
                    C.Placement, C);
   end Cylinder;

   function Cone (P : in out Parser) return Objects.Object_Access is
      type Parameter is (Base, Base_Radius, Top, Top_Radius, Open);
      package Table is new Tables (Parameter, "cone");
      S      : Table.Table :=
        [Base        => Point_Setting (Origin),
         Base_Radius => Number_Setting (A_Positive, 1.0),
         Top         => Point_Setting (ConstructPoint3D (0.0, 1.0, 0.0)),
         Top_Radius  => Number_Setting (A_Non_Negative, 0.0),
         Open        => Flag_Setting (False)];
      C      : Common;
      Opened : Positive;
   begin
      Table.Read (P, S, C, Opened);
      Check_Axis (P, "cone", S (Base), S (Top), Opened);
      return Place (Objects.Cones.Create
                      (Point_Of (S (Base)), S (Base_Radius).Num,
                       Point_Of (S (Top)), S (Top_Radius).Num, S (Open).Flag),
                    C.Placement, C);
   end Cone;

   function Torus (P : in out Parser) return Objects.Object_Access is
      type Parameter is (Major, Minor);
      package Table is new Tables (Parameter, "torus");
      S      : Table.Table :=
        [Major => Number_Setting (A_Positive, 1.0),
         Minor => Number_Setting (A_Positive, 0.25)];
      C      : Common;
      Opened : Positive;
   begin
      Table.Read (P, S, C, Opened);
      return Place (Objects.Tori.Create (S (Major).Num, S (Minor).Num),
                    C.Placement, C);
   end Torus;

   function Plane (P : in out Parser) return Objects.Object_Access is
      type Parameter is (Normal, Distance);
      package Table is new Tables (Parameter, "plane");
      S      : Table.Table :=
        [Normal   => Vector_Setting (A_Nonzero_Vector,
                                     ConstructVector3D (0.0, 1.0, 0.0)),
         Distance => Number_Setting (A_Number, 0.0)];
      C      : Common;
      Opened : Positive;
   begin
      Table.Read (P, S, C, Opened);
      return Place (Objects.Planes.Create (S (Normal).Vec, S (Distance).Num),
                    C.Placement, C);
   end Plane;

   function Disk (P : in out Parser) return Objects.Object_Access is
      type Parameter is (Center, Normal, Radius, Hole);
      package Table is new Tables (Parameter, "disk");
      S      : Table.Table :=
        [Center => Point_Setting (Origin),
         Normal => Vector_Setting (A_Nonzero_Vector,
                                   ConstructVector3D (0.0, 1.0, 0.0)),
         Radius => Number_Setting (A_Positive, 1.0),
         Hole   => Number_Setting (A_Non_Negative, 0.0)];
      C      : Common;
      Opened : Positive;
   begin
      Table.Read (P, S, C, Opened);
      if S (Hole).Num >= S (Radius).Num then
         Fail (P, (if S (Hole).Given_At /= 0 then S (Hole).Given_At
                   elsif S (Radius).Given_At /= 0 then S (Radius).Given_At
                   else Opened),
               "the disk's 'hole' (" & Image (S (Hole).Num) & ") must be "
               & "smaller than its 'radius' (" & Image (S (Radius).Num)
               & ")");
      end if;
      return Place (Objects.Disks.Create (Point_Of (S (Center)), S (Normal).Vec,
                                          S (Radius).Num, S (Hole).Num),
                    C.Placement, C);
   end Disk;

   function Rectangle (P : in out Parser) return Objects.Object_Access is
      type Parameter is (Corner, Edge1, Edge2);
      package Table is new Tables (Parameter, "rectangle");
      S      : Table.Table :=
        [Corner => Point_Setting (ConstructPoint3D (-1.0, 0.0, -1.0)),
         Edge1  => Vector_Setting (A_Vector, ConstructVector3D (0.0, 0.0, 2.0)),
         Edge2  => Vector_Setting (A_Vector, ConstructVector3D (2.0, 0.0, 0.0))];
      C      : Common;
      Opened : Positive;
   begin
      Table.Read (P, S, C, Opened);
      if not (Length_Squared (S (Edge1).Vec ** S (Edge2).Vec) > 0.0) then
         Fail (P, Last_Given (S (Edge1), S (Edge2), Opened),
               "the rectangle's 'edge1' and 'edge2' are parallel (or zero):"
               & " it has no area");
      end if;
      return Place (Objects.Rectangles.Create
                      (Point_Of (S (Corner)), S (Edge1).Vec, S (Edge2).Vec),
                    C.Placement, C);
   end Rectangle;

   function Triangle (P : in out Parser) return Objects.Object_Access is
      C        : Common;
      Seen     : Seen_Maps.Map;
      Opened   : Positive;
      Vertices : array (1 .. 3) of Point3D := [others => Origin];
      Count    : Natural := 0;
      List_At  : Natural := 0;

      procedure Vertex (P : in out Parser; Number_Of : Positive) is
         V : constant Point3D := Point (P, "vertices");
      begin
         if Number_Of <= 3 then
            Vertices (Number_Of) := V;
         end if;
         Count := Number_Of;
      end Vertex;

      procedure Read_Vertices is new List (Vertex);

      procedure Own (P : in out Parser; Name : String; Name_At : Positive) is
         pragma Unreferenced (Name);
      begin
         List_At := Name_At;
         Count := 0;
         Read_Vertices (P, "vertices");
         if Count /= 3 then
            Fail (P, Name_At, "a triangle has three 'vertices', not"
                  & Integer'Image (Count));
         end if;
      end Own;

      procedure Read is new Read_Block ("triangle", "vertices", Own);
   begin
      Read (P, C, Seen, Opened);
      if List_At = 0 then
         Fail (P, Opened, "the triangle needs its 'vertices [p1, p2, p3]'");
      end if;
      if not (Length_Squared ((Vertices (2) - Vertices (1))
                              ** (Vertices (3) - Vertices (1))) > 0.0)
      then
         Fail (P, List_At, "the triangle is degenerate: its vertices are "
               & "on one line");
      end if;
      return Place (Objects.Triangles.Create (Vertices (1), Vertices (2),
                                              Vertices (3)),
                    C.Placement, C);
   end Triangle;

   ------------
   -- Meshes --
   ------------

   type Triple is array (1 .. 3) of LARGE_FLOAT;

   function Mesh (P : in out Parser) return Objects.Object_Access is
      use Objects.Meshes;
      C        : Common;
      Seen     : Seen_Maps.Map;
      Opened   : Positive;
      Data     : Mesh_Data;
      File_At  : Natural := 0;
      --  The token of the file name.
      Path     : Ada.Strings.Unbounded.Unbounded_String;
      Inline_At : Natural := 0;
      --  The first of points, faces, normals, uvs.
      Smooth    : Boolean := False;
      Smooth_Given : Boolean := False;
      Face_At   : Object_Lists.Vector;
      --  The token of each face (Object unused).
      Points_Count, Normals_Count, UVs_Count : Natural := 0;
      Normals_At, UVs_At : Natural := 0;

      procedure Store (V : in out Float_Vectors.Vector; X : LARGE_FLOAT;
                       At_Token : Positive) is
      begin
         if abs X > LARGE_FLOAT (SMALL_FLOAT'Last) then
            Fail (P, At_Token, "the coordinate " & Image (X) & " is too "
                  & "large for a mesh");
         end if;
         V.Append (SMALL_FLOAT (X));
      end Store;

      procedure Store (V : in out Float_Vectors.Vector; X : Vector3D;
                       At_Token : Positive) is
      begin
         Store (V, GetX (X), At_Token);
         Store (V, GetY (X), At_Token);
         Store (V, GetZ (X), At_Token);
      end Store;
      --  The three coordinates of X.

      procedure Point_Item (P : in out Parser; Number_Of : Positive) is
         Start : constant Positive := P.Pos;
      begin
         Store (Data.Positions, Vector (P, "points"), Start);
         Points_Count := Number_Of;
      end Point_Item;

      procedure Normal_Item (P : in out Parser; Number_Of : Positive) is
         Start : constant Positive := P.Pos;
      begin
         Store (Data.Normals, Nonzero_Vector (P, "normals"), Start);
         Normals_Count := Number_Of;
      end Normal_Item;

      procedure UV_Item (P : in out Parser; Number_Of : Positive) is
         Start : constant Positive := P.Pos;
         V     : constant Value := Pair (P, "uvs");
      begin
         Store (Data.UVs, V.X, Start);
         Store (Data.UVs, V.Y, Start);
         UVs_Count := Number_Of;
      end UV_Item;

      procedure Face_Item (P : in out Parser; Number_Of : Positive) is
         pragma Unreferenced (Number_Of);
         Start : constant Positive := P.Pos;
         V     : constant Value := Expression (P);
      begin
         if V.Size /= 3 then
            Fail (P, Start, "a face is (i, j, k): three vertex numbers, "
                  & "counted from 0; got " & Image (V));
         end if;
         for X of Triple'(V.X, V.Y, V.Z) loop
            if X /= LARGE_FLOAT'Floor (X) or else X < 0.0
              or else X > 2.0E9
            then
               Fail (P, Start, "a face's vertex numbers are whole numbers "
                     & "counted from 0; got " & Image (V));
            end if;
            Data.Triangles.Append (Natural (X));
         end loop;
         Face_At.Append (Placed_Object'(null, Start));
      end Face_Item;

      function Coordinate (I : Natural) return LARGE_FLOAT is
        (LARGE_FLOAT (Data.Positions.Element (I)));

      procedure Read_Points is new List (Point_Item);
      procedure Read_Normals is new List (Normal_Item);
      procedure Read_UVs is new List (UV_Item);
      procedure Read_Faces is new List (Face_Item);

      procedure Own (P : in out Parser; Name : String; Name_At : Positive) is
      begin
         if Name = "file" then
            File_At := P.Pos;
            Path := Ada.Strings.Unbounded.To_Unbounded_String
              (Path_Of (P, P.Pos, String_Value (P, Name)));
         elsif Name = "smooth" then
            Smooth := Boolean_Value (P, Name);
            Smooth_Given := True;
         else
            if Inline_At = 0 then
               Inline_At := Name_At;
            end if;
            if Name = "points" then
               Read_Points (P, Name);
            elsif Name = "faces" then
               Read_Faces (P, Name);
            elsif Name = "normals" then
               Normals_At := Name_At;
               Read_Normals (P, Name);
            else
               UVs_At := Name_At;
               Read_UVs (P, Name);
            end if;
         end if;
      end Own;

      procedure Read is new Read_Block
        ("mesh", "file points faces normals uvs smooth", Own);

      Slots : Material_Id_Array (1 .. 0);
      Obj   : Objects.Object_Access;
   begin
      Read (P, C, Seen, Opened);
      if File_At /= 0 and then Inline_At /= 0 then
         Fail (P, Inline_At, "a mesh takes either a 'file' or inline "
               & "'points' and 'faces', not both");
      elsif File_At = 0 and then Inline_At = 0 then
         Fail (P, Opened, "the mesh needs a 'file' or inline 'points' and "
               & "'faces'");
      end if;
      if File_At /= 0 then
         declare
            Name      : constant String :=
              Ada.Strings.Unbounded.To_String (Path);
            Materials : Mesh_Files.Material_Vectors.Vector;
            Stats     : Mesh_Files.Load_Statistics;
         begin
            if not File_Exists (Name) then
               Fail (P, File_At, "mesh file '" & Name & "' not found");
            end if;
            Mesh_Files.Load (Name, Data, Materials, Stats);
            Scenes.Add_Input (P.World, Name, Scenes.Mesh_File);
            for L of Stats.Libraries loop
               Scenes.Add_Input
                 (P.World, Ada.Strings.Unbounded.To_String (L),
                  Scenes.Material_Library);
            end loop;
            if not Seen.Contains ("material") and then not Materials.Is_Empty
            then
               declare
                  Ids : Material_Id_Array (1 .. Natural (Materials.Length));
               begin
                  for K in Ids'Range loop
                     declare
                        MM : constant Mesh_Files.Mesh_Material :=
                          Materials (K);
                        M  : M_Dart.Materials.Material;
                     begin
                        if Colors.Max_Component (MM.Emission) > 0.0 then
                           M := M_Dart.Materials.Defaults
                             (M_Dart.Materials.Emissive);
                           M.Color := MM.Emission;
                        elsif Colors.Max_Component (MM.Specular) > 0.0 then
                           M := M_Dart.Materials.Defaults
                             (M_Dart.Materials.Phong);
                           M.Color := MM.Diffuse;
                           M.Specular := 1.0;
                           M.Specular_Color := MM.Specular;
                           if MM.Shininess > 0.0 then
                              M.Exponent := MM.Shininess;
                           end if;
                        else
                           M := M_Dart.Materials.Defaults
                             (M_Dart.Materials.Matte);
                           M.Color := MM.Diffuse;
                        end if;
                        if Ada.Strings.Unbounded.Length (MM.Diffuse_Map) > 0
                        then
                           --  map_Kd: the diffuse color from the picture,
                           --  by the mesh's (u, v).
                           M.Color_Texture := Looks.Image_Texture
                             (P, Ada.Strings.Unbounded.To_String
                                   (MM.Diffuse_Map), File_At);
                        end if;
                        if Ada.Strings.Unbounded.Length (MM.Bump_Map) > 0
                        then
                           --  map_Bump: a height map by (u, v), its values
                           --  as they are (not sRGB), times -bm.
                           M.Bump := Looks.Image_Texture
                             (P, Ada.Strings.Unbounded.To_String
                                   (MM.Bump_Map), File_At, SRGB => False);
                           M.Bump_Scale := MM.Bump_Scale;
                        end if;
                        Ids (K) := Scenes.Add_Material (P.World, M);
                     end;
                  end loop;
                  return Place (Objects.Meshes.Create_Consuming
                                  (Data, (if Smooth_Given then Smooth
                                          else not Data.Normals.Is_Empty),
                                   Ids),
                                C.Placement, C);
               end;
            end if;
         exception
            when E : Mesh_Files.Mesh_Error =>
               Fail (P, File_At, Ada.Exceptions.Exception_Message (E));
         end;
      else
         if Face_At.Is_Empty then
            Fail (P, Opened, "the mesh needs 'faces' as well as 'points'");
         end if;
         if Normals_At /= 0 and then Normals_Count /= Points_Count then
            Fail (P, Normals_At, "'normals' has" & Integer'Image
                    (Normals_Count) & " entries but 'points' has"
                  & Integer'Image (Points_Count) & ": give one normal per "
                  & "point");
         end if;
         if UVs_At /= 0 and then UVs_Count /= Points_Count then
            Fail (P, UVs_At, "'uvs' has" & Integer'Image (UVs_Count)
                  & " entries but 'points' has" & Integer'Image (Points_Count)
                  & ": give one (u, v) per point");
         end if;
         declare
            Has_Area : Boolean := False;
         begin
            for F in 1 .. Natural (Face_At.Length) loop
               declare
                  Q : array (1 .. 3) of Point3D;
               begin
                  for K in 1 .. 3 loop
                     declare
                        Index : constant Natural :=
                          Data.Triangles (3 * (F - 1) + K - 1);
                     begin
                        if Index >= Points_Count then
                           Fail (P, Face_At (F).At_Token, "the vertex number"
                                 & Integer'Image (Index) & " is out of range:"
                                 & " the mesh has" & Integer'Image
                                   (Points_Count) & " points (numbered from"
                                 & " 0)");
                        end if;
                        Q (K) := ConstructPoint3D
                          (Coordinate (3 * Index), Coordinate (3 * Index + 1),
                           Coordinate (3 * Index + 2));
                     end;
                  end loop;
                  if Length_Squared ((Q (2) - Q (1)) ** (Q (3) - Q (1)))
                    > 0.0
                  then
                     Has_Area := True;
                  end if;
               end;
            end loop;
            if not Has_Area then
               Fail (P, Opened, "every triangle of the mesh is degenerate "
                     & "(no area)");
            end if;
         end;
      end if;
      declare
         Given : constant Natural := Objects.Meshes.Triangle_Count (Data);
      begin
         Obj := Objects.Meshes.Create_Consuming
           (Data, (if Smooth_Given then Smooth
                   else not Data.Normals.Is_Empty),
            Slots);
         declare
            Kept : constant Natural := Objects.Meshes.Triangle_Count
              (Objects.Meshes.Mesh (Obj.all));
         begin
            if Kept < Given then
               Warn (P, Opened, "the mesh has" & Natural'Image (Given - Kept)
                     & " degenerate triangle"
                     & (if Given - Kept = 1 then "" else "s")
                     & " (no area), dropped;" & Natural'Image (Kept)
                     & " kept");
            end if;
         end;
      end;
      return Place (Obj, C.Placement, C);
   end Mesh;

   -----------------------------
   -- CSG, groups, instances  --
   -----------------------------

   function Operands_Of (List : Object_Lists.Vector)
     return Objects.CSG.Object_Array
   is
   begin
      return Operands : Objects.CSG.Object_Array (1 .. Natural (List.Length))
      do
         for I in Operands'Range loop
            Operands (I) := List (I).Object;
         end loop;
      end return;
   end Operands_Of;
   --  The objects of List, as the operands of a CSG.

   function Container (P : in out Parser) return Objects.Object_Access is
      What     : constant String := Current_Text (P);
      C        : Common;
      Seen     : Seen_Maps.Map;
      Children : Object_Lists.Vector;
      Opened   : constant Positive := Block_Open (P, What);
      Names    : constant Natural := Mark (P);
   begin
      while Block_Continues (P, Opened, What) loop
         if Kind (P) /= Identifier then
            Fail_Here (P, "expected an object or a parameter of the " & What
                       & " or '}', got " & Describe (P, P.Pos));
         end if;
         declare
            Name_At : constant Positive := P.Pos;
            Name    : constant String := Current_Text (P);
         begin
            if Is_Object_Kind (Name) then
               Children.Append (Placed_Object'(Object (P), Name_At));
            elsif Name = "let" then
               Statements.Let_Statement (P);
            elsif Name = "for" then
               Statements.For_Statement (P, Statements.Inside_Object,
                                         Children);
            else
               Advance (P);
               if not Common_Parameter (P, C, Seen, Name, Name_At) then
                  Fail (P, Name_At, "unknown object or parameter '" & Name
                        & "' in " & Article (What)
                        & Suggestion (Name, Object_Kinds & " let for "
                                      & Common_Parameters));
               end if;
            end if;
         end;
      end loop;
      Advance (P);
      Release (P, Names);
      if What = "group" then
         declare
            G : constant Objects.Groups.Group_Access :=
              Objects.Groups.Create;
         begin
            for Child of Children loop
               G.Add (Child.Object);
            end loop;
            return Place (Objects.Object_Access (G), C.Placement, C);
         end;
      end if;
      if Children.Length < 2 then
         Fail (P, Opened, Article (What) & " needs at least two objects, not"
               & Integer'Image (Natural (Children.Length)));
      end if;
      for Child of Children loop
         if not Child.Object.Is_Closed then
            declare
               K : constant String := Child.Object.Kind_Name;
            begin
               Fail (P, Child.At_Token, "the operands of " & Article (What)
                     & " must be closed solids, and this " & K & " is not"
                     & (if K in "disk" | "rectangle" | "triangle"
                        then " (it has no inside)"
                        elsif K in "cylinder" | "cone"
                        then " (it is open: it has no caps)"
                        elsif K = "mesh"
                        then " (not every edge joins two triangles)"
                        elsif K = "group"
                        then " (use a union to combine solids)"
                        else ""));
            end;
         end if;
      end loop;
      return Place
        (Objects.CSG.Create
           ((if What = "union" then Objects.CSG.Union
             elsif What = "merge" then Objects.CSG.Merge
             elsif What = "intersection" then Objects.CSG.Intersection
             else Objects.CSG.Difference),
            Operands_Of (Children)),
         C.Placement, C);
   end Container;

   function Instance (P : in out Parser) return Objects.Object_Access is
      C        : Common;
      Seen     : Seen_Maps.Map;
      Opened   : Positive;
      Geometry : Objects.Object_Access;

      procedure Own (P : in out Parser; Name : String; Name_At : Positive) is
         pragma Unreferenced (Name, Name_At);
         Ref_At : constant Positive := P.Pos;
      begin
         if Kind (P) /= Identifier then
            Fail_Here (P, "expected the name of a defined object after "
                       & "'of', got " & Describe (P, P.Pos));
         end if;
         declare
            Ref : constant String := Current_Text (P);
         begin
            if not P.Symbols.Contains (Ref) then
               Fail (P, Ref_At, "unknown object '" & Ref & "'"
                     & Suggestion (Ref, Names_Of (P, Object_Symbol)));
            elsif P.Symbols.Element (Ref).Kind /= Object_Symbol then
               Fail (P, Ref_At, "'" & Ref & "' is a "
                     & (case P.Symbols.Element (Ref).Kind is
                          when Value_Symbol    => "value",
                          when Material_Symbol => "material",
                          when Texture_Symbol  => "texture",
                          when Object_Symbol   => "")
                     & ", not a defined object");
            end if;
            Geometry := P.Symbols.Element (Ref).Object;
            Advance (P);
         end;
      end Own;

      procedure Read is new Read_Block ("instance", "of", Own);
   begin
      Read (P, C, Seen, Opened);
      if Geometry = null then
         Fail (P, Opened, "the instance needs 'of NAME', the name of a "
               & "defined object");
      end if;
      return Place (Geometry, C.Placement, C, Always => True);
   end Instance;

   -----------
   -- Blobs --
   -----------

   --  A blob of balls and capsules (M_Dart.Objects.Blobs); `hierarchy
   --  false` tests every component on every ray (for measurements).

   function Blob (P : in out Parser) return Objects.Object_Access is
      C         : Common;
      Seen      : Seen_Maps.Map;
      Opened    : constant Positive := Block_Open (P, "blob");
      Threshold : LARGE_FLOAT := 0.5;
      Threshold_At : Natural := 0;
      Hierarchy : Boolean := True;

      type Component is record
         Base, Top : Point3D := Origin;
         Is_Ball   : Boolean := True;
         Radius    : LARGE_FLOAT := 1.0;
         Strength  : LARGE_FLOAT := 1.0;
         At_Token  : Positive := 1;
      end record;
      package Component_Vectors is
        new Ada.Containers.Vectors (Positive, Component);
      Parts : Component_Vectors.Vector;

      procedure Read_Component (Ball : Boolean) is
         What      : constant String := (if Ball then "ball" else "capsule");
         Part      : Component;
         Part_Seen : Seen_Maps.Map;
         Inner     : constant Positive := Block_Open (P, What);

         procedure Own (P : in out Parser; Name : String; Name_At : Positive)
         is
            pragma Unreferenced (Name_At);
         begin
            if Name = "center" or else Name = "base" then
               Part.Base := Point (P, Name);
            elsif Name = "top" then
               Part.Top := Point (P, Name);
            elsif Name = "radius" then
               Part.Radius := Positive_Number (P, Name);
            else
               declare
                  Start : constant Positive := P.Pos;
               begin
                  Part.Strength := Number (P, Name);
                  if Part.Strength = 0.0 then
                     Fail (P, Start, "a blob component's 'strength' must "
                           & "not be 0");
                  end if;
               end;
            end if;
         end Own;

         procedure Read is new Parameters (Own);
      begin
         Part.Is_Ball := Ball;
         Part.At_Token := Inner;
         Part.Top := (if Ball then Origin
                      else ConstructPoint3D (0.0, 1.0, 0.0));
         Read (P, Inner, What, "a blob's " & What,
               (if Ball then "center radius strength"
                else "base top radius strength"),
               Part_Seen);
         if Ball then
            Part.Top := Part.Base;
         elsif not (Distance (Part.Base, Part.Top) > 0.0) then
            Fail (P, Inner, "the capsule's 'base' and 'top' are the same "
                  & "point");
         end if;
         Parts.Append (Part);
      end Read_Component;

      procedure Own (P : in out Parser; Name : String; Name_At : Positive) is
         pragma Unreferenced (Name_At);
      begin
         if Name = "hierarchy" then
            Hierarchy := Boolean_Value (P, Name);
         else
            Threshold_At := P.Pos;
            Threshold := Positive_Number (P, Name);
         end if;
      end Own;
      --  The blob's own parameters: threshold, hierarchy.

      function Other (P : in out Parser; Name : String; Name_At : Positive)
        return Boolean is
      begin
         if Name = "ball" or else Name = "capsule" then
            P.Pos := Name_At;
            Read_Component (Name = "ball");
            return True;
         end if;
         return Common_Parameter (P, C, Seen, Name, Name_At);
      end Other;

      procedure Read is new Parameters (Own, Other);
   begin
      Read (P, Opened, "blob", "a blob", "threshold hierarchy", Seen,
            Listed => "threshold hierarchy ball capsule "
                      & Common_Parameters);
      if Parts.Is_Empty then
         Fail (P, Opened, "the blob needs at least one ball or capsule");
      end if;
      declare
         Components : Objects.Blobs.Component_Array
           (1 .. Natural (Parts.Length));
         Positive_Sum : LARGE_FLOAT := 0.0;
      begin
         for I in Components'Range loop
            declare
               Part : constant Component := Parts.Element (I);
            begin
               Components (I) :=
                 (if Part.Is_Ball
                  then Objects.Blobs.Make_Ball
                         (Part.Base, Part.Radius, Part.Strength)
                  else Objects.Blobs.Make_Capsule
                         (Part.Base, Part.Top, Part.Radius, Part.Strength));
               if Part.Strength > 0.0 then
                  Positive_Sum := Positive_Sum + Part.Strength;
               end if;
            end;
         end loop;
         if not (Positive_Sum > Threshold) then
            Fail (P, (if Threshold_At = 0 then Opened else Threshold_At),
                  "the blob has no surface: its positive strengths sum to "
                  & Image (Positive_Sum) & ", not above its threshold ("
                  & Image (Threshold) & ")");
         end if;
         return Place (Objects.Blobs.Create (Components, Threshold,
                                             Hierarchy),
                       C.Placement, C);
      end;
   end Blob;

   -----------------
   -- Isosurfaces --
   -----------------

   function Isosurface (P : in out Parser) return Objects.Object_Access is
      C         : Common;
      Seen      : Seen_Maps.Map;
      Opened    : constant Positive := Block_Open (P, "isosurface");
      Threshold : LARGE_FLOAT := 0.0;
      Lipschitz : LARGE_FLOAT := 0.0;
      Low       : Point3D := ConstructPoint3D (-1.0, -1.0, -1.0);
      High      : Point3D := ConstructPoint3D (1.0, 1.0, 1.0);
      type Program_Access is access Objects.Isosurfaces.Program;
      Code      : Program_Access;

      procedure Read_Bounds is
         Inner     : Positive;
         Box_Seen  : Seen_Maps.Map;

         procedure Own (P : in out Parser; Name : String; Name_At : Positive)
         is
            pragma Unreferenced (Name_At);
         begin
            if Name = "min" then
               Low := Point (P, Name);
            else
               High := Point (P, Name);
            end if;
         end Own;

         procedure Read is new Parameters (Own);
      begin
         if not Is_Word (P, "box") then
            Fail_Here (P, "expected 'box { min V max V }' after 'bounds', "
                       & "got " & Describe (P, P.Pos));
         end if;
         Inner := Block_Open (P, "box");
         Read (P, Inner, "box", "the bounds' box", "min max", Box_Seen);
         if not (GetX (Low) < GetX (High) and then GetY (Low) < GetY (High)
                 and then GetZ (Low) < GetZ (High))
         then
            Fail (P, Inner, "the bounds' 'min' " & Point_Image (Low)
                  & " must be below its 'max' " & Point_Image (High)
                  & " on every axis");
         end if;
      end Read_Bounds;

      procedure Own (P : in out Parser; Name : String; Name_At : Positive) is
         pragma Unreferenced (Name_At);
      begin
         if Name = "function" then
            Code := new Objects.Isosurfaces.Program'(Deferred.Compile (P));
         elsif Name = "threshold" then
            Threshold := Number (P, Name);
         elsif Name = "lipschitz" then
            Lipschitz := Positive_Number (P, Name);
         else
            Read_Bounds;
         end if;
      end Own;

      function Other (P : in out Parser; Name : String; Name_At : Positive)
        return Boolean is
        (Common_Parameter (P, C, Seen, Name, Name_At));

      procedure Read is new Parameters (Own, Other);
   begin
      Read (P, Opened, "isosurface", "an isosurface",
            "function threshold bounds lipschitz", Seen,
            Listed => "function threshold bounds lipschitz "
                      & Common_Parameters);
      if Code = null then
         Fail (P, Opened, "the isosurface needs 'function EXPRESSION' (an "
               & "expression in x, y and z)");
      elsif not Seen.Contains ("lipschitz") then
         Fail (P, Opened, "the isosurface needs 'lipschitz N': a bound on "
               & "how fast its function changes (|f(p) - f(q)| <= N |p - q|"
               & " within its bounds), which the ray marching relies on");
      end if;
      return Place (Objects.Isosurfaces.Create
                      (Code.all, Threshold, Bounding_Boxes.Make (Low, High),
                       Lipschitz),
                    C.Placement, C);
   end Isosurface;

   ------------
   -- Object --
   ------------

   function Object (P : in out Parser) return Objects.Object_Access is
      Name   : constant String := Current_Text (P);
      Result : Objects.Object_Access;
   begin
      Enter (P);
      if Name = "sphere" then
         Result := Sphere (P);
      elsif Name = "box" then
         Result := Box (P);
      elsif Name = "cylinder" then
         Result := Cylinder (P);
      elsif Name = "cone" then
         Result := Cone (P);
      elsif Name = "torus" then
         Result := Torus (P);
      elsif Name = "plane" then
         Result := Plane (P);
      elsif Name = "disk" then
         Result := Disk (P);
      elsif Name = "rectangle" then
         Result := Rectangle (P);
      elsif Name = "triangle" then
         Result := Triangle (P);
      elsif Name = "mesh" then
         Result := Mesh (P);
      elsif Name = "instance" then
         Result := Instance (P);
      elsif Name in "union" | "merge" | "intersection" | "difference"
        | "group"
      then
         Result := Container (P);
      elsif Name = "blob" then
         Result := Blob (P);
      elsif Name = "isosurface" then
         Result := Isosurface (P);
      else
         Fail_Here (P, "unknown object kind '" & Name & "'"
                    & Suggestion (Name, Object_Kinds));
      end if;
      Leave (P);
      return Result;
   end Object;

   procedure Define_Statement (P : in out Parser) is
      Name_At : constant Positive := New_Name (P);
   begin
      Expect_Kind (P, Object_Kinds, "an object after 'define "
                   & Text (P, Name_At) & "'");
      declare
         Obj : constant Objects.Object_Access := Object (P);
      begin
         Define (P, Name_At, (Kind => Object_Symbol, Object => Obj,
                              others => <>));
      end;
   end Define_Statement;

end M_Dart.Scene_Files.Parsing.Shapes;
