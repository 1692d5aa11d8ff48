with Ada.Containers.Hashed_Maps;
with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Unchecked_Deallocation;
with Interfaces;

package body M_Dart.Radiosity is

   package EF is new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   package BVH renames Acceleration.Flat_BVH;

   function Triangle_Area (A, B, C : Point3D) return LARGE_FLOAT is
     (0.5 * Length ((B - A) ** (C - A)));

   ----------------
   -- Make_Patch --
   ----------------

   function Make_Patch
     (Corners     : Corner_Array;
      Sides       : Positive;
      Normal      : Vector3D;
      Reflectance : RGB_Color;
      Emission    : RGB_Color;
      Surface     : Positive;
      Depth       : Natural := 0;
      Sag         : LARGE_FLOAT := 0.0) return Patch
   is
      Result : Patch;
      Sum    : Vector3D := Zero_Vector;
      Last   : constant Corner_Index := Corner_Index (Sides);
      Size   : LARGE_FLOAT := 0.0;
   begin
      Result.Corners := Corners;
      if Sides = 3 then
         Result.Corners (4) := Corners (3);
      end if;
      Result.Sides := Sides;
      Result.Normal := Normalize (Normal);
      for K in 1 .. Last loop
         Sum := Sum + To_Vector (Corners (K));
         Size := LARGE_FLOAT'Max
           (Size, Distance (Corners (K),
                            Corners (if K = Last then 1 else K + 1)));
      end loop;
      Result.Centre := To_Point (Sum / LARGE_FLOAT (Sides));
      Result.Area := Triangle_Area (Corners (1), Corners (2), Corners (3));
      if Sides = 4 then
         Result.Area := Result.Area
           + Triangle_Area (Corners (1), Corners (3), Corners (4));
      end if;
      Result.Size := Size;
      Result.Reflectance := Reflectance;
      Result.Emission := Emission;
      Result.Surface := Surface;
      Result.Depth := Depth;
      Result.Sag := Sag;
      return Result;
   end Make_Patch;

   --------------
   -- Point_On --
   --------------

   function Point_On (P : Patch; U, V : LARGE_FLOAT) return Point3D is
      C : Corner_Array renames P.Corners;
   begin
      if P.Sides = 4 then
         return To_Point
           ((1.0 - U) * (1.0 - V) * To_Vector (C (1))
            + U * (1.0 - V) * To_Vector (C (2))
            + U * V * To_Vector (C (3))
            + (1.0 - U) * V * To_Vector (C (4)));
      else
         declare
            S  : constant LARGE_FLOAT := EF.Sqrt (U);
            B1 : constant LARGE_FLOAT := S * (1.0 - V);
            B2 : constant LARGE_FLOAT := S * V;
         begin
            return To_Point
              ((1.0 - B1 - B2) * To_Vector (C (1)) + B1 * To_Vector (C (2))
               + B2 * To_Vector (C (3)));
         end;
      end if;
   end Point_On;

   -----------
   -- Split --
   -----------

   procedure Split (P : Patch; Children : out Four_Patches) is
      C : Corner_Array renames P.Corners;

      function Mid (A, B : Corner_Index) return Point3D is
        (To_Point (0.5 * (To_Vector (C (A)) + To_Vector (C (B)))));

      function Child (Corners : Corner_Array; Sides : Positive) return Patch
      is (Make_Patch (Corners, Sides, P.Normal, P.Reflectance, P.Emission,
                      P.Surface, P.Depth + 1, P.Sag / 4.0));
   begin
      if P.Sides = 4 then
         declare
            M12 : constant Point3D := Mid (1, 2);
            M23 : constant Point3D := Mid (2, 3);
            M34 : constant Point3D := Mid (3, 4);
            M41 : constant Point3D := Mid (4, 1);
            Ctr : constant Point3D := To_Point
              (0.5 * (To_Vector (M12) + To_Vector (M34)));
         begin
            Children :=
              [Child ([C (1), M12, Ctr, M41], 4),
               Child ([M12, C (2), M23, Ctr], 4),
               Child ([Ctr, M23, C (3), M34], 4),
               Child ([M41, Ctr, M34, C (4)], 4)];
         end;
      else
         declare
            M12 : constant Point3D := Mid (1, 2);
            M23 : constant Point3D := Mid (2, 3);
            M31 : constant Point3D := Mid (3, 1);
         begin
            Children :=
              [Child ([C (1), M12, M31, M31], 3),
               Child ([M12, C (2), M23, M23], 3),
               Child ([M31, M23, C (3), C (3)], 3),
               Child ([M12, M23, M31, M31], 3)];
         end;
      end if;
   end Split;

   -----------------
   -- Set_Patches --
   -----------------

   procedure Free is new Ada.Unchecked_Deallocation
     (Patch_Array, Patch_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Color_Array, Color_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Corner_Color_Array, Corner_Color_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (Triangle_Array, Triangle_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (BVH.Build_Item_Array, Item_Array_Access);
   procedure Free is new Ada.Unchecked_Deallocation
     (BVH.Node_Array, Node_Array_Access);

   procedure Set_Patches (S : in out Solution; Patches : Patch_Vectors.Vector)
   is
      N : constant Natural := Natural (Patches.Length);
   begin
      Free (S.Patches);
      Free (S.Radiance);
      Free (S.Corners);
      S.Patches := new Patch_Array (1 .. N);
      for I in 1 .. N loop
         S.Patches (I) := Patches.Element (I);
      end loop;
      S.Radiance := new Color_Array'(1 .. N => Black);
      S.Corners := new Corner_Color_Array'(1 .. N => [others => Black]);
      S.Ambient := Black;
      Build_Index (S);
   end Set_Patches;

   -----------------
   -- Build_Index --
   -----------------

   procedure Build_Index (S : in out Solution) is
      N     : constant Natural := Patch_Count (S);
      Count : Natural := 0;
      Extent : LARGE_FLOAT := 0.0;
      Sag    : LARGE_FLOAT := 0.0;
   begin
      Free (S.Triangles);
      Free (S.Items);
      Free (S.Nodes);
      for I in 1 .. N loop
         Count := Count + (if S.Patches (I).Sides = 4 then 2 else 1);
      end loop;
      S.Triangles := new Triangle_Array (0 .. Count - 1);
      S.Items := new BVH.Build_Item_Array (0 .. Count - 1);
      Count := 0;
      for I in 1 .. N loop
         declare
            P : Patch renames S.Patches (I);

            procedure Add (A, B, C : Corner_Index) is
               type Three is array (1 .. 3) of Corner_Index;
               Ks  : constant Three := [A, B, C];
               Box : BVH.Box3 := BVH.Empty_Box3;
            begin
               for K of Ks loop
                  declare
                     Q : constant Point3D := P.Corners (K);
                     Margin : constant LARGE_FLOAT :=
                       1.0E-6 * (1.0 + abs GetX (Q) + abs GetY (Q)
                                 + abs GetZ (Q));
                  begin
                     Box := BVH.Union
                       (Box, BVH.Coordinates'(SMALL_FLOAT (GetX (Q) - Margin),
                              SMALL_FLOAT (GetY (Q) - Margin),
                              SMALL_FLOAT (GetZ (Q) - Margin)));
                     Box := BVH.Union
                       (Box, BVH.Coordinates'(SMALL_FLOAT (GetX (Q) + Margin),
                              SMALL_FLOAT (GetY (Q) + Margin),
                              SMALL_FLOAT (GetZ (Q) + Margin)));
                     Extent := LARGE_FLOAT'Max
                       (Extent, LARGE_FLOAT'Max
                          (abs GetX (Q), LARGE_FLOAT'Max
                             (abs GetY (Q), abs GetZ (Q))));
                  end;
               end loop;
               S.Triangles (Count) := (I, A, B, C);
               S.Items (Count) := (Box, Integer_32 (Count));
               Count := Count + 1;
            end Add;
         begin
            Add (1, 2, 3);
            if P.Sides = 4 then
               Add (1, 3, 4);
            end if;
            Sag := LARGE_FLOAT'Max (Sag, P.Sag);
         end;
      end loop;
      S.Nodes := new BVH.Node_Array (0 .. BVH.Node_Capacity (Count) - 1);
      BVH.Build (S.Items.all, S.Nodes.all, S.Node_Count);
      S.Lookup_Height := 1.5 * Sag + 1.0E-5 * (1.0 + Extent);
   end Build_Index;

   -----------
   -- Trace --
   -----------

   procedure Hit_Triangle
     (S      : Solution;
      Index  : Natural;
      R      : Ray;
      T_Min  : LARGE_FLOAT;
      T_Far  : LARGE_FLOAT;
      Hit    : out Boolean;
      T      : out LARGE_FLOAT;
      B1, B2 : out LARGE_FLOAT) with Inline;
   --  Möller–Trumbore on triangle Index, facing R, in (T_Min, T_Far).

   procedure Hit_Triangle
     (S      : Solution;
      Index  : Natural;
      R      : Ray;
      T_Min  : LARGE_FLOAT;
      T_Far  : LARGE_FLOAT;
      Hit    : out Boolean;
      T      : out LARGE_FLOAT;
      B1, B2 : out LARGE_FLOAT)
   is
      Tri : Patch_Triangle renames S.Triangles (Index);
      P   : Patch renames S.Patches (Tri.Patch);
      Margin : constant := 1.0E-9;
   begin
      Hit := False;
      T := 0.0;
      B1 := 0.0;
      B2 := 0.0;
      if P.Normal * R.Direction >= 0.0 then
         return;
      end if;
      declare
         P0  : constant Point3D := P.Corners (Tri.A);
         E1  : constant Vector3D := P.Corners (Tri.B) - P0;
         E2  : constant Vector3D := P.Corners (Tri.C) - P0;
         PV  : constant Vector3D := R.Direction ** E2;
         Det : constant LARGE_FLOAT := E1 * PV;
      begin
         if Det = 0.0 then
            return;
         end if;
         declare
            Inv : constant LARGE_FLOAT := 1.0 / Det;
            TV  : constant Vector3D := R.Origin - P0;
            U   : constant LARGE_FLOAT := (TV * PV) * Inv;
         begin
            if U < -Margin or else U > 1.0 + Margin then
               return;
            end if;
            declare
               QV : constant Vector3D := TV ** E1;
               V  : constant LARGE_FLOAT := (R.Direction * QV) * Inv;
               TT : constant LARGE_FLOAT := (E2 * QV) * Inv;
            begin
               if V < -Margin or else U + V > 1.0 + Margin
                 or else TT <= T_Min or else TT >= T_Far
               then
                  return;
               end if;
               Hit := True;
               T := TT;
               B1 := U;
               B2 := V;
            end;
         end;
      end;
   end Hit_Triangle;

   procedure Trace
     (S          : Solution;
      R          : Ray;
      T_Min      : LARGE_FLOAT;
      T_Max      : LARGE_FLOAT;
      Found      : out Boolean;
      Patch      : out Positive;
      T          : out LARGE_FLOAT;
      Triangle   : out Natural;
      B1, B2     : out LARGE_FLOAT)
   is
      Best : Natural := 0;
      Got  : Boolean := False;
      BT   : LARGE_FLOAT := T_Max;
      BB1, BB2 : LARGE_FLOAT := 0.0;

      procedure Visit
        (First, Count : Natural; T_Far : in out LARGE_FLOAT;
         Stop : out Boolean)
      is
         H      : Boolean;
         TT, U, V : LARGE_FLOAT;
      begin
         Stop := False;
         for K in First .. First + Count - 1 loop
            declare
               Index : constant Natural := Natural (S.Items (K).Index);
            begin
               Hit_Triangle (S, Index, R, T_Min, T_Far, H, TT, U, V);
               if H then
                  T_Far := TT;
                  BT := TT;
                  Best := Index;
                  Got := True;
                  BB1 := U;
                  BB2 := V;
               end if;
            end;
         end loop;
      end Visit;

      procedure Walk is new BVH.Traverse (Visit);
   begin
      if S.Node_Count > 0 then
         Walk (S.Nodes (0 .. S.Node_Count - 1), R, T_Min, T_Max);
      end if;
      Found := Got;
      T := BT;
      Triangle := Best;
      Patch := (if Got then S.Triangles (Best).Patch else 1);
      B1 := BB1;
      B2 := BB2;
   end Trace;

   --------------
   -- Occluded --
   --------------

   function Occluded
     (S : Solution; R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean
   is
      Got : Boolean := False;

      procedure Visit
        (First, Count : Natural; T_Far : in out LARGE_FLOAT;
         Stop : out Boolean)
      is
         H        : Boolean;
         TT, U, V : LARGE_FLOAT;
      begin
         Stop := False;
         for K in First .. First + Count - 1 loop
            Hit_Triangle (S, Natural (S.Items (K).Index), R, T_Min, T_Far,
                          H, TT, U, V);
            if H then
               Got := True;
               Stop := True;
               return;
            end if;
         end loop;
      end Visit;

      procedure Walk is new BVH.Traverse (Visit);
   begin
      if S.Node_Count > 0 then
         Walk (S.Nodes (0 .. S.Node_Count - 1), R, T_Min, T_Max);
      end if;
      return Got;
   end Occluded;

   ---------------------
   -- Average_Corners --
   ---------------------

   type Corner_Key is record
      Surface : Positive;
      X, Y, Z : Interfaces.Integer_64;
   end record;

   function Hash (K : Corner_Key) return Ada.Containers.Hash_Type is
      use Interfaces;
      H : Unsigned_64 := Unsigned_64 (K.Surface);
   begin
      H := Random.Mix (H xor Unsigned_64'Mod (K.X));
      H := Random.Mix (H xor Unsigned_64'Mod (K.Y));
      H := Random.Mix (H xor Unsigned_64'Mod (K.Z));
      return Ada.Containers.Hash_Type'Mod (H);
   end Hash;

   type Corner_Sum is record
      Sum    : RGB_Color := Black;
      Weight : LARGE_FLOAT := 0.0;
   end record;

   package Corner_Maps is new Ada.Containers.Hashed_Maps
     (Corner_Key, Corner_Sum, Hash, "=");

   procedure Average_Corners (S : in out Solution) is
      Sums : Corner_Maps.Map;
      Step : LARGE_FLOAT := LARGE_FLOAT'Last;

      function Cell (V : LARGE_FLOAT) return Interfaces.Integer_64 is
        (Interfaces.Integer_64
           (LARGE_FLOAT'Rounding
              (LARGE_FLOAT'Max (-2.0 ** 62,
                                LARGE_FLOAT'Min (2.0 ** 62, V / Step)))));
      --  V's cell; clamped, so that coordinates far beyond 2^62 steps (a
      --  huge scene, a corrupt radiosity file) share the outermost cells
      --  instead of overflowing.

      function Key (I : Positive; K : Corner_Index) return Corner_Key is
         Q : constant Point3D := S.Patches (I).Corners (K);
      begin
         return (S.Patches (I).Surface,
                 Cell (GetX (Q)), Cell (GetY (Q)), Cell (GetZ (Q)));
      end Key;
   begin
      for I in 1 .. Patch_Count (S) loop
         Step := LARGE_FLOAT'Min (Step, S.Patches (I).Size);
      end loop;
      Step := LARGE_FLOAT'Max (Step * 1.0E-4, 1.0E-9);
      for I in 1 .. Patch_Count (S) loop
         declare
            P : Patch renames S.Patches (I);
         begin
            for K in 1 .. Corner_Index (P.Sides) loop
               declare
                  KK : constant Corner_Key := Key (I, K);
                  Old : constant Corner_Sum :=
                    (if Sums.Contains (KK) then Sums.Element (KK)
                     else (Black, 0.0));
               begin
                  Sums.Include
                    (KK, (Old.Sum + S.Radiance (I) * P.Area,
                          Old.Weight + P.Area));
               end;
            end loop;
         end;
      end loop;
      for I in 1 .. Patch_Count (S) loop
         declare
            P : Patch renames S.Patches (I);
         begin
            for K in Corner_Index loop
               if K <= Corner_Index (P.Sides) then
                  declare
                     Sum : constant Corner_Sum := Sums.Element (Key (I, K));
                  begin
                     S.Corners (I) (K) :=
                       (if Sum.Weight > 0.0 then Sum.Sum / Sum.Weight
                        else S.Radiance (I));
                  end;
               else
                  S.Corners (I) (K) := S.Corners (I) (3);
               end if;
            end loop;
         end;
      end loop;
   end Average_Corners;

   ------------
   -- Lookup --
   ------------

   procedure Lookup
     (S      : Solution;
      P      : Point3D;
      N      : Vector3D;
      Found  : out Boolean;
      Patch  : out Positive;
      Value  : out RGB_Color)
   is
      H : constant LARGE_FLOAT := S.Lookup_Height;
      T, B1, B2 : LARGE_FLOAT;
      Tri : Natural;
   begin
      Trace (S, Make_Ray (P + N * H, -N), 0.0, 3.0 * H, Found, Patch, T,
             Tri, B1, B2);
      if not Found then
         Value := Black;
         return;
      end if;
      declare
         PT : Patch_Triangle renames S.Triangles (Tri);
         C  : Corner_Colors renames S.Corners (Patch);
      begin
         Value := C (PT.A) * (1.0 - B1 - B2) + C (PT.B) * B1 + C (PT.C) * B2
           + S.Patches (Patch).Reflectance * S.Ambient;
      end;
   end Lookup;

   function Total_Area (S : Solution) return LARGE_FLOAT is
      Sum : LARGE_FLOAT := 0.0;
   begin
      for I in 1 .. Patch_Count (S) loop
         Sum := Sum + S.Patches (I).Area;
      end loop;
      return Sum;
   end Total_Area;

end M_Dart.Radiosity;
