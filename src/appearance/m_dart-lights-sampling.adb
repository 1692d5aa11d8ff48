with Ada.Numerics.Generic_Elementary_Functions;
with Ada.Unchecked_Deallocation;
with M_Dart.Frames;
with M_Dart.Samplers.Mappings;

package body M_Dart.Lights.Sampling is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;


   procedure Free is
     new Ada.Unchecked_Deallocation (Part_Array, Part_Array_Access);
   procedure Free is
     new Ada.Unchecked_Deallocation (Light_Array, Light_Array_Access);
   procedure Free is
     new Ada.Unchecked_Deallocation
       (Distributions.Weight_Array, Weights_Access);

   function Safe_Sqrt (X : LARGE_FLOAT) return LARGE_FLOAT is
     (Sqrt (LARGE_FLOAT'Max (X, 0.0))) with Inline;

   -------------
   -- Queries --
   -------------

   function Count (Set : Light_Set) return Natural is
     (if Set.Lights = null then 0 else Set.Lights'Length);

   function Kind (Set : Light_Set; Light : Positive) return Sampled_Kind is
     (Set.Lights (Light).Kind);

   function Is_Area_Light (Set : Light_Set; Id : Rays.Emitter_Id)
     return Boolean is
     (Id /= Rays.No_Emitter and then Id <= Count (Set)
      and then Set.Lights (Id).Kind = Area_Light);

   function Environment_Index (Set : Light_Set) return Natural is
     (Set.Env_Index);

   function Power (Set : Light_Set; Light : Positive) return LARGE_FLOAT is
     (Set.Lights (Light).Power);

   function Selection_Probability (Set : Light_Set; Light : Positive)
     return LARGE_FLOAT is
     (Distributions.Probability (Set.Choice, Light));

   function Area (Set : Light_Set; Light : Positive) return LARGE_FLOAT is
     (Set.Lights (Light).Area);

   function Part_Count (Set : Light_Set) return Natural is
     (Natural (Set.Pending.Length)
      + (if Set.Parts = null then 0 else Set.Parts'Length));

   --------------
   -- Emission --
   --------------

   use type Materials.Material_Kind;

   function Emission_Of (M : Materials.Material) return Emission is
     ((if M.Kind = Materials.Emissive then M.Color * M.Strength else Black),
      M.Two_Sided, False);

   function Emitted
     (M : Materials.Material; Geometric_Normal : Normal3D;
      Towards : Vector3D) return RGB_Color is
     (Materials.Emitted (M, Front => Geometric_Normal * Towards > 0.0));

   function Environment_Radiance (Set : Light_Set; Direction : Vector3D)
     return RGB_Color is
     (Environments.Radiance (Set.Environment, Direction));

   --------------
   -- Building --
   --------------

   procedure Clear (Set : in out Light_Set) is
   begin
      Set.Building.Clear;
      Set.Pending.Clear;
      Set.Open := 0;
      Free (Set.Lights);
      Free (Set.Parts);
      Free (Set.Part_CDF);
      Distributions.Clear (Set.Choice);
      Environments.Clear (Set.Environment);
      Set.Env_Index := 0;
   end Clear;

   procedure Add_Light (Set : in out Light_Set; L : Light) is
      subtype Sampled_Source is Light_Kind range Point .. Spot;
      --  Point, Directional, Spot: every kind but Ambient (the Pre).
   begin
      Set.Building.Append
        (Light_Record'(Kind   => (case Sampled_Source'(L.Kind) is
                        when Point       => Point_Light,
                        when Spot        => Spot_Light,
                        when Directional => Directional_Light),
          Source => L,
          others => <>));
   end Add_Light;

   procedure Begin_Area_Light (Set : in out Light_Set; Id : out Positive) is
   begin
      Set.Building.Append
        (Light_Record'(Kind       => Area_Light,
          First_Part => Natural (Set.Pending.Length) + 1,
          Last_Part  => Natural (Set.Pending.Length),
          others     => <>));
      Set.Open := Natural (Set.Building.Length);
      Id := Set.Open;
   end Begin_Area_Light;

   procedure Add_Part (Set : in out Light_Set; P : Part) is
      R : Light_Record := Set.Building.Element (Set.Open);
   begin
      Set.Pending.Append (P);
      R.Last_Part := Natural (Set.Pending.Length);
      R.Area := R.Area + P.Area;
      R.Power := R.Power + MyPI * P.Area * Luminance (P.Light.Radiance)
        * (if P.Light.Two_Sided then 2.0 else 1.0);
      Set.Building.Replace_Element (Set.Open, R);
   end Add_Part;

   procedure Add_Parallelogram
     (Set    : in out Light_Set;
      Corner : Point3D;
      Edge1, Edge2 : Vector3D;
      Front  : Normal3D;
      Light  : Emission)
   is
      Orthogonal : constant Boolean :=
        abs (Edge1 * Edge2) <= 1.0E-9 * Length (Edge1) * Length (Edge2);
   begin
      Add_Part (Set, (Kind   => (if Orthogonal then Rectangle
                                 else Parallelogram),
                      Origin => Corner, Edge1 => Edge1, Edge2 => Edge2,
                      Front  => Front, Area => Length (Edge1 ** Edge2),
                      Light  => Light, others => <>));
   end Add_Parallelogram;

   procedure Add_Triangle
     (Set        : in out Light_Set;
      P1, P2, P3 : Point3D;
      Front      : Normal3D;
      Light      : Emission) is
   begin
      Add_Part (Set, (Kind   => Triangle, Origin => P1,
                      Edge1  => P2 - P1, Edge2 => P3 - P1, Front => Front,
                      Area   => 0.5 * Length ((P2 - P1) ** (P3 - P1)),
                      Light  => Light, others => <>));
   end Add_Triangle;

   procedure Add_Ellipse
     (Set          : in out Light_Set;
      Center       : Point3D;
      Axis1, Axis2 : Vector3D;
      Hole         : LARGE_FLOAT;
      Front        : Normal3D;
      Light        : Emission) is
   begin
      Add_Part (Set, (Kind   => Ellipse, Origin => Center,
                      Edge1  => Axis1, Edge2 => Axis2, Hole => Hole,
                      Front  => Front,
                      Area   => MyPI * Length (Axis1 ** Axis2)
                                  * (1.0 - Hole * Hole),
                      Light  => Light, others => <>));
   end Add_Ellipse;

   procedure Add_Sphere
     (Set    : in out Light_Set;
      Center : Point3D;
      Radius : LARGE_FLOAT;
      Light  : Emission) is
   begin
      Add_Part (Set, (Kind   => Sphere, Origin => Center, Radius => Radius,
                      Area   => 4.0 * MyPI * Radius * Radius,
                      Light  => Light, others => <>));
   end Add_Sphere;

   procedure End_Area_Light (Set : in out Light_Set) is
   begin
      Set.Open := 0;
   end End_Area_Light;

   procedure Set_Environment
     (Set       : in out Light_Set;
      Color     : RGB_Color;
      Picture   : Images.Image;
      Intensity : LARGE_FLOAT;
      Rotate_Y  : LARGE_FLOAT) is
   begin
      if Picture.Width > 0 and then Picture.Height > 0 then
         Environments.Set_Image
           (Set.Environment, Picture, Intensity, Rotate_Y);
      else
         Environments.Set_Constant (Set.Environment, Color * Intensity);
      end if;
   end Set_Environment;

   procedure Finish (Set : in out Light_Set; Scene_Radius : LARGE_FLOAT) is
      Disk : constant LARGE_FLOAT := MyPI * Scene_Radius * Scene_Radius;
      --  The scene's cross-section.
   begin
      Free (Set.Lights);
      Free (Set.Parts);
      Free (Set.Part_CDF);
      if not Environments.Is_Black (Set.Environment) then
         Set.Building.Append
           (Light_Record'(Kind  => Environment_Light,
             Power => 4.0 * MyPI * Disk
                        * Environments.Mean_Luminance (Set.Environment),
             others => <>));
         Set.Env_Index := Natural (Set.Building.Length);
      else
         Set.Env_Index := 0;
      end if;

      Set.Lights := new Light_Array (1 .. Natural (Set.Building.Length));
      for I in Set.Lights'Range loop
         Set.Lights (I) := Set.Building.Element (I);
         declare
            R    : Light_Record renames Set.Lights (I);
            L    : Light renames R.Source;
            Y    : constant LARGE_FLOAT := L.Intensity * Luminance (L.Color);
            Flat : constant LARGE_FLOAT :=
              (if L.Falloff = None then Scene_Radius * Scene_Radius
               else 1.0);
            --  Without falloff a light gives at any distance what a
            --  quadratic one gives at distance 1.
         begin
            case R.Kind is
               when Point_Light =>
                  R.Power := 4.0 * MyPI * Y * Flat;
               when Spot_Light =>
                  R.Power := 2.0 * MyPI * Y * Flat
                    * (1.0 - 0.5 * (Cos (L.Angle * MyPI / 180.0)
                                    + Cos (LARGE_FLOAT'Min
                                             (L.Falloff_Angle, L.Angle)
                                           * MyPI / 180.0)));
               when Directional_Light =>
                  R.Power := Disk * Y;
               when Area_Light | Environment_Light =>
                  null;
            end case;
            if not (R.Power >= 0.0 and then R.Power <= LARGE_FLOAT'Last)
            then
               R.Power := 0.0;
            end if;
         end;
      end loop;

      Set.Parts := new Part_Array (1 .. Natural (Set.Pending.Length));
      Set.Part_CDF :=
        new Distributions.Weight_Array (1 .. Natural (Set.Pending.Length));
      for I in Set.Parts'Range loop
         Set.Parts (I) := Set.Pending.Element (I);
         declare
            Pt : Part renames Set.Parts (I);
         begin
            if Pt.Kind = Rectangle then
               Pt.Length1 := Length (Pt.Edge1);
               Pt.Length2 := Length (Pt.Edge2);
               Pt.Unit1 := Pt.Edge1 / Pt.Length1;
               Pt.Unit2 := Pt.Edge2 / Pt.Length2;
               Pt.Unit_Normal := Pt.Unit1 ** Pt.Unit2;
            end if;
         end;
      end loop;
      for R of Set.Lights.all loop
         if R.Kind = Area_Light and then R.Last_Part >= R.First_Part then
            declare
               Sum : LARGE_FLOAT := 0.0;
            begin
               for K in R.First_Part .. R.Last_Part loop
                  Sum := Sum + Set.Parts (K).Area;
                  Set.Part_CDF (K) := Sum;
               end loop;
               for K in R.First_Part .. R.Last_Part loop
                  Set.Part_CDF (K) := Set.Part_CDF (K) / Sum;
               end loop;
               Set.Part_CDF (R.Last_Part) := 1.0;
            end;
         end if;
      end loop;

      declare
         Weights : Distributions.Weight_Array (1 .. Set.Lights'Length);
      begin
         for I in Weights'Range loop
            Weights (I) := Set.Lights (I).Power;
         end loop;
         Distributions.Build (Set.Choice, Weights);
      end;
      Set.Building.Clear;
      Set.Pending.Clear;
   end Finish;

   ---------------------------------
   -- Spherical rectangle (Urena) --
   ---------------------------------

   type Spherical_Rectangle is record
      X, Y, Z        : Vector3D;
      --  The rectangle's unit edge directions and Z = X × Y turned away
      --  from the rectangle: the local frame at the reference point.
      X0, Y0, Z0     : LARGE_FLOAT;
      X1, Y1         : LARGE_FLOAT;
      --  The rectangle in that frame: [X0, X1] × [Y0, Y1] at height
      --  Z0 <= 0.
      B0, B1, K      : LARGE_FLOAT;
      Solid_Angle    : LARGE_FLOAT;
      --  0 where the rectangle is to be sampled by area instead
      --  (Spherical_Pays).
   end record;

   function Spherical_Pays (S : Spherical_Rectangle) return Boolean is
      function Nearest (Lo, Hi : LARGE_FLOAT) return LARGE_FLOAT is
        (if Lo > 0.0 then Lo elsif Hi < 0.0 then -Hi else 0.0);
      Z2 : constant LARGE_FLOAT := S.Z0 * S.Z0;
      Near_X : constant LARGE_FLOAT := Nearest (S.X0, S.X1);
      Near_Y : constant LARGE_FLOAT := Nearest (S.Y0, S.Y1);
      Near2 : constant LARGE_FLOAT := Z2 + Near_X * Near_X + Near_Y * Near_Y;
      Far2  : constant LARGE_FLOAT :=
        Z2 + LARGE_FLOAT'Max (S.X0 * S.X0, S.X1 * S.X1)
           + LARGE_FLOAT'Max (S.Y0 * S.Y0, S.Y1 * S.Y1);
   begin
      return Far2 > Spherical_Spread * Near2;
   end Spherical_Pays;
   --  Whether the rectangle S (its frame set, Z0 /= 0) is near enough to
   --  the reference point for sampling by solid angle to pay for its four
   --  arc cosines: the density by area, per steradian, is d³ / (|Z0| A)
   --  at distance d, so it varies over the rectangle by (Far / Near)³,
   --  with Near and Far bounds of the nearest and farthest distances.
   --  Where that is at most Spherical_Spread ** 1.5 the two densities
   --  differ little and sampling by area costs a fraction.

   function Setup (Pt : Part; P : Point3D) return Spherical_Rectangle is
      L1 : constant LARGE_FLOAT := Pt.Length1;
      L2 : constant LARGE_FLOAT := Pt.Length2;
      S  : Spherical_Rectangle;
      D  : constant Vector3D := Pt.Origin - P;

      function Angle (Cos_Value : LARGE_FLOAT) return LARGE_FLOAT is
        (Arccos (LARGE_FLOAT'Min (1.0, LARGE_FLOAT'Max (-1.0, Cos_Value))));
   begin
      S.X := Pt.Unit1;
      S.Y := Pt.Unit2;
      S.Z := Pt.Unit_Normal;
      S.X0 := D * S.X;
      S.Y0 := D * S.Y;
      S.Z0 := D * S.Z;
      if S.Z0 > 0.0 then
         S.Z0 := -S.Z0;
         S.Z := -S.Z;
      end if;
      S.X1 := S.X0 + L1;
      S.Y1 := S.Y0 + L2;
      if S.Z0 = 0.0 or else not Spherical_Pays (S) then
         S.Solid_Angle := 0.0;
         S.B0 := 0.0;
         S.B1 := 0.0;
         S.K := 0.0;
         return S;
      end if;
      declare
         --  The inward normals of the four sides of the pyramid from P,
         --  as (x, y, z) of v00 × v10, v10 × v11, v11 × v01, v01 × v00.
         Z0  : constant LARGE_FLOAT := S.Z0;
         N0  : constant Vector3D :=
           Normalize (ConstructVector3D (0.0, Z0, -S.Y0));
         N1  : constant Vector3D :=
           Normalize (ConstructVector3D (-Z0, 0.0, S.X1));
         N2  : constant Vector3D :=
           Normalize (ConstructVector3D (0.0, -Z0, S.Y1));
         N3  : constant Vector3D :=
           Normalize (ConstructVector3D (Z0, 0.0, -S.X0));
         G0  : constant LARGE_FLOAT := Angle (-(N0 * N1));
         G1  : constant LARGE_FLOAT := Angle (-(N1 * N2));
         G2  : constant LARGE_FLOAT := Angle (-(N2 * N3));
         G3  : constant LARGE_FLOAT := Angle (-(N3 * N0));
      begin
         S.B0 := GetZ (N0);
         S.B1 := GetZ (N2);
         S.K := 2.0 * MyPI - G2 - G3;
         S.Solid_Angle := LARGE_FLOAT'Max (0.0, G0 + G1 - S.K);
      end;
      return S;
   end Setup;

   function Spherical_Point
     (S : Spherical_Rectangle; P : Point3D; U, V : LARGE_FLOAT)
      return Point3D
   is
      AU : constant LARGE_FLOAT := U * S.Solid_Angle + S.K;
      FU : constant LARGE_FLOAT := (Cos (AU) * S.B0 - S.B1) / Sin (AU);
      CU : constant LARGE_FLOAT :=
        LARGE_FLOAT'Min
          (1.0, LARGE_FLOAT'Max
             (-1.0, (if FU > 0.0 then 1.0 else -1.0)
                    / Sqrt (FU * FU + S.B0 * S.B0)));
      XU : constant LARGE_FLOAT :=
        LARGE_FLOAT'Min
          (S.X1, LARGE_FLOAT'Max
             (S.X0, -(CU * S.Z0) / Safe_Sqrt (1.0 - CU * CU)));
      D  : constant LARGE_FLOAT := Sqrt (XU * XU + S.Z0 * S.Z0);
      H0 : constant LARGE_FLOAT := S.Y0 / Sqrt (D * D + S.Y0 * S.Y0);
      H1 : constant LARGE_FLOAT := S.Y1 / Sqrt (D * D + S.Y1 * S.Y1);
      HV : constant LARGE_FLOAT := H0 + V * (H1 - H0);
      YV : constant LARGE_FLOAT :=
        (if HV * HV < 1.0 - 1.0E-12 then HV * D / Sqrt (1.0 - HV * HV)
         else S.Y1);
   begin
      return P + (XU * S.X + LARGE_FLOAT'Min (S.Y1, LARGE_FLOAT'Max
                                               (S.Y0, YV)) * S.Y
                  + S.Z0 * S.Z);
   end Spherical_Point;

   function Rectangle_Solid_Angle (Pt : Part; P : Point3D)
     return LARGE_FLOAT is (Setup (Pt, P).Solid_Angle);
   --  The solid angle of Pt at P, 0 where it is sampled by area.

   -------------------
   -- Sphere's cone --
   -------------------

   function Outside (Pt : Part; P : Point3D) return Boolean is
     (Distance_Squared (P, Pt.Origin)
      > Pt.Radius * Pt.Radius * (1.0 + 1.0E-9));
   --  Whether P is outside the sphere Pt (by a margin: on it, the cone is
   --  a hemisphere and the construction loses precision).

   function One_Minus_Cos_Max (Pt : Part; P : Point3D) return LARGE_FLOAT is
      Sin2 : constant LARGE_FLOAT :=
        Pt.Radius * Pt.Radius / Distance_Squared (P, Pt.Origin);
   begin
      --  1 - cos = sin² / (1 + cos), without cancellation for small cones.
      return Sin2 / (1.0 + Safe_Sqrt (1.0 - Sin2));
   end One_Minus_Cos_Max;

   function Cone_Pdf (Pt : Part; P : Point3D) return LARGE_FLOAT is
     (1.0 / (2.0 * MyPI * One_Minus_Cos_Max (Pt, P)));

   --------------------
   -- Sample_Light --
   --------------------

   function Area_Density
     (P, Y : Point3D; Normal_Y : Normal3D; Total_Area : LARGE_FLOAT)
      return LARGE_FLOAT
   is
      To_Y : constant Vector3D := Y - P;
      D2   : constant LARGE_FLOAT := Length_Squared (To_Y);
      Cos_Y : constant LARGE_FLOAT :=
        (if D2 > 0.0 then abs (Normal_Y * To_Y) / Sqrt (D2) else 0.0);
   begin
      if not (Cos_Y > 0.0) or else Total_Area <= 0.0 then
         return 0.0;
      end if;
      return D2 / (Cos_Y * Total_Area);
   end Area_Density;
   --  The area density 1 / Total_Area at Y turned into a density per
   --  steradian at P.

   procedure Point_On_Part
     (Pt : Part; U, V : LARGE_FLOAT; Y : out Point3D; Normal_Y : out Normal3D)
   is
   begin
      case Pt.Kind is
         when Parallelogram | Rectangle =>
            Y := Pt.Origin + (U * Pt.Edge1 + V * Pt.Edge2);
            Normal_Y := Pt.Front;
         when Triangle =>
            declare
               B0, B1 : LARGE_FLOAT;
            begin
               Samplers.Mappings.Uniform_Triangle (U, V, B0, B1);
               --  B0 · P1 + B1 · P2 + (1 - B0 - B1) · P3.
               Y := Pt.Origin + (B1 * Pt.Edge1 + (1.0 - B0 - B1) * Pt.Edge2);
               Normal_Y := Pt.Front;
            end;
         when Ellipse =>
            declare
               R   : constant LARGE_FLOAT :=
                 Sqrt (Pt.Hole * Pt.Hole + U * (1.0 - Pt.Hole * Pt.Hole));
               Phi : constant LARGE_FLOAT := 2.0 * MyPI * V;
            begin
               Y := Pt.Origin
                 + R * (Cos (Phi) * Pt.Edge1 + Sin (Phi) * Pt.Edge2);
               Normal_Y := Pt.Front;
            end;
         when Sphere =>
            declare
               D : constant Vector3D := Samplers.Mappings.Uniform_Sphere
                 (U, V);
            begin
               Y := Pt.Origin + Pt.Radius * D;
               Normal_Y := To_Normal (D);
            end;
      end case;
   end Point_On_Part;
   --  A point uniform by area on the part, and the part's normal there.

   function Facing (Pt : Part; P, Y : Point3D; Normal_Y : Normal3D)
     return Boolean is
     (Pt.Light.Two_Sided or else Normal_Y * (P - Y) > 0.0);
   --  Whether the part sends light from Y towards P.

   procedure Sample_Area
     (Set    : Light_Set;
      Light  : Positive;
      P      : Point3D;
      U, V   : LARGE_FLOAT;
      Result : out Light_Sample;
      Found  : out Boolean)
   is
      R        : Light_Record renames Set.Lights (Light);
      Index    : Positive := R.First_Part;
      U2       : LARGE_FLOAT := U;
      Y        : Point3D;
      Normal_Y : Normal3D;
      Pdf      : LARGE_FLOAT := -1.0;
      --  -1: by area, computed below.
   begin
      Found := False;
      if R.Last_Part < R.First_Part then
         return;
      end if;
      if R.Last_Part = R.First_Part then
         declare
            Pt : Part renames Set.Parts (Index);
         begin
            if Pt.Kind = Sphere and then Outside (Pt, P) then
               declare
                  Axis   : constant Vector3D := Pt.Origin - P;
                  DC     : constant LARGE_FLOAT := Length (Axis);
                  F      : constant Frames.Frame :=
                    Frames.From_Normal (Axis / DC);
                  OMC    : constant LARGE_FLOAT :=
                    One_Minus_Cos_Max (Pt, P);
                  One_Minus_Cos : constant LARGE_FLOAT := U * OMC;
                  Cos_T  : constant LARGE_FLOAT := 1.0 - One_Minus_Cos;
                  Sin2_T : constant LARGE_FLOAT :=
                    One_Minus_Cos * (2.0 - One_Minus_Cos);
                  Sin_T  : constant LARGE_FLOAT := Safe_Sqrt (Sin2_T);
                  Phi    : constant LARGE_FLOAT := 2.0 * MyPI * V;
                  W      : constant Vector3D := Frames.To_World
                    (F, ConstructVector3D
                       (Sin_T * Cos (Phi), Sin_T * Sin (Phi), Cos_T));
                  --  The nearer intersection of P + t W with the sphere,
                  --  from the distance of the centre to the line.
                  Along  : constant LARGE_FLOAT := DC * Cos_T;
                  Across : constant LARGE_FLOAT :=
                    Pt.Radius * Pt.Radius - DC * DC * Sin2_T;
                  T      : constant LARGE_FLOAT :=
                    LARGE_FLOAT'Max (0.0, Along - Safe_Sqrt (Across));
               begin
                  Y := P + T * W;
                  Normal_Y := To_Normal (Normalize (Y - Pt.Origin));
                  Pdf := 1.0 / (2.0 * MyPI * OMC);
               end;
            elsif Pt.Kind = Rectangle then
               declare
                  S : constant Spherical_Rectangle := Setup (Pt, P);
               begin
                  if S.Solid_Angle >= Min_Solid_Angle then
                     Y := Spherical_Point (S, P, U, V);
                     Normal_Y := Pt.Front;
                     Pdf := 1.0 / S.Solid_Angle;
                  end if;
               end;
            end if;
         end;
      else
         Distributions.Find_Interval
           (Set.Part_CDF (R.First_Part .. R.Last_Part), U, Index, U2);
      end if;
      if Pdf < 0.0 then
         Point_On_Part (Set.Parts (Index), U2, V, Y, Normal_Y);
         Pdf := Area_Density (P, Y, Normal_Y, R.Area);
      end if;
      declare
         To_Y : constant Vector3D := Y - P;
         D    : constant LARGE_FLOAT := Length (To_Y);
      begin
         if not (D > 0.0) or else not (Pdf > 0.0)
           or else Pdf > LARGE_FLOAT'Last
           or else not Facing (Set.Parts (Index), P, Y, Normal_Y)
         then
            return;
         end if;
         Result := (Light    => Light,
                    Wi       => To_Y / D,
                    Distance => D,
                    Point    => Y,
                    Normal   => Normal_Y,
                    Li       => Set.Parts (Index).Light.Radiance,
                    Pdf      => Pdf,
                    Is_Delta => False,
                    Textured => Set.Parts (Index).Light.Textured);
         Found := not Is_Black (Result.Li);
      end;
   end Sample_Area;

   procedure Sample_Light
     (Set    : Light_Set;
      Light  : Positive;
      P      : Point3D;
      U, V   : LARGE_FLOAT;
      Result : out Light_Sample;
      Found  : out Boolean)
   is
      R : Light_Record renames Set.Lights (Light);
   begin
      Found := False;
      case R.Kind is
         when Point_Light | Spot_Light | Directional_Light =>
            declare
               I : constant Incident_Light := Illuminate (R.Source, P);
            begin
               if Is_Black (I.Irradiance) then
                  return;
               end if;
               Result := (Light    => Light,
                          Wi       => I.Direction,
                          Distance => (if R.Kind = Directional_Light
                                       then Rays.Infinity else I.Distance),
                          Point    => (if R.Kind = Directional_Light then P
                                       else R.Source.Position),
                          Normal   => To_Normal (-I.Direction),
                          Li       => I.Irradiance,
                          Pdf      => 1.0,
                          Is_Delta => True,
                          Textured => False);
               Found := True;
            end;
         when Environment_Light =>
            declare
               Direction : Vector3D;
               Radiance  : RGB_Color;
               Pdf       : LARGE_FLOAT;
            begin
               Environments.Sample
                 (Set.Environment, U, V, Direction, Radiance, Pdf);
               if not (Pdf > 0.0) or else Is_Black (Radiance) then
                  return;
               end if;
               Result := (Light    => Light,
                          Wi       => Direction,
                          Distance => Rays.Infinity,
                          Point    => P,
                          Normal   => To_Normal (-Direction),
                          Li       => Radiance,
                          Pdf      => Pdf,
                          Is_Delta => False,
                          Textured => False);
               Found := True;
            end;
         when Area_Light =>
            Sample_Area (Set, Light, P, U, V, Result, Found);
      end case;
   end Sample_Light;

   procedure Sample
     (Set      : Light_Set;
      P        : Point3D;
      U_Select : LARGE_FLOAT;
      U, V     : LARGE_FLOAT;
      Result   : out Light_Sample;
      Found    : out Boolean)
   is
      Light       : Positive;
      Probability : LARGE_FLOAT;
   begin
      if Count (Set) = 0 or else Distributions.Total (Set.Choice) = 0.0 then
         Found := False;
         return;
      end if;
      Distributions.Sample (Set.Choice, U_Select, Light, Probability);
      Sample_Light (Set, Light, P, U, V, Result, Found);
      if Found then
         Result.Pdf := Result.Pdf * Probability;
      end if;
   end Sample;

   ----------
   -- Pdfs --
   ----------

   function Area_Pdf
     (Set            : Light_Set;
      Light          : Positive;
      P              : Point3D;
      Y              : Point3D;
      Normal_Y       : Normal3D;
      With_Selection : Boolean := True) return LARGE_FLOAT
   is
      R   : Light_Record renames Set.Lights (Light);
      Pdf : LARGE_FLOAT := -1.0;
   begin
      if R.Last_Part < R.First_Part then
         return 0.0;
      end if;
      if R.Last_Part = R.First_Part then
         declare
            Pt : Part renames Set.Parts (R.First_Part);
         begin
            if Pt.Kind = Sphere and then Outside (Pt, P) then
               Pdf := Cone_Pdf (Pt, P);
            elsif Pt.Kind = Rectangle then
               declare
                  Omega : constant LARGE_FLOAT :=
                    Rectangle_Solid_Angle (Pt, P);
               begin
                  if Omega >= Min_Solid_Angle then
                     Pdf := 1.0 / Omega;
                  end if;
               end;
            end if;
         end;
      end if;
      if Pdf < 0.0 then
         Pdf := Area_Density (P, Y, Normal_Y, R.Area);
      end if;
      if not (Pdf <= LARGE_FLOAT'Last) then
         Pdf := 0.0;
      end if;
      return (if With_Selection then Pdf * Selection_Probability (Set, Light)
              else Pdf);
   end Area_Pdf;

   function Environment_Pdf
     (Set            : Light_Set;
      Direction      : Vector3D;
      With_Selection : Boolean := True) return LARGE_FLOAT
   is
   begin
      if Set.Env_Index = 0 then
         return 0.0;
      end if;
      return Environments.Pdf (Set.Environment, Direction)
        * (if With_Selection
           then Selection_Probability (Set, Set.Env_Index) else 1.0);
   end Environment_Pdf;

end M_Dart.Lights.Sampling;
