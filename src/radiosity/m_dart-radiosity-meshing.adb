with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Strings.Unbounded;
with M_Dart.Transformations;  use M_Dart.Transformations;
with M_Dart.Bounding_Boxes;   use M_Dart.Bounding_Boxes;
with M_Dart.Frames;
with M_Dart.Materials;
with M_Dart.BRDFs;
with M_Dart.Textures;
with M_Dart.Objects;           use M_Dart.Objects;
with M_Dart.Objects.Groups;
with M_Dart.Objects.Instances;
with M_Dart.Objects.Rectangles;
with M_Dart.Objects.Disks;
with M_Dart.Objects.Spheres;
with M_Dart.Objects.Boxes;
with M_Dart.Objects.Triangles;
with M_Dart.Objects.Meshes;
with M_Dart.Objects.Planes;

package body M_Dart.Radiosity.Meshing is

   package EF is new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   function Cells (Extent, Size : LARGE_FLOAT) return Positive is
     (Positive (LARGE_FLOAT'Max (1.0, LARGE_FLOAT'Ceiling (Extent / Size
                                                          - 1.0E-9))));
   --  The number of pieces of at most Size an extent is cut into.

   function Front_Of (M : Transformation; N : Vector3D) return Vector3D is
     (To_Vector (Normalize (Apply (M, To_Normal (Normalize (N))))));
   --  An object-space normal in world space, as instances move normals.

   procedure Mesh_World
     (W          : Scenes.World;
      Patch_Size : LARGE_FLOAT;
      Patches    : out Patch_Vectors.Vector;
      Warnings   : out Scenes.String_Vectors.Vector)
   is
      Surface   : Natural := 0;
      Scene_Box : Bounding_Box := Empty;
      Skipped   : Scenes.String_Vectors.Vector;
      Textured  : Boolean := False;

      type Look is record
         Rho         : RGB_Color;
         Front, Back : RGB_Color;
      end record;

      function Look_Of (Id : Material_Id) return Look is
         M : constant Materials.Material := Scenes.Material_Of (W, Id);
      begin
         if M.Color_Texture /= Textures.No_Texture then
            Textured := True;
         end if;
         return (BRDFs.Diffuse_Reflectance (BRDFs.For_Material (M)),
                 Materials.Emitted (M, True), Materials.Emitted (M, False));
      end Look_Of;

      function New_Surface return Positive is
      begin
         Surface := Surface + 1;
         return Surface;
      end New_Surface;

      procedure Add
        (Corners : Corner_Array; Sides : Positive; Normal : Vector3D;
         L : Look; Front : Boolean; Id : Positive; Sag : LARGE_FLOAT := 0.0)
      is
         P : constant Patch :=
           Make_Patch (Corners, Sides, Normal, L.Rho,
                       (if Front then L.Front else L.Back), Id, 0, Sag);
      begin
         if P.Area > 0.0 then
            Patches.Append (P);
         end if;
      end Add;

      procedure Grid
        (Corner : Point3D; E1, E2 : Vector3D; Normal : Vector3D;
         L : Look; Two_Sided : Boolean)
      is
         --  A parallelogram in world space, Normal its front.
         NU : constant Positive := Cells (Length (E1), Patch_Size);
         NV : constant Positive := Cells (Length (E2), Patch_Size);

         function At_Grid (I, J : Natural) return Point3D is
           (Corner + E1 * (LARGE_FLOAT (I) / LARGE_FLOAT (NU))
                   + E2 * (LARGE_FLOAT (J) / LARGE_FLOAT (NV)));
      begin
         for Side in reverse Boolean loop
            --  The front (True) first; the back only when two-sided.
            exit when not Side and then not Two_Sided;
            declare
               Id : constant Positive := New_Surface;
            begin
               for J in 0 .. NV - 1 loop
                  for I in 0 .. NU - 1 loop
                     Add ([At_Grid (I, J), At_Grid (I + 1, J),
                           At_Grid (I + 1, J + 1), At_Grid (I, J + 1)], 4,
                          (if Side then Normal else -Normal), L, Side, Id);
                  end loop;
               end loop;
            end;
         end loop;
      end Grid;

      procedure Triangle_Grid
        (P1, P2, P3 : Point3D; Normal : Vector3D; L : Look;
         Two_Sided : Boolean)
      is
         K : constant Positive :=
           Cells (LARGE_FLOAT'Max (Distance (P1, P2), LARGE_FLOAT'Max
                    (Distance (P2, P3), Distance (P3, P1))), Patch_Size);
         E1 : constant Vector3D := P2 - P1;
         E2 : constant Vector3D := P3 - P1;

         function At_Grid (I, J : Natural) return Point3D is
           (P1 + E1 * (LARGE_FLOAT (I) / LARGE_FLOAT (K))
               + E2 * (LARGE_FLOAT (J) / LARGE_FLOAT (K)));
      begin
         for Side in reverse Boolean loop
            --  The front (True) first; the back only when two-sided.
            exit when not Side and then not Two_Sided;
            declare
               Id : constant Positive := New_Surface;
               N  : constant Vector3D := (if Side then Normal else -Normal);
            begin
               for J in 0 .. K - 1 loop
                  for I in 0 .. K - 1 - J loop
                     Add ([At_Grid (I, J), At_Grid (I + 1, J),
                           At_Grid (I, J + 1), At_Grid (I, J + 1)], 3,
                          N, L, Side, Id);
                     if I + J < K - 1 then
                        Add ([At_Grid (I + 1, J), At_Grid (I + 1, J + 1),
                              At_Grid (I, J + 1), At_Grid (I, J + 1)], 3,
                             N, L, Side, Id);
                     end if;
                  end loop;
               end loop;
            end;
         end loop;
      end Triangle_Grid;

      procedure Quad_Or_Triangle
        (A, B, C, D : Point3D; Outward_Hint : Vector3D; L : Look;
         Front : Boolean; Id : Positive; Sag : LARGE_FLOAT)
      is
         --  A patch A B C D whose corners may coincide (at a pole or a
         --  disk's centre), its normal from its corners turned to the side
         --  of Outward_Hint.
         Pts   : Corner_Array;
         Count : Natural := 0;
         Given : constant Corner_Array := [A, B, C, D];
      begin
         for Q of Given loop
            if Count = 0 or else Distance (Q, Pts (Corner_Index (Count)))
                                 > 1.0E-12 * (1.0 + Distance_Org (Q))
            then
               if not (Count = 3 and then
                       Distance (Q, Pts (1)) <= 1.0E-12
                                                * (1.0 + Distance_Org (Q)))
               then
                  Count := Count + 1;
                  Pts (Corner_Index (Count)) := Q;
               end if;
            end if;
         end loop;
         if Count < 3 then
            return;
         end if;
         declare
            N : Vector3D := (Pts (2) - Pts (1)) ** (Pts (3) - Pts (1));
         begin
            if Count = 4 then
               N := N + (Pts (3) - Pts (1)) ** (Pts (4) - Pts (1));
            end if;
            if Length (N) = 0.0 then
               return;
            end if;
            if N * Outward_Hint < 0.0 then
               N := -N;
            end if;
            if Count = 3 then
               Pts (4) := Pts (3);
            end if;
            Add (Pts, Count, N, L, Front, Id, Sag);
         end;
      end Quad_Or_Triangle;

      procedure Sphere (M : Transformation; L : Look) is
         Radius : constant LARGE_FLOAT := LARGE_FLOAT'Max
           (Length (Apply (M, ConstructVector3D (1.0, 0.0, 0.0))),
            LARGE_FLOAT'Max
              (Length (Apply (M, ConstructVector3D (0.0, 1.0, 0.0))),
               Length (Apply (M, ConstructVector3D (0.0, 0.0, 1.0)))));
         NT : constant Positive :=
           Positive'Max (4, Cells (MyPI * Radius, Patch_Size));
         NP : constant Positive :=
           Positive'Max (8, Cells (MyPI2 * Radius, Patch_Size));
         Step : constant LARGE_FLOAT :=
           LARGE_FLOAT'Max (MyPI / LARGE_FLOAT (NT),
                            MyPI2 / LARGE_FLOAT (NP));
         Sag  : constant LARGE_FLOAT :=
           Radius * (1.0 - EF.Cos (Step / 1.4));
         Id   : constant Positive := New_Surface;
         Centre : constant Point3D := Apply (M, Origin);

         function At_Grid (I, J : Natural) return Point3D is
            Theta : constant LARGE_FLOAT :=
              MyPI * LARGE_FLOAT (I) / LARGE_FLOAT (NT);
            Phi   : constant LARGE_FLOAT :=
              MyPI2 * LARGE_FLOAT (J mod NP) / LARGE_FLOAT (NP);
         begin
            if I = 0 then
               return Apply (M, ConstructPoint3D (0.0, -1.0, 0.0));
            elsif I = NT then
               return Apply (M, ConstructPoint3D (0.0, 1.0, 0.0));
            end if;
            return Apply (M, ConstructPoint3D
                          (EF.Sin (Theta) * EF.Sin (Phi), -EF.Cos (Theta),
                           EF.Sin (Theta) * EF.Cos (Phi)));
         end At_Grid;
      begin
         for I in 0 .. NT - 1 loop
            for J in 0 .. NP - 1 loop
               declare
                  A : constant Point3D := At_Grid (I, J);
                  B : constant Point3D := At_Grid (I, J + 1);
                  C : constant Point3D := At_Grid (I + 1, J + 1);
                  D : constant Point3D := At_Grid (I + 1, J);
                  Mid : constant Vector3D :=
                    (To_Vector (A) + To_Vector (B) + To_Vector (C)
                     + To_Vector (D)) / 4.0 - To_Vector (Centre);
               begin
                  Quad_Or_Triangle (A, B, C, D, Mid, L, True, Id, Sag);
               end;
            end loop;
         end loop;
      end Sphere;

      procedure Disk (D : Objects.Disks.Disk'Class; M : Transformation;
                      L : Look)
      is
         F  : constant Frames.Frame :=
           Frames.From_Normal (To_Vector (D.Normal));
         Scale : constant LARGE_FLOAT := LARGE_FLOAT'Max
           (Length (Apply (M, F.S)), Length (Apply (M, F.T)));
         NR : constant Positive :=
           Cells ((D.Radius - D.Hole) * Scale, Patch_Size);
         NS : constant Positive :=
           Positive'Max (8, Cells (MyPI2 * D.Radius * Scale, Patch_Size));
         Normal : constant Vector3D := Front_Of (M, To_Vector (D.Normal));

         function At_Grid (I, J : Natural) return Point3D is
            R   : constant LARGE_FLOAT :=
              D.Hole + (D.Radius - D.Hole) * LARGE_FLOAT (I)
                                           / LARGE_FLOAT (NR);
            Phi : constant LARGE_FLOAT :=
              MyPI2 * LARGE_FLOAT (J mod NS) / LARGE_FLOAT (NS);
         begin
            return Apply (M, D.Center + F.S * (R * EF.Cos (Phi))
                                      + F.T * (R * EF.Sin (Phi)));
         end At_Grid;
      begin
         for Side in Boolean loop
            declare
               Id : constant Positive := New_Surface;
               N  : constant Vector3D := (if Side then Normal else -Normal);
            begin
               for I in 0 .. NR - 1 loop
                  for J in 0 .. NS - 1 loop
                     Quad_Or_Triangle
                       (At_Grid (I, J), At_Grid (I, J + 1),
                        At_Grid (I + 1, J + 1), At_Grid (I + 1, J), N, L,
                        Side, Id, 0.0);
                  end loop;
               end loop;
            end;
         end loop;
      end Disk;

      procedure Plane (P : Objects.Planes.Plane'Class; M : Transformation;
                       L : Look)
      is
         N0     : constant Vector3D := To_Vector (P.Plane_Normal);
         On     : constant Point3D :=
           Apply (M, To_Point (N0 * P.Plane_Distance));
         Normal : constant Vector3D := Front_Of (M, N0);
         F      : constant Frames.Frame := Frames.From_Normal (Normal);
         Box    : constant Bounding_Box :=
           (if Is_Empty (Scene_Box)
            then Make (On - ConstructVector3D (10.0, 10.0, 10.0),
                       On + ConstructVector3D (10.0, 10.0, 10.0))
            else Scene_Box);
         Centre : constant Point3D :=
           To_Point (0.5 * (To_Vector (Box.Min) + To_Vector (Box.Max)));
         Foot   : constant Point3D :=
           Centre - Normal * ((Centre - On) * Normal);
         Half   : constant LARGE_FLOAT :=
           LARGE_FLOAT'Max (0.5 * Distance (Box.Min, Box.Max), Patch_Size);
      begin
         Grid (Foot - F.S * Half - F.T * Half, F.S * (2.0 * Half),
               F.T * (2.0 * Half), Normal, L, Two_Sided => False);
      end Plane;

      procedure Skip (Name : String) is
      begin
         Skipped.Append (Ada.Strings.Unbounded.To_Unbounded_String (Name));
      end Skip;

      procedure Shape (Obj : Object_Access; M : Transformation;
                       Here : Material_Id)
      is
         L : constant Look := Look_Of (Here);
      begin
         if Obj.all in Objects.Rectangles.Rectangle'Class then
            declare
               R : Objects.Rectangles.Rectangle'Class renames
                 Objects.Rectangles.Rectangle'Class (Obj.all);
            begin
               Grid (Apply (M, R.Corner), Apply (M, R.Edge1),
                     Apply (M, R.Edge2), Front_Of (M, R.Edge1 ** R.Edge2),
                     L, Two_Sided => True);
            end;
         elsif Obj.all in Objects.Boxes.Box'Class then
            declare
               procedure Face (Corner : Point3D; E1, E2, Outward : Vector3D)
               is
               begin
                  Grid (Apply (M, Corner), Apply (M, E1), Apply (M, E2),
                        Front_Of (M, Outward), L, Two_Sided => False);
               end Face;
            begin
               Objects.Boxes.Box'Class (Obj.all).Faces (Face'Access);
            end;
         elsif Obj.all in Objects.Triangles.Triangle'Class then
            declare
               T  : Objects.Triangles.Triangle'Class renames
                 Objects.Triangles.Triangle'Class (Obj.all);
               P1 : constant Point3D := T.Vertex (1);
               P2 : constant Point3D := T.Vertex (2);
               P3 : constant Point3D := T.Vertex (3);
            begin
               Triangle_Grid (Apply (M, P1), Apply (M, P2), Apply (M, P3),
                              Front_Of (M, (P2 - P1) ** (P3 - P1)), L,
                              Two_Sided => True);
            end;
         elsif Obj.all in Objects.Meshes.Mesh'Class then
            declare
               Mesh       : Objects.Meshes.Mesh'Class renames
                 Objects.Meshes.Mesh'Class (Obj.all);
               Closed     : constant Boolean := Mesh.Is_Closed;
               P1, P2, P3 : Point3D;
               Own        : Material_Id;
            begin
               for K in 1 .. Mesh.Triangle_Count loop
                  Mesh.Get_Triangle (K, P1, P2, P3, Own);
                  Triangle_Grid
                    (Apply (M, P1), Apply (M, P2), Apply (M, P3),
                     Front_Of (M, (P2 - P1) ** (P3 - P1)),
                     (if Own = No_Material then L else Look_Of (Own)),
                     Two_Sided => not Closed);
               end loop;
            end;
         elsif Obj.all in Objects.Disks.Disk'Class then
            Disk (Objects.Disks.Disk'Class (Obj.all), M, L);
         elsif Obj.all in Objects.Spheres.Sphere'Class then
            Sphere (M, L);
         elsif Obj.all in Objects.Planes.Plane'Class then
            Plane (Objects.Planes.Plane'Class (Obj.all), M, L);
         else
            Skip (Obj.Kind_Name);
         end if;
      end Shape;

      procedure Walk
        (Obj : Object_Access; M : Transformation; Inherited : Material_Id;
         Bounds_Only : Boolean)
      is
         Here : constant Material_Id :=
           (if Obj.Material /= No_Material then Obj.Material else Inherited);
      begin
         if Obj.all in Objects.Instances.Instance'Class then
            declare
               I : Objects.Instances.Instance'Class renames
                 Objects.Instances.Instance'Class (Obj.all);
            begin
               Walk (I.Geometry, M * I.Placement, Here, Bounds_Only);
            end;
         elsif Obj.all in Objects.Groups.Group'Class then
            declare
               G : Objects.Groups.Group'Class renames
                 Objects.Groups.Group'Class (Obj.all);
            begin
               for I in 1 .. G.Length loop
                  Walk (G.Child (I), M, Here, Bounds_Only);
               end loop;
            end;
         elsif Bounds_Only then
            declare
               Box : constant Bounding_Box := Obj.Bounds;
            begin
               if Is_Finite (Box) and then not Is_Empty (Box) then
                  Scene_Box := Union (Scene_Box, Transform (M, Box));
               end if;
            end;
         else
            Shape (Obj, M, Here);
         end if;
      end Walk;

   begin
      Patches.Clear;
      Warnings.Clear;
      Walk (Object_Access (W.Root), Identity, No_Material, True);
      Walk (Object_Access (W.Root), Identity, No_Material, False);
      declare
         use Ada.Strings.Unbounded;
         Done : Scenes.String_Vectors.Vector;
      begin
         for I in 1 .. Natural (Skipped.Length) loop
            declare
               Name  : constant Unbounded_String := Skipped.Element (I);
               Count : Natural := 0;
            begin
               if not Done.Contains (Name) then
                  Done.Append (Name);
                  for J in 1 .. Natural (Skipped.Length) loop
                     if Skipped.Element (J) = Name then
                        Count := Count + 1;
                     end if;
                  end loop;
                  Warnings.Append
                    (To_Unbounded_String
                       ("radiosity:" & Count'Image & " " & To_String (Name)
                        & " object" & (if Count > 1 then "s are" else " is")
                        & " not meshed: drawn, but without radiosity, and "
                        & "transparent to the exchange of light"));
               end if;
            end;
         end loop;
      end;
      if Textured then
         Warnings.Append
           (Ada.Strings.Unbounded.To_Unbounded_String
              ("radiosity: textured colors take part in the exchange of "
               & "light by the material's plain color (final_gather true "
               & "shows the texture)"));
      end if;
   end Mesh_World;

end M_Dart.Radiosity.Meshing;
