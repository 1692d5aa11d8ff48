with Ada.Numerics.Generic_Elementary_Functions;

package body M_Dart.Cameras is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   function Look_At
     (Position : Point3D;
      Target   : Point3D;
      Up       : Vector3D;
      Fov      : LARGE_FLOAT;
      Aspect   : LARGE_FLOAT) return Pinhole_Camera
   is
      Forward : constant Vector3D := Normalize (Target - Position);
      Right   : constant Vector3D := Normalize (Forward ** Up);
      True_Up : constant Vector3D := Right ** Forward;
      Half_H  : constant LARGE_FLOAT :=
        Elementary.Tan (Fov * MyPI / 360.0);
   begin
      return (Eye         => Position,
              Forward     => Forward,
              Right       => Right,
              Up          => True_Up,
              Half_Width  => Half_H * Aspect,
              Half_Height => Half_H,
              Lens_Radius    => 0.0,
              Focus_Distance => 1.0);
   end Look_At;

   function Thin_Lens
     (Camera         : Perspective_Camera;
      Aperture       : LARGE_FLOAT;
      Focus_Distance : LARGE_FLOAT) return Perspective_Camera is
     ((Camera with delta Lens_Radius => Aperture,
                         Focus_Distance => Focus_Distance));

   function Generate_Ray
     (Camera : Pinhole_Camera; U, V : LARGE_FLOAT; Lens_U, Lens_V : LARGE_FLOAT)
      return Ray
   is
      Through : constant Vector3D :=
        Camera.Forward
        + Camera.Right * ((2.0 * U - 1.0) * Camera.Half_Width)
        + Camera.Up * ((1.0 - 2.0 * V) * Camera.Half_Height);
      --  Unnormalized, with unit length along Forward.
      A : constant LARGE_FLOAT := 2.0 * Lens_U - 1.0;
      B : constant LARGE_FLOAT := 2.0 * Lens_V - 1.0;
      R, Phi : LARGE_FLOAT;
   begin
      if Camera.Lens_Radius = 0.0 then
         return Make_Ray (Camera.Eye, Normalize (Through));
      end if;
      --  Shirley and Chiu's concentric map of the square to the disk.
      if A = 0.0 and then B = 0.0 then
         R := 0.0;
         Phi := 0.0;
      elsif abs A > abs B then
         R := A;
         Phi := MyPI_Quart * (B / A);
      else
         R := B;
         Phi := MyPI_Half - MyPI_Quart * (A / B);
      end if;
      declare
         Lens_Point : constant Point3D :=
           Camera.Eye
           + Camera.Right * (Camera.Lens_Radius * R * Elementary.Cos (Phi))
           + Camera.Up * (Camera.Lens_Radius * R * Elementary.Sin (Phi));
         Focus      : constant Point3D :=
           Camera.Eye + Through * Camera.Focus_Distance;
      begin
         return Make_Ray (Lens_Point, Normalize (Focus - Lens_Point));
      end;
   end Generate_Ray;

   function Generate_Ray (Camera : Pinhole_Camera; U, V : LARGE_FLOAT)
     return Ray
   is
      Direction : constant Vector3D :=
        Camera.Forward
        + Camera.Right * ((2.0 * U - 1.0) * Camera.Half_Width)
        + Camera.Up * ((1.0 - 2.0 * V) * Camera.Half_Height);
   begin
      return Make_Ray (Camera.Eye, Normalize (Direction));
   end Generate_Ray;

end M_Dart.Cameras;
