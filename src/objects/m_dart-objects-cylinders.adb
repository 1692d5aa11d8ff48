with M_Dart.Transformations;       use M_Dart.Transformations;
with M_Dart.Objects.Shape_Support; use M_Dart.Objects.Shape_Support;

package body M_Dart.Objects.Cylinders is

   type Cylinder_Access is access all Cylinder;

   function Create
     (Base, Top : Point3D; Radius : LARGE_FLOAT; Open : Boolean)
      return Object_Access
   is
      Result : constant Cylinder_Access := new Cylinder;
      Axis   : constant Vector3D := (Top - Base) / Distance (Base, Top);
   begin
      Result.Frame := Axis_Frame (Base, Top, Radius);
      Result.Open := Open;
      Result.Box := Union (Disk_Bounds (Base, Axis, Radius),
                           Disk_Bounds (Top, Axis, Radius));
      return Object_Access (Result);
   end Create;

   function To_Unit (Obj : Cylinder; R : Ray) return Ray is
     (Make_Ray (Apply_Inverse (Obj.Frame, R.Origin),
                Apply_Inverse (Obj.Frame, R.Direction)))
     with Inline;
   --  R in the unit cylinder's space (the same t).

   overriding function Intersect
     (Obj : Cylinder; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Hits     : Frustum_Hit_Array;
      Count    : Natural;
      Touching : Boolean;
   begin
      Frustum_Intersections (To_Unit (Obj, R), 1.0, Obj.Open, T_Min, T_Max,
                             Hits, Count, Touching);
      if Count = 0 then
         return False;
      end if;
      Hit := Frustum_Surface (Obj.Frame, 1.0, Hits (1));
      Set_Object_Properties (Obj, Hit);
      return True;
   end Intersect;

   overriding function Bounds (Obj : Cylinder) return Bounding_Box is
     (Obj.Box);

   overriding function Is_Closed (Obj : Cylinder) return Boolean is
     (not Obj.Open);

   overriding procedure Crossings
     (Obj : Cylinder; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      Hits     : Frustum_Hit_Array;
      Count    : Natural;
      Touching : Boolean;
      Hit      : Hit_Record;
   begin
      Frustum_Intersections (To_Unit (Obj, R), 1.0, Obj.Open, T_Min, T_Max,
                             Hits, Count, Touching);
      --  A tangent ray touches without crossing.
      if Touching then
         return;
      end if;
      for I in 1 .. Count loop
         Hit := Frustum_Surface (Obj.Frame, 1.0, Hits (I));
         Set_Object_Properties (Obj, Hit);
         Add (List, Hit);
      end loop;
   end Crossings;

   overriding function Contains (Obj : Cylinder; P : Point3D)
     return Boolean is
     (not Obj.Open
      and then Frustum_Contains (1.0, Apply_Inverse (Obj.Frame, P)));

end M_Dart.Objects.Cylinders;
