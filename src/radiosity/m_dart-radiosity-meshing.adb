with Ada.Containers.Vectors;
with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Unchecked_Deallocation;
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
with M_Dart.Objects.Cylinders;
with M_Dart.Objects.Cones;
with M_Dart.Objects.Tori;
with M_Dart.Objects.Blobs;
with M_Dart.Objects.Isosurfaces;
with M_Dart.Objects.CSG;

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

      package Id_Vectors is new Ada.Containers.Vectors
        (Positive, Material_Id);
      Surface_Texture : Id_Vectors.Vector;
      --  For each surface cut so far, its material when its color is
      --  textured (Average_Textures), else No_Material.

      type Look is record
         Rho         : RGB_Color;
         Front, Back : RGB_Color;
         Id          : Material_Id;
         Textured    : Boolean;
      end record;

      function Look_Of (Id : Material_Id) return Look is
         M : constant Materials.Material := Scenes.Material_Of (W, Id);
      begin
         return (BRDFs.Diffuse_Reflectance (BRDFs.For_Material (M)),
                 Materials.Emitted (M, True), Materials.Emitted (M, False),
                 Id, M.Color_Texture /= Textures.No_Texture);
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
            if L.Textured then
               while Natural (Surface_Texture.Length) < Id loop
                  Surface_Texture.Append (No_Material);
               end loop;
               Surface_Texture.Replace_Element (Id, L.Id);
            end if;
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

      function Scale_Of (M : Transformation) return LARGE_FLOAT is
        (LARGE_FLOAT'Max
           (Length (Apply (M, ConstructVector3D (1.0, 0.0, 0.0))),
            LARGE_FLOAT'Max
              (Length (Apply (M, ConstructVector3D (0.0, 1.0, 0.0))),
               Length (Apply (M, ConstructVector3D (0.0, 0.0, 1.0))))));
      --  The most M stretches a length.

      procedure Frustum
        (U : Transformation; Ratio : LARGE_FLOAT; Open : Boolean; L : Look)
      is
         --  The unit cone of radius 1 at y = 0 and Ratio at y = 1 (1: the
         --  unit cylinder) placed in world space by U: NS sectors round
         --  the axis (at least 8), NV rings along the side, caps of rings
         --  × sectors.  Open: the side on both sides, no caps.
         Unit_R : constant LARGE_FLOAT := LARGE_FLOAT'Max
           (Length (Apply (U, ConstructVector3D (1.0, 0.0, 0.0))),
            Length (Apply (U, ConstructVector3D (0.0, 0.0, 1.0))));
         Rad    : constant LARGE_FLOAT := Unit_R * LARGE_FLOAT'Max (1.0, Ratio);
         Slant  : constant LARGE_FLOAT := LARGE_FLOAT'Max
           (Length (Apply (U, ConstructVector3D (Ratio - 1.0, 1.0, 0.0))),
            Length (Apply (U, ConstructVector3D (0.0, 1.0, Ratio - 1.0))));
         NS     : constant Positive :=
           Positive'Max (8, Cells (MyPI2 * Rad, Patch_Size));
         NV     : constant Positive := Cells (Slant, Patch_Size);
         Sag    : constant LARGE_FLOAT :=
           Rad * (1.0 - EF.Cos (MyPI / LARGE_FLOAT (NS)));

         function Angle (J : Natural) return LARGE_FLOAT is
           (MyPI2 * LARGE_FLOAT (J mod NS) / LARGE_FLOAT (NS));

         function On_Side (I, J : Natural) return Point3D is
            V : constant LARGE_FLOAT := LARGE_FLOAT (I) / LARGE_FLOAT (NV);
            S : constant LARGE_FLOAT := 1.0 + (Ratio - 1.0) * V;
         begin
            return Apply (U, ConstructPoint3D (S * EF.Sin (Angle (J)), V,
                                               S * EF.Cos (Angle (J))));
         end On_Side;

         procedure Cap (Y, Radius : LARGE_FLOAT) is
            NR   : constant Positive := Cells (Radius * Unit_R, Patch_Size);
            Axis : constant Vector3D :=
              Apply (U, ConstructVector3D (0.0, (if Y > 0.5 then 1.0
                                                 else -1.0), 0.0));
            Id   : constant Positive := New_Surface;

            function On_Cap (I, J : Natural) return Point3D is
               R : constant LARGE_FLOAT :=
                 Radius * LARGE_FLOAT (I) / LARGE_FLOAT (NR);
            begin
               return Apply (U, ConstructPoint3D (R * EF.Sin (Angle (J)), Y,
                                                  R * EF.Cos (Angle (J))));
            end On_Cap;
         begin
            for I in 0 .. NR - 1 loop
               for J in 0 .. NS - 1 loop
                  Quad_Or_Triangle
                    (On_Cap (I, J), On_Cap (I, J + 1), On_Cap (I + 1, J + 1),
                     On_Cap (I + 1, J), Axis, L, True, Id, 0.0);
               end loop;
            end loop;
         end Cap;
      begin
         for Side in reverse Boolean loop
            --  The outside (True) first; the inside only when open.
            exit when not Side and then not Open;
            declare
               Id : constant Positive := New_Surface;
            begin
               for I in 0 .. NV - 1 loop
                  for J in 0 .. NS - 1 loop
                     declare
                        Mid : constant LARGE_FLOAT :=
                          MyPI2 * (LARGE_FLOAT (J) + 0.5) / LARGE_FLOAT (NS);
                        Outward : constant Vector3D :=
                          Apply (U, ConstructVector3D
                                   (EF.Sin (Mid), 1.0 - Ratio, EF.Cos (Mid)));
                        --  The unit shape's normal moved by U as a vector:
                        --  on the outer side of the true normal.
                     begin
                        Quad_Or_Triangle
                          (On_Side (I, J), On_Side (I, J + 1),
                           On_Side (I + 1, J + 1), On_Side (I + 1, J),
                           (if Side then Outward else -Outward), L, Side, Id,
                           Sag);
                     end;
                  end loop;
               end loop;
            end;
         end loop;
         if not Open then
            Cap (0.0, 1.0);
            if Ratio > 0.0 then
               Cap (1.0, Ratio);
            end if;
         end if;
      end Frustum;

      procedure Torus (M : Transformation; Major, Minor : LARGE_FLOAT;
                       L : Look)
      is
         --  NU steps round the axis (at least 12) × NV round the tube (at
         --  least 8): isosceles trapezoids, planar.
         Sc  : constant LARGE_FLOAT := Scale_Of (M);
         NU  : constant Positive :=
           Positive'Max (12, Cells (MyPI2 * (Major + Minor) * Sc,
                                    Patch_Size));
         NV  : constant Positive :=
           Positive'Max (8, Cells (MyPI2 * Minor * Sc, Patch_Size));
         Sag : constant LARGE_FLOAT :=
           Sc * ((Major + Minor) * (1.0 - EF.Cos (MyPI / LARGE_FLOAT (NU)))
                 + Minor * (1.0 - EF.Cos (MyPI / LARGE_FLOAT (NV))));
         Id  : constant Positive := New_Surface;

         function Theta (I : Natural) return LARGE_FLOAT is
           (MyPI2 * LARGE_FLOAT (I mod NU) / LARGE_FLOAT (NU));
         function Phi (J : Natural) return LARGE_FLOAT is
           (MyPI2 * LARGE_FLOAT (J mod NV) / LARGE_FLOAT (NV));

         function At_Grid (I, J : Natural) return Point3D is
            Rho : constant LARGE_FLOAT := Major + Minor * EF.Cos (Phi (J));
         begin
            return Apply (M, ConstructPoint3D
                          (Rho * EF.Sin (Theta (I)), Minor * EF.Sin (Phi (J)),
                           Rho * EF.Cos (Theta (I))));
         end At_Grid;
      begin
         for I in 0 .. NU - 1 loop
            for J in 0 .. NV - 1 loop
               declare
                  TM : constant LARGE_FLOAT :=
                    MyPI2 * (LARGE_FLOAT (I) + 0.5) / LARGE_FLOAT (NU);
                  PM : constant LARGE_FLOAT :=
                    MyPI2 * (LARGE_FLOAT (J) + 0.5) / LARGE_FLOAT (NV);
                  Outward : constant Vector3D :=
                    Apply (M, ConstructVector3D
                             (EF.Cos (PM) * EF.Sin (TM), EF.Sin (PM),
                              EF.Cos (PM) * EF.Cos (TM)));
               begin
                  Quad_Or_Triangle
                    (At_Grid (I, J), At_Grid (I + 1, J), At_Grid (I + 1, J + 1),
                     At_Grid (I, J + 1), Outward, L, True, Id, Sag);
               end;
            end loop;
         end loop;
      end Torus;

      Max_Cells : constant := 96;
      --  The finest grid Polygonize lays along an axis.
      Coarse    : Boolean := False;
      --  Whether some grid was capped at Max_Cells (warned).

      procedure Polygonize
        (Box   : Bounding_Box;
         Value : not null access function (P : Point3D) return LARGE_FLOAT;
         M     : Transformation;
         L     : Look)
      is
         --  Marching tetrahedra (the Freudenthal split of each cube of a
         --  grid into six) over Box grown by a cell on every side: the
         --  surface Value = 0 (Value < 0 inside, in the object's space),
         --  each crossing of a tetrahedron's edge found by the Illinois
         --  method on Value, each tetrahedron giving a triangle or two.
         --  Cells of Patch_Size / sqrt 3 in world space (so that no
         --  triangle is larger), at most Max_Cells along an axis.
         Sc     : constant LARGE_FLOAT := Scale_Of (M);
         Wanted : constant LARGE_FLOAT :=
           Patch_Size / (Sc * EF.Sqrt (3.0));
         Extent : constant Vector3D := Box.Max - Box.Min;

         type Axis_Index is range 1 .. 3;
         type Counts is array (Axis_Index) of Positive;
         type Steps is array (Axis_Index) of LARGE_FLOAT;
         type Index3 is array (Axis_Index) of Integer;

         function Along (E : LARGE_FLOAT) return Positive is
            K : constant Positive := Cells (E, Wanted);
         begin
            if K > Max_Cells then
               Coarse := True;
            end if;
            return Positive'Min (Max_Cells, K);
         end Along;
         N : constant Counts :=
           [Along (GetX (Extent)), Along (GetY (Extent)),
            Along (GetZ (Extent))];
         function Step_Of (E : LARGE_FLOAT; K : Positive) return LARGE_FLOAT
         is (if E > 0.0 then E / LARGE_FLOAT (K) else Wanted);
         H : constant Steps :=
           [Step_Of (GetX (Extent), N (1)), Step_Of (GetY (Extent), N (2)),
            Step_Of (GetZ (Extent), N (3))];
         Sag : constant LARGE_FLOAT :=
           0.1 * Sc * EF.Sqrt (H (1) * H (1) + H (2) * H (2) + H (3) * H (3));

         type Grid_Values is array (Integer range <>, Integer range <>,
                                    Integer range <>) of LARGE_FLOAT;
         type Grid_Access is access Grid_Values;
         procedure Free is new Ada.Unchecked_Deallocation
           (Grid_Values, Grid_Access);
         G  : Grid_Access :=
           new Grid_Values (-1 .. N (1) + 1, -1 .. N (2) + 1,
                            -1 .. N (3) + 1);
         Id : constant Positive := New_Surface;

         function Node (Q : Index3) return Point3D is
           (ConstructPoint3D (GetX (Box.Min) + LARGE_FLOAT (Q (1)) * H (1),
                              GetY (Box.Min) + LARGE_FLOAT (Q (2)) * H (2),
                              GetZ (Box.Min) + LARGE_FLOAT (Q (3)) * H (3)));
         function Val (Q : Index3) return LARGE_FLOAT is
           (G (Q (1), Q (2), Q (3)));
         function Before (A, B : Index3) return Boolean is
           (A (1) < B (1) or else (A (1) = B (1) and then
              (A (2) < B (2) or else (A (2) = B (2) and then A (3) < B (3)))));

         function Crossing (A, B : Index3) return Point3D is
            --  Where Value is 0 on the edge A-B (one end inside), the ends
            --  taken in a fixed order so that the tetrahedra sharing the
            --  edge find the same point.
            First  : constant Boolean := Before (A, B);
            PA     : Point3D := Node (if First then A else B);
            PB     : Point3D := Node (if First then B else A);
            FA     : LARGE_FLOAT := Val (if First then A else B);
            FB     : LARGE_FLOAT := Val (if First then B else A);
            X      : Point3D := PA;
            Side   : Integer := 0;
         begin
            for Iteration in 1 .. 8 loop
               declare
                  T  : constant LARGE_FLOAT := FA / (FA - FB);
                  FX : LARGE_FLOAT;
               begin
                  X := PA + (PB - PA) * T;
                  exit when Iteration = 8;
                  FX := Value (X);
                  exit when FX = 0.0;
                  if (FX < 0.0) = (FA < 0.0) then
                     PA := X;
                     FA := FX;
                     if Side = -1 then
                        FB := FB / 2.0;
                     end if;
                     Side := -1;
                  else
                     PB := X;
                     FB := FX;
                     if Side = 1 then
                        FA := FA / 2.0;
                     end if;
                     Side := 1;
                  end if;
               end;
            end loop;
            return X;
         end Crossing;

         procedure Emit (A, B, C : Point3D; Hint : Vector3D) is
         begin
            Quad_Or_Triangle (Apply (M, A), Apply (M, B), Apply (M, C),
                              Apply (M, C), Apply (M, Hint), L, True, Id,
                              Sag);
         end Emit;

         type Tet is array (0 .. 3) of Index3;

         procedure Tetrahedron (T : Tet) is
            Inside  : array (0 .. 3) of Boolean;
            Ins     : array (1 .. 4) of Natural := [others => 0];
            Outs    : array (1 .. 4) of Natural := [others => 0];
            NI, NO  : Natural := 0;
            Hint    : Vector3D := Zero_Vector;
         begin
            for K in T'Range loop
               Inside (K) := Val (T (K)) < 0.0;
               if Inside (K) then
                  NI := NI + 1;
                  Ins (NI) := K;
               else
                  NO := NO + 1;
                  Outs (NO) := K;
               end if;
            end loop;
            if NI = 0 or else NO = 0 then
               return;
            end if;
            for K in 1 .. NO loop
               Hint := Hint + To_Vector (Node (T (Outs (K))))
                 / LARGE_FLOAT (NO);
            end loop;
            for K in 1 .. NI loop
               Hint := Hint - To_Vector (Node (T (Ins (K))))
                 / LARGE_FLOAT (NI);
            end loop;
            if NI = 1 or else NO = 1 then
               declare
                  A : constant Natural := (if NI = 1 then Ins (1) else Outs (1));
                  O : array (1 .. 3) of Natural;
                  C : Natural := 0;
               begin
                  for K in T'Range loop
                     if K /= A then
                        C := C + 1;
                        O (C) := K;
                     end if;
                  end loop;
                  Emit (Crossing (T (A), T (O (1))),
                        Crossing (T (A), T (O (2))),
                        Crossing (T (A), T (O (3))), Hint);
               end;
            else
               declare
                  AC : constant Point3D := Crossing (T (Ins (1)), T (Outs (1)));
                  AD : constant Point3D := Crossing (T (Ins (1)), T (Outs (2)));
                  BD : constant Point3D := Crossing (T (Ins (2)), T (Outs (2)));
                  BC : constant Point3D := Crossing (T (Ins (2)), T (Outs (1)));
               begin
                  Emit (AC, AD, BD, Hint);
                  Emit (AC, BD, BC, Hint);
               end;
            end if;
         end Tetrahedron;

         type Order is array (1 .. 3) of Axis_Index;
         Orders : constant array (1 .. 6) of Order :=
           [[1, 2, 3], [1, 3, 2], [2, 1, 3], [2, 3, 1], [3, 1, 2], [3, 2, 1]];
      begin
         for I in G'Range (1) loop
            for J in G'Range (2) loop
               for K in G'Range (3) loop
                  G (I, J, K) := Value (Node ([I, J, K]));
               end loop;
            end loop;
         end loop;
         for I in -1 .. N (1) loop
            for J in -1 .. N (2) loop
               for K in -1 .. N (3) loop
                  for O of Orders loop
                     declare
                        T : Tet;
                     begin
                        T (0) := [I, J, K];
                        for Step in 1 .. 3 loop
                           T (Step) := T (Step - 1);
                           T (Step) (O (Step)) := T (Step) (O (Step)) + 1;
                        end loop;
                        Tetrahedron (T);
                     end;
                  end loop;
               end loop;
            end loop;
         end loop;
         Free (G);
      end Polygonize;

      procedure Blob (B : Objects.Blobs.Blob'Class; M : Transformation;
                      L : Look)
      is
         Threshold : constant LARGE_FLOAT := B.Threshold;
         function Value (P : Point3D) return LARGE_FLOAT is
           (Threshold - B.Field (P));
      begin
         if not Is_Empty (B.Bounds) then
            Polygonize (B.Bounds, Value'Access, M, L);
         end if;
      end Blob;

      procedure Isosurface
        (F : Objects.Isosurfaces.Isosurface'Class; M : Transformation;
         L : Look)
      is
         --  The solid f < threshold cut by the box: the box's faces are
         --  part of its surface where the solid reaches them.
         Box       : constant Bounding_Box := F.Bounds;
         Threshold : constant LARGE_FLOAT := F.Threshold;
         Centre    : constant Vector3D :=
           0.5 * (To_Vector (Box.Min) + To_Vector (Box.Max));
         Half      : constant Vector3D :=
           0.5 * (Box.Max - Box.Min);
         function Value (P : Point3D) return LARGE_FLOAT is
            D : constant Vector3D := To_Vector (P) - Centre;
            Outside : constant LARGE_FLOAT := LARGE_FLOAT'Max
              (abs GetX (D) - GetX (Half), LARGE_FLOAT'Max
                 (abs GetY (D) - GetY (Half), abs GetZ (D) - GetZ (Half)));
         begin
            return LARGE_FLOAT'Max (F.Value (P) - Threshold, Outside);
         end Value;
      begin
         Polygonize (Box, Value'Access, M, L);
      end Isosurface;

      procedure Walk
        (Obj : Object_Access; M : Transformation; Inherited : Material_Id;
         Bounds_Only : Boolean);
      --  Mesh Obj (placed by M) and what it holds, or only grow Scene_Box
      --  by their bounds.

      Min_Fraction : constant := 1.0 / 16.0;
      --  The smallest piece of an operand's patch a CSG result keeps
      --  where the patch straddles the result's boundary, as a fraction
      --  of Patch_Size.

      procedure Solid
        (C : Objects.CSG.CSG_Object'Class; M : Transformation;
         Here : Material_Id)
      is
         --  Each operand meshed, and its patches sorted out by the other
         --  operands' Contains (in the CSG's space): kept on the result's
         --  boundary, dropped elsewhere, split into four down to
         --  Min_Fraction × Patch_Size where they straddle it (the last
         --  pieces kept when their centre is on it).  The subtracted
         --  operands' patches face into them (out of the result).
         use Objects.CSG;
         Count : constant Positive := C.Operand_Count;
         Kept  : Patch_Vectors.Vector;

         function On_Boundary (K : Positive; Q : Point3D) return Boolean is
            Local : constant Point3D := Apply_Inverse (M, Q);
         begin
            for J in 1 .. Count loop
               if J /= K then
                  declare
                     In_J : constant Boolean :=
                       C.Operand (J).Contains (Local);
                  begin
                     case C.Op is
                        when Union | Merge =>
                           if In_J then
                              return False;
                           end if;
                        when Intersection =>
                           if not In_J then
                              return False;
                           end if;
                        when Difference =>
                           if J = 1 then
                              if not In_J then
                                 return False;
                              end if;
                           elsif In_J then
                              return False;
                           end if;
                     end case;
                  end;
               end if;
            end loop;
            return True;
         end On_Boundary;

         procedure Keep (K : Positive; P : Patch) is
         begin
            if C.Op = Difference and then K > 1 then
               declare
                  Turned : Corner_Array := P.Corners;
               begin
                  if P.Sides = 4 then
                     Turned (2) := P.Corners (4);
                     Turned (4) := P.Corners (2);
                  else
                     Turned (2) := P.Corners (3);
                     Turned (3) := P.Corners (2);
                     Turned (4) := P.Corners (2);
                  end if;
                  Kept.Append (Make_Patch (Turned, P.Sides, -P.Normal,
                                           P.Reflectance, P.Emission,
                                           P.Surface, P.Depth, P.Sag));
               end;
            else
               Kept.Append (P);
            end if;
         end Keep;

         procedure Sort_Out (K : Positive; P : Patch) is
            Centre_In : constant Boolean := On_Boundary (K, P.Centre);
            Votes     : Natural := Boolean'Pos (Centre_In);
         begin
            for Q in 1 .. Corner_Index (P.Sides) loop
               if On_Boundary
                    (K, P.Centre + (P.Corners (Q) - P.Centre) * 0.95)
               then
                  Votes := Votes + 1;
               end if;
            end loop;
            if Votes = P.Sides + 1 then
               Keep (K, P);
            elsif Votes = 0 then
               null;
            elsif P.Size > Min_Fraction * Patch_Size and then P.Area > 0.0
            then
               declare
                  Children : Four_Patches;
               begin
                  Split (P, Children);
                  for Child of Children loop
                     if Child.Area > 0.0 then
                        Sort_Out (K, Child);
                     end if;
                  end loop;
               end;
            elsif Centre_In then
               Keep (K, P);
            end if;
         end Sort_Out;
      begin
         for K in 1 .. Count loop
            declare
               First : constant Positive := Natural (Patches.Length) + 1;
            begin
               Walk (C.Operand (K), M, Here, False);
               for I in First .. Natural (Patches.Length) loop
                  Sort_Out (K, Patches.Element (I));
               end loop;
               Patches.Set_Length (Ada.Containers.Count_Type (First - 1));
               Patches.Append (Kept);
               Kept.Clear;
            end;
         end loop;
      end Solid;

      Texture_Side : constant := 8;
      --  Average_Textures samples a patch at Texture_Side² points.

      procedure Average_Textures is
         --  Each patch of a textured surface takes the mean over a grid of
         --  points of it of the diffuse reflectance and the emission of
         --  its material with the texture's value there: the point of the
         --  true surface under each (a ray along -Normal from just above
         --  it, as Lookup finds patches) gives the texture's object point
         --  and (u, v).  Points whose ray meets another material are left
         --  out; a patch none of whose points are kept keeps the plain
         --  color.
      begin
         for I in 1 .. Natural (Patches.Length) loop
            declare
               P    : Patch := Patches.Element (I);
               Want : constant Material_Id :=
                 (if P.Surface <= Natural (Surface_Texture.Length)
                  then Surface_Texture.Element (P.Surface) else No_Material);
               Rho, Emit : RGB_Color := Black;
               Got  : Natural := 0;
            begin
               if Want /= No_Material then
                  for A in 0 .. Texture_Side - 1 loop
                     for B in 0 .. Texture_Side - 1 loop
                        declare
                           Q   : constant Point3D := Point_On
                             (P, (LARGE_FLOAT (A) + 0.5) / LARGE_FLOAT
                                   (Texture_Side),
                              (LARGE_FLOAT (B) + 0.5) / LARGE_FLOAT
                                   (Texture_Side));
                           H   : constant LARGE_FLOAT := 1.5 * P.Sag
                             + 1.0E-5 * (1.0 + Distance_Org (Q));
                           Hit : Hit_Record;
                        begin
                           if W.Root.Intersect
                                (Make_Ray (Q + P.Normal * H, -P.Normal),
                                 0.0, 3.0 * H, Hit)
                             and then Hit.Material = Want
                           then
                              declare
                                 M : constant Materials.Material :=
                                   Scenes.Material_At (W, Hit);
                              begin
                                 Rho := Rho + BRDFs.Diffuse_Reflectance
                                   (BRDFs.For_Material (M));
                                 Emit := Emit + Materials.Emitted
                                   (M, Hit.Geometric_Normal * P.Normal
                                         >= 0.0);
                                 Got := Got + 1;
                              end;
                           end if;
                        end;
                     end loop;
                  end loop;
                  if Got > 0 then
                     P.Reflectance := Rho / LARGE_FLOAT (Got);
                     P.Emission := Emit / LARGE_FLOAT (Got);
                     Patches.Replace_Element (I, P);
                  end if;
               end if;
            end;
         end loop;
      end Average_Textures;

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
         elsif Obj.all in Objects.Cylinders.Cylinder'Class then
            declare
               C : Objects.Cylinders.Cylinder'Class renames
                 Objects.Cylinders.Cylinder'Class (Obj.all);
            begin
               Frustum (M * C.Unit_Placement, 1.0, C.Is_Open, L);
            end;
         elsif Obj.all in Objects.Cones.Cone'Class then
            declare
               C : Objects.Cones.Cone'Class renames
                 Objects.Cones.Cone'Class (Obj.all);
            begin
               Frustum (M * C.Unit_Placement, C.Top_Ratio, C.Is_Open, L);
            end;
         elsif Obj.all in Objects.Tori.Torus'Class then
            declare
               T : Objects.Tori.Torus'Class renames
                 Objects.Tori.Torus'Class (Obj.all);
            begin
               Torus (M, T.Major_Radius, T.Minor_Radius, L);
            end;
         elsif Obj.all in Objects.Blobs.Blob'Class then
            Blob (Objects.Blobs.Blob'Class (Obj.all), M, L);
         elsif Obj.all in Objects.Isosurfaces.Isosurface'Class then
            Isosurface (Objects.Isosurfaces.Isosurface'Class (Obj.all), M, L);
         elsif Obj.all in Objects.CSG.CSG_Object'Class then
            Solid (Objects.CSG.CSG_Object'Class (Obj.all), M, Here);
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
      Average_Textures;
      if Coarse then
         Warnings.Append
           (Ada.Strings.Unbounded.To_Unbounded_String
              ("radiosity: a blob or isosurface needs more than"
               & Natural'Image (Max_Cells) & " cells along an axis at this "
               & "patch_size: its grid is capped, and its patches are "
               & "larger than patch_size"));
      end if;
   end Mesh_World;

end M_Dart.Radiosity.Meshing;
