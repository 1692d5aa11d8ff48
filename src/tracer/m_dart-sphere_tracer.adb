with Ada.Numerics.Generic_Elementary_Functions;

package body M_Dart.Sphere_Tracer is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   function Intersect_Unit_Sphere
     (R : Ray; T_Min, T_Max : LARGE_FLOAT; T : out LARGE_FLOAT)
      return Boolean
   is
      O      : constant Vector3D := To_Vector (R.Origin);
      D      : constant Vector3D := R.Direction;
      A      : constant LARGE_FLOAT := Length_Squared (D);
      Half_B : constant LARGE_FLOAT := O * D;
      C      : constant LARGE_FLOAT := Length_Squared (O) - 1.0;
      --  The quadratic A t² + 2 Half_B t + C = 0.  Its quarter discriminant
      --  Half_B² − A·C cancels catastrophically when the ray starts far
      --  away; the same value is A (1 − |L|²), L being the point of the
      --  ray's line nearest the centre, and that form loses nothing
      --  (Haines et al., "Precision Improvements for Ray/Sphere
      --  Intersection", Ray Tracing Gems, 2019).
      L      : constant Vector3D := O - D * (Half_B / A);
      Disc   : constant LARGE_FLOAT := A * (1.0 - Length_Squared (L));
      Q      : LARGE_FLOAT;
      Near, Far : LARGE_FLOAT;
   begin
      T := T_Max;
      --  The early bail-out of the book: no real root, no hit, and no
      --  square root taken.
      if Disc < 0.0 then
         return False;
      end if;
      --  The two roots without subtracting nearly equal numbers: q has the
      --  sign of −Half_B, and the roots are q / A and C / q.
      Q := -(Half_B + (if Half_B >= 0.0 then 1.0 else -1.0)
                      * Elementary.Sqrt (Disc));
      if Q = 0.0 then
         --  Half_B = 0 and a tangent ray: the double root 0.
         Near := 0.0;
         Far := 0.0;
      else
         Near := LARGE_FLOAT'Min (Q / A, C / Q);
         Far := LARGE_FLOAT'Max (Q / A, C / Q);
      end if;
      if Near > T_Min and then Near < T_Max then
         T := Near;
         return True;
      elsif Far > T_Min and then Far < T_Max then
         T := Far;
         return True;
      end if;
      return False;
   end Intersect_Unit_Sphere;

   function Make_Sphere
     (Center : Point3D; Radius : LARGE_FLOAT; Color : RGB_Color)
      return Sphere is
     ((Placement => Translation (To_Vector (Center)) * Scaling (Radius),
       Color     => Color));

   function Intersect
     (S : Sphere; R : Ray; T_Min, T_Max : LARGE_FLOAT; Hit : out Hit_Record)
      return Boolean
   is
      --  The ray in the sphere's own space; its direction is deliberately
      --  not normalized, so that t means the same in both spaces.
      Local : constant Ray :=
        Make_Ray (Apply_Inverse (S.Placement, R.Origin),
                  Apply_Inverse (S.Placement, R.Direction));
      T     : LARGE_FLOAT;
   begin
      Hit := (others => <>);
      if not Intersect_Unit_Sphere (Local, T_Min, T_Max, T) then
         return False;
      end if;
      declare
         P : constant Point3D := Point_At (Local, T);
         --  On the unit sphere the point is its own outward normal.
         N : constant Normal3D := To_Normal (To_Vector (P));
      begin
         Hit.T := T;
         Hit.Point := Point_At (R, T);
         Hit.Normal := Normalize (Apply (S.Placement, N));
         Hit.UV := ConstructPoint2D
           ((if GetX (P) = 0.0 and then GetZ (P) = 0.0 then 0.5
             else 0.5 + Elementary.Arctan (GetX (P), GetZ (P)) * MyPI2_Inv),
            Elementary.Arccos
              (LARGE_FLOAT'Max (-1.0, LARGE_FLOAT'Min (1.0, -GetY (P))))
            * MyPI_Inv);
      end;
      return True;
   end Intersect;

   function Closest_Hit
     (S : Scene; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : out Hit_Record; Index : out Natural) return Boolean
   is
      Nearest   : LARGE_FLOAT := T_Max;
      Candidate : Hit_Record;
   begin
      Hit := (others => <>);
      Index := 0;
      for I in S.Spheres'Range loop
         if Intersect (S.Spheres (I), R, T_Min, Nearest, Candidate) then
            Nearest := Candidate.T;
            Hit := Candidate;
            Index := I;
         end if;
      end loop;
      return Index /= 0;
   end Closest_Hit;

   function Shade
     (S : Scene; Hit : Hit_Record; Albedo : RGB_Color) return RGB_Color
   is
      To_Light   : constant Vector3D := S.Light.Position - Hit.Point;
      R_Squared  : constant LARGE_FLOAT := Length_Squared (To_Light);
      L          : constant Vector3D := Normalize (To_Light);
      Cos_Theta  : constant LARGE_FLOAT := Hit.Normal * L;
      Result     : RGB_Color := Albedo * S.Ambient;
   begin
      if Cos_Theta <= 0.0 then
         return Result;
      end if;
      if S.Shadows then
         declare
            Blocker : Hit_Record;
            Index   : Natural;
            Shadow  : constant Ray :=
              Make_Ray (Hit.Point + Hit.Normal * Ray_Epsilon, To_Light);
         begin
            --  The light is at t = 1 along the unnormalized shadow ray.
            if Closest_Hit (S, Shadow, 0.0, 1.0, Blocker, Index) then
               return Result;
            end if;
         end;
      end if;
      Result := Result
        + Albedo * S.Light.Intensity * (MyPI_Inv * Cos_Theta / R_Squared);
      return Result;
   end Shade;

   function Trace (S : Scene; R : Ray) return RGB_Color is
      Hit   : Hit_Record;
      Index : Natural;
   begin
      if Closest_Hit (S, R, 0.0, Infinity, Hit, Index) then
         return Shade (S, Hit, S.Spheres (Index).Color);
      else
         return S.Background;
      end if;
   end Trace;

   procedure Render
     (S                 : Scene;
      Camera            : Pinhole_Camera;
      Target            : in out Graphics.Canvas'Class;
      Samples_Per_Pixel : Positive := 1;
      Seed              : Random.Unsigned_64 := 1)
   is
      W    : constant Natural := Target.Width;
      H    : constant Natural := Target.Height;
      Side : constant Natural :=
        Natural (LARGE_FLOAT'Floor
                   (Elementary.Sqrt (LARGE_FLOAT (Samples_Per_Pixel))));
      Grid : constant Boolean := Side * Side = Samples_Per_Pixel;
   begin
      for Y in 0 .. H - 1 loop
         for X in 0 .. W - 1 loop
            declare
               Sum : RGB_Color := Black;
               DX, DY : LARGE_FLOAT;
            begin
               for K in 0 .. Samples_Per_Pixel - 1 loop
                  if Samples_Per_Pixel = 1 then
                     DX := 0.5;
                     DY := 0.5;
                  else
                     declare
                        G : Random.Generator :=
                          Random.Sample_Stream (Seed, X, Y, K);
                        JX, JY : LARGE_FLOAT;
                     begin
                        Random.Next_Float (G, JX);
                        Random.Next_Float (G, JY);
                        if Grid then
                           DX := (LARGE_FLOAT (K mod Side) + JX)
                             / LARGE_FLOAT (Side);
                           DY := (LARGE_FLOAT (K / Side) + JY)
                             / LARGE_FLOAT (Side);
                        else
                           DX := JX;
                           DY := JY;
                        end if;
                     end;
                  end if;
                  Sum := Sum + Trace
                    (S, Generate_Ray (Camera,
                                      (LARGE_FLOAT (X) + DX) / LARGE_FLOAT (W),
                                      (LARGE_FLOAT (Y) + DY) / LARGE_FLOAT (H)));
               end loop;
               Target.Set_Pixel (X, Y, Sum / LARGE_FLOAT (Samples_Per_Pixel));
            end;
         end loop;
         Target.Report_Progress (Y + 1, H);
      end loop;
   end Render;

   function Degrees (A : LARGE_FLOAT) return LARGE_FLOAT is (A * MyPI / 180.0);

   function Default_Scene return Scene is
      function Placed
        (Scale : Vector3D; Rotation : Transformation; Center : Point3D)
         return Transformation is
        (Translation (To_Vector (Center)) * Rotation * Scaling (Scale));
      --  Scale first, then rotate, then move: the order of the book.
   begin
      return (Sphere_Count => 6,
              Spheres =>
                [1 => Make_Sphere (ConstructPoint3D (0.0, -100.8, 0.0), 100.0,
                                   (0.55, 0.55, 0.5)),
                 2 => Make_Sphere (ConstructPoint3D (0.0, 0.0, 0.0), 0.8,
                                   (0.85, 0.62, 0.2)),
                 3 => (Placed (ConstructVector3D (0.9, 0.45, 0.45),
                               Rotation_Z (Degrees (35.0)),
                               ConstructPoint3D (-1.75, -0.2, -0.3)),
                       (0.75, 0.12, 0.1)),
                 4 => (Placed (ConstructVector3D (0.35, 0.8, 0.35),
                               Rotation_X (Degrees (-20.0)),
                               ConstructPoint3D (1.6, 0.0, -0.6)),
                       (0.15, 0.3, 0.75)),
                 5 => Make_Sphere (ConstructPoint3D (1.0, -0.55, 1.1), 0.25,
                                   (0.2, 0.6, 0.25)),
                 6 => (Placed (ConstructVector3D (0.5, 0.12, 0.5),
                               Rotation (ConstructVector3D (1.0, 0.0, 1.0),
                                         Degrees (15.0)),
                               ConstructPoint3D (-0.6, -0.6, 1.3)),
                       (0.8, 0.8, 0.8))],
              Light => (Position  => ConstructPoint3D (-4.0, 6.0, 6.0),
                        Intensity => Gray (220.0)),
              Ambient => (0.08, 0.09, 0.12),
              Background => (0.30, 0.42, 0.62),
              Shadows => True);
   end Default_Scene;

   function Default_Camera (Aspect : LARGE_FLOAT) return Pinhole_Camera is
     (Look_At (Position => ConstructPoint3D (0.0, 0.9, 6.0),
               Target   => ConstructPoint3D (0.0, -0.15, 0.0),
               Up       => Default_Up,
               Fov      => 36.0,
               Aspect   => Aspect));

end M_Dart.Sphere_Tracer;
