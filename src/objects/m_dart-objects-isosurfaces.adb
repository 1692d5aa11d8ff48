with Ada.Numerics;
with Ada.Numerics.Generic_Elementary_Functions;
with M_Dart.Objects.Shape_Support; use M_Dart.Objects.Shape_Support;

package body M_Dart.Objects.Isosurfaces is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   Huge : constant LARGE_FLOAT := 1.0E300;

   function Pops (Op : Opcode) return Natural is
     (case Op is
         when Push_Constant | Push_X | Push_Y | Push_Z => 0,
         when Add | Subtract | Multiply | Divide | Atan2 | Min | Max
            | Pow => 2,
         when others => 1);
   --  The values Op takes from the stack (it always pushes one).

   function Stack_Need (Code : Program) return Integer is
      Depth : Natural := 0;
      Most  : Natural := 0;
   begin
      for I of Code loop
         if Pops (I.Op) > Depth then
            return -1;
         end if;
         Depth := Depth - Pops (I.Op) + 1;
         Most := Natural'Max (Most, Depth);
      end loop;
      return (if Depth = 1 then Most else -1);
   end Stack_Need;

   function Evaluate (Code : Program; P : Point3D) return LARGE_FLOAT is
      use Elementary;
      Stack : array (1 .. Max_Stack) of LARGE_FLOAT;
      Top   : Natural := 0;
   begin
      for I in Code'Range loop
         declare
            Ins : Instruction renames Code (I);
         begin
            case Ins.Op is
               when Push_Constant | Push_X | Push_Y | Push_Z =>
                  Top := Top + 1;
                  Stack (Top) :=
                    (case Ins.Op is
                        when Push_X => GetX (P),
                        when Push_Y => GetY (P),
                        when Push_Z => GetZ (P),
                        when others => Ins.Value);
               when Add | Subtract | Multiply | Divide | Atan2 | Min | Max
                  | Pow =>
                  declare
                     A : constant LARGE_FLOAT := Stack (Top - 1);
                     B : constant LARGE_FLOAT := Stack (Top);
                     R : LARGE_FLOAT;
                  begin
                     case Ins.Op is
                        when Add      => R := A + B;
                        when Subtract => R := A - B;
                        when Multiply => R := A * B;
                        when Divide   =>
                           R := (if B /= 0.0 then A / B
                                 elsif A > 0.0 then LARGE_FLOAT'Last
                                 elsif A < 0.0 then -LARGE_FLOAT'Last
                                 else 0.0);
                        when Atan2    =>
                           R := (if A = 0.0 and then B = 0.0 then 0.0
                                 else Arctan (A, B));
                        when Min      => R := LARGE_FLOAT'Min (A, B);
                        when Max      => R := LARGE_FLOAT'Max (A, B);
                        when others   =>
                           if B = LARGE_FLOAT'Floor (B) and then abs B <= 64.0
                           then
                              R := (if A = 0.0 and then B < 0.0 then Huge
                                    else A ** Integer (B));
                           elsif A < 0.0 then
                              R := 0.0;
                           elsif A = 0.0 then
                              R := (if B < 0.0 then Huge else 0.0);
                           else
                              R := A ** B;
                           end if;
                     end case;
                     Top := Top - 1;
                     Stack (Top) := R;
                  end;
               when others =>
                  declare
                     A : constant LARGE_FLOAT := Stack (Top);
                  begin
                     Stack (Top) :=
                       (case Ins.Op is
                           when Negate    => -A,
                           when Sin       => Sin (A),
                           when Cos       => Cos (A),
                           when Tan       => Tan (A),
                           when Asin      =>
                             Arcsin (LARGE_FLOAT'Max
                                       (-1.0, LARGE_FLOAT'Min (1.0, A))),
                           when Acos      =>
                             Arccos (LARGE_FLOAT'Max
                                       (-1.0, LARGE_FLOAT'Min (1.0, A))),
                           when Atan      => Arctan (A),
                           when Sqrt      => Sqrt (abs A),
                           when Abs_Value => abs A,
                           when Exp       =>
                             (if A > 690.0 then Huge else Exp (A)),
                           when Log       =>
                             (if A = 0.0 then -Huge else Log (abs A)),
                           when Floor     => LARGE_FLOAT'Floor (A),
                           when Ceil      => LARGE_FLOAT'Ceiling (A),
                           when others    => A);
                  end;
            end case;
         end;
      end loop;
      return Stack (1);
   exception
      when Constraint_Error | Ada.Numerics.Argument_Error =>
         --  Overflow in a checked build, or an argument no guard above
         --  foresaw (an infinity): far from any surface.
         return Huge;
   end Evaluate;

   type Isosurface_Access is access all Isosurface;

   function Create
     (Code      : Program;
      Threshold : LARGE_FLOAT;
      Box       : Bounding_Box;
      Lipschitz : LARGE_FLOAT) return Object_Access
   is
      Result : constant Isosurface_Access := new Isosurface (Code'Length);
   begin
      Result.Code := Code;
      Result.Threshold := Threshold;
      Result.Box := Box;
      Result.Lipschitz := Lipschitz;
      Result.Diagonal := Length (Diagonal (Box));
      return Object_Access (Result);
   end Create;

   function Value (Obj : Isosurface; P : Point3D) return LARGE_FLOAT is
     (Evaluate (Obj.Code, P));

   overriding function Bounds (Obj : Isosurface) return Bounding_Box is
     (Obj.Box);

   overriding function Contains (Obj : Isosurface; P : Point3D)
     return Boolean is
     (Contains (Obj.Box, P) and then Value (Obj, P) < Obj.Threshold);

   -------------
   -- March   --
   -------------

   type Face_Kind is (On_Surface, On_Box);

   type Root_Record is record
      T     : LARGE_FLOAT;
      Point : Point3D;
      Kind  : Face_Kind;
   end record;

   type Root_Record_Array is array (1 .. Max_Crossings) of Root_Record;

   type Roots_Found is record
      Count : Natural range 0 .. Max_Crossings := 0;
      Items : Root_Record_Array;
   end record;

   procedure March
     (Obj   : Isosurface;
      R     : Ray;
      T_Min : LARGE_FLOAT;
      T_Max : LARGE_FLOAT;
      First : Boolean;
      Roots : out Roots_Found)
   is
      L      : constant LARGE_FLOAT := Length (R.Direction);
      T0, T1 : LARGE_FLOAT;

      procedure Add (T : LARGE_FLOAT; Kind : Face_Kind) is
      begin
         if Roots.Count < Max_Crossings then
            Roots.Count := Roots.Count + 1;
            Roots.Items (Roots.Count) := (T, Point_At (R, T), Kind);
         end if;
      end Add;
   begin
      Roots.Count := 0;
      if not (L > 0.0)
        or else not Hit (Obj.Box, R, T_Min, T_Max, T0, T1)
        or else not (T1 > T0)
      then
         return;
      end if;
      declare
         D        : constant Vector3D := R.Direction / L;
         Lo       : constant LARGE_FLOAT := T0 * L;
         Hi       : constant LARGE_FLOAT := T1 * L;
         Shortest : constant LARGE_FLOAT := Min_Step * Obj.Diagonal;
         Lambda   : constant LARGE_FLOAT := Obj.Lipschitz;
         function G (S : LARGE_FLOAT) return LARGE_FLOAT is
           (Value (Obj, R.Origin + D * S) - Obj.Threshold);
         S        : LARGE_FLOAT := Lo;
         G_S      : LARGE_FLOAT := G (Lo);
         Step     : LARGE_FLOAT;
         Steps    : Natural := 0;
      begin
         if T0 > T_Min and then G_S < 0.0 then
            --  The solid reaches the face the ray enters the box by.
            Add (T0, On_Box);
            if First then
               return;
            end if;
         end if;
         while S < Hi and then Steps < Max_Steps loop
            Steps := Steps + 1;
            Step := abs G_S / Lambda;
            if not (Step >= Shortest) then
               --  Also for a NaN.
               Step := Shortest;
            end if;
            declare
               S_Next : constant LARGE_FLOAT := LARGE_FLOAT'Min (S + Step, Hi);
               G_Next : constant LARGE_FLOAT := G (S_Next);
            begin
               if (G_Next < 0.0) /= (G_S < 0.0) then
                  declare
                     A : LARGE_FLOAT := S;
                     B : LARGE_FLOAT := S_Next;
                     Inside_A : constant Boolean := G_S < 0.0;
                  begin
                     while B - A > 1.0E-10 * (1.0 + abs B) loop
                        declare
                           M : constant LARGE_FLOAT := 0.5 * (A + B);
                        begin
                           exit when M <= A or else M >= B;
                           if (G (M) < 0.0) = Inside_A then
                              A := M;
                           else
                              B := M;
                           end if;
                        end;
                     end loop;
                     Add (0.5 * (A + B) / L, On_Surface);
                     if First then
                        return;
                     end if;
                  end;
               end if;
               S := S_Next;
               G_S := G_Next;
            end;
         end loop;
         if S >= Hi and then T1 < T_Max and then G_S < 0.0 then
            --  The solid reaches the face the ray leaves the box by.
            Add (T1, On_Box);
         end if;
      end;
   end March;
   --  The points of R on the surface of the solid for t in (T_Min,
   --  T_Max), by increasing t (the first only when First).

   function Surface_Hit (Obj : Isosurface; Root : Root_Record; R : Ray)
     return Hit_Record
   is
      Q   : constant Point3D := Root.Point;
      Hit : Hit_Record;
      G   : Vector3D;
   begin
      if Root.Kind = On_Box then
         --  The face whose plane Q is nearest.
         declare
            Best : LARGE_FLOAT := LARGE_FLOAT'Last;
         begin
            G := Zero_Vector;
            for A in Axis loop
               declare
                  Low  : constant LARGE_FLOAT :=
                    abs (Get (Q, A) - Get (Obj.Box.Min, A));
                  High : constant LARGE_FLOAT :=
                    abs (Get (Q, A) - Get (Obj.Box.Max, A));
                  E    : constant Vector3D :=
                    (case A is
                        when X_Axis => ConstructVector3D (1.0, 0.0, 0.0),
                        when Y_Axis => ConstructVector3D (0.0, 1.0, 0.0),
                        when Z_Axis => ConstructVector3D (0.0, 0.0, 1.0));
               begin
                  if Low < Best then
                     Best := Low;
                     G := -E;
                  end if;
                  if High < Best then
                     Best := High;
                     G := E;
                  end if;
               end;
            end loop;
         end;
      else
         declare
            H : constant LARGE_FLOAT := 1.0E-6 * Obj.Diagonal;
            function D (E : Vector3D) return LARGE_FLOAT is
              (Value (Obj, Q + E * H) - Value (Obj, Q - E * H));
         begin
            G := ConstructVector3D
              (D (ConstructVector3D (1.0, 0.0, 0.0)),
               D (ConstructVector3D (0.0, 1.0, 0.0)),
               D (ConstructVector3D (0.0, 0.0, 1.0)));
         end;
      end if;
      declare
         Len : constant LARGE_FLOAT := Length (G);
         N   : constant Normal3D :=
           (if Len > 0.0 and then Len <= LARGE_FLOAT'Last
            then To_Normal (G / Len)
            else To_Normal (-Normalize (R.Direction)));
         NX  : constant LARGE_FLOAT := GetX (N);
         NY  : constant LARGE_FLOAT := GetY (N);
         NZ  : constant LARGE_FLOAT := GetZ (N);
      begin
         Hit.T := Root.T;
         Hit.Point := Q;
         Hit.Object_Point := Q;
         Hit.Placement := null;
         Hit.Normal := N;
         Hit.Geometric_Normal := N;
         Hit.UV := ConstructPoint2D
           (Longitude (NX, NZ),
            Clamp_Unit (Elementary.Arccos (LARGE_FLOAT'Max
              (-1.0, LARGE_FLOAT'Min (1.0, -NY))) * MyPI_Inv));
         Hit.DPDU :=
           (if NX = 0.0 and then NZ = 0.0
            then ConstructVector3D (MyPI2, 0.0, 0.0)
            else ConstructVector3D (MyPI2 * NZ, 0.0, -MyPI2 * NX));
      end;
      return Hit;
   end Surface_Hit;
   --  (u, v) and dP/du from the normal, as for blobs.

   overriding function Intersect
     (Obj : Isosurface; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean
   is
      Roots : Roots_Found;
   begin
      March (Obj, R, T_Min, T_Max, True, Roots);
      if Roots.Count = 0 then
         return False;
      end if;
      Hit := Surface_Hit (Obj, Roots.Items (1), R);
      Set_Object_Properties (Obj, Hit);
      return True;
   end Intersect;

   overriding procedure Crossings
     (Obj : Isosurface; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List)
   is
      Roots : Roots_Found;
      Hit   : Hit_Record;
   begin
      March (Obj, R, T_Min, T_Max, False, Roots);
      for I in 1 .. Roots.Count loop
         Hit := Surface_Hit (Obj, Roots.Items (I), R);
         Set_Object_Properties (Obj, Hit);
         Add (List, Hit);
      end loop;
   end Crossings;

end M_Dart.Objects.Isosurfaces;
