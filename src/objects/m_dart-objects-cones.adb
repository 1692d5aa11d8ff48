with M_Dart.Transformations;       use M_Dart.Transformations;
with M_Dart.Objects.Shape_Support; use M_Dart.Objects.Shape_Support;

package body M_Dart.Objects.Cones is

   type Cone_Access is access all Cone;

   function Create
     (Base        : Point3D;
      Base_Radius : LARGE_FLOAT;
      Top         : Point3D;
      Top_Radius  : LARGE_FLOAT;
      Open        : Boolean) return Object_Access
   is
      Result : constant Cone_Access := new Cone;
      Axis   : constant Vector3D := (Top - Base) / Distance (Base, Top);
   begin
      Result.Flipped := Base_Radius = 0.0;
      if Result.Flipped then
         Result.Frame := Axis_Frame (Top, Base, Top_Radius);
         Result.Ratio := 0.0;
      else
         Result.Frame := Axis_Frame (Base, Top, Base_Radius);
         Result.Ratio := Top_Radius / Base_Radius;
      end if;
      Result.Open := Open;
      Result.Box := Union (Disk_Bounds (Base, Axis, Base_Radius),
                           Disk_Bounds (Top, Axis, Top_Radius));
      return Object_Access (Result);
   end Create;

   function Surface_Hit (Obj : Cone; H : Frustum_Hit) return Hit_Record is
      Result : Hit_Record := Frustum_Surface (Obj.Frame, Obj.Ratio, H);
   begin
      if Obj.Flipped and then H.Part = Side then
         --  v is the height from Base, at the unit frustum's top.
         Result.UV := ConstructPoint2D (GetX (Result.UV),
                                        1.0 - GetY (Result.UV));
      end if;
      Set_Object_Properties (Obj, Result);
      return Result;
   end Surface_Hit;
   --  The complete record of H, with the cone's material.

   function To_Unit (Obj : Cone; R : Ray) return Ray is
     (Make_Ray (Apply_Inverse (Obj.Frame, R.Origin),
                Apply_Inverse (Obj.Frame, R.Direction)))
     with Inline;
   --  R in the unit cone's space (the same t).

   overriding function Intersect
     (Obj : Cone; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Hits     : Frustum_Hit_Array;
      Count    : Natural;
      Touching : Boolean;
   begin
      Frustum_Intersections (To_Unit (Obj, R), Obj.Ratio, Obj.Open, T_Min,
                             T_Max, Hits, Count, Touching);
      if Count = 0 then
         return False;
      end if;
      Hit := Surface_Hit (Obj, Hits (1));
      return True;
   end Intersect;

   overriding function Bounds (Obj : Cone) return Bounding_Box is (Obj.Box);

   overriding function Is_Closed (Obj : Cone) return Boolean is
     (not Obj.Open);

   overriding procedure Crossings
     (Obj : Cone; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      Hits     : Frustum_Hit_Array;
      Count    : Natural;
      Touching : Boolean;
   begin
      Frustum_Intersections (To_Unit (Obj, R), Obj.Ratio, Obj.Open, T_Min,
                             T_Max, Hits, Count, Touching);
      --  A tangent ray touches without crossing.
      if Touching then
         return;
      end if;
      for I in 1 .. Count loop
         Add (List, Surface_Hit (Obj, Hits (I)));
      end loop;
   end Crossings;

   overriding function Contains (Obj : Cone; P : Point3D) return Boolean is
     (not Obj.Open
      and then Frustum_Contains (Obj.Ratio, Apply_Inverse (Obj.Frame, P)));

end M_Dart.Objects.Cones;
