with Ada.Numerics.Generic_Elementary_Functions;
with AUnit.Test_Cases;        use AUnit.Test_Cases;
with M_Dart.Transformations;
with M_Dart.Samplers.Mappings;
with Test_Support;            use Test_Support;

package body M_Dart.Lights.Sampling.Tests is

   use AUnit.Test_Cases.Registration;

   package EF is new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use EF;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Light sampling"));

   function P3 (X, Y, Z : LARGE_FLOAT) return Point3D
     renames ConstructPoint3D;
   function V3 (X, Y, Z : LARGE_FLOAT) return Vector3D
     renames ConstructVector3D;
   function N3 (X, Y, Z : LARGE_FLOAT) return Normal3D
     renames ConstructNormal3D;

   -------------
   -- Helpers --
   -------------

   type Accumulator is record
      N         : Natural := 0;
      Sum, Sum2 : LARGE_FLOAT := 0.0;
   end record;
   --  The mean of Monte Carlo samples and its standard error.

   procedure Add (A : in out Accumulator; X : LARGE_FLOAT) is
   begin
      A.N := A.N + 1;
      A.Sum := A.Sum + X;
      A.Sum2 := A.Sum2 + X * X;
   end Add;

   function Mean (A : Accumulator) return LARGE_FLOAT is
     (A.Sum / LARGE_FLOAT (A.N));

   function Standard_Error (A : Accumulator) return LARGE_FLOAT is
     (Sqrt (LARGE_FLOAT'Max (0.0, A.Sum2 / LARGE_FLOAT (A.N) - Mean (A) ** 2)
            / LARGE_FLOAT (A.N - 1)));

   procedure Assert_Estimate
     (A : Accumulator; Expected : LARGE_FLOAT; Message : String) is
   begin
      Assert (abs (Mean (A) - Expected)
                <= 3.0 * Standard_Error (A) + 1.0E-12 * abs Expected,
              Message & ": estimate" & Mean (A)'Image & " +-"
              & Standard_Error (A)'Image & ", expected" & Expected'Image);
   end Assert_Estimate;
   --  Within three standard errors.

   function Chi_Square_Limit (Degrees : Positive) return LARGE_FLOAT is
      K : constant LARGE_FLOAT := LARGE_FLOAT (Degrees);
      A : constant LARGE_FLOAT := 2.0 / (9.0 * K);
   begin
      return K * (1.0 - A + 3.719 * Sqrt (A)) ** 3;
   end Chi_Square_Limit;
   --  P (chi² > limit) = 1e-4 (Wilson and Hilferty).

   procedure Sphere_Hit
     (P : Point3D; D : Vector3D; C : Point3D; R : LARGE_FLOAT;
      Far : Boolean; Hit : out Boolean; T : out LARGE_FLOAT)
   is
      B    : constant LARGE_FLOAT := D * (C - P);
      Disc : constant LARGE_FLOAT := B * B - (Distance_Squared (P, C) - R * R);
   begin
      Hit := Disc >= 0.0;
      T := 0.0;
      if Hit then
         T := (if Far then B + Sqrt (Disc) else B - Sqrt (Disc));
         Hit := T > 0.0;
      end if;
   end Sphere_Hit;
   --  The ray P + t D (D unit) against the sphere (C, R), independently of
   --  the library: the near or far root.

   function Near (A, B, Tolerance : LARGE_FLOAT) return Boolean is
     (abs (A - B) <= Tolerance);
   --  For checks inside loops: Assert_Near formats its message on every
   --  call.

   function Gray_Emission (L : LARGE_FLOAT; Two_Sided : Boolean := False)
     return Emission is ((Gray (L), Two_Sided, False));

   -------------
   -- Spheres --
   -------------

   procedure Test_Sphere (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      C      : constant Point3D := P3 (0.0, 0.0, -3.0);
      R      : constant LARGE_FLOAT := 1.0;
      L      : constant LARGE_FLOAT := 2.0;
      P      : constant Point3D := Origin;
      N      : constant Vector3D := V3 (0.0, 0.0, -1.0);
      Set    : Light_Set;
      Id     : Positive;
      Source : Random_Source := Make (21);
      Total, Cone, By_Area : Accumulator;
      U, V, TH : LARGE_FLOAT;
      Hit, Found : Boolean;
      S      : Light_Sample;
      Draws  : constant := 30_000;
   begin
      Begin_Area_Light (Set, Id);
      Add_Sphere (Set, C, R, Gray_Emission (L));
      End_Area_Light (Set);
      Finish (Set, 10.0);
      Assert (Count (Set) = 1 and then Id = 1
              and then Kind (Set, 1) = Area_Light, "one area light");
      Assert_Near (Area (Set, 1), 4.0 * MyPI, 1.0E-12, "the sphere's area");
      Assert_Near (Area_Pdf (Set, 1, P, P3 (0.0, 0.0, -2.0),
                             N3 (0.0, 0.0, 1.0), With_Selection => False),
                   1.0 / (2.0 * MyPI * (1.0 - Sqrt (8.0 / 9.0))), 1.0E-9,
                   "the cone's pdf");

      for K in 1 .. Draws loop
         --  The pdf over uniform directions: its integral is 1.
         Uniform (Source, 0.0, 1.0, U);
         Uniform (Source, 0.0, 1.0, V);
         declare
            D : constant Vector3D := Samplers.Mappings.Uniform_Sphere (U, V);
         begin
            Sphere_Hit (P, D, C, R, False, Hit, TH);
            if Hit then
               declare
                  Y : constant Point3D := P + TH * D;
               begin
                  Add (Total, 4.0 * MyPI * Area_Pdf
                         (Set, 1, P, Y, To_Normal ((Y - C) / R),
                          With_Selection => False));
               end;
            else
               Add (Total, 0.0);
            end if;
         end;

         --  Cone sampling: points on the visible cap, the irradiance.
         Uniform (Source, 0.0, 1.0, U);
         Uniform (Source, 0.0, 1.0, V);
         Sample_Light (Set, 1, P, U, V, S, Found);
         Assert (Found, "a sample of the sphere");
         Assert (Near (Distance (S.Point, C), R, 1.0E-9), "on the sphere");
         Assert (Near (Length (S.Wi), 1.0, 1.0E-12), "unit direction");
         Assert (Nearly_Equal (S.Point, P + S.Distance * S.Wi, 1.0E-9),
                 "Point = P + Distance Wi");
         Assert (S.Normal * (P - S.Point) >= -1.0E-9, "on the visible cap");
         Assert (Near (S.Pdf, Area_Pdf (Set, 1, P, S.Point, S.Normal, False),
                       1.0E-9 * S.Pdf), "Area_Pdf at the sample");
         Assert (not S.Is_Delta and then S.Li = Gray (L), "radiance");
         Add (Cone, L * (N * S.Wi) / S.Pdf);

         --  Uniform area sampling, independently.
         Uniform (Source, 0.0, 1.0, U);
         Uniform (Source, 0.0, 1.0, V);
         declare
            Ny : constant Vector3D := Samplers.Mappings.Uniform_Sphere (U, V);
            Y  : constant Point3D := C + R * Ny;
            W  : constant Vector3D := Normalize (Y - P);
         begin
            if Ny * (P - Y) > 0.0 then
               Add (By_Area, L * (N * W) * (-(Ny * W))
                      / Distance_Squared (P, Y) * 4.0 * MyPI * R * R);
            else
               Add (By_Area, 0.0);
            end if;
         end;
      end loop;
      Assert_Estimate (Total, 1.0, "the cone pdf integrates to 1");
      Assert_Estimate (Cone, MyPI * L / 9.0,
                       "irradiance by cone sampling (pi L sin² theta)");
      Assert_Estimate (By_Area, MyPI * L / 9.0,
                       "irradiance by area sampling");

      --  Inside a two-sided sphere: uniform by area, pdf integrating to 1.
      declare
         Inside : constant Point3D := C + V3 (0.3, 0.2, 0.1);
         Sum    : Accumulator;
      begin
         Clear (Set);
         Begin_Area_Light (Set, Id);
         Add_Sphere (Set, C, R, Gray_Emission (L, Two_Sided => True));
         End_Area_Light (Set);
         Finish (Set, 10.0);
         for K in 1 .. 5_000 loop
            Uniform (Source, 0.0, 1.0, U);
            Uniform (Source, 0.0, 1.0, V);
            declare
               D : constant Vector3D :=
                 Samplers.Mappings.Uniform_Sphere (U, V);
            begin
               Sphere_Hit (Inside, D, C, R, True, Hit, TH);
               Assert (Hit, "from inside, every ray meets the sphere");
               Add (Sum, 4.0 * MyPI * Area_Pdf
                      (Set, 1, Inside, Inside + TH * D,
                       To_Normal ((Inside + TH * D - C) / R), False));
            end;
            Sample_Light (Set, 1, Inside, U, V, S, Found);
            Assert (Found, "inside a two-sided sphere");
            Assert (Near (S.Pdf, Area_Pdf (Set, 1, Inside, S.Point, S.Normal,
                                           False),
                          1.0E-9 * S.Pdf), "Area_Pdf inside");
         end loop;
         Assert_Estimate (Sum, 1.0, "the area pdf inside integrates to 1");
         --  One-sided, from inside: no light reaches the point.
         Clear (Set);
         Begin_Area_Light (Set, Id);
         Add_Sphere (Set, C, R, Gray_Emission (L));
         End_Area_Light (Set);
         Finish (Set, 10.0);
         Sample_Light (Set, 1, Inside, 0.3, 0.6, S, Found);
         Assert (not Found, "a one-sided sphere does not light its inside");
      end;
   end Test_Sphere;

   ----------------
   -- Rectangles --
   ----------------

   function Corner_Angle (X, Y, H : LARGE_FLOAT) return LARGE_FLOAT is
     (Arctan (X * Y / (H * Sqrt (X * X + Y * Y + H * H))));
   --  The solid angle of the rectangle [0, X] × [0, Y] at height H above
   --  the point below its corner (signed by X and Y).

   function Corner_Factor (X, Y, H : LARGE_FLOAT) return LARGE_FLOAT is
      A : constant LARGE_FLOAT := X / H;
      B : constant LARGE_FLOAT := Y / H;
   begin
      return (A / Sqrt (1.0 + A * A) * Arctan (B / Sqrt (1.0 + A * A))
              + B / Sqrt (1.0 + B * B) * Arctan (A / Sqrt (1.0 + B * B)))
        / (2.0 * MyPI);
   end Corner_Factor;
   --  The view factor from a point to the parallel rectangle [0, X] ×
   --  [0, Y] at height H above it (signed).

   generic
      with function F (X, Y, H : LARGE_FLOAT) return LARGE_FLOAT;
   function Over (X0, X1, Y0, Y1, H : LARGE_FLOAT) return LARGE_FLOAT;
   function Over (X0, X1, Y0, Y1, H : LARGE_FLOAT) return LARGE_FLOAT is
     (F (X1, Y1, H) - F (X0, Y1, H) - F (X1, Y0, H) + F (X0, Y0, H));
   --  The same over [X0, X1] × [Y0, Y1], by inclusion and exclusion.

   function Solid_Angle is new Over (Corner_Angle);
   function View_Factor is new Over (Corner_Factor);

   procedure Test_Rectangle (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A      : constant LARGE_FLOAT := 0.6;
      B      : constant LARGE_FLOAT := 0.4;
      H      : constant LARGE_FLOAT := 0.4;
      --  Near: the squared distances to the nearest and farthest points
      --  differ by more than Spherical_Spread, so it is sampled by solid
      --  angle.
      L      : constant LARGE_FLOAT := 3.0;
      Corner : constant Point3D := P3 (-A, H, -B);
      E1     : constant Vector3D := V3 (2.0 * A, 0.0, 0.0);
      E2     : constant Vector3D := V3 (0.0, 0.0, 2.0 * B);
      Down   : constant Normal3D := N3 (0.0, -1.0, 0.0);
      Centre : constant Point3D := P3 (0.0, H, 0.0);
      Set    : Light_Set;
      Id     : Positive;
      Q      : constant Point3D := P3 (0.5, 0.0, 0.7);
      --  Off-centre: the rectangle spans x in [-1.1, 0.1], z in [-1.1,
      --  -0.3] seen from Q.
      X0 : constant LARGE_FLOAT := -A - 0.5;
      X1 : constant LARGE_FLOAT := A - 0.5;
      Z0 : constant LARGE_FLOAT := -B - 0.7;
      Z1 : constant LARGE_FLOAT := B - 0.7;
      Omega  : constant LARGE_FLOAT := Solid_Angle (X0, X1, Z0, Z1, H);
      Source : Random_Source := Make (22);
      Counts : array (0 .. 3, 0 .. 3) of Natural := [others => [others => 0]];
      Irradiance : Accumulator;
      S      : Light_Sample;
      Found  : Boolean;
      U, V   : LARGE_FLOAT;
      Draws  : constant := 40_000;
      Chi2   : LARGE_FLOAT := 0.0;
   begin
      Begin_Area_Light (Set, Id);
      Add_Parallelogram (Set, Corner, E1, E2, Down, Gray_Emission (L));
      End_Area_Light (Set);
      Finish (Set, 10.0);
      Assert_Near (1.0 / Area_Pdf (Set, 1, Origin, Centre, Down, False),
                   4.0 * Arcsin (A * B / Sqrt ((A * A + H * H)
                                               * (B * B + H * H))),
                   1.0E-9, "solid angle from below the centre");
      Assert_Near (1.0 / Area_Pdf (Set, 1, Q, Centre, Down, False), Omega,
                   1.0E-9, "solid angle off the centre");
      Assert_Near (Area_Pdf (Set, 1, P3 (0.0, H - 5.0, 0.0), Centre, Down,
                             False),
                   25.0 / (4.0 * A * B), 1.0E-9,
                   "far below the centre: by area, d² / (cos A)");

      for K in 1 .. Draws loop
         Uniform (Source, 0.0, 1.0, U);
         Uniform (Source, 0.0, 1.0, V);
         Sample_Light (Set, 1, Q, U, V, S, Found);
         Assert (Found, "a sample of the rectangle");
         Assert (abs (GetY (S.Point) - H) < 1.0E-9
                 and then GetX (S.Point) in -A - 1.0E-9 .. A + 1.0E-9
                 and then GetZ (S.Point) in -B - 1.0E-9 .. B + 1.0E-9,
                 "the sample lies on the rectangle");
         Assert (Near (S.Pdf, 1.0 / Omega, 1.0E-9 / Omega), "pdf 1 / Omega");
         Add (Irradiance, L * GetY (S.Wi) / S.Pdf);
         declare
            I : constant Natural := Natural'Min
              (3, Natural (LARGE_FLOAT'Floor
                             ((GetX (S.Point) + A) / (2.0 * A) * 4.0)));
            J : constant Natural := Natural'Min
              (3, Natural (LARGE_FLOAT'Floor
                             ((GetZ (S.Point) + B) / (2.0 * B) * 4.0)));
         begin
            Counts (I, J) := Counts (I, J) + 1;
         end;
      end loop;
      for I in 0 .. 3 loop
         for J in 0 .. 3 loop
            declare
               CX0 : constant LARGE_FLOAT :=
                 -A + 2.0 * A * LARGE_FLOAT (I) / 4.0 - 0.5;
               CZ0 : constant LARGE_FLOAT :=
                 -B + 2.0 * B * LARGE_FLOAT (J) / 4.0 - 0.7;
               Expected : constant LARGE_FLOAT :=
                 LARGE_FLOAT (Draws)
                 * Solid_Angle (CX0, CX0 + A / 2.0, CZ0, CZ0 + B / 2.0, H)
                 / Omega;
            begin
               Chi2 := Chi2
                 + (LARGE_FLOAT (Counts (I, J)) - Expected) ** 2 / Expected;
            end;
         end loop;
      end loop;
      Assert (Chi2 < Chi_Square_Limit (15),
              "samples uniform in solid angle: chi-square" & Chi2'Image);
      Assert_Estimate (Irradiance, MyPI * L * View_Factor (X0, X1, Z0, Z1, H),
                       "irradiance by spherical rectangle sampling");

      --  One-sided: nothing above it; two-sided: light on both sides.
      Sample_Light (Set, 1, P3 (0.0, 3.0, 0.0), 0.5, 0.5, S, Found);
      Assert (not Found, "nothing behind a one-sided rectangle");

      --  A small far rectangle is sampled by area (its solid angle is
      --  below Min_Solid_Angle), two-sided, seen from above.
      declare
         Small  : constant LARGE_FLOAT := 0.05;
         Height : constant LARGE_FLOAT := 4.0;
         By_Area : Accumulator;
      begin
         Clear (Set);
         Begin_Area_Light (Set, Id);
         Add_Parallelogram
           (Set, P3 (0.0, -Height, 0.0), V3 (Small, 0.0, 0.0),
            V3 (0.0, 0.0, Small), Down, Gray_Emission (L, True));
         End_Area_Light (Set);
         Finish (Set, 10.0);
         for K in 1 .. 5_000 loop
            Uniform (Source, 0.0, 1.0, U);
            Uniform (Source, 0.0, 1.0, V);
            Sample_Light (Set, 1, Origin, U, V, S, Found);
            Assert (Found, "a two-sided rectangle lights its back");
            Assert (Near
                      (S.Pdf, S.Distance ** 2
                              / (abs (S.Wi * To_Vector (Down)) * Small * Small),
                       1.0E-9 * S.Pdf), "area sampling's pdf");
            Assert (Near (S.Pdf, Area_Pdf (Set, 1, Origin, S.Point, S.Normal,
                                           False),
                          1.0E-9 * S.Pdf), "Area_Pdf of area sampling");
            Add (By_Area, L * (-GetY (S.Wi)) / S.Pdf);
         end loop;
         Assert_Estimate
           (By_Area, MyPI * L * View_Factor (0.0, Small, 0.0, Small, Height),
            "irradiance by area sampling");
      end;

      --  A sheared parallelogram is sampled by area, on its surface.
      Clear (Set);
      Begin_Area_Light (Set, Id);
      Add_Parallelogram (Set, Corner, E1, V3 (0.5, 0.0, 2.0 * B), Down,
                         Gray_Emission (L));
      End_Area_Light (Set);
      Finish (Set, 10.0);
      for K in 1 .. 1000 loop
         Uniform (Source, 0.0, 1.0, U);
         Uniform (Source, 0.0, 1.0, V);
         Sample_Light (Set, 1, Origin, U, V, S, Found);
         declare
            Z : constant LARGE_FLOAT := (GetZ (S.Point) + B) / (2.0 * B);
            X : constant LARGE_FLOAT := GetX (S.Point) + A - 0.5 * Z;
         begin
            Assert (Found and then abs (GetY (S.Point) - H) < 1.0E-9
                    and then Z in -1.0E-9 .. 1.0 + 1.0E-9
                    and then X in -1.0E-9 .. 2.0 * A + 1.0E-9,
                    "on the parallelogram");
         end;
      end loop;
   end Test_Rectangle;

   ------------------
   -- Environments --
   ------------------

   function Test_Picture return Images.Image is
      Img : Images.Image := Images.Create (16, 8);
   begin
      for Y in 0 .. 7 loop
         for X in 0 .. 15 loop
            Img.Set (X, Y, (0.2 + 0.1 * LARGE_FLOAT (X) / 16.0, 0.3,
                            0.5 * LARGE_FLOAT (Y + 1) / 8.0));
         end loop;
      end loop;
      for X in 0 .. 15 loop
         Img.Set (X, 7, Black);
      end loop;
      Img.Set (11, 2, (50.0, 40.0, 30.0));
      return Img;
   end Test_Picture;

   procedure Test_Environment (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      use Environments;
      Picture   : constant Images.Image := Test_Picture;
      Intensity : constant LARGE_FLOAT := 2.0;
      Turn      : constant LARGE_FLOAT := 30.0;
      Rotation  : constant Transformations.Transformation :=
        Transformations.Rotation_Y (Transformations.Degrees_To_Radians (Turn));
      E         : Environment_Map;
      S, TT     : LARGE_FLOAT;
      Source    : Random_Source := Make (23);
      Theta_Bins : constant := 8;
      Phi_Bins  : constant := 16;
      Sub       : constant := 12;
      Counts    : array (0 .. Theta_Bins - 1, 0 .. Phi_Bins - 1) of Natural :=
        [others => [others => 0]];
      Draws     : constant := 60_000;
      Chi2      : LARGE_FLOAT := 0.0;
      Integral  : LARGE_FLOAT := 0.0;

      function Direction (Theta, Phi : LARGE_FLOAT) return Vector3D is
        (V3 (Sin (Theta) * Cos (Phi), Cos (Theta), Sin (Theta) * Sin (Phi)));
      --  The world direction at the angle Theta from +y and the azimuth Phi
      --  about it.
   begin
      --  The mapping: the centre is straight ahead (-z), +x at s = 3/4,
      --  the zenith at the top.
      Assert_Near (From_Map (0.5, 0.5), V3 (0.0, 0.0, -1.0), 1.0E-12,
                   "centre of the picture");
      Assert_Near (From_Map (0.75, 0.5), V3 (1.0, 0.0, 0.0), 1.0E-12,
                   "three quarters across");
      Assert_Near (From_Map (0.3, 0.0), V3 (0.0, 1.0, 0.0), 1.0E-12,
                   "top row");
      To_Map (Normalize (V3 (0.3, -0.4, 0.5)), S, TT);
      Assert_Near (From_Map (S, TT), Normalize (V3 (0.3, -0.4, 0.5)),
                   1.0E-12, "round trip");

      Set_Image (E, Picture, Intensity, Turn);
      Assert (Has_Image (E) and then not Is_Black (E), "an image");
      --  At pixel centres, bilinear lookup gives the pixel; the map is
      --  turned by Rotation_Y.
      for Y in 0 .. 7 loop
         for X in 0 .. 15 loop
            declare
               Map_D : constant Vector3D :=
                 From_Map ((LARGE_FLOAT (X) + 0.5) / 16.0,
                           (LARGE_FLOAT (Y) + 0.5) / 8.0);
               Got   : constant RGB_Color :=
                 Radiance (E, Transformations.Apply (Rotation, Map_D));
               Want  : constant RGB_Color := Picture.Get (X, Y) * Intensity;
            begin
               Assert (abs (Got.R - Want.R) + abs (Got.G - Want.G)
                       + abs (Got.B - Want.B) < 1.0E-5 * (1.0 + Want.R),
                       "a pixel seen turned by 30 degrees");
            end;
         end loop;
      end loop;

      --  Pdf integrates to 1 (midpoint rule over the angles, d omega =
      --  sin theta d theta d phi), and the expected share of each cell of
      --  the histogram.
      declare
         Expected : array (0 .. Theta_Bins - 1, 0 .. Phi_Bins - 1)
           of LARGE_FLOAT := [others => [others => 0.0]];
         DTheta : constant LARGE_FLOAT :=
           MyPI / LARGE_FLOAT (Theta_Bins * Sub);
         DPhi   : constant LARGE_FLOAT :=
           2.0 * MyPI / LARGE_FLOAT (Phi_Bins * Sub);
      begin
         for I in 0 .. Theta_Bins * Sub - 1 loop
            for J in 0 .. Phi_Bins * Sub - 1 loop
               declare
                  Theta : constant LARGE_FLOAT :=
                    (LARGE_FLOAT (I) + 0.5) * DTheta;
                  P : constant LARGE_FLOAT := Pdf
                    (E, Direction (Theta, (LARGE_FLOAT (J) + 0.5) * DPhi))
                    * Sin (Theta) * DTheta * DPhi;
               begin
                  Integral := Integral + P;
                  Expected (I / Sub, J / Sub) :=
                    Expected (I / Sub, J / Sub) + P;
               end;
            end loop;
         end loop;
         Assert_Near (Integral, 1.0, 2.0E-3, "Pdf integrates to 1");

         for K in 1 .. Draws loop
            declare
               U, V, P  : LARGE_FLOAT;
               D        : Vector3D;
               L        : RGB_Color;
            begin
               Uniform (Source, 0.0, 1.0, U);
               Uniform (Source, 0.0, 1.0, V);
               Sample (E, U, V, D, L, P);
               Assert (Near (Length (D), 1.0, 1.0E-12), "unit direction");
               Assert (Near (P, Pdf (E, D), 1.0E-9 * P), "pdf of the sample");
               Assert (abs (L.R - Radiance (E, D).R) <= 1.0E-6 * (1.0 + L.R),
                       "radiance of the sample");
               declare
                  Theta : constant LARGE_FLOAT :=
                    Arccos (LARGE_FLOAT'Min (1.0, LARGE_FLOAT'Max
                                               (-1.0, GetY (D))));
                  Phi : LARGE_FLOAT :=
                    Arctan (GetZ (D), GetX (D));
               begin
                  if Phi < 0.0 then
                     Phi := Phi + 2.0 * MyPI;
                  end if;
                  declare
                     I : constant Natural := Natural'Min
                       (Theta_Bins - 1, Natural (LARGE_FLOAT'Floor
                          (Theta / MyPI * LARGE_FLOAT (Theta_Bins))));
                     J : constant Natural := Natural'Min
                       (Phi_Bins - 1, Natural (LARGE_FLOAT'Floor
                          (Phi / (2.0 * MyPI) * LARGE_FLOAT (Phi_Bins))));
                  begin
                     Counts (I, J) := Counts (I, J) + 1;
                  end;
               end;
            end;
         end loop;
         for I in 0 .. Theta_Bins - 1 loop
            for J in 0 .. Phi_Bins - 1 loop
               declare
                  Want : constant LARGE_FLOAT :=
                    Expected (I, J) / Integral * LARGE_FLOAT (Draws);
               begin
                  Chi2 := Chi2 + (LARGE_FLOAT (Counts (I, J)) - Want) ** 2
                    / Want;
               end;
            end loop;
         end loop;
         Assert (Chi2 < Chi_Square_Limit (Theta_Bins * Phi_Bins - 1),
                 "histogram of environment samples against Pdf: chi-square"
                 & Chi2'Image & " above"
                 & Chi_Square_Limit (Theta_Bins * Phi_Bins - 1)'Image);
      end;

      --  Mean luminance of a uniform picture; the constant environment.
      Set_Image (E, Images.Create (8, 4, (0.5, 0.25, 1.0)), 2.0, 0.0);
      Assert_Near (Mean_Luminance (E), 2.0 * Luminance ((0.5, 0.25, 1.0)),
                   1.0E-6, "mean luminance");
      Set_Constant (E, (0.25, 0.5, 0.75));
      Assert (not Has_Image (E)
              and then Radiance (E, V3 (0.0, 1.0, 0.0)) = (0.25, 0.5, 0.75),
              "constant environment");
      Assert_Near (Pdf (E, V3 (1.0, 0.0, 0.0)), 1.0 / (4.0 * MyPI), 1.0E-15,
                   "uniform pdf");
      Set_Constant (E, Black);
      Assert (Is_Black (E) and then Pdf (E, V3 (1.0, 0.0, 0.0)) = 0.0,
              "black environment");

      --  In a light set.
      declare
         Set   : Light_Set;
         Ls    : Light_Sample;
         Found : Boolean;
      begin
         Set_Environment (Set, Black, Picture, Intensity, Turn);
         Finish (Set, 1.0);
         Assert (Count (Set) = 1 and then Environment_Index (Set) = 1
                 and then Kind (Set, 1) = Environment_Light,
                 "the environment is a light");
         Sample_Light (Set, 1, Origin, 0.4, 0.3, Ls, Found);
         Assert (Found and then Ls.Distance = Rays.Infinity, "sampled");
         Assert_Near (Ls.Pdf, Environment_Pdf (Set, Ls.Wi, False),
                      1.0E-9 * Ls.Pdf, "Environment_Pdf");
         Assert (abs (Environment_Radiance (Set, Ls.Wi).G - Ls.Li.G)
                 <= 1.0E-9 * Ls.Li.G, "radiance");
      end;
   end Test_Environment;

   -------------------
   -- Light choice  --
   -------------------

   procedure Test_Choice (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Set    : Light_Set;
      Id     : Positive;
      Radius : constant LARGE_FLOAT := 2.0;
      Spot_Color : constant RGB_Color := (1.0, 0.5, 0.25);
      Powers : array (1 .. 5) of LARGE_FLOAT;
      Sum    : LARGE_FLOAT := 0.0;
      S      : Light_Sample;
      Found  : Boolean;
      Counts : array (1 .. 5) of Natural := [others => 0];
      Source : Random_Source := Make (24);
      U      : LARGE_FLOAT;
      Draws  : constant := 50_000;
   begin
      Add_Light (Set, (Light'(others => <>) with delta
                         Kind => Point, Position => P3 (0.0, 2.0, 0.0),
                         Intensity => 10.0));
      Add_Light (Set, (Light'(others => <>) with delta
                         Kind => Spot, Position => P3 (0.0, 3.0, 0.0),
                         Target => Origin, Angle => 30.0,
                         Falloff_Angle => 20.0, Color => Spot_Color,
                         Intensity => 5.0));
      Add_Light (Set, (Light'(others => <>) with delta
                         Kind => Directional, Intensity => 2.0));
      Begin_Area_Light (Set, Id);
      Add_Parallelogram (Set, P3 (-0.5, 1.0, -1.0), V3 (0.0, 0.0, 2.0),
                         V3 (1.0, 0.0, 0.0), N3 (0.0, -1.0, 0.0),
                         Gray_Emission (3.0));
      End_Area_Light (Set);
      Set_Environment (Set, Gray (0.5), Images.Create (0, 0), 1.0, 0.0);
      Finish (Set, Radius);
      Assert (Id = 4 and then Count (Set) = 5
              and then Environment_Index (Set) = 5, "five lights");
      Powers :=
        [4.0 * MyPI * 10.0,
         2.0 * MyPI * 5.0 * Luminance (Spot_Color)
           * (1.0 - 0.5 * (Cos (MyPI / 6.0) + Cos (MyPI / 9.0))),
         MyPI * Radius ** 2 * 2.0,
         MyPI * 2.0 * 3.0,
         4.0 * MyPI * MyPI * Radius ** 2 * 0.5];
      for I in Powers'Range loop
         Sum := Sum + Powers (I);
      end loop;
      for I in Powers'Range loop
         Assert_Near (Power (Set, I), Powers (I), 1.0E-9 * Powers (I),
                      "power of light" & I'Image);
         Assert_Near (Selection_Probability (Set, I), Powers (I) / Sum,
                      1.0E-12, "selection probability of light" & I'Image);
      end loop;

      for K in 1 .. Draws loop
         Uniform (Source, 0.0, 1.0, U);
         Sample (Set, P3 (0.1, 0.0, 0.1), U, 0.5, 0.5, S, Found);
         if Found then
            Counts (S.Light) := Counts (S.Light) + 1;
            if S.Is_Delta then
               Assert (Near (S.Pdf, Selection_Probability (Set, S.Light),
                             1.0E-15), "a delta light's pdf is its choice");
            end if;
         end if;
      end loop;
      for I in Counts'Range loop
         declare
            P : constant LARGE_FLOAT := Powers (I) / Sum;
         begin
            Assert (abs (LARGE_FLOAT (Counts (I)) - P * LARGE_FLOAT (Draws))
                    <= 4.0 * Sqrt (P * (1.0 - P) * LARGE_FLOAT (Draws)),
                    "light" & I'Image & " chosen" & Counts (I)'Image
                    & " times");
         end;
      end loop;

      --  The point light seen from (1, 0, 0): I / r² towards it.
      Sample_Light (Set, 1, P3 (1.0, 0.0, 0.0), 0.5, 0.5, S, Found);
      Assert (Found and then S.Is_Delta and then S.Pdf = 1.0, "point light");
      Assert_Near (S.Li.R, 10.0 / 5.0, 1.0E-12, "I / r²");
      Assert_Near (S.Wi, Normalize (V3 (-1.0, 2.0, 0.0)), 1.0E-12,
                   "towards the light");
      Assert_Near (S.Distance, Sqrt (5.0), 1.0E-12, "distance");
      --  The spot, outside its cone: nothing.
      Sample_Light (Set, 2, P3 (3.0, 0.0, 0.0), 0.5, 0.5, S, Found);
      Assert (not Found, "outside the spot's cone");
      --  The directional light: from above, at any distance.
      Sample_Light (Set, 3, Origin, 0.5, 0.5, S, Found);
      Assert (Found and then S.Distance = Rays.Infinity
              and then S.Li = Gray (2.0), "directional light");
      Assert_Near (S.Wi, V3 (0.0, 1.0, 0.0), 1.0E-15, "towards the light");
      Assert (Is_Area_Light (Set, 4) and then not Is_Area_Light (Set, 1)
              and then not Is_Area_Light (Set, Rays.No_Emitter)
              and then not Is_Area_Light (Set, Rays.Not_Sampled),
              "Is_Area_Light");
   end Test_Choice;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Sphere'Access,
                        "spheres: cone sampling, pdf, irradiance");
      Register_Routine (T, Test_Rectangle'Access,
                        "rectangles: spherical sampling, histogram, "
                        & "irradiance");
      Register_Routine (T, Test_Environment'Access,
                        "environment maps: histogram against Pdf, mapping");
      Register_Routine (T, Test_Choice'Access,
                        "lights chosen by power; delta lights");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Lights.Sampling.Tests;
