with M_Dart.Objects.Shape_Support; use M_Dart.Objects.Shape_Support;

package body M_Dart.Objects.Planes is

   type Plane_Access is access all Plane;

   Big : constant LARGE_FLOAT := LARGE_FLOAT'Last;

   function Create (Normal : Vector3D; Distance : LARGE_FLOAT)
     return Object_Access
   is
      Result : constant Plane_Access := new Plane;
      N      : constant Vector3D := Normalize (Normal);
   begin
      Result.Normal := To_Normal (N);
      Result.Distance := Distance / Length (Normal);
      Perpendicular_Axes (N, Result.U_Axis, Result.V_Axis);
      return Object_Access (Result);
   end Create;

   function Fraction (X : LARGE_FLOAT) return LARGE_FLOAT is
      F : constant LARGE_FLOAT := X - LARGE_FLOAT'Floor (X);
   begin
      --  x - floor (x) rounds to 1 for tiny negative x.
      return (if F >= 1.0 then 0.0 else F);
   end Fraction;
   --  X modulo 1, in [0, 1).

   function Plane_Hit (Obj : Plane; R : Ray; T : out LARGE_FLOAT)
     return Boolean
   is
      Denominator : constant LARGE_FLOAT := Obj.Normal * R.Direction;
   begin
      T := 0.0;
      if Denominator = 0.0 then
         return False;
      end if;
      T := (Obj.Distance - Obj.Normal * To_Vector (R.Origin)) / Denominator;
      return True;
   end Plane_Hit;
   --  The parameter where the line of R meets the plane; False when it is
   --  parallel.

   function Surface_Hit (Obj : Plane; R : Ray; T : LARGE_FLOAT)
     return Hit_Record
   is
      P : constant Point3D := Point_At (R, T);
   begin
      return (T                => T,
              Point            => P,
              Object_Point     => P,
              Placement        => null,
              Normal           => Obj.Normal,
              Geometric_Normal => Obj.Normal,
              UV               => ConstructPoint2D
                (Fraction (To_Vector (P) * Obj.U_Axis),
                 Fraction (To_Vector (P) * Obj.V_Axis)),
              DPDU             => Obj.U_Axis,
              DPDV             => Obj.V_Axis,
              Curvature        => 0.0,
              Material         => No_Material,
              Casts_Shadows    => True,
              Emitter          => No_Emitter);
   end Surface_Hit;

   overriding function Intersect
     (Obj : Plane; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      T : LARGE_FLOAT;
   begin
      if Plane_Hit (Obj, R, T) and then T > T_Min and then T < T_Max then
         Hit := Surface_Hit (Obj, R, T);
         Set_Object_Properties (Obj, Hit);
         return True;
      end if;
      return False;
   end Intersect;

   overriding function Bounds (Obj : Plane) return Bounding_Box is
      NX : constant LARGE_FLOAT := GetX (Obj.Normal);
      NY : constant LARGE_FLOAT := GetY (Obj.Normal);
      NZ : constant LARGE_FLOAT := GetZ (Obj.Normal);
      D  : constant LARGE_FLOAT := Obj.Distance;
   begin
      if NY = 0.0 and then NZ = 0.0 then
         return Make (ConstructPoint3D (D / NX, -Big, -Big),
                      ConstructPoint3D (D / NX, Big, Big));
      elsif NX = 0.0 and then NZ = 0.0 then
         return Make (ConstructPoint3D (-Big, D / NY, -Big),
                      ConstructPoint3D (Big, D / NY, Big));
      elsif NX = 0.0 and then NY = 0.0 then
         return Make (ConstructPoint3D (-Big, -Big, D / NZ),
                      ConstructPoint3D (Big, Big, D / NZ));
      else
         return Everything;
      end if;
   end Bounds;

   overriding procedure Crossings
     (Obj : Plane; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      T   : LARGE_FLOAT;
      Hit : Hit_Record;
   begin
      if Plane_Hit (Obj, R, T) and then T > T_Min and then T < T_Max then
         Hit := Surface_Hit (Obj, R, T);
         Set_Object_Properties (Obj, Hit);
         Add (List, Hit);
      end if;
   end Crossings;

   overriding function Contains (Obj : Plane; P : Point3D) return Boolean is
     (Obj.Normal * To_Vector (P) < Obj.Distance);

end M_Dart.Objects.Planes;
