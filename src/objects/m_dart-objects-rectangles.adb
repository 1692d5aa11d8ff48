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
      Hit : in out Hit_Record) return Boolean
   is
      --  Möller–Trumbore with the parallelogram's bounds a, b in [0, 1]:
      --  Origin + t·D = Corner + a·Edge1 + b·Edge2 by Cramer's rule.
      P     : constant Vector3D := R.Direction ** Obj.Edge2;
      Det   : constant LARGE_FLOAT := Obj.Edge1 * P;
      Inv   : LARGE_FLOAT;
      S, Q  : Vector3D;
      A, B, T : LARGE_FLOAT;
   begin
      if Det = 0.0 then
         --  The ray is parallel to the plane.
         return False;
      end if;
      Inv := 1.0 / Det;
      S := R.Origin - Obj.Corner;
      A := (S * P) * Inv;
      if A < 0.0 or else A > 1.0 then
         return False;
      end if;
      Q := S ** Obj.Edge1;
      B := (R.Direction * Q) * Inv;
      if B < 0.0 or else B > 1.0 then
         return False;
      end if;
      T := (Obj.Edge2 * Q) * Inv;
      if not (T > T_Min and then T < T_Max) then
         return False;
      end if;
      Hit := (T                => T,
              Point            => Obj.Corner + Obj.Edge1 * A + Obj.Edge2 * B,
              Normal           => Obj.Normal,
              Geometric_Normal => Obj.Normal,
              UV               => ConstructPoint2D (A, B),
              DPDU             => Obj.Edge1,
              Material         => No_Material,
              Casts_Shadows    => True);
      Set_Object_Properties (Obj, Hit);
      return True;
   end Intersect;

   overriding function Bounds (Obj : Rectangle) return Bounding_Box is
     (Union (Make (Obj.Corner, Obj.Corner + Obj.Edge1 + Obj.Edge2),
             Make (Obj.Corner + Obj.Edge1, Obj.Corner + Obj.Edge2)));

end M_Dart.Objects.Rectangles;
