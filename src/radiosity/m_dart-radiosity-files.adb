with Ada.Exceptions;
with Ada.Streams;
with Ada.Strings.Unbounded;
with Ada.Unchecked_Conversion;
with Ada.Unchecked_Deallocation;
with Interfaces;
with M_Dart.Images;
with M_Dart.Lights;
with M_Dart.Radiosity.Meshing;

package body M_Dart.Radiosity.Files is

   use Interfaces;
   use Ada.Streams;

   Magic : constant String := "M-DART radiosity 1" & ASCII.LF;

   function Bits is new Ada.Unchecked_Conversion (LARGE_FLOAT, Unsigned_64);
   function Value is new Ada.Unchecked_Conversion (Unsigned_64, LARGE_FLOAT);

   ----------------
   -- Scene_Hash --
   ----------------

   function Scene_Hash
     (W : Scenes.World; Patches : Patch_Vectors.Vector)
      return Random.Unsigned_64
   is
      H : Unsigned_64 := 16#9E37_79B9_7F4A_7C15#;

      procedure Add (X : Unsigned_64) is
      begin
         H := Random.Mix (H xor X) + 16#632B_E59B_D9B4_E019#;
      end Add;

      procedure Add (X : LARGE_FLOAT) is
      begin
         Add (Bits (X + 0.0));
      end Add;

      procedure Add (C : RGB_Color) is
      begin
         Add (C.R);
         Add (C.G);
         Add (C.B);
      end Add;

      procedure Add (P : Point3D) is
      begin
         Add (GetX (P));
         Add (GetY (P));
         Add (GetZ (P));
      end Add;

      procedure Add (V : Vector3D) is
      begin
         Add (To_Point (V));
      end Add;

      procedure Add (S : String) is
      begin
         Add (Unsigned_64 (S'Length));
         for C of S loop
            Add (Unsigned_64 (Character'Pos (C)));
         end loop;
      end Add;

      Set : Scenes.Settings_Record renames W.Settings;
   begin
      Add (Unsigned_64 (Patches.Length));
      for I in 1 .. Natural (Patches.Length) loop
         declare
            P : constant Patch := Patches.Element (I);
         begin
            for K in Corner_Index loop
               Add (P.Corners (K));
            end loop;
            Add (Unsigned_64 (P.Sides));
            Add (P.Normal);
            Add (P.Reflectance);
            Add (P.Emission);
         end;
      end loop;
      Add (Unsigned_64 (W.Lights.Length));
      for I in 1 .. Natural (W.Lights.Length) loop
         declare
            L : constant Lights.Light := W.Lights.Element (I);
         begin
            Add (Unsigned_64 (Lights.Light_Kind'Pos (L.Kind)));
            Add (L.Position);
            Add (L.Direction);
            Add (L.Color);
            Add (L.Intensity);
            Add (Unsigned_64 (Lights.Falloff_Kind'Pos (L.Falloff)));
            Add (L.Target);
            Add (L.Angle);
            Add (L.Falloff_Angle);
            Add (L.Reach);
         end;
      end loop;
      Add (Unsigned_64 (Boolean'Pos (W.Environment.Present)));
      Add (W.Environment.Color);
      Add (Ada.Strings.Unbounded.To_String (W.Environment.Image));
      Add (W.Environment.Intensity);
      Add (W.Environment.Rotate_Y);
      Add (Set.Background);
      Add (Set.Patch_Size);
      Add (Unsigned_64 (Set.Iterations));
      Add (Set.Tolerance);
      Add (Unsigned_64 (Scenes.Form_Factor_Method'Pos (Set.Form_Factor)));
      Add (Unsigned_64 (Scenes.Radiosity_Solver'Pos (Set.Solver)));
      Add (Unsigned_64 (Set.Subdivide));
      --  The bytes of the meshes and pictures the scene read (a texture's
      --  or environment image's texels do not all show in the patches).
      Add (Scenes.Input_Digest (W, Data_Only => True));
      return H;
   end Scene_Hash;

   ----------
   -- Save --
   ----------

   Per_Patch : constant := 29;
   --  64-bit values per patch.
   Header_Values : constant := 9;
   --  hash, count, ambient (3), initial patches, iterations, residual,
   --  solve seconds.

   type Byte_Array_Access is access Images.Byte_Array;
   procedure Free is new Ada.Unchecked_Deallocation
     (Images.Byte_Array, Byte_Array_Access);

   procedure Save (S : Solution; Path : String) is
      N    : constant Natural := Patch_Count (S);
      Size : constant Stream_Element_Offset :=
        Stream_Element_Offset (Magic'Length
                               + 8 * (Header_Values + Per_Patch * N));
      Data : Byte_Array_Access := new Images.Byte_Array (1 .. Size);
      At_Byte : Stream_Element_Offset := 1;

      procedure Put (X : Unsigned_64) is
         V : Unsigned_64 := X;
      begin
         for K in 0 .. 7 loop
            Data (At_Byte + Stream_Element_Offset (K)) :=
              Stream_Element (V and 16#FF#);
            V := Shift_Right (V, 8);
         end loop;
         At_Byte := At_Byte + 8;
      end Put;

      procedure Put (X : LARGE_FLOAT) is
      begin
         Put (Bits (X));
      end Put;

      procedure Put (C : RGB_Color) is
      begin
         Put (C.R);
         Put (C.G);
         Put (C.B);
      end Put;

      procedure Put (P : Point3D) is
      begin
         Put (GetX (P));
         Put (GetY (P));
         Put (GetZ (P));
      end Put;
   begin
      for C of Magic loop
         Data (At_Byte) := Stream_Element (Character'Pos (C));
         At_Byte := At_Byte + 1;
      end loop;
      Put (S.Hash);
      Put (Unsigned_64 (N));
      Put (S.Ambient);
      Put (Unsigned_64 (S.Initial_Patches));
      Put (Unsigned_64 (S.Iterations));
      Put (S.Residual);
      Put (LARGE_FLOAT (S.Solve_Seconds));
      for I in 1 .. N loop
         declare
            P : Patch renames S.Patches (I);
         begin
            for K in Corner_Index loop
               Put (P.Corners (K));
            end loop;
            Put (Unsigned_64 (P.Sides));
            Put (To_Point (P.Normal));
            Put (P.Reflectance);
            Put (P.Emission);
            Put (Unsigned_64 (P.Surface));
            Put (Unsigned_64 (P.Depth));
            Put (P.Sag);
            Put (P.Area);
            Put (S.Radiance (I));
         end;
      end loop;
      pragma Assert (At_Byte = Size + 1);
      Images.Write_File_Atomically (Path, Data.all);
      Free (Data);
   exception
      when others =>
         Free (Data);
         raise;
   end Save;

   ----------
   -- Load --
   ----------

   function Load (W : Scenes.World; Path : String) return Solution_Access is
      Data : Byte_Array_Access;
      At_Byte : Stream_Element_Offset;

      procedure Refuse (Why : String) with No_Return;
      procedure Refuse (Why : String) is
      begin
         Free (Data);
         raise Format_Error with Path & ": " & Why;
      end Refuse;

      function Get return Unsigned_64 is
         V : Unsigned_64 := 0;
      begin
         if At_Byte + 7 > Data'Last then
            Refuse ("not a radiosity file: it ends too soon");
         end if;
         for K in reverse 0 .. 7 loop
            V := Shift_Left (V, 8)
              or Unsigned_64 (Data (At_Byte + Stream_Element_Offset (K)));
         end loop;
         At_Byte := At_Byte + 8;
         return V;
      end Get;

      function Get return LARGE_FLOAT is (Value (Get));

      function Get_Finite return LARGE_FLOAT is
         X : constant LARGE_FLOAT := Get;
      begin
         if not (X >= -LARGE_FLOAT'Last and then X <= LARGE_FLOAT'Last) then
            Refuse ("not a radiosity file: a value is not finite");
         end if;
         return X;
      end Get_Finite;

      function Get_Color return RGB_Color is
         R : constant LARGE_FLOAT := Get_Finite;
         G : constant LARGE_FLOAT := Get_Finite;
         B : constant LARGE_FLOAT := Get_Finite;
      begin
         return (R, G, B);
      end Get_Color;

      function Get_Coordinate return LARGE_FLOAT is
         X : constant LARGE_FLOAT := Get_Finite;
      begin
         if abs X > 1.0E30 then
            Refuse ("not a radiosity file: a corner or normal coordinate is"
                    & " out of range");
         end if;
         return X;
      end Get_Coordinate;
      --  Within 1e30, so that the patches' edges, cross products and
      --  lengths stay finite.

      function Get_Point return Point3D is
         X : constant LARGE_FLOAT := Get_Coordinate;
         Y : constant LARGE_FLOAT := Get_Coordinate;
         Z : constant LARGE_FLOAT := Get_Coordinate;
      begin
         return ConstructPoint3D (X, Y, Z);
      end Get_Point;

      function Get_Small (Low, High : Unsigned_64) return Natural is
         V : constant Unsigned_64 := Get;
      begin
         if V < Low or else V > High then
            Refuse ("not a radiosity file: a count is out of range");
         end if;
         return Natural (V);
      end Get_Small;

      Initial  : Patch_Vectors.Vector;
      Warnings : Scenes.String_Vectors.Vector;
   begin
      begin
         Data := new Images.Byte_Array'(Images.Read_File (Path));
      exception
         when E : Images.Format_Error =>
            raise Format_Error with Ada.Exceptions.Exception_Message (E);
      end;
      if Data'Length < Magic'Length then
         Refuse ("not a radiosity file");
      end if;
      for K in Magic'Range loop
         if Data (Data'First + Stream_Element_Offset (K - Magic'First))
           /= Stream_Element (Character'Pos (Magic (K)))
         then
            Refuse ("not a radiosity file (it does not start with '"
                    & Magic (Magic'First .. Magic'Last - 1) & "')");
         end if;
      end loop;
      At_Byte := Data'First + Magic'Length;
      Meshing.Mesh_World (W, W.Settings.Patch_Size, Initial, Warnings);
      declare
         Hash : constant Unsigned_64 := Get;
      begin
         if Hash /= Scene_Hash (W, Initial) then
            Refuse ("the radiosity solution belongs to a different scene "
                    & "(its geometry, materials, lights or radiosity "
                    & "settings differ): solve it again, without "
                    & "--load-radiosity");
         end if;
         declare
            N : constant Natural := Get_Small (0, 100_000_000);
            S : constant Solution_Access := new Solution;
            Patches : Patch_Vectors.Vector;
            L : Color_Array_Access;
            Ambient : RGB_Color;
         begin
            if Data'Last - At_Byte + 1
              /= Stream_Element_Offset (8 * (Header_Values - 2
                                             + Per_Patch * N))
            then
               Refuse ("not a radiosity file: its size does not match its "
                       & "patch count");
            end if;
            S.Hash := Hash;
            Ambient := Get_Color;
            S.Initial_Patches := Get_Small (0, 100_000_000);
            S.Iterations := Get_Small (0, Unsigned_64 (Natural'Last));
            S.Residual := Get_Finite;
            declare
               Seconds : constant LARGE_FLOAT := Get_Finite;
            begin
               if not (Seconds in 0.0 .. 1.0E9) then
                  Refuse ("not a radiosity file: the solve's time is out of"
                          & " range");
               end if;
               S.Solve_Seconds := Duration (Seconds);
            end;
            L := new Color_Array (1 .. N);
            for I in 1 .. N loop
               declare
                  C : Corner_Array;
                  Sides : Natural;
                  Normal : Vector3D;
                  Rho, Emit : RGB_Color;
                  Surface, Depth : Natural;
                  Sag, Area : LARGE_FLOAT;
               begin
                  for K in Corner_Index loop
                     C (K) := Get_Point;
                  end loop;
                  Sides := Get_Small (3, 4);
                  Normal := To_Vector (Get_Point);
                  Rho := Get_Color;
                  Emit := Get_Color;
                  Surface := Get_Small (1, Unsigned_64 (Natural'Last));
                  Depth := Get_Small (0, 64);
                  Sag := Get_Finite;
                  Area := Get_Finite;
                  L (I) := Get_Color;
                  if not (Length (Normal) > 0.0) or else Area < 0.0 then
                     Refuse ("not a radiosity file: a patch has no normal"
                             & " or a negative area");
                  end if;
                  declare
                     P : Patch := Make_Patch
                       (C, Sides, Normal, Rho, Emit, Surface, Depth, Sag);
                  begin
                     P.Area := Area;
                     --  The visible area the solve found.
                     P.Normal := Normal;
                     Patches.Append (P);
                  end;
               end;
            end loop;
            Set_Patches (S.all, Patches);
            S.Ambient := Ambient;
            S.Radiance.all := L.all;
            Average_Corners (S.all);
            Free (Data);
            declare
               procedure Free_Colors is new Ada.Unchecked_Deallocation
                 (Color_Array, Color_Array_Access);
            begin
               Free_Colors (L);
            end;
            return S;
         end;
      end;
   end Load;

end M_Dart.Radiosity.Files;
