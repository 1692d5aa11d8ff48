package body M_Dart.Objects.Flat_Patches is

   function Intersect_Patch
     (Obj           : Object'Class;
      Shape         : Patch_Shape;
      Corner        : Point3D;
      Edge1, Edge2  : Vector3D;
      Normal        : Normal3D;
      R             : Ray;
      T_Min, T_Max  : LARGE_FLOAT;
      Hit           : in out Hit_Record) return Boolean
   is
      P     : constant Vector3D := R.Direction ** Edge2;
      Det   : constant LARGE_FLOAT := Edge1 * P;
      Inv   : LARGE_FLOAT;
      S, Q  : Vector3D;
      A, B, T : LARGE_FLOAT;
   begin
      if Det = 0.0 then
         --  The ray is parallel to the plane.
         return False;
      end if;
      Inv := 1.0 / Det;
      S := R.Origin - Corner;
      A := (S * P) * Inv;
      if A < 0.0 or else A > 1.0 then
         return False;
      end if;
      Q := S ** Edge1;
      B := (R.Direction * Q) * Inv;
      if B < 0.0 or else (case Shape is
                             when Parallelogram => B,
                             when Triangle      => A + B) > 1.0
      then
         return False;
      end if;
      T := (Edge2 * Q) * Inv;
      if not (T > T_Min and then T < T_Max) then
         return False;
      end if;
      Hit := (T                => T,
              Point            => Corner + Edge1 * A + Edge2 * B,
              Object_Point     => Corner + Edge1 * A + Edge2 * B,
              Placement        => null,
              Normal           => Normal,
              Geometric_Normal => Normal,
              UV               => ConstructPoint2D (A, B),
              DPDU             => Edge1,
              DPDV             => Edge2,
              Curvature        => 0.0,
              Material         => No_Material,
              Casts_Shadows    => True,
              Emitter          => No_Emitter);
      Set_Object_Properties (Obj, Hit);
      return True;
   end Intersect_Patch;

end M_Dart.Objects.Flat_Patches;
