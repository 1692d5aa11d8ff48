package body M_Dart.Objects.Instances is

   Sqrt_Third : constant := 0.57735_02691_89625_76450_91487_80502;
   --  The coordinates of a unit vector along (1, 1, 1): its image's length
   --  is the placement's scale (exact for uniform scales).

   type Instance_Access is access all Instance;

   function Create
     (Geometry : not null Object_Access; Placement : Transformation)
      return Object_Access
   is
      Result : constant Instance_Access := new Instance;
   begin
      Result.Geometry := Geometry;
      Result.Placement := Placement;
      Result.Box := Transform (Placement, Geometry.Bounds);
      return Object_Access (Result);
   end Create;

   function Geometry (Obj : Instance) return Object_Access is (Obj.Geometry);
   function Placement (Obj : Instance) return Transformation is
     (Obj.Placement);

   function To_Local (Obj : Instance; R : Ray) return Ray is
     (Make_Ray (Apply_Inverse (Obj.Placement, R.Origin),
                Apply_Inverse (Obj.Placement, R.Direction)))
     with Inline;

   function To_Parent (Obj : Instance; Hit : Hit_Record; R : Ray)
     return Hit_Record
   is
      Result : Hit_Record := Hit;
   begin
      Result.Point := Point_At (R, Hit.T);
      Result.Normal := Normalize (Apply (Obj.Placement, Hit.Normal));
      Result.Geometric_Normal :=
        Normalize (Apply (Obj.Placement, Hit.Geometric_Normal));
      Result.DPDU := Apply (Obj.Placement, Hit.DPDU);
      Result.DPDV := Apply (Obj.Placement, Hit.DPDV);
      if Hit.Curvature > 0.0 then
         --  1 / radius shrinks as the placement's scale grows.
         Result.Curvature := Hit.Curvature
           / Length (Apply (Obj.Placement, ConstructVector3D
                              (Sqrt_Third, Sqrt_Third, Sqrt_Third)));
      end if;
      if Result.Placement = null then
         Result.Placement := Obj.Placement'Unchecked_Access;
      end if;
      Set_Object_Properties (Obj, Result);
      return Result;
   end To_Parent;

   overriding function Intersect
     (Obj : Instance; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Local : Hit_Record;
   begin
      if Obj.Geometry.Intersect (To_Local (Obj, R), T_Min, T_Max, Local) then
         Hit := To_Parent (Obj, Local, R);
         return True;
      end if;
      return False;
   end Intersect;

   overriding function Occluded
     (Obj : Instance; R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean is
     (Obj.Casts_Shadows
      and then Obj.Geometry.Occluded (To_Local (Obj, R), T_Min, T_Max));

   overriding function Bounds (Obj : Instance) return Bounding_Box is
     (Obj.Box);

   overriding function Is_Closed (Obj : Instance) return Boolean is
     (Obj.Geometry.Is_Closed);

   overriding procedure Crossings
     (Obj : Instance; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      Local : Crossing_List;
   begin
      Obj.Geometry.Crossings (To_Local (Obj, R), T_Min, T_Max, Local);
      for I in 1 .. Local.Count loop
         Add (List, To_Parent (Obj, Local.Items (I), R));
      end loop;
   end Crossings;

   overriding function Contains (Obj : Instance; P : Point3D) return Boolean
   is (Obj.Geometry.Contains (Apply_Inverse (Obj.Placement, P)));

   overriding function Kind_Name (Obj : Instance) return String is
     (Obj.Geometry.Kind_Name);

   overriding procedure Count_Primitives
     (Obj : Instance; Objects : in out Natural; Triangles : in out Natural) is
   begin
      Obj.Geometry.Count_Primitives (Objects, Triangles);
   end Count_Primitives;

end M_Dart.Objects.Instances;
