package body M_Dart.Objects.Boxes is

   type Box_Access is access all Box;

   Big : constant LARGE_FLOAT := LARGE_FLOAT'Last;

   function Create (Min, Max : Point3D) return Object_Access is
      Result : constant Box_Access := new Box;
   begin
      Result.Extent := (Min => Min, Max => Max);
      return Object_Access (Result);
   end Create;

   type Face is record
      Normal_Axis : Axis;
      High        : Boolean;
      --  The face Max (Normal_Axis) when True, Min (Normal_Axis) when False.
   end record;

   procedure Slabs
     (Obj : Box; R : Ray; T_Near, T_Far : out LARGE_FLOAT;
      Near_Face, Far_Face : out Face; Found : out Boolean)
   is
      Min : constant Point3D := Obj.Extent.Min;
      Max : constant Point3D := Obj.Extent.Max;
      Any : Boolean := False;
   begin
      T_Near := -Big;
      T_Far := Big;
      Near_Face := (X_Axis, False);
      Far_Face := (X_Axis, True);
      Found := False;
      for A in Axis loop
         declare
            O : constant LARGE_FLOAT := Get (R.Origin, A);
            D : constant LARGE_FLOAT := Get (R.Direction, A);
            Inv, T1, T2 : LARGE_FLOAT;
         begin
            if D = 0.0 then
               --  Parallel to the slab: inside it for every t, or never.
               if O < Get (Min, A) or else O > Get (Max, A) then
                  return;
               end if;
            else
               Inv := 1.0 / D;
               T1 := (Get (Min, A) - O) * Inv;
               T2 := (Get (Max, A) - O) * Inv;
               if D < 0.0 then
                  declare
                     Swap : constant LARGE_FLOAT := T1;
                  begin
                     T1 := T2;
                     T2 := Swap;
                  end;
               end if;
               --  A ray going towards +A enters by the Min face.
               if T1 > T_Near then
                  T_Near := T1;
                  Near_Face := (A, D < 0.0);
               end if;
               if T2 < T_Far then
                  T_Far := T2;
                  Far_Face := (A, D > 0.0);
               end if;
               Any := True;
            end if;
         end;
      end loop;
      Found := Any and then T_Near <= T_Far;
   end Slabs;
   --  The slab method: the line of R is inside the box for T_Near .. T_Far,
   --  entering through Near_Face and leaving through Far_Face; Found False
   --  when it misses (or R has no direction).

   function Surface_Hit (Obj : Box; R : Ray; T : LARGE_FLOAT; F : Face)
     return Hit_Record
   is
      Min : constant Point3D := Obj.Extent.Min;
      Max : constant Point3D := Obj.Extent.Max;
      P   : constant Point3D := Point_At (R, T);
      --  The two other axes, in the order x, y, z.
      U_Axis : constant Axis := (if F.Normal_Axis = X_Axis then Y_Axis
                                 else X_Axis);
      V_Axis : constant Axis := (if F.Normal_Axis = Z_Axis then Y_Axis
                                 else Z_Axis);
      Coords : array (Axis) of LARGE_FLOAT :=
        [GetX (P), GetY (P), GetZ (P)];
      N, U_Vector, V_Vector : array (Axis) of LARGE_FLOAT :=
        [others => 0.0];

      function Fraction (A : Axis) return LARGE_FLOAT is
        (LARGE_FLOAT'Max (0.0, LARGE_FLOAT'Min (1.0,
           (Coords (A) - Get (Min, A)) / (Get (Max, A) - Get (Min, A)))));
   begin
      --  The point exactly on its face.
      Coords (F.Normal_Axis) :=
        (if F.High then Get (Max, F.Normal_Axis)
         else Get (Min, F.Normal_Axis));
      N (F.Normal_Axis) := (if F.High then 1.0 else -1.0);
      U_Vector (U_Axis) := Get (Max, U_Axis) - Get (Min, U_Axis);
      V_Vector (V_Axis) := Get (Max, V_Axis) - Get (Min, V_Axis);
      return (T                => T,
              Point            => ConstructPoint3D
                (Coords (X_Axis), Coords (Y_Axis), Coords (Z_Axis)),
              Object_Point     => ConstructPoint3D
                (Coords (X_Axis), Coords (Y_Axis), Coords (Z_Axis)),
              Placement        => null,
              Normal           => ConstructNormal3D
                (N (X_Axis), N (Y_Axis), N (Z_Axis)),
              Geometric_Normal => ConstructNormal3D
                (N (X_Axis), N (Y_Axis), N (Z_Axis)),
              UV               => ConstructPoint2D
                (Fraction (U_Axis), Fraction (V_Axis)),
              DPDU             => ConstructVector3D
                (U_Vector (X_Axis), U_Vector (Y_Axis), U_Vector (Z_Axis)),
              DPDV             => ConstructVector3D
                (V_Vector (X_Axis), V_Vector (Y_Axis), V_Vector (Z_Axis)),
              Curvature        => 0.0,
              Material         => No_Material,
              Casts_Shadows    => True,
              Emitter          => No_Emitter);
   end Surface_Hit;

   overriding function Intersect
     (Obj : Box; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      T_Near, T_Far : LARGE_FLOAT;
      Near_Face, Far_Face : Face;
      Found : Boolean;
   begin
      Slabs (Obj, R, T_Near, T_Far, Near_Face, Far_Face, Found);
      if not Found then
         return False;
      elsif T_Near > T_Min and then T_Near < T_Max then
         Hit := Surface_Hit (Obj, R, T_Near, Near_Face);
      elsif T_Far > T_Min and then T_Far < T_Max then
         Hit := Surface_Hit (Obj, R, T_Far, Far_Face);
      else
         return False;
      end if;
      Set_Object_Properties (Obj, Hit);
      return True;
   end Intersect;

   overriding function Bounds (Obj : Box) return Bounding_Box is
     (Obj.Extent);

   overriding procedure Crossings
     (Obj : Box; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      T_Near, T_Far : LARGE_FLOAT;
      Near_Face, Far_Face : Face;
      Found : Boolean;
      Hit   : Hit_Record;
   begin
      Slabs (Obj, R, T_Near, T_Far, Near_Face, Far_Face, Found);
      --  T_Near = T_Far: the line touches an edge or a corner, no crossing.
      if not Found or else T_Near = T_Far then
         return;
      end if;
      if T_Near > T_Min and then T_Near < T_Max then
         Hit := Surface_Hit (Obj, R, T_Near, Near_Face);
         Set_Object_Properties (Obj, Hit);
         Add (List, Hit);
      end if;
      if T_Far > T_Min and then T_Far < T_Max then
         Hit := Surface_Hit (Obj, R, T_Far, Far_Face);
         Set_Object_Properties (Obj, Hit);
         Add (List, Hit);
      end if;
   end Crossings;

   overriding function Contains (Obj : Box; P : Point3D) return Boolean is
     (GetX (P) > GetX (Obj.Extent.Min)
      and then GetX (P) < GetX (Obj.Extent.Max)
      and then GetY (P) > GetY (Obj.Extent.Min)
      and then GetY (P) < GetY (Obj.Extent.Max)
      and then GetZ (P) > GetZ (Obj.Extent.Min)
      and then GetZ (P) < GetZ (Obj.Extent.Max));

   procedure Faces
     (Obj  : Box;
      Face : not null access procedure
               (Corner : Point3D; Edge1, Edge2, Outward : Vector3D))
   is
      Low  : constant Point3D := Obj.Extent.Min;
      Size : constant Vector3D := Obj.Extent.Max - Obj.Extent.Min;
      DX   : constant Vector3D := ConstructVector3D (GetX (Size), 0.0, 0.0);
      DY   : constant Vector3D := ConstructVector3D (0.0, GetY (Size), 0.0);
      DZ   : constant Vector3D := ConstructVector3D (0.0, 0.0, GetZ (Size));
   begin
      Face (Low, DY, DZ, -DX);
      Face (Low + DX, DY, DZ, DX);
      Face (Low, DX, DZ, -DY);
      Face (Low + DY, DX, DZ, DY);
      Face (Low, DX, DY, -DZ);
      Face (Low + DZ, DX, DY, DZ);
   end Faces;

end M_Dart.Objects.Boxes;
