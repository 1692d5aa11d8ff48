with M_Dart.Bounding_Boxes;     use M_Dart.Bounding_Boxes;
with M_Dart.Objects.Instances;

package body Shape_Checks is

   function Image (X : LARGE_FLOAT) return String renames
     M_Dart.StdTypes.Image;

   function Image (R : Ray) return String is
     ("ray " & Image (R.Origin) & " + t " & Image (R.Direction));

   procedure Fail (Message : String) is
   begin
      Assert (False, Message);
   end Fail;
   --  The assertions of the loops below build their message only on
   --  failure: thousands of images would make the suite slow.

   function Random_Point
     (Source : in out Random_Source; Center : Point3D; Half : LARGE_FLOAT)
      return Point3D
   is
      X, Y, Z : LARGE_FLOAT;
   begin
      Uniform (Source, -Half, Half, X);
      Uniform (Source, -Half, Half, Y);
      Uniform (Source, -Half, Half, Z);
      return Center + ConstructVector3D (X, Y, Z);
   end Random_Point;

   function Random_Unit (Source : in out Random_Source) return Vector3D is
      X, Y, Z : LARGE_FLOAT;
      V       : Vector3D;
   begin
      --  Rejection from the cube: uniform in the ball, then projected.
      loop
         Uniform (Source, -1.0, 1.0, X);
         Uniform (Source, -1.0, 1.0, Y);
         Uniform (Source, -1.0, 1.0, Z);
         V := ConstructVector3D (X, Y, Z);
         exit when Length_Squared (V) in 0.01 .. 1.0;
      end loop;
      return Normalize (V);
   end Random_Unit;

   function Random_Ray
     (Source : in out Random_Source; Center : Point3D; Size : LARGE_FLOAT)
      return Ray
   is
      From   : constant Point3D := Random_Point (Source, Center, 3.0 * Size);
      Target : constant Point3D := Random_Point (Source, Center, Size);
      Scale  : LARGE_FLOAT;
   begin
      Uniform (Source, 0.5, 2.0, Scale);
      if Distance (From, Target) = 0.0 then
         return Make_Ray (From, ConstructVector3D (0.0, 0.0, Scale));
      end if;
      return Make_Ray (From, Normalize (Target - From) * Scale);
   end Random_Ray;

   procedure Check_Record (Hit : Hit_Record; R : Ray; Message : String) is
      Scale : constant LARGE_FLOAT :=
        LARGE_FLOAT'Max (1.0, Distance_Org (Hit.Point));
   begin
      if abs (Length (Hit.Normal) - 1.0) > 1.0E-12
        or else abs (Length (Hit.Geometric_Normal) - 1.0) > 1.0E-12
      then
         Fail (Message & ": normals not of unit length, "
               & Image (Hit.Normal) & " " & Image (Hit.Geometric_Normal));
      end if;
      if Hit.Normal * Hit.Geometric_Normal <= 0.0 then
         Fail (Message & ": shading normal in the other hemisphere");
      end if;
      if GetX (Hit.UV) not in 0.0 .. 1.0
        or else GetY (Hit.UV) not in 0.0 .. 1.0
      then
         Fail (Message & ": (u, v) outside [0, 1]²: " & Image (Hit.UV));
      end if;
      if Distance (Hit.Point, Point_At (R, Hit.T)) > 1.0E-9 * Scale then
         Fail (Message & ": Point is not Point_At (R, T): "
               & Image (Hit.Point) & " at t = " & Image (Hit.T));
      end if;
      if not Is_Finite (Hit.DPDU) or else Length_Squared (Hit.DPDU) = 0.0
      then
         Fail (Message & ": DPDU " & Image (Hit.DPDU));
      end if;
   end Check_Record;

   procedure Check_Bounds
     (Obj : Object_Access; Seed : Interfaces.Unsigned_64; Count : Positive;
      Size : LARGE_FLOAT; Name : String; Min_Hits : Natural := 100)
   is
      Source : Random_Source := Make (Seed);
      Box    : constant Bounding_Box := Obj.Bounds;
      Center : constant Point3D :=
        (if Is_Finite (Box) then Centroid (Box) else Origin);
      R      : Ray;
      Hit    : Hit_Record;
      Hits   : Natural := 0;
   begin
      for I in 1 .. Count loop
         R := Random_Ray (Source, Center, Size);
         if Obj.Intersect (R, Ray_Epsilon, Infinity, Hit) then
            Hits := Hits + 1;
            Check_Record (Hit, R, Name & ", " & Image (R));
            if not Contains (Box, Hit.Point, 1.0E-9 * Size) then
               Fail (Name & ": hit " & Image (Hit.Point)
                     & " outside the bounds " & Image (Box) & ", "
                     & Image (R));
            end if;
         end if;
      end loop;
      Assert (Hits >= Min_Hits, Name & ": only" & Hits'Image & " of"
              & Count'Image & " random rays hit");
      --  Set_Object_Properties on the way out.
      Obj.Material := 9;
      Obj.Casts_Shadows := False;
      Source := Make (Seed);
      loop
         R := Random_Ray (Source, Center, Size);
         exit when Obj.Intersect (R, Ray_Epsilon, Infinity, Hit);
      end loop;
      Obj.Material := No_Material;
      Obj.Casts_Shadows := True;
      Assert (Hit.Material = 9, Name & ": the hit lacks the material");
      Assert (not Hit.Casts_Shadows, Name & ": the hit casts shadows");
      Obj.Casts_Shadows := False;
      Assert (not Obj.Occluded (R, Ray_Epsilon, Infinity),
              Name & ": occludes without casting shadows");
      Obj.Casts_Shadows := True;
      Assert (Obj.Occluded (R, Ray_Epsilon, Infinity),
              Name & ": does not occlude the ray it hits");
   end Check_Bounds;

   function Gradient
     (G : not null access function (P : Point3D) return LARGE_FLOAT;
      P : Point3D; H : LARGE_FLOAT) return Vector3D
   is
      function Along (V : Vector3D) return LARGE_FLOAT is
        ((G (P + V * H) - G (P - V * H)) / (2.0 * H));
   begin
      return ConstructVector3D (Along (ConstructVector3D (1.0, 0.0, 0.0)),
                                Along (ConstructVector3D (0.0, 1.0, 0.0)),
                                Along (ConstructVector3D (0.0, 0.0, 1.0)));
   end Gradient;
   --  The gradient of G at P by central differences of step H.

   procedure Check_Normal
     (G : not null access function (P : Point3D) return LARGE_FLOAT;
      Hit : Hit_Record; Step : LARGE_FLOAT; Message : String;
      Checked : in out Natural)
   is
      G1 : constant Vector3D := Gradient (G, Hit.Point, Step);
      G2 : constant Vector3D := Gradient (G, Hit.Point, 0.1 * Step);
   begin
      if Length (G1) = 0.0 or else Length (G2) = 0.0
        or else Length (Normalize (G1) - Normalize (G2)) > 1.0E-5
      then
         --  An edge (of a box face, a cap) within the stencil: the
         --  function has a kink there and no gradient to compare with.
         return;
      end if;
      Checked := Checked + 1;
      if Length (To_Vector (Hit.Geometric_Normal) - Normalize (G1)) > 1.0E-6
        or else Length (To_Vector (Hit.Normal) - Normalize (G1)) > 1.0E-6
      then
         Fail (Message & ": normal " & Image (Hit.Geometric_Normal)
               & " but the gradient is along " & Image (Normalize (G1))
               & " at " & Image (Hit.Point));
      end if;
   end Check_Normal;

   procedure Check_Surface
     (Obj : Object_Access; F : Surface_Function; Inside : Membership;
      Seed : Interfaces.Unsigned_64; Count : Positive; Size : LARGE_FLOAT;
      Name : String)
   is
      Source  : Random_Source := Make (Seed);
      Box     : constant Bounding_Box := Obj.Bounds;
      Center  : constant Point3D :=
        (if Is_Finite (Box) then Centroid (Box) else Origin);
      R       : Ray;
      Hit     : Hit_Record;
      Hits    : Natural := 0;
      Checked : Natural := 0;

      function G (P : Point3D) return LARGE_FLOAT is (F (P));
   begin
      for I in 1 .. Count loop
         R := Random_Ray (Source, Center, Size);
         if Obj.Intersect (R, Ray_Epsilon, Infinity, Hit) then
            Hits := Hits + 1;
            if abs F (Hit.Point) > 1.0E-9 * Size then
               Fail (Name & ": hit " & Image (Hit.Point)
                     & " is off the surface by " & Image (F (Hit.Point))
                     & ", " & Image (R));
            end if;
            if Inside /= null and then not Inside (Hit.Point) then
               Fail (Name & ": hit " & Image (Hit.Point)
                     & " outside the shape, " & Image (R));
            end if;
            Check_Normal (G'Access, Hit, 1.0E-5 * Size,
                          Name & ", " & Image (R), Checked);
         end if;
      end loop;
      Assert (Hits >= Count / 20, Name & ": too few hits," & Hits'Image);
      Assert (Checked >= Hits * 9 / 10,
              Name & ": normals compared at only" & Checked'Image & " of"
              & Hits'Image & " hits");
   end Check_Surface;

   function Hit_Of
     (Obj : Object_Access; R : Ray; Message : String;
      T_Min : LARGE_FLOAT := Ray_Epsilon; T_Max : LARGE_FLOAT := Infinity)
      return Hit_Record
   is
      Hit : Hit_Record;
   begin
      if not Obj.Intersect (R, T_Min, T_Max, Hit) then
         Fail (Message & ": no hit of " & Image (R));
      end if;
      Check_Record (Hit, R, Message);
      return Hit;
   end Hit_Of;

   procedure Expect_Hit
     (Obj       : Object_Access;
      R         : Ray;
      T         : LARGE_FLOAT;
      Point     : Point3D;
      Normal    : Normal3D;
      Message   : String;
      T_Min     : LARGE_FLOAT := Ray_Epsilon;
      T_Max     : LARGE_FLOAT := Infinity;
      Tolerance : LARGE_FLOAT := 1.0E-12)
   is
      Hit : constant Hit_Record := Hit_Of (Obj, R, Message, T_Min, T_Max);
   begin
      Assert_Near (Hit.T, T, Tolerance, Message & ", t");
      Assert_Near (Hit.Point, Point, Tolerance, Message & ", point");
      Assert_Near (Hit.Geometric_Normal, Normal, Tolerance,
                   Message & ", geometric normal");
      Assert_Near (Hit.Normal, Normal, Tolerance, Message & ", normal");
   end Expect_Hit;

   procedure Expect_UV
     (Hit : Hit_Record; U, V : LARGE_FLOAT; Message : String;
      Tolerance : LARGE_FLOAT := 1.0E-12) is
   begin
      Assert_Near (GetX (Hit.UV), U, Tolerance, Message & ", u");
      Assert_Near (GetY (Hit.UV), V, Tolerance, Message & ", v");
   end Expect_UV;

   procedure Expect_Miss
     (Obj : Object_Access; R : Ray; Message : String;
      T_Min : LARGE_FLOAT := Ray_Epsilon; T_Max : LARGE_FLOAT := Infinity)
   is
      Sentinel : constant Hit_Record :=
        (T => 123.0, Point => P (1.0, 2.0, 3.0),
         Object_Point => P (1.0, 2.0, 3.0), Placement => null, Normal => N (0.0, 1.0, 0.0),
         Geometric_Normal => N (0.0, 1.0, 0.0),
         UV => ConstructPoint2D (0.25, 0.75), DPDU => V (1.0, 0.0, 0.0),
         DPDV => V (0.0, 0.0, 1.0), Curvature => 0.5, Material => 7, Casts_Shadows => False, Emitter => 3);
      Hit : Hit_Record := Sentinel;
   begin
      if Obj.Intersect (R, T_Min, T_Max, Hit) then
         Fail (Message & ": expected a miss, got t = " & Image (Hit.T)
               & " at " & Image (Hit.Point));
      end if;
      Assert (Hit = Sentinel, Message & ": a miss changed the hit record");
   end Expect_Miss;

   function Crossings_Of
     (Obj : Object_Access; R : Ray;
      T_Min : LARGE_FLOAT := 0.0; T_Max : LARGE_FLOAT := Infinity)
      return Crossing_List
   is
      List : Crossing_List;
   begin
      Obj.Crossings (R, T_Min, T_Max, List);
      return List;
   end Crossings_Of;

   procedure Expect_Crossings
     (Obj : Object_Access; R : Ray; Expected : Root_Like_Array;
      Message : String; Tolerance : LARGE_FLOAT := 1.0E-12)
   is
      List   : constant Crossing_List := Crossings_Of (Obj, R);
      Inside : Boolean := Obj.Contains (R.Origin);
   begin
      Assert (List.Count = Expected'Length,
              Message & ": expected" & Expected'Length'Image
              & " crossings, got" & List.Count'Image);
      for I in Expected'Range loop
         declare
            Item : Hit_Record renames
              List.Items (I - Expected'First + 1);
         begin
            Assert_Near (Item.T, Expected (I), Tolerance,
                         Message & ", crossing" & I'Image);
            Assert (Entering (Item, R) /= Inside,
                    Message & ", crossing" & I'Image
                    & (if Inside then " should leave" else " should enter"));
            Inside := not Inside;
         end;
      end loop;
   end Expect_Crossings;

   function Placement return Transformation is
     (Translation (ConstructVector3D (0.5, -1.0, 2.0))
      * Rotation (ConstructVector3D (1.0, 2.0, 3.0), 0.7)
      * Skewing (XY => 0.3, ZX => -0.2)
      * Scaling (ConstructVector3D (2.0, 0.5, 1.5)));

   procedure Check_Instance
     (Obj : Object_Access; F : Surface_Function; Inside : Membership;
      Seed : Interfaces.Unsigned_64; Count : Positive; Name : String)
   is
      M       : constant Transformation := Placement;
      Inst    : constant Object_Access :=
        M_Dart.Objects.Instances.Create (Obj, M);
      Box     : constant Bounding_Box := Inst.Bounds;
      Finite  : constant Boolean := Is_Finite (Box);
      Center  : constant Point3D := (if Finite then Centroid (Box)
                                     else Apply (M, Origin));
      Size    : constant LARGE_FLOAT :=
        (if Finite then 0.5 * Length (Diagonal (Box)) else 4.0);
      Source  : Random_Source := Make (Seed);
      R       : Ray;
      Hit     : Hit_Record;
      Hits    : Natural := 0;
      Checked : Natural := 0;

      function G (P : Point3D) return LARGE_FLOAT is
        (F (Apply_Inverse (M, P)));
      --  The implicit equation of the placed shape, in world space.
   begin
      for I in 1 .. Count loop
         R := Random_Ray (Source, Center, Size);
         if Inst.Intersect (R, Ray_Epsilon, Infinity, Hit) then
            Hits := Hits + 1;
            Check_Record (Hit, R, Name & " instance, " & Image (R));
            if abs G (Hit.Point) > 1.0E-9 * Size then
               Fail (Name & " instance: hit " & Image (Hit.Point)
                     & " is off the surface by " & Image (G (Hit.Point))
                     & ", " & Image (R));
            end if;
            if Inside /= null
              and then not Inside (Apply_Inverse (M, Hit.Point))
            then
               Fail (Name & " instance: hit " & Image (Hit.Point)
                     & " outside the shape, " & Image (R));
            end if;
            if Finite and then not Contains (Box, Hit.Point, 1.0E-9 * Size)
            then
               Fail (Name & " instance: hit " & Image (Hit.Point)
                     & " outside the bounds " & Image (Box));
            end if;
            Check_Normal (G'Access, Hit, 1.0E-5 * Size,
                          Name & " instance, " & Image (R), Checked);
         end if;
      end loop;
      Assert (Hits >= Count / 20,
              Name & " instance: too few hits," & Hits'Image);
      Assert (Checked >= Hits * 9 / 10,
              Name & " instance: normals compared at only" & Checked'Image
              & " of" & Hits'Image & " hits");
   end Check_Instance;

   procedure Check_Crossings
     (Obj : Object_Access; Seed : Interfaces.Unsigned_64; Count : Positive;
      Size : LARGE_FLOAT; Name : String)
   is
      Source   : Random_Source := Make (Seed);
      Box      : constant Bounding_Box := Obj.Bounds;
      Bounded  : constant Boolean := Is_Finite (Box);
      Center   : constant Point3D := (if Bounded then Centroid (Box)
                                      else Origin);
      R        : Ray;
      List     : Crossing_List;
      Hit      : Hit_Record;
      Inside   : Boolean;
      Pairs    : Natural := 0;
      Gap      : constant LARGE_FLOAT := 1.0E-7 * Size;
   begin
      Obj.Material := 8;
      for I in 1 .. Count loop
         if I mod 2 = 1 then
            R := Random_Ray (Source, Center, Size);
         else
            R := Make_Ray (Random_Point (Source, Center, Size),
                           Random_Unit (Source));
         end if;
         List.Count := 0;
         Obj.Crossings (R, 0.0, Infinity, List);
         Inside := Obj.Contains (R.Origin);
         if List.Count > 0 and then List.Items (1).T > Gap
           and then Obj.Contains (Point_At (R, 0.5 * List.Items (1).T))
                    /= Inside
         then
            Fail (Name & ": Contains changes before the first crossing, "
                  & Image (R));
         end if;
         for J in 1 .. List.Count loop
            Check_Record (List.Items (J), R, Name & " crossing, " & Image (R));
            if List.Items (J).Material /= 8 then
               Fail (Name & ": a crossing lacks the material");
            end if;
            if Entering (List.Items (J), R) = Inside then
               Fail (Name & ": crossing" & J'Image & " of" & List.Count'Image
                     & (if Inside then " enters again" else " leaves again")
                     & ", " & Image (R));
            end if;
            Inside := Entering (List.Items (J), R);
            if J > 1 and then List.Items (J).T < List.Items (J - 1).T then
               Fail (Name & ": crossings not sorted, " & Image (R));
            end if;
            declare
               Next : constant LARGE_FLOAT :=
                 (if J < List.Count then List.Items (J + 1).T
                  else List.Items (J).T + 2.0 * Size / Length (R.Direction));
            begin
               if Next - List.Items (J).T > Gap
                 and then Obj.Contains
                   (Point_At (R, 0.5 * (List.Items (J).T + Next))) /= Inside
               then
                  Fail (Name & ": Contains disagrees after crossing" & J'Image
                        & " of" & List.Count'Image & ", " & Image (R));
               end if;
            end;
         end loop;
         if Bounded and then Inside then
            Fail (Name & ": still inside after the last crossing, "
                  & Image (R));
         end if;
         if List.Count > 0 then
            if List.Count >= 2 or else not Bounded then
               Pairs := Pairs + 1;
            end if;
            if not Obj.Intersect (R, 0.0, Infinity, Hit)
              or else Hit.T > List.Items (1).T + Gap
            then
               Fail (Name & ": Intersect misses the first crossing, "
                     & Image (R));
            end if;
         end if;
      end loop;
      --  A bounded solid is crossed an even number of times; a half-space
      --  once at most.
      Obj.Material := No_Material;
      Assert (Pairs >= Count / 20,
              Name & ": too few rays crossed" & (if Bounded then " twice,"
                                                  else ",") & Pairs'Image);
   end Check_Crossings;

   procedure Check_Surface_Starts
     (Obj : Object_Access; Seed : Interfaces.Unsigned_64; Count : Positive;
      Size : LARGE_FLOAT; Kind : Shape_Kind; Name : String;
      T_Min : LARGE_FLOAT := 1.0E-9)
   is
      Source  : Random_Source := Make (Seed);
      Box     : constant Bounding_Box := Obj.Bounds;
      Center  : constant Point3D :=
        (if Is_Finite (Box) then Centroid (Box) else Origin);
      R, Out_Ray : Ray;
      Hit, Again : Hit_Record;
      W       : Vector3D;
      C, Scale : LARGE_FLOAT;
      Starts  : Natural := 0;
   begin
      for I in 1 .. Count loop
         R := Random_Ray (Source, Center, Size);
         if Obj.Intersect (R, Ray_Epsilon, Infinity, Hit) then
            Starts := Starts + 1;
            loop
               W := Random_Unit (Source);
               C := W * Hit.Geometric_Normal;
               exit when abs C >= 0.1;
            end loop;
            Uniform (Source, 0.5, 2.0, Scale);
            Out_Ray := Make_Ray (Hit.Point, W * Scale);
            if Obj.Intersect (Out_Ray, T_Min, Infinity, Again) then
               declare
                  D : constant LARGE_FLOAT := Again.T * Scale;
                  --  The distance travelled.
               begin
                  if Kind = Flat then
                     Fail (Name & ": a ray leaving the surface at "
                           & Image (Hit.Point) & " hits it again at t = "
                           & Image (Again.T));
                  elsif C > 0.0 and then D < 1.0E-3 then
                     Fail (Name & ": a ray leaving " & Image (Hit.Point)
                           & " outwards hits the surface again at distance "
                           & Image (D) & ", " & Image (Out_Ray));
                  elsif C < 0.0 and then D < 1.0E-6 then
                     Fail (Name & ": a ray leaving " & Image (Hit.Point)
                           & " inwards hits the surface again at distance "
                           & Image (D) & ", " & Image (Out_Ray));
                  end if;
               end;
            elsif Kind = Closed and then C < 0.0 then
               Fail (Name & ": a ray entering at " & Image (Hit.Point)
                     & " never leaves, " & Image (Out_Ray));
            end if;
         end if;
      end loop;
      Assert (Starts >= Count / 20,
              Name & ": too few surface points," & Starts'Image);
   end Check_Surface_Starts;

end Shape_Checks;
