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
              Half_Height => Half_H);
   end Look_At;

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
