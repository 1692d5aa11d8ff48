with Ada.Unchecked_Deallocation;
with M_Dart.Objects.Instances;

package body M_Dart.Objects.Groups is

   use type Acceleration.Method;

   procedure Drop_Structure (Obj : in out Group);
   --  Free the structure, if any, and go back to the linear search.

   procedure Drop_Structure (Obj : in out Group) is
   begin
      Acceleration.Hierarchies.Clear (Obj.Tree);
      Acceleration.Grids.Clear (Obj.Cells);
      Obj.Method := Acceleration.None;
   end Drop_Structure;

   function Create return Group_Access is (new Group);

   procedure Add (Obj : in out Group; Child : not null Object_Access) is
      Box : constant Bounding_Box := Child.Bounds;
   begin
      if Obj.Method /= Acceleration.None then
         Drop_Structure (Obj);
      end if;
      Obj.Members.Append (Member'(Child, Box));
      Obj.Box := Union (Obj.Box, Box);
   end Add;

   ----------------
   -- Accelerate --
   ----------------

   Pass : Natural := 0;
   --  The number of calls of Accelerate so far: each marks the groups it
   --  has seen with its own number, so that a group shared by many
   --  instances is visited once per call (and a group that would contain
   --  itself does not loop).  Accelerate is never called concurrently.

   procedure Visit
     (Obj : in out Group'Class; How : Acceleration.Method; This : Positive);
   --  Accelerate Obj and the groups nested in it, unless pass This has
   --  seen Obj already.

   procedure Visit
     (Obj : in out Group'Class; How : Acceleration.Method; This : Positive)
   is
   begin
      if Obj.Visited = This then
         return;
      end if;
      Obj.Visited := This;
      --  The nested groups first: through any chain of instances.
      for M of Obj.Members loop
         declare
            Inner : Object_Access := M.Child;
         begin
            while Inner.all in Instances.Instance'Class loop
               Inner := Instances.Geometry (Instances.Instance'Class
                                              (Inner.all));
            end loop;
            if Inner.all in Group'Class then
               Visit (Group'Class (Inner.all), How, This);
            end if;
         end;
      end loop;
      if How = Acceleration.None then
         Drop_Structure (Group (Obj));
      elsif Obj.Method /= How then
         --  (A structure How built before, with no Add since, is kept.)
         Drop_Structure (Group (Obj));
         declare
            type Object_Array_Access is access Acceleration.Object_Array;
            procedure Free is new Ada.Unchecked_Deallocation
              (Acceleration.Object_Array, Object_Array_Access);
            Children : Object_Array_Access :=
              new Acceleration.Object_Array (1 .. Obj.Length);
            --  On the heap: a scene may have millions of members.
         begin
            for I in Children'Range loop
               Children (I) := Obj.Members (I).Child;
            end loop;
            case How is
               when Acceleration.BVH =>
                  Acceleration.Hierarchies.Build (Obj.Tree, Children.all);
               when Acceleration.Grid =>
                  Acceleration.Grids.Build (Obj.Cells, Children.all);
               when Acceleration.None =>
                  null;
            end case;
            Free (Children);
         exception
            when others =>
               Free (Children);
               Drop_Structure (Group (Obj));
               raise;
         end;
         Obj.Method := How;
      end if;
   end Visit;

   procedure Accelerate (Obj : in out Group; How : Acceleration.Method) is
   begin
      Pass := (if Pass = Natural'Last then 1 else Pass + 1);
      Visit (Group'Class (Obj), How, Pass);
   end Accelerate;

   function Acceleration_Method (Obj : Group) return Acceleration.Method is
     (Obj.Method);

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
      case Obj.Method is
         when Acceleration.BVH =>
            Found := Acceleration.Hierarchies.Intersect
              (Obj.Tree, R, T_Min, T_Max, Hit);
         when Acceleration.Grid =>
            Found := Acceleration.Grids.Intersect
              (Obj.Cells, R, T_Min, T_Max, Hit);
         when Acceleration.None =>
            --  Element, not "for ... of": the loop runs per ray in every
            --  task, and the iterator would write the vector's shared
            --  tampering counter.
            for I in 1 .. Natural (Obj.Members.Length) loop
               declare
                  M : constant Member := Obj.Members.Element (I);
               begin
                  if Bounding_Boxes.Hit (M.Box, R, T_Min, Nearest, T0, T1)
                    and then M.Child.Intersect (R, T_Min, Nearest, Hit)
                  then
                     Nearest := Hit.T;
                     Found := True;
                  end if;
               end;
            end loop;
      end case;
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
      case Obj.Method is
         when Acceleration.BVH =>
            return Acceleration.Hierarchies.Occluded
              (Obj.Tree, R, T_Min, T_Max);
         when Acceleration.Grid =>
            return Acceleration.Grids.Occluded (Obj.Cells, R, T_Min, T_Max);
         when Acceleration.None =>
            null;
      end case;
      for I in 1 .. Natural (Obj.Members.Length) loop
         declare
            M : constant Member := Obj.Members.Element (I);
         begin
            if Bounding_Boxes.Hit (M.Box, R, T_Min, T_Max, T0, T1)
              and then M.Child.Occluded (R, T_Min, T_Max)
            then
               return True;
            end if;
         end;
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
