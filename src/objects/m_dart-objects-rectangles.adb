with M_Dart.Objects.Flat_Patches;

package body M_Dart.Objects.Rectangles is

   type Rectangle_Access is access all Rectangle;

   function Create (Corner : Point3D; Edge1, Edge2 : Vector3D)
     return Object_Access
   is
      Result : constant Rectangle_Access := new Rectangle;
   begin
      Result.Corner := Corner;
      Result.Edge1 := Edge1;
      Result.Edge2 := Edge2;
      Result.Normal := To_Normal (Normalize (Edge1 ** Edge2));
      return Object_Access (Result);
   end Create;

   overriding function Intersect
     (Obj : Rectangle; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean is
     (Flat_Patches.Intersect_Patch
        (Obj, Flat_Patches.Parallelogram, Obj.Corner, Obj.Edge1, Obj.Edge2,
         Obj.Normal, R, T_Min, T_Max, Hit));
   --  The parallelogram's bounds a, b in [0, 1] (Flat_Patches).

   overriding function Bounds (Obj : Rectangle) return Bounding_Box is
     (Union (Make (Obj.Corner, Obj.Corner + Obj.Edge1 + Obj.Edge2),
             Make (Obj.Corner + Obj.Edge1, Obj.Corner + Obj.Edge2)));

end M_Dart.Objects.Rectangles;
