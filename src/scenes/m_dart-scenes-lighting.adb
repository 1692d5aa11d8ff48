with Ada.Containers.Hashed_Maps;
with System.Storage_Elements;
with M_Dart.Transformations;  use M_Dart.Transformations;
with M_Dart.Bounding_Boxes;   use M_Dart.Bounding_Boxes;
with M_Dart.Frames;
with M_Dart.Objects.Instances;
with M_Dart.Objects.CSG;
with M_Dart.Objects.Rectangles;
with M_Dart.Objects.Disks;
with M_Dart.Objects.Spheres;
with M_Dart.Objects.Boxes;
with M_Dart.Objects.Triangles;
with M_Dart.Objects.Meshes;

package body M_Dart.Scenes.Lighting is

   use Objects;
   use type System.Storage_Elements.Integer_Address;
   use type Materials.Material_Kind;
   use type Lights.Light_Kind;
   package LS renames Lights.Sampling;

   function Hash (Obj : Object_Access) return Ada.Containers.Hash_Type is
     (Ada.Containers.Hash_Type'Mod
        (System.Storage_Elements.To_Integer (Obj.all'Address) / 8));

   package Count_Maps is new Ada.Containers.Hashed_Maps
     (Key_Type        => Object_Access,
      Element_Type    => Natural,
      Hash            => Hash,
      Equivalent_Keys => "=");

   type Occurrence is record
      Shape     : Object_Access;
      --  A shape, or a CSG object taken as a whole.
      Namer     : Object_Access;
      --  The innermost object on its way that no other way reaches.
      Placement : Transformation;
      --  Shape space to world space.
      Material  : Material_Id;
      --  The shape's material after inheritance.
      Sampled   : Boolean;
      --  A kind Lights.Sampling can sample, placed so that it can.
   end record;

   package Occurrence_Vectors is
     new Ada.Containers.Vectors (Positive, Occurrence);

   function Is_Emissive (W : World; Id : Material_Id) return Boolean is
     (Material_Of (W, Id).Kind = Materials.Emissive);

   type Glow_Answer is record
      Mesh     : Object_Access;
      Material : Material_Id;
      Glows    : Boolean;
   end record;
   package Glow_Vectors is new Ada.Containers.Vectors (Positive, Glow_Answer);
   --  The meshes already examined, with the material they inherited: a
   --  mesh placed many times is read once per material.

   function Mesh_Glows
     (W : World; Mesh : Object_Access; Inherited : Material_Id;
      Known : in out Glow_Vectors.Vector) return Boolean
   is
      M          : Meshes.Mesh'Class renames Meshes.Mesh'Class (Mesh.all);
      P1, P2, P3 : Point3D;
      Own        : Material_Id;
      Result     : Boolean := False;
   begin
      for I in 1 .. Natural (Known.Length) loop
         if Known.Element (I).Mesh = Mesh
           and then Known.Element (I).Material = Inherited
         then
            return Known.Element (I).Glows;
         end if;
      end loop;
      for K in 1 .. M.Triangle_Count loop
         M.Get_Triangle (K, P1, P2, P3, Own);
         if Is_Emissive (W, (if Own = No_Material then Inherited else Own))
         then
            Result := True;
            exit;
         end if;
      end loop;
      Known.Append (Glow_Answer'(Mesh, Inherited, Result));
      return Result;
   end Mesh_Glows;

   function Glows
     (W : World; Obj : Object_Access; Inherited : Material_Id;
      Known : in out Glow_Vectors.Vector) return Boolean
   is
      Here : constant Material_Id :=
        (if Obj.Material /= No_Material then Obj.Material else Inherited);
   begin
      if Obj.all in Instances.Instance'Class then
         return Glows
           (W, Instances.Instance'Class (Obj.all).Geometry, Here, Known);
      elsif Obj.all in Groups.Group'Class then
         declare
            G : Groups.Group'Class renames Groups.Group'Class (Obj.all);
         begin
            return (for some I in 1 .. G.Length =>
                      Glows (W, G.Child (I), Here, Known));
         end;
      elsif Obj.all in CSG.CSG_Object'Class then
         declare
            C : CSG.CSG_Object'Class renames CSG.CSG_Object'Class (Obj.all);
         begin
            return (for some I in 1 .. C.Operand_Count =>
                      Glows (W, C.Operand (I), Here, Known));
         end;
      elsif Obj.all in Meshes.Mesh'Class then
         return Mesh_Glows (W, Obj, Here, Known);
      else
         return Is_Emissive (W, Here);
      end if;
   end Glows;
   --  Whether any surface of Obj, under the material Inherited, is
   --  emissive.

   function Is_Similarity (M : Transformation) return Boolean is
      A : constant Vector3D := Apply (M, ConstructVector3D (1.0, 0.0, 0.0));
      B : constant Vector3D := Apply (M, ConstructVector3D (0.0, 1.0, 0.0));
      C : constant Vector3D := Apply (M, ConstructVector3D (0.0, 0.0, 1.0));
      L : constant LARGE_FLOAT := Length (A);
      Tolerance : constant LARGE_FLOAT := 1.0E-9 * L * L;
   begin
      return abs (Length_Squared (B) - L * L) <= Tolerance
        and then abs (Length_Squared (C) - L * L) <= Tolerance
        and then abs (A * B) <= Tolerance and then abs (A * C) <= Tolerance
        and then abs (B * C) <= Tolerance;
   end Is_Similarity;
   --  Whether M maps spheres to spheres (rotation, uniform scale,
   --  translation, reflection).

   function Front_Of (M : Transformation; N : Vector3D) return Normal3D is
     (Normalize (Apply (M, To_Normal (Normalize (N)))));
   --  The object-space normal N brought to world space as Instances do it.

   function Part_Estimate (Obj : Object_Access) return Natural is
     (if Obj.all in Meshes.Mesh'Class
      then Meshes.Mesh'Class (Obj.all).Triangle_Count
      elsif Obj.all in Boxes.Box'Class then 6 else 1);

   function Emission_Of (W : World; M : Materials.Material)
      return LS.Emission
   is
      E : LS.Emission := LS.Emission_Of (M);
   begin
      if M.Kind = Materials.Emissive
        and then M.Color_Texture /= M_Dart.Textures.No_Texture
        and then M.Color_Texture <= Natural (W.Textures.Length)
      then
         E.Radiance :=
           M_Dart.Textures.Mean (W.Textures, M.Color_Texture) * M.Strength;
         E.Textured := True;
      end if;
      return E;
   end Emission_Of;
   --  The emission of M, a textured one by its texture's mean.

   procedure Add_Parts
     (W : World; Set : in out LS.Light_Set; Item : Occurrence)
   is
      M        : Transformation renames Item.Placement;
      Obj      : constant Object_Access := Item.Shape;
      Emission : constant LS.Emission :=
        Emission_Of (W, Material_Of (W, Item.Material));
   begin
      if Obj.all in Rectangles.Rectangle'Class then
         declare
            R : Rectangles.Rectangle'Class renames
              Rectangles.Rectangle'Class (Obj.all);
         begin
            LS.Add_Parallelogram
              (Set, Apply (M, R.Corner), Apply (M, R.Edge1),
               Apply (M, R.Edge2), Front_Of (M, R.Edge1 ** R.Edge2),
               Emission);
         end;
      elsif Obj.all in Triangles.Triangle'Class then
         declare
            T  : Triangles.Triangle'Class renames
              Triangles.Triangle'Class (Obj.all);
            P1 : constant Point3D := T.Vertex (1);
            P2 : constant Point3D := T.Vertex (2);
            P3 : constant Point3D := T.Vertex (3);
         begin
            LS.Add_Triangle
              (Set, Apply (M, P1), Apply (M, P2), Apply (M, P3),
               Front_Of (M, (P2 - P1) ** (P3 - P1)), Emission);
         end;
      elsif Obj.all in Disks.Disk'Class then
         declare
            D : Disks.Disk'Class renames Disks.Disk'Class (Obj.all);
            F : constant Frames.Frame :=
              Frames.From_Normal (To_Vector (D.Normal));
         begin
            LS.Add_Ellipse
              (Set, Apply (M, D.Center), Apply (M, D.Radius * F.S),
               Apply (M, D.Radius * F.T), D.Hole / D.Radius,
               Front_Of (M, To_Vector (D.Normal)), Emission);
         end;
      elsif Obj.all in Spheres.Sphere'Class then
         LS.Add_Sphere
           (Set, Apply (M, Origin),
            Length (Apply (M, ConstructVector3D (1.0, 0.0, 0.0))), Emission);
      elsif Obj.all in Boxes.Box'Class then
         declare
            procedure Face (Corner : Point3D; E1, E2, Outward : Vector3D) is
            begin
               LS.Add_Parallelogram
                 (Set, Apply (M, Corner), Apply (M, E1), Apply (M, E2),
                  Front_Of (M, Outward), Emission);
            end Face;
         begin
            Boxes.Box'Class (Obj.all).Faces (Face'Access);
         end;
      elsif Obj.all in Meshes.Mesh'Class then
         declare
            Mesh       : Meshes.Mesh'Class renames
              Meshes.Mesh'Class (Obj.all);
            P1, P2, P3 : Point3D;
            Own        : Material_Id;
            Id         : Material_Id;
         begin
            for K in 1 .. Mesh.Triangle_Count loop
               Mesh.Get_Triangle (K, P1, P2, P3, Own);
               Id := (if Own = No_Material then Item.Material else Own);
               if Is_Emissive (W, Id) then
                  LS.Add_Triangle
                    (Set, Apply (M, P1), Apply (M, P2), Apply (M, P3),
                     Front_Of (M, (P2 - P1) ** (P3 - P1)),
                     Emission_Of (W, Material_Of (W, Id)));
               end if;
            end loop;
         end;
      end if;
   end Add_Parts;

   procedure Prepare (W : World) is
      Set         : LS.Light_Set renames W.Light_Set.all;
      Paths       : Count_Maps.Map;
      Namers      : Count_Maps.Map;
      Found       : Occurrence_Vectors.Vector;
      Known       : Glow_Vectors.Vector;
      Scene_Box   : Bounding_Box := Empty;

      procedure Count (Obj : Object_Access) is
         C : constant Positive :=
           (if Paths.Contains (Obj) then Paths.Element (Obj) + 1 else 1);
      begin
         Paths.Include (Obj, C);
         Obj.Emitter := Rays.No_Emitter;
         if C > 2 then
            --  Its children have been reached twice already: shared.
            return;
         end if;
         if Obj.all in Instances.Instance'Class then
            Count (Instances.Instance'Class (Obj.all).Geometry);
         elsif Obj.all in Groups.Group'Class then
            declare
               G : Groups.Group'Class renames Groups.Group'Class (Obj.all);
            begin
               for I in 1 .. G.Length loop
                  Count (G.Child (I));
               end loop;
            end;
         elsif Obj.all in CSG.CSG_Object'Class then
            declare
               C : CSG.CSG_Object'Class renames
                 CSG.CSG_Object'Class (Obj.all);
            begin
               for I in 1 .. C.Operand_Count loop
                  Count (C.Operand (I));
               end loop;
            end;
         end if;
      end Count;
      --  How many ways from the root reach each object (1, 2, or more).

      procedure Found_One
        (Shape, Namer : Object_Access; M : Transformation;
         Here : Material_Id; Sampled : Boolean) is
      begin
         Found.Append (Occurrence'(Shape, Namer, M, Here, Sampled));
         Namers.Include
           (Namer, (if Namers.Contains (Namer) then Namers.Element (Namer)
                    else 0) + 1);
      end Found_One;

      procedure Walk
        (Obj : Object_Access; M : Transformation; Inherited : Material_Id;
         Namer : Object_Access)
      is
         Here  : constant Material_Id :=
           (if Obj.Material /= No_Material then Obj.Material else Inherited);
         Named : constant Object_Access :=
           (if Paths.Element (Obj) = 1 then Obj else Namer);
      begin
         if Obj.all in Instances.Instance'Class then
            declare
               I : Instances.Instance'Class renames
                 Instances.Instance'Class (Obj.all);
            begin
               Walk (I.Geometry, M * I.Placement, Here, Named);
            end;
            return;
         elsif Obj.all in Groups.Group'Class then
            declare
               G : Groups.Group'Class renames Groups.Group'Class (Obj.all);
            begin
               for I in 1 .. G.Length loop
                  Walk (G.Child (I), M, Here, Named);
               end loop;
            end;
            return;
         end if;
         declare
            Box : constant Bounding_Box := Obj.Bounds;
         begin
            if Is_Finite (Box) and then not Is_Empty (Box) then
               Scene_Box := Union (Scene_Box, Transform (M, Box));
            end if;
         end;
         if Glows (W, Obj, Inherited, Known) then
            Found_One
              (Obj, Named, M, Here,
               Sampled =>
                 Obj.all in Rectangles.Rectangle'Class
                 | Triangles.Triangle'Class | Disks.Disk'Class
                 | Boxes.Box'Class | Meshes.Mesh'Class
                 or else (Obj.all in Spheres.Sphere'Class
                          and then Is_Similarity (M)));
         end if;
      end Walk;
      --  Every occurrence of a glowing shape or CSG object below Obj,
      --  reached through the transformation M with the material Inherited,
      --  Namer being the innermost object on the way reached by one way
      --  only.

   begin
      LS.Clear (Set);
      for I in 1 .. Natural (W.Lights.Length) loop
         if W.Lights.Element (I).Kind /= Lights.Ambient then
            LS.Add_Light (Set, W.Lights.Element (I));
         end if;
      end loop;

      Count (Object_Access (W.Root));
      Walk (Object_Access (W.Root), Identity, No_Material,
            Object_Access (W.Root));
      for Item of Found loop
         if Item.Sampled and then Namers.Element (Item.Namer) = 1
           and then LS.Part_Count (Set) + Part_Estimate (Item.Shape)
                    <= LS.Max_Parts
         then
            declare
               Id : Positive;
            begin
               LS.Begin_Area_Light (Set, Id);
               Add_Parts (W, Set, Item);
               LS.End_Area_Light (Set);
               Item.Namer.Emitter := Id;
            end;
         else
            Item.Namer.Emitter := Rays.Not_Sampled;
         end if;
      end loop;

      if W.Environment.Present then
         LS.Set_Environment
           (Set, W.Environment.Color, W.Environment.Picture,
            W.Environment.Intensity, W.Environment.Rotate_Y);
      end if;
      LS.Finish
        (Set, (if Is_Empty (Scene_Box) then 1.0
               else LARGE_FLOAT'Max (1.0E-6, 0.5 * Distance (Scene_Box.Min,
                                                             Scene_Box.Max))));
   end Prepare;

end M_Dart.Scenes.Lighting;
