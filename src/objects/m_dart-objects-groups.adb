package body M_Dart.Objects.Groups is

   function Create return Group_Access is (new Group);

   procedure Add (Obj : in out Group; Child : not null Object_Access) is
      Box : constant Bounding_Box := Child.Bounds;
   begin
      Obj.Members.Append (Member'(Child, Box));
      Obj.Box := Union (Obj.Box, Box);
   end Add;

   function Length (Obj : Group) return Natural is
     (Natural (Obj.Members.Length));

   function Child (Obj : Group; Index : Positive) return Object_Access is
     (Obj.Members (Index).Child);

   overriding function Intersect
     (Obj : Group; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Nearest : LARGE_FLOAT := T_Max;
      Found   : Boolean := False;
      T0, T1  : LARGE_FLOAT;
   begin
      for M of Obj.Members loop
         if Bounding_Boxes.Hit (M.Box, R, T_Min, Nearest, T0, T1)
           and then M.Child.Intersect (R, T_Min, Nearest, Hit)
         then
            Nearest := Hit.T;
            Found := True;
         end if;
      end loop;
      if Found then
         Set_Object_Properties (Obj, Hit);
      end if;
      return Found;
   end Intersect;

   overriding function Occluded
     (Obj : Group; R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean
   is
      T0, T1 : LARGE_FLOAT;
   begin
      if not Obj.Casts_Shadows then
         return False;
      end if;
      for M of Obj.Members loop
         if Bounding_Boxes.Hit (M.Box, R, T_Min, T_Max, T0, T1)
           and then M.Child.Occluded (R, T_Min, T_Max)
         then
            return True;
         end if;
      end loop;
      return False;
   end Occluded;

   overriding function Bounds (Obj : Group) return Bounding_Box is (Obj.Box);

   overriding procedure Count_Primitives
     (Obj : Group; Objects : in out Natural; Triangles : in out Natural) is
   begin
      for M of Obj.Members loop
         M.Child.Count_Primitives (Objects, Triangles);
      end loop;
   end Count_Primitives;

end M_Dart.Objects.Groups;
