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
      Hit : in out Hit_Record) return Boolean
   is
      --  Möller–Trumbore (1997), in double precision: Origin + t·D =
      --  P1 + u·Edge1 + v·Edge2 solved by Cramer's rule with triple
      --  products, u, v >= 0 and u + v <= 1 inside.
      P     : constant Vector3D := R.Direction ** Obj.Edge2;
      Det   : constant LARGE_FLOAT := Obj.Edge1 * P;
      Inv   : LARGE_FLOAT;
      S, Q  : Vector3D;
      U, V, T : LARGE_FLOAT;
   begin
      if Det = 0.0 then
         --  The ray is parallel to the triangle's plane.
         return False;
      end if;
      Inv := 1.0 / Det;
      S := R.Origin - Obj.P1;
      U := (S * P) * Inv;
      if U < 0.0 or else U > 1.0 then
         return False;
      end if;
      Q := S ** Obj.Edge1;
      V := (R.Direction * Q) * Inv;
      if V < 0.0 or else U + V > 1.0 then
         return False;
      end if;
      T := (Obj.Edge2 * Q) * Inv;
      if not (T > T_Min and then T < T_Max) then
         return False;
      end if;
      Hit := (T                => T,
              Point            => Obj.P1 + Obj.Edge1 * U + Obj.Edge2 * V,
              Normal           => Obj.Normal,
              Geometric_Normal => Obj.Normal,
              UV               => ConstructPoint2D (U, V),
              DPDU             => Obj.Edge1,
              Material         => No_Material,
              Casts_Shadows    => True);
      Set_Object_Properties (Obj, Hit);
      return True;
   end Intersect;

   overriding function Bounds (Obj : Triangle) return Bounding_Box is
     (Union (Make (Obj.P1, Obj.P2), Obj.P3));

end M_Dart.Objects.Triangles;
