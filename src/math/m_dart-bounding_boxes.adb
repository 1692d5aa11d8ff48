package body M_Dart.Bounding_Boxes is

   function Min (A, B : LARGE_FLOAT) return LARGE_FLOAT renames
     LARGE_FLOAT'Min;
   function Max (A, B : LARGE_FLOAT) return LARGE_FLOAT renames
     LARGE_FLOAT'Max;

   function Make (A, B : Point3D) return Bounding_Box is
     ((Min => ConstructPoint3D (Min (GetX (A), GetX (B)),
                                Min (GetY (A), GetY (B)),
                                Min (GetZ (A), GetZ (B))),
       Max => ConstructPoint3D (Max (GetX (A), GetX (B)),
                                Max (GetY (A), GetY (B)),
                                Max (GetZ (A), GetZ (B)))));

   function Is_Empty (Box : Bounding_Box) return Boolean is
     (GetX (Box.Min) > GetX (Box.Max) or else GetY (Box.Min) > GetY (Box.Max)
      or else GetZ (Box.Min) > GetZ (Box.Max));

   function Is_Finite (Box : Bounding_Box) return Boolean is
     (not Is_Empty (Box)
      and then abs GetX (Box.Min) < Big and then abs GetY (Box.Min) < Big
      and then abs GetZ (Box.Min) < Big and then abs GetX (Box.Max) < Big
      and then abs GetY (Box.Max) < Big and then abs GetZ (Box.Max) < Big);

   function Union (A, B : Bounding_Box) return Bounding_Box is
     ((Min => ConstructPoint3D (Min (GetX (A.Min), GetX (B.Min)),
                                Min (GetY (A.Min), GetY (B.Min)),
                                Min (GetZ (A.Min), GetZ (B.Min))),
       Max => ConstructPoint3D (Max (GetX (A.Max), GetX (B.Max)),
                                Max (GetY (A.Max), GetY (B.Max)),
                                Max (GetZ (A.Max), GetZ (B.Max)))));

   function Union (Box : Bounding_Box; P : Point3D) return Bounding_Box is
     (Union (Box, (P, P)));

   function Intersection (A, B : Bounding_Box) return Bounding_Box is
     ((Min => ConstructPoint3D (Max (GetX (A.Min), GetX (B.Min)),
                                Max (GetY (A.Min), GetY (B.Min)),
                                Max (GetZ (A.Min), GetZ (B.Min))),
       Max => ConstructPoint3D (Min (GetX (A.Max), GetX (B.Max)),
                                Min (GetY (A.Max), GetY (B.Max)),
                                Min (GetZ (A.Max), GetZ (B.Max)))));

   function Contains
     (Box : Bounding_Box; P : Point3D; Tolerance : LARGE_FLOAT := 0.0)
      return Boolean is
     (GetX (P) >= GetX (Box.Min) - Tolerance
      and then GetX (P) <= GetX (Box.Max) + Tolerance
      and then GetY (P) >= GetY (Box.Min) - Tolerance
      and then GetY (P) <= GetY (Box.Max) + Tolerance
      and then GetZ (P) >= GetZ (Box.Min) - Tolerance
      and then GetZ (P) <= GetZ (Box.Max) + Tolerance);

   function Centroid (Box : Bounding_Box) return Point3D is
     (ConstructPoint3D (0.5 * (GetX (Box.Min) + GetX (Box.Max)),
                        0.5 * (GetY (Box.Min) + GetY (Box.Max)),
                        0.5 * (GetZ (Box.Min) + GetZ (Box.Max))));

   function Diagonal (Box : Bounding_Box) return Vector3D is
     (if Is_Empty (Box) then Zero_Vector else Box.Max - Box.Min);

   function Surface_Area (Box : Bounding_Box) return LARGE_FLOAT is
      D : constant Vector3D := Diagonal (Box);
   begin
      return 2.0 * (GetX (D) * GetY (D) + GetY (D) * GetZ (D)
                    + GetZ (D) * GetX (D));
   end Surface_Area;

   function Transform (T : Transformation; Box : Bounding_Box)
     return Bounding_Box
   is
      Result : Bounding_Box := Empty;
   begin
      if Is_Empty (Box) then
         return Empty;
      elsif not Is_Finite (Box) then
         return Everything;
      end if;
      for Corner in 0 .. 7 loop
         Result := Union
           (Result,
            Apply (T, ConstructPoint3D
                     ((if Corner mod 2 = 0 then GetX (Box.Min)
                       else GetX (Box.Max)),
                      (if (Corner / 2) mod 2 = 0 then GetY (Box.Min)
                       else GetY (Box.Max)),
                      (if Corner / 4 = 0 then GetZ (Box.Min)
                       else GetZ (Box.Max)))));
      end loop;
      return Result;
   end Transform;

   function Hit
     (Box : Bounding_Box; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      T_Enter, T_Exit : out LARGE_FLOAT) return Boolean
   is
      T0 : LARGE_FLOAT := T_Min;
      T1 : LARGE_FLOAT := T_Max;
   begin
      for A in Axis loop
         declare
            Inv  : constant LARGE_FLOAT := 1.0 / Get (R.Direction, A);
            --  +-infinity for a direction parallel to this slab.
            Near : LARGE_FLOAT := (Get (Box.Min, A) - Get (R.Origin, A)) * Inv;
            Far  : LARGE_FLOAT := (Get (Box.Max, A) - Get (R.Origin, A)) * Inv;
         begin
            if Near > Far then
               declare
                  Swap : constant LARGE_FLOAT := Near;
               begin
                  Near := Far;
                  Far := Swap;
               end;
            end if;
            --  NaN (0 · infinity, the origin on a slab plane and parallel)
            --  fails both comparisons and leaves the interval unchanged.
            if Near > T0 then
               T0 := Near;
            end if;
            if Far < T1 then
               T1 := Far;
            end if;
            if T0 > T1 then
               T_Enter := T0;
               T_Exit := T1;
               return False;
            end if;
         end;
      end loop;
      T_Enter := T0;
      T_Exit := T1;
      return True;
   end Hit;

   function Image (Box : Bounding_Box) return String is
     (if Is_Empty (Box) then "(empty)"
      else Image (Box.Min) & " .. " & Image (Box.Max));

end M_Dart.Bounding_Boxes;
