with Ada.Numerics.Generic_Elementary_Functions;

package body M_Dart.Objects.Spheres is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   function Create return Object_Access is (new Sphere);

   procedure Roots
     (R : Ray; Near, Far : out LARGE_FLOAT; Count : out Natural)
   is
      O      : constant Vector3D := To_Vector (R.Origin);
      D      : constant Vector3D := R.Direction;
      A      : constant LARGE_FLOAT := Length_Squared (D);
      Half_B : constant LARGE_FLOAT := O * D;
      C      : constant LARGE_FLOAT := Length_Squared (O) - 1.0;
      L      : constant Vector3D := O - D * (Half_B / A);
      Disc   : constant LARGE_FLOAT := A * (1.0 - Length_Squared (L));
      Q      : LARGE_FLOAT;
   begin
      Near := 0.0;
      Far := 0.0;
      Count := 0;
      if Disc < 0.0 then
         return;
      end if;
      Q := -(Half_B + (if Half_B >= 0.0 then 1.0 else -1.0)
                      * Elementary.Sqrt (Disc));
      Count := 2;
      if Q /= 0.0 then
         Near := LARGE_FLOAT'Min (Q / A, C / Q);
         Far := LARGE_FLOAT'Max (Q / A, C / Q);
      end if;
   end Roots;

   function Sphere_DPDV (X, Y, Z : LARGE_FLOAT) return Vector3D is
      Rho : constant LARGE_FLOAT := Elementary.Sqrt (X * X + Z * Z);
   begin
      --  v = acos (-y) / pi: the point moves by pi (-y x / rho, rho,
      --  -y z / rho) per unit of v (zero at the poles: unknown there).
      return (if Rho > 0.0
              then ConstructVector3D (-MyPI * Y * X / Rho, MyPI * Rho,
                                      -MyPI * Y * Z / Rho)
              else Zero_Vector);
   end Sphere_DPDV;

   function Surface_Hit (R : Ray; T : LARGE_FLOAT) return Hit_Record is
      P : constant Point3D := Point_At (R, T);
      X : constant LARGE_FLOAT := GetX (P);
      Y : constant LARGE_FLOAT := GetY (P);
      Z : constant LARGE_FLOAT := GetZ (P);
      --  The point is on the sphere up to rounding: normalize it.
      N : constant Normal3D := Normalize (To_Normal (To_Vector (P)));
   begin
      return (T                => T,
              Point            => P,
              Object_Point     => P,
              Placement        => null,
              Normal           => N,
              Geometric_Normal => N,
              UV               => ConstructPoint2D
                ((if X = 0.0 and then Z = 0.0 then 0.5
                  else 0.5 + Elementary.Arctan (X, Z) * MyPI2_Inv),
                 Elementary.Arccos
                   (LARGE_FLOAT'Max (-1.0, LARGE_FLOAT'Min (1.0, -Y)))
                 * MyPI_Inv),
              DPDU             => ConstructVector3D (MyPI2 * Z, 0.0,
                                                     -MyPI2 * X),
              DPDV             => Sphere_DPDV (X, Y, Z),
              Curvature        => 1.0,
              Material         => No_Material,
              Casts_Shadows    => True,
              Emitter          => No_Emitter);
   end Surface_Hit;

   overriding function Intersect
     (Obj : Sphere; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Near, Far : LARGE_FLOAT;
      Count     : Natural;
      T         : LARGE_FLOAT;
   begin
      Roots (R, Near, Far, Count);
      if Count = 0 then
         return False;
      elsif Near > T_Min and then Near < T_Max then
         T := Near;
      elsif Far > T_Min and then Far < T_Max then
         T := Far;
      else
         return False;
      end if;
      Hit := Surface_Hit (R, T);
      Set_Object_Properties (Obj, Hit);
      return True;
   end Intersect;

   overriding function Bounds (Obj : Sphere) return Bounding_Box is
     (Make (ConstructPoint3D (-1.0, -1.0, -1.0),
            ConstructPoint3D (1.0, 1.0, 1.0)));

   overriding procedure Crossings
     (Obj : Sphere; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      Near, Far : LARGE_FLOAT;
      Count     : Natural;
      Hit       : Hit_Record;
      T         : LARGE_FLOAT;
   begin
      Roots (R, Near, Far, Count);
      --  A tangent ray (Near = Far) touches without crossing.
      if Count = 0 or else Near = Far then
         return;
      end if;
      for I in 1 .. 2 loop
         T := (if I = 1 then Near else Far);
         if T > T_Min and then T < T_Max then
            Hit := Surface_Hit (R, T);
            Set_Object_Properties (Obj, Hit);
            Add (List, Hit);
         end if;
      end loop;
   end Crossings;

   overriding function Contains (Obj : Sphere; P : Point3D) return Boolean is
     (Distance_Squared_Org (P) < 1.0);

end M_Dart.Objects.Spheres;
