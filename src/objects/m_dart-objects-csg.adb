with M_Dart.Objects.Instances;

package body M_Dart.Objects.CSG is

   Big : constant LARGE_FLOAT := LARGE_FLOAT'Last;

   type CSG_Access is access all CSG_Object;

   -------------------------
   -- Creation and bounds --
   -------------------------

   function Solid_Bounds (Box : Bounding_Box) return Bounding_Box is
     (if Is_Empty (Box) or else Is_Finite (Box) then Box else Everything);
   --  A box that holds the solid, not only the surface: a plane's bounds
   --  hold its surface but not the half-space behind it.

   function Has_Inner_Surfaces (Obj : Object'Class) return Boolean;
   --  Whether the crossings of Obj may include surfaces that neither enter
   --  nor leave it (a union, seen through any instances and CSG nodes).

   function Has_Inner_Surfaces (Obj : Object'Class) return Boolean is
   begin
      if Obj in CSG_Object'Class then
         return CSG_Object'Class (Obj).Inner;
      elsif Obj in Instances.Instance'Class then
         return Has_Inner_Surfaces
           (Instances.Instance'Class (Obj).Geometry.all);
      else
         return False;
      end if;
   end Has_Inner_Surfaces;

   function Create (Op : Operation; Operands : Object_Array)
     return Object_Access
   is
      Result : constant CSG_Access := new CSG_Object (Operands'Length);
   begin
      Result.Op := Op;
      Result.Operands := Operands;
      Result.Inner := Op = Union;
      for I in 1 .. Result.Count loop
         Result.Solids (I) := Solid_Bounds (Result.Operands (I).Bounds);
         Result.Layered (I) := Has_Inner_Surfaces (Result.Operands (I).all);
         Result.Inner := Result.Inner or else Result.Layered (I);
      end loop;
      case Op is
         when Union | Merge =>
            Result.Box := Empty;
            for O of Result.Operands loop
               Result.Box := Union (Result.Box, O.Bounds);
            end loop;
         when Intersection =>
            Result.Box := Everything;
            for S of Result.Solids loop
               Result.Box := Intersection (Result.Box, S);
            end loop;
         when Difference =>
            Result.Box := Result.Solids (1);
      end case;
      return Object_Access (Result);
   end Create;

   function Op (Obj : CSG_Object) return Operation is (Obj.Op);

   overriding function Bounds (Obj : CSG_Object) return Bounding_Box is
     (Obj.Box);

   function May_Meet
     (Box : Bounding_Box; R : Ray; T_Min, T_Max : LARGE_FLOAT)
      return Boolean;
   --  False only when R surely misses Box for t in [T_Min, T_Max].

   function May_Meet
     (Box : Bounding_Box; R : Ray; T_Min, T_Max : LARGE_FLOAT)
      return Boolean
   is
      T0, T1 : LARGE_FLOAT;
   begin
      if Is_Empty (Box) then
         return False;
      elsif not Is_Finite (Box) then
         return True;
      else
         return Hit (Box, R, T_Min, T_Max, T0, T1);
      end if;
   end May_Meet;

   ------------------------------
   -- Operand states by probes --
   ------------------------------

   function Is_Finite (T : LARGE_FLOAT) return Boolean is
     (T > -Big and then T < Big) with Inline;

   function Inside_Between
     (Operand : Object'Class; Solid : Bounding_Box; R : Ray;
      Low, High : LARGE_FLOAT) return Boolean;
   --  Whether Operand contains the points of R for t in (Low, High), where
   --  its state does not change: Contains at one finite t of the interval,
   --  inside Solid where Solid is finite (so that neither an open end nor
   --  a huge t makes a huge point).

   function Inside_Between
     (Operand : Object'Class; Solid : Bounding_Box; R : Ray;
      Low, High : LARGE_FLOAT) return Boolean
   is
      Lo : LARGE_FLOAT := Low;
      Hi : LARGE_FLOAT := High;
      T  : LARGE_FLOAT;
   begin
      if Is_Empty (Solid) then
         return False;
      elsif Is_Finite (Solid) then
         --  The solid lies in its box: outside it, nothing is contained.
         if not Hit (Solid, R, Low, High, Lo, Hi) then
            return False;
         end if;
      end if;
      if Is_Finite (Lo) and then Is_Finite (Hi) then
         T := Lo / 2.0 + Hi / 2.0;
      elsif Is_Finite (Lo) then
         T := (if Lo > Big / 4.0 then Lo
               else Lo + LARGE_FLOAT'Max (1.0, abs Lo));
      elsif Is_Finite (Hi) then
         T := (if Hi < -Big / 4.0 then Hi
               else Hi - LARGE_FLOAT'Max (1.0, abs Hi));
      else
         T := 0.0;
      end if;
      return Operand.Contains (Point_At (R, T));
   end Inside_Between;

   ----------------------------------------
   -- The walk along the merged crossings --
   ----------------------------------------

   Merge_Capacity : constant := 2 * Max_Crossings;
   --  The most operand crossings one walk keeps (farthest dropped).

   type Tagged_Crossing is record
      Hit          : Hit_Record;
      Operand      : Positive;
      --  Which operand the crossing belongs to.
      Inside_After : Boolean;
      --  The operand's state just beyond the crossing.
   end record;

   type Tagged_Array is array (1 .. Merge_Capacity) of Tagged_Crossing;
   pragma Suppress_Initialization (Tagged_Array);
   --  Only the first Count items are ever read: filling 128 default hit
   --  records on every ray would cost more than the walk itself.

   type Merged_List is record
      Count : Natural range 0 .. Merge_Capacity := 0;
      Items : Tagged_Array;
      Cut   : LARGE_FLOAT := Infinity;
      --  The list is complete for t < Cut: crossings were dropped (here,
      --  or by an operand whose own list was full) from Cut on.
   end record;
   --  The operands' crossings sorted by T.

   procedure Insert (List : in out Merged_List; Item : Tagged_Crossing);
   --  Insert Item at its place by T, dropping the farthest when full.

   procedure Insert (List : in out Merged_List; Item : Tagged_Crossing) is
      Position : Positive := List.Count + 1;
   begin
      if List.Count = Merge_Capacity then
         if Item.Hit.T >= List.Items (Merge_Capacity).Hit.T then
            List.Cut := LARGE_FLOAT'Min (List.Cut, Item.Hit.T);
            return;
         end if;
         List.Cut := LARGE_FLOAT'Min
           (List.Cut, List.Items (Merge_Capacity).Hit.T);
         Position := Merge_Capacity;
      else
         List.Count := List.Count + 1;
      end if;
      while Position > 1 and then List.Items (Position - 1).Hit.T > Item.Hit.T
      loop
         List.Items (Position) := List.Items (Position - 1);
         Position := Position - 1;
      end loop;
      List.Items (Position) := Item;
   end Insert;

   type Walk_Mode is (All_Crossings, First_Crossing, First_Shadowing);
   --  Collect every crossing of the result into List, or stop at the first
   --  (that casts shadows) and return it in First.

   procedure Walk
     (Obj   : CSG_Object; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Mode  : Walk_Mode;
      List  : in out Crossing_List;
      First : in out Hit_Record;
      Found : out Boolean)
     with Pre => Obj.Op /= Union;
   --  The crossings of the boundary of a merge, intersection or
   --  difference: gather each operand's crossings once, then keep each
   --  operand's state along the merged list.

   procedure Walk
     (Obj   : CSG_Object; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Mode  : Walk_Mode;
      List  : in out Crossing_List;
      First : in out Hit_Record;
      Found : out Boolean)
   is
      Inside       : Flag_Array (1 .. Obj.Count) := [others => False];
      Inside_Count : Natural := 0;
      Merged       : Merged_List;
      Local        : Crossing_List;
      pragma Suppress_Initialization (Local);
      --  Count is set before each use; only Items 1 .. Count are read.
      State        : Boolean;
   begin
      Found := False;
      for I in 1 .. Obj.Count loop
         Local.Count := 0;
         if May_Meet (Obj.Solids (I), R, T_Min, T_Max) then
            Obj.Operands (I).Crossings (R, T_Min, T_Max, Local);
         end if;
         if Local.Count = 0 then
            State := Inside_Between
              (Obj.Operands (I).all, Obj.Solids (I), R, T_Min, T_Max);
            --  A constant operand may decide the result along the whole
            --  interval: then there is no boundary to find.
            case Obj.Op is
               when Union | Merge =>
                  if State then
                     return;
                  end if;
               when Intersection =>
                  if not State then
                     return;
                  end if;
               when Difference =>
                  if State = (I > 1) then
                     return;
                  end if;
            end case;
         elsif Obj.Layered (I) then
            State := Inside_Between
              (Obj.Operands (I).all, Obj.Solids (I), R,
               T_Min, Local.Items (1).T);
            for K in 1 .. Local.Count loop
               Insert (Merged,
                       (Hit          => Local.Items (K),
                        Operand      => I,
                        Inside_After => Inside_Between
                          (Obj.Operands (I).all, Obj.Solids (I), R,
                           Local.Items (K).T,
                           (if K < Local.Count then Local.Items (K + 1).T
                            else T_Max))));
            end loop;
         else
            State := not Entering (Local.Items (1), R);
            for K in 1 .. Local.Count loop
               Insert (Merged,
                       (Hit          => Local.Items (K),
                        Operand      => I,
                        Inside_After => Entering (Local.Items (K), R)));
            end loop;
         end if;
         if Local.Count = Max_Crossings then
            Merged.Cut := LARGE_FLOAT'Min
              (Merged.Cut, Local.Items (Max_Crossings).T);
         end if;
         Inside (I) := State;
         if State then
            Inside_Count := Inside_Count + 1;
         end if;
      end loop;

      for K in 1 .. Merged.Count loop
         declare
            C      : Tagged_Crossing renames Merged.Items (K);
            I      : constant Positive := C.Operand;
            Others_In : constant Natural :=
              Inside_Count - (if Inside (I) then 1 else 0);
            --  How many of the other operands are inside here.
            Keep   : Boolean;
            Hit    : Hit_Record;
         begin
            exit when C.Hit.T >= Merged.Cut;
            case Obj.Op is
               when Union | Merge =>
                  Keep := Others_In = 0;
               when Intersection =>
                  Keep := Others_In = Obj.Count - 1;
               when Difference =>
                  Keep := (if I = 1 then Others_In = 0
                           else Inside (1) and then Others_In = 1);
            end case;
            if Inside (I) /= C.Inside_After then
               Inside (I) := C.Inside_After;
               Inside_Count := (if C.Inside_After then Inside_Count + 1
                                else Inside_Count - 1);
            end if;
            if Keep then
               Hit := C.Hit;
               if Obj.Op = Difference and then I > 1 then
                  Hit.Normal := -Hit.Normal;
                  Hit.Geometric_Normal := -Hit.Geometric_Normal;
               end if;
               Set_Object_Properties (Obj, Hit);
               case Mode is
                  when All_Crossings =>
                     Add (List, Hit);
                     Found := True;
                  when First_Crossing =>
                     First := Hit;
                     Found := True;
                     return;
                  when First_Shadowing =>
                     if Hit.Casts_Shadows then
                        First := Hit;
                        Found := True;
                        return;
                     end if;
               end case;
            end if;
         end;
      end loop;
   end Walk;

   ---------------------------
   -- The object operations --
   ---------------------------

   overriding function Intersect
     (Obj : CSG_Object; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Found   : Boolean := False;
      Nearest : LARGE_FLOAT := T_Max;
      Unused  : Crossing_List;
      pragma Suppress_Initialization (Unused);
      --  Walk in First_Crossing mode never touches it.
   begin
      if not May_Meet (Obj.Box, R, T_Min, T_Max) then
         return False;
      end if;
      if Obj.Op = Union then
         for I in 1 .. Obj.Count loop
            if May_Meet (Obj.Solids (I), R, T_Min, Nearest)
              and then Obj.Operands (I).Intersect (R, T_Min, Nearest, Hit)
            then
               Nearest := Hit.T;
               Found := True;
            end if;
         end loop;
         if Found then
            Set_Object_Properties (Obj, Hit);
         end if;
      else
         Walk (Obj, R, T_Min, T_Max, First_Crossing, Unused, Hit, Found);
      end if;
      return Found;
   end Intersect;

   overriding function Occluded
     (Obj : CSG_Object; R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean
   is
      Found  : Boolean;
      Unused : Crossing_List;
      pragma Suppress_Initialization (Unused);
      --  Walk in First_Shadowing mode never touches it.
      Hit    : Hit_Record;
   begin
      if not Obj.Casts_Shadows
        or else not May_Meet (Obj.Box, R, T_Min, T_Max)
      then
         return False;
      end if;
      if Obj.Op = Union then
         for I in 1 .. Obj.Count loop
            if May_Meet (Obj.Solids (I), R, T_Min, T_Max)
              and then Obj.Operands (I).Occluded (R, T_Min, T_Max)
            then
               return True;
            end if;
         end loop;
         return False;
      end if;
      Walk (Obj, R, T_Min, T_Max, First_Shadowing, Unused, Hit, Found);
      return Found;
   end Occluded;

   overriding procedure Crossings
     (Obj : CSG_Object; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      Local  : Crossing_List;
      pragma Suppress_Initialization (Local);
      --  Count is set before each use; only Items 1 .. Count are read.
      Hit    : Hit_Record;
      Found  : Boolean;
   begin
      if not May_Meet (Obj.Box, R, T_Min, T_Max) then
         return;
      end if;
      if Obj.Op = Union then
         for I in 1 .. Obj.Count loop
            if May_Meet (Obj.Solids (I), R, T_Min, T_Max) then
               Local.Count := 0;
               Obj.Operands (I).Crossings (R, T_Min, T_Max, Local);
               for K in 1 .. Local.Count loop
                  Hit := Local.Items (K);
                  Set_Object_Properties (Obj, Hit);
                  Add (List, Hit);
               end loop;
            end if;
         end loop;
      else
         Walk (Obj, R, T_Min, T_Max, All_Crossings, List, Hit, Found);
      end if;
   end Crossings;

   overriding function Contains (Obj : CSG_Object; P : Point3D)
     return Boolean is
   begin
      case Obj.Op is
         when Union | Merge =>
            return (for some O of Obj.Operands => O.Contains (P));
         when Intersection =>
            return (for all O of Obj.Operands => O.Contains (P));
         when Difference =>
            return Obj.Operands (1).Contains (P)
              and then (for all I in 2 .. Obj.Count =>
                          not Obj.Operands (I).Contains (P));
      end case;
   end Contains;

   overriding function Kind_Name (Obj : CSG_Object) return String is
     (case Obj.Op is
         when Union        => "union",
         when Merge        => "merge",
         when Intersection => "intersection",
         when Difference   => "difference");

   overriding procedure Count_Primitives
     (Obj : CSG_Object; Objects : in out Natural;
      Triangles : in out Natural) is
   begin
      for O of Obj.Operands loop
         O.Count_Primitives (Objects, Triangles);
      end loop;
   end Count_Primitives;

end M_Dart.Objects.CSG;
