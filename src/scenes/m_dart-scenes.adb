package body M_Dart.Scenes is

   use type Lights.Light_Kind;

   function Make_Camera
     (Description : Camera_Description; Aspect : LARGE_FLOAT)
      return Cameras.Perspective_Camera
   is
      Pinhole : constant Cameras.Perspective_Camera :=
        Cameras.Look_At (Description.Position, Description.Look_At,
                         Description.Up, Description.Fov, Aspect);
   begin
      if Description.Aperture = 0.0 then
         return Pinhole;
      end if;
      return Cameras.Thin_Lens
        (Pinhole, Description.Aperture,
         (if Description.Focus_Distance > 0.0 then Description.Focus_Distance
          else Distance (Description.Position, Description.Look_At)));
   end Make_Camera;

   function Add_Material
     (W : in out World; M : Materials.Material) return Material_Id is
   begin
      W.Materials.Append (M);
      return Material_Id (W.Materials.Length);
   end Add_Material;

   function Material_Of (W : World; Id : Material_Id)
     return Materials.Material is
     (if Id = No_Material or else Id > Natural (W.Materials.Length)
      then Materials.Default_Material
      else W.Materials.Element (Id));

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
