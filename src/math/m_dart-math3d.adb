with Ada.Text_IO;

package body M_Dart.Math3D is

   function Image (Pnt : Point3D) return String is
     ("(" & StdTypes.Image (Pnt.x) & "," & StdTypes.Image (Pnt.y) & ","
      & StdTypes.Image (Pnt.z) & ")");

   function Image (Vec : Vector3D) return String is
     (Image (To_Point (Vec)));

   function Image (Nrm : Normal3D) return String is
     (Image (To_Point (To_Vector (Nrm))));

   function Image (Pnt : Point2D) return String is
     ("(" & StdTypes.Image (Pnt.x) & "," & StdTypes.Image (Pnt.y) & ")");

   procedure Put (Pnt : Point3D) is
   begin
      Ada.Text_IO.Put (Image (Pnt));
   end Put;

   procedure Put (Vec : Vector3D) is
   begin
      Ada.Text_IO.Put (Image (Vec));
   end Put;

   procedure Put (Nrm : Normal3D) is
   begin
      Ada.Text_IO.Put (Image (Nrm));
   end Put;

   procedure Put (Pnt : Point2D) is
   begin
      Ada.Text_IO.Put (Image (Pnt));
   end Put;

end M_Dart.Math3D;
