with M_Dart.Objects.Flat_Patches;

package body M_Dart.Objects.Triangles is

   type Triangle_Access is access all Triangle;

   function Create (P1, P2, P3 : Point3D) return Object_Access is
      Result : constant Triangle_Access := new Triangle;
   begin
      Result.P1 := P1;
      Result.P2 := P2;
      Result.P3 := P3;
      Result.Edge1 := P2 - P1;
      Result.Edge2 := P3 - P1;
      Result.Normal := To_Normal (Normalize (Result.Edge1 ** Result.Edge2));
      return Object_Access (Result);
   end Create;

   overriding function Intersect
     (Obj : Triangle; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean is
     (Flat_Patches.Intersect_Patch
        (Obj, Flat_Patches.Triangle, Obj.P1, Obj.Edge1, Obj.Edge2,
         Obj.Normal, R, T_Min, T_Max, Hit));
   --  P1 + u·Edge1 + v·Edge2 with u, v >= 0 and u + v <= 1 inside
   --  (Flat_Patches).

   overriding function Bounds (Obj : Triangle) return Bounding_Box is
     (Union (Make (Obj.P1, Obj.P2), Obj.P3));

end M_Dart.Objects.Triangles;
