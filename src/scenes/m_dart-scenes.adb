with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Streams.Stream_IO;
with GNAT.SHA256;
with M_Dart.Frames;
with M_Dart.Transformations;

package body M_Dart.Scenes is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   function Tan (X : LARGE_FLOAT) return LARGE_FLOAT renames Elementary.Tan;

   use type Lights.Light_Kind;

   function Make_Camera
     (Description : Camera_Description; Aspect : LARGE_FLOAT)
      return Cameras.Camera
   is
      D : Camera_Description renames Description;
      Distance_To_Target : constant LARGE_FLOAT :=
        Distance (D.Position, D.Look_At);
   begin
      case D.Kind is
         when Cameras.Perspective =>
            declare
               Pinhole : constant Cameras.Perspective_Camera :=
                 Cameras.Look_At (D.Position, D.Look_At, D.Up, D.Fov, Aspect);
            begin
               if D.Aperture = 0.0 then
                  return Pinhole;
               end if;
               return Cameras.Thin_Lens
                 (Pinhole, D.Aperture,
                  (if D.Focus_Distance > 0.0 then D.Focus_Distance
                   else Distance_To_Target));
            end;
         when Cameras.Orthographic =>
            return Cameras.Orthographic_Camera
              (D.Position, D.Look_At, D.Up,
               (if D.Width > 0.0 then D.Width
                else 2.0 * Distance_To_Target
                     * Tan (Cameras.Default_Fov * MyPI / 360.0) * Aspect),
               Aspect);
         when Cameras.Fisheye =>
            return Cameras.Fisheye_Camera
              (D.Position, D.Look_At, D.Up, D.Fov, Aspect);
         when Cameras.Spherical =>
            return Cameras.Spherical_Camera (D.Position, D.Look_At, D.Up);
      end case;
   end Make_Camera;

   procedure Add_Input
     (W : in out World; Name : String; Kind : Input_Kind)
   is
      use type Ada.Strings.Unbounded.Unbounded_String;
   begin
      for I in 1 .. Natural (W.Inputs.Length) loop
         if W.Inputs.Element (I).Name = Name then
            return;
         end if;
      end loop;
      W.Inputs.Append
        (Input_File'(Name => Ada.Strings.Unbounded.To_Unbounded_String (Name),
                     Kind => Kind));
   end Add_Input;

   function Input_Digest
     (W : World; Data_Only : Boolean := False) return Digest_Text
   is
      use Ada.Strings.Unbounded;
      use Ada.Streams;
      Context : GNAT.SHA256.Context := GNAT.SHA256.Initial_Context;
      Base    : Unbounded_String;
      --  The scene file's folder and a slash ("" when none is known).

      function Relative (Name : String) return String is
        (if Length (Base) > 0 and then Name'Length > Length (Base)
           and then Name (Name'First .. Name'First + Length (Base) - 1)
                    = To_String (Base)
         then Name (Name'First + Length (Base) .. Name'Last)
         else Name);

      procedure Add_Bytes (Name : String) is
         use Ada.Streams.Stream_IO;
         F     : File_Type;
         Chunk : Stream_Element_Array (1 .. 65_536);
         Last  : Stream_Element_Offset;
      begin
         Open (F, In_File, Name);
         GNAT.SHA256.Update
           (Context, " size="
            & Ada.Streams.Stream_IO.Count'Image (Size (F)) & ASCII.LF);
         loop
            Read (F, Chunk, Last);
            exit when Last < Chunk'First;
            GNAT.SHA256.Update (Context, Chunk (Chunk'First .. Last));
         end loop;
         Close (F);
      exception
         when others =>
            if Is_Open (F) then
               Close (F);
            end if;
            GNAT.SHA256.Update (Context, " unreadable" & ASCII.LF);
      end Add_Bytes;
   begin
      if not W.Inputs.Is_Empty and then W.Inputs.First_Element.Kind = Scene_File
      then
         declare
            Scene : constant String := To_String (W.Inputs.First_Element.Name);
         begin
            for I in reverse Scene'Range loop
               if Scene (I) = '/' then
                  Base := To_Unbounded_String (Scene (Scene'First .. I));
                  exit;
               end if;
            end loop;
         end;
      end if;
      for I in 1 .. Natural (W.Inputs.Length) loop
         declare
            F : constant Input_File := W.Inputs.Element (I);
         begin
            if not Data_Only or else F.Kind not in Scene_File | Included_File
            then
               GNAT.SHA256.Update
                 (Context, Input_Kind'Image (F.Kind) & " "
                  & Relative (To_String (F.Name)));
               Add_Bytes (To_String (F.Name));
            end if;
         end;
      end loop;
      return GNAT.SHA256.Digest (Context);
   end Input_Digest;

   function Add_Material
     (W : in out World; M : Materials.Material) return Material_Id is
   begin
      W.Materials.Append (M);
      W.Bumpy := W.Bumpy
        or else M.Normal_Map /= M_Dart.Textures.No_Texture
        or else M.Bump /= M_Dart.Textures.No_Texture;
      return Material_Id (W.Materials.Length);
   end Add_Material;

   function Material_Of (W : World; Id : Material_Id)
     return Materials.Material is
     (if Id = No_Material or else Id > Natural (W.Materials.Length)
      then Materials.Default_Material
      else W.Materials.Element (Id));

   procedure Apply_Textures
     (W : World; Hit : Hit_Record; F : M_Dart.Textures.Footprint;
      M : in out Materials.Material) is
   begin
      if M.Color_Texture /= M_Dart.Textures.No_Texture then
         M.Color := M_Dart.Textures.Evaluate
           (W.Textures, M.Color_Texture, Hit.Object_Point, Hit.UV, F);
      end if;
      if M.Specular_Texture /= M_Dart.Textures.No_Texture then
         M.Specular_Color := M_Dart.Textures.Evaluate
           (W.Textures, M.Specular_Texture, Hit.Object_Point, Hit.UV, F);
      end if;
      if M.Reflection_Texture /= M_Dart.Textures.No_Texture then
         M.Reflection_Color := M_Dart.Textures.Evaluate
           (W.Textures, M.Reflection_Texture, Hit.Object_Point, Hit.UV,
            F);
      end if;
   end Apply_Textures;

   function Material_At
     (W : World; Hit : Hit_Record;
      F : M_Dart.Textures.Footprint := M_Dart.Textures.No_Footprint)
     return Materials.Material
   is
      M : Materials.Material := Material_Of (W, Hit.Material);
   begin
      Apply_Textures (W, Hit, F, M);
      return M;
   end Material_At;

   function Camera_Cone (W : World) return M_Dart.Textures.Ray_Cone is
   begin
      if W.Camera.Kind = Cameras.Perspective then
         --  Cameras.Pixel_Spread of Make_Camera's camera, without making
         --  one per ray.
         return (Width  => 0.0,
                 Spread => 2.0 * Tan (W.Camera.Fov * MyPI / 360.0)
                           / LARGE_FLOAT (W.Settings.Height));
      end if;
      declare
         Cam : constant Cameras.Camera :=
           Make_Camera (W.Camera, LARGE_FLOAT (W.Settings.Width)
                                  / LARGE_FLOAT (W.Settings.Height));
      begin
         return (Width  => Cameras.Pixel_Base (Cam, W.Settings.Height),
                 Spread => Cameras.Pixel_Spread (Cam, W.Settings.Height));
      end;
   end Camera_Cone;

   function Cone_Footprint
     (Cone : M_Dart.Textures.Ray_Cone; R : Ray; Hit : Hit_Record)
      return M_Dart.Textures.Footprint
   is
      D_Len  : constant LARGE_FLOAT := Length (R.Direction);
      Cos    : constant LARGE_FLOAT :=
        (if D_Len > 0.0
         then abs (To_Vector (Hit.Geometric_Normal) * R.Direction) / D_Len
         else 1.0);
      Tangent : constant LARGE_FLOAT := Length (Hit.DPDU);
      Width  : constant LARGE_FLOAT :=
        M_Dart.Textures.Width_At (Cone, Hit.T * D_Len)
        / LARGE_FLOAT'Max (Cos, 1.0E-3);
      Diag   : constant LARGE_FLOAT := Width / Elementary.Sqrt (3.0);
   begin
      if not (Width > 0.0 and then Width < 1.0E30) then
         return M_Dart.Textures.No_Footprint;
      end if;
      return
        (Width    =>
           (if Hit.Placement = null then Width
            else Length (Transformations.Apply_Inverse
                           (Hit.Placement.all,
                            ConstructVector3D (Diag, Diag, Diag)))),
         UV_Width => (if Tangent > 1.0E-12 then Width / Tangent else 0.0));
   end Cone_Footprint;

   function Pixel_Footprint
     (W : World; Camera_Ray : Ray; Hit : Hit_Record)
      return M_Dart.Textures.Footprint is
     (Cone_Footprint (Camera_Cone (W), Camera_Ray, Hit));

   function Has_Image (W : World; M : Materials.Material) return Boolean is
     (M_Dart.Textures.Has_Image (W.Textures, M.Color_Texture)
      or else M_Dart.Textures.Has_Image (W.Textures, M.Specular_Texture)
      or else M_Dart.Textures.Has_Image (W.Textures, M.Reflection_Texture));

   function Needs_Footprint (W : World; Hit : Hit_Record) return Boolean is
     (Has_Image (W, Material_Of (W, Hit.Material)));

   function Material_At
     (W : World; Hit : Hit_Record; R : Ray;
      Cone : M_Dart.Textures.Ray_Cone)
     return Materials.Material
   is
      M : Materials.Material := Material_Of (W, Hit.Material);
   begin
      if M.Color_Texture /= M_Dart.Textures.No_Texture
        or else M.Specular_Texture /= M_Dart.Textures.No_Texture
        or else M.Reflection_Texture /= M_Dart.Textures.No_Texture
      then
         Apply_Textures
           (W, Hit,
            (if Has_Image (W, M) then Cone_Footprint (Cone, R, Hit)
             else M_Dart.Textures.No_Footprint),
            M);
      end if;
      return M;
   end Material_At;

   function Material_At
     (W : World; Hit : Hit_Record; Camera_Ray : Ray)
     return Materials.Material
   is
      M : Materials.Material := Material_Of (W, Hit.Material);
   begin
      if M.Color_Texture /= M_Dart.Textures.No_Texture
        or else M.Specular_Texture /= M_Dart.Textures.No_Texture
        or else M.Reflection_Texture /= M_Dart.Textures.No_Texture
      then
         Apply_Textures
           (W, Hit,
            (if Has_Image (W, M) then Pixel_Footprint (W, Camera_Ray, Hit)
             else M_Dart.Textures.No_Footprint),
            M);
      end if;
      return M;
   end Material_At;

   procedure Apply_Maps (W : World; Hit : in out Hit_Record);
   --  Apply_Bump for a world with bump or normal maps.

   procedure Apply_Bump (W : World; Hit : in out Hit_Record) is
   begin
      if W.Bumpy then
         Apply_Maps (W, Hit);
      end if;
   end Apply_Bump;

   procedure Apply_Maps (W : World; Hit : in out Hit_Record) is
      M : constant Materials.Material := Material_Of (W, Hit.Material);
   begin
      if M.Normal_Map /= M_Dart.Textures.No_Texture then
         declare
            N  : constant Vector3D := To_Vector (Hit.Normal);
            Ng : constant Vector3D := To_Vector (Hit.Geometric_Normal);
            F  : constant Frames.Frame :=
              Frames.From_Normal_And_Tangent (N, Hit.DPDU);
            C  : constant RGB_Color := M_Dart.Textures.Evaluate
              (W.Textures, M.Normal_Map, Hit.Object_Point, Hit.UV);
            Mapped : constant Vector3D :=
              Frames.To_World (F, ConstructVector3D (2.0 * C.R - 1.0,
                                                     2.0 * C.G - 1.0,
                                                     2.0 * C.B - 1.0));
         begin
            if Length (Mapped) > 0.0
              and then (Mapped * Ng) * (N * Ng) > 0.0
            then
               Hit.Normal := To_Normal (Normalize (Mapped));
            end if;
         end;
      end if;
      if M.Bump = M_Dart.Textures.No_Texture then
         return;
      end if;
      declare
         N  : constant Vector3D := To_Vector (Hit.Normal);
         Ng : constant Vector3D := To_Vector (Hit.Geometric_Normal);
         F  : constant Frames.Frame :=
           Frames.From_Normal_And_Tangent (N, Hit.DPDU);

         --  The tangents of (u, v): dP/dv unknown is taken as N x dP/du.
         A  : constant Vector3D := Hit.DPDU;
         B  : constant Vector3D :=
           (if Length_Squared (Hit.DPDV) > 0.0 then Hit.DPDV else N ** A);
         AA : constant LARGE_FLOAT := A * A;
         AB : constant LARGE_FLOAT := A * B;
         BB : constant LARGE_FLOAT := B * B;
         Gram : constant LARGE_FLOAT := AA * BB - AB * AB;

         function UV_Step (Step : Vector3D) return Point2D is
           (if Gram > 1.0E-12 * (AA * BB) and then AA * BB > 0.0
            then ConstructPoint2D
                   (GetX (Hit.UV) + (BB * (A * Step) - AB * (B * Step)) / Gram,
                    GetY (Hit.UV) + (AA * (B * Step) - AB * (A * Step)) / Gram)
            else Hit.UV);
         --  The (u, v) a step along the surface reaches: the least-squares
         --  solution of du A + dv B = Step.

         function Height (Step : Vector3D) return LARGE_FLOAT is
           (M.Bump_Scale * M_Dart.Textures.Value
              (W.Textures, M.Bump,
               Hit.Object_Point
               + (if Hit.Placement = null then Step
                  else Transformations.Apply_Inverse
                         (Hit.Placement.all, Step)),
               UV_Step (Step)));

         H  : constant LARGE_FLOAT := LARGE_FLOAT (Bump_Step);
         GS : constant LARGE_FLOAT :=
           (Height (F.S * H) - Height (F.S * (-H))) / (2.0 * H);
         GT : constant LARGE_FLOAT :=
           (Height (F.T * H) - Height (F.T * (-H))) / (2.0 * H);
         Tilted : constant Vector3D := N - F.S * GS - F.T * GT;
         Bumped : constant Vector3D := Normalize (Tilted);
      begin
         if (Bumped * Ng) * (N * Ng) > 0.0 then
            Hit.Normal := To_Normal (Bumped);
         end if;
      end;
   end Apply_Maps;

   function Ambient_Light (W : World) return RGB_Color is
      Sum : RGB_Color := Black;
   begin
      for I in 1 .. Natural (W.Lights.Length) loop
         if W.Lights.Element (I).Kind = Lights.Ambient then
            Sum := Sum + Lights.Ambient_Radiance (W.Lights.Element (I));
         end if;
      end loop;
      return Sum;
   end Ambient_Light;

end M_Dart.Scenes;
