with Ada.Numerics.Generic_Elementary_Functions;
with AUnit.Test_Cases; use AUnit.Test_Cases;
with M_Dart.Graphics.Image_Canvases;
with M_Dart.Images;
with Test_Support;     use Test_Support;

package body M_Dart.Sphere_Tracer.Tests is

   use AUnit.Test_Cases.Registration;

   package EF is new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use EF;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Sphere_Tracer"));

   function P (X, Y, Z : LARGE_FLOAT) return Point3D
     renames ConstructPoint3D;
   function V (X, Y, Z : LARGE_FLOAT) return Vector3D
     renames ConstructVector3D;

   function Misses (R : Ray; T_Min, T_Max : LARGE_FLOAT) return Boolean is
      Ignored : LARGE_FLOAT;
   begin
      return not Intersect_Unit_Sphere (R, T_Min, T_Max, Ignored);
   end Misses;

   procedure Test_Unit_Sphere (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Hit_T : LARGE_FLOAT;
   begin
      Assert (Intersect_Unit_Sphere
                (Make_Ray (P (0.0, 0.0, 5.0), V (0.0, 0.0, -1.0)),
                 0.0, Infinity, Hit_T), "head-on ray hits");
      Assert_Near (Hit_T, 4.0, 1.0E-15, "head-on: t = 5 - 1");
      Assert (Intersect_Unit_Sphere
                (Make_Ray (P (0.0, 0.0, 5.0), V (0.0, 0.0, -2.0)),
                 0.0, Infinity, Hit_T), "unnormalized direction hits");
      Assert_Near (Hit_T, 2.0, 1.0E-15, "t scales with 1 / |D|");
      Assert (Intersect_Unit_Sphere
                (Make_Ray (Origin, V (0.0, 1.0, 0.0)), 0.0, Infinity,
                 Hit_T), "from inside");
      Assert_Near (Hit_T, 1.0, 1.0E-15, "from the centre: t = 1");
      Assert (Misses (Make_Ray (P (0.0, 1.5, 5.0), V (0.0, 0.0, -1.0)),
                      0.0, Infinity), "a ray above the sphere misses");
      Assert (Misses (Make_Ray (P (0.0, 0.0, 5.0), V (0.0, 0.0, 1.0)),
                      0.0, Infinity), "a sphere behind the ray is missed");
      Assert (Misses (Make_Ray (P (0.0, 0.0, 5.0), V (0.0, 0.0, -1.0)),
                      0.0, 3.9), "beyond T_Max is no hit");
      Assert (Intersect_Unit_Sphere
                (Make_Ray (P (0.0, 0.0, 5.0), V (0.0, 0.0, -1.0)),
                 4.5, Infinity, Hit_T), "T_Min skips the near root");
      Assert_Near (Hit_T, 6.0, 1.0E-15, "the far root");
      --  Far away, the schoolbook formula loses the near root to
      --  cancellation; the stable one must not.
      Assert (Intersect_Unit_Sphere
                (Make_Ray (P (0.0, 0.6, 1.0E7), V (0.0, 0.0, -1.0)),
                 0.0, Infinity, Hit_T), "a distant ray hits");
      Assert_Near (Hit_T, 1.0E7 - 0.8, 1.0E-8, "distant ray: t = 1e7 - 0.8");
   end Test_Unit_Sphere;

   --  An ellipsoid with semi-axes (A, B, C), turned by Theta about y and
   --  centred at Ctr: the unit sphere placed by Ctr · Ry (Theta) · S.
   A_Axis : constant LARGE_FLOAT := 2.0;
   B_Axis : constant LARGE_FLOAT := 0.5;
   C_Axis : constant LARGE_FLOAT := 1.0;
   Theta  : constant LARGE_FLOAT := 0.6;
   Cx     : constant LARGE_FLOAT := 0.3;
   Cy     : constant LARGE_FLOAT := -0.2;
   Cz     : constant LARGE_FLOAT := -0.5;

   function Placement return Transformation is
     (Translation (V (Cx, Cy, Cz)) * Rotation_Y (Theta)
      * Scaling (V (A_Axis, B_Axis, C_Axis)));

   --  The same ellipsoid by hand, in world coordinates: a point p is on it
   --  when q = Ry(-Theta) (p - Ctr) satisfies (qx/A)² + (qy/B)² + (qz/C)² = 1.
   --  Ry(phi) maps (x, y, z) to (x cos phi + z sin phi, y,
   --  -x sin phi + z cos phi).
   procedure To_Local (X, Y, Z : LARGE_FLOAT; Qx, Qy, Qz : out LARGE_FLOAT)
   is
   begin
      Qx := X * Cos (-Theta) + Z * Sin (-Theta);
      Qy := Y;
      Qz := -X * Sin (-Theta) + Z * Cos (-Theta);
   end To_Local;

   procedure Hand_Hit
     (Ox, Oy, Oz, Dx, Dy, Dz : LARGE_FLOAT;
      T_Hit : out LARGE_FLOAT; Hit : out Point3D; N : out Vector3D)
   is
      Qx, Qy, Qz, Ex, Ey, Ez : LARGE_FLOAT;
      QA, QB, QC, Disc       : LARGE_FLOAT;
      Gx, Gy, Gz             : LARGE_FLOAT;
   begin
      To_Local (Ox - Cx, Oy - Cy, Oz - Cz, Qx, Qy, Qz);
      To_Local (Dx, Dy, Dz, Ex, Ey, Ez);
      QA := (Ex / A_Axis) ** 2 + (Ey / B_Axis) ** 2 + (Ez / C_Axis) ** 2;
      QB := 2.0 * (Qx * Ex / A_Axis ** 2 + Qy * Ey / B_Axis ** 2
                   + Qz * Ez / C_Axis ** 2);
      QC := (Qx / A_Axis) ** 2 + (Qy / B_Axis) ** 2 + (Qz / C_Axis) ** 2
        - 1.0;
      Disc := QB * QB - 4.0 * QA * QC;
      T_Hit := (-QB - Sqrt (Disc)) / (2.0 * QA);
      Hit := P (Ox + T_Hit * Dx, Oy + T_Hit * Dy, Oz + T_Hit * Dz);
      --  The normal is the gradient of the implicit function: in local
      --  coordinates (2qx/A², 2qy/B², 2qz/C²), turned back by Ry(Theta).
      To_Local (GetX (Hit) - Cx, GetY (Hit) - Cy, GetZ (Hit) - Cz,
                Qx, Qy, Qz);
      Gx := Qx / A_Axis ** 2;
      Gy := Qy / B_Axis ** 2;
      Gz := Qz / C_Axis ** 2;
      N := Normalize (V (Gx * Cos (Theta) + Gz * Sin (Theta), Gy,
                         -Gx * Sin (Theta) + Gz * Cos (Theta)));
   end Hand_Hit;

   procedure Test_Transformed_Sphere (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      S      : constant Sphere := (Placement, White);
      Source : Random_Source := Make (77);
      Hit    : Hit_Record;
      Tx, Ty : LARGE_FLOAT;
      T_Hand : LARGE_FLOAT;
      P_Hand : Point3D;
      N_Hand : Vector3D;
      Hits   : Natural := 0;
   begin
      for I in 1 .. 2_000 loop
         Uniform (Source, -2.5, 2.5, Tx);
         Uniform (Source, -1.0, 1.0, Ty);
         declare
            Eye : constant Point3D := P (0.1, 0.4, 6.0);
            Dir : constant Vector3D :=
              Normalize (P (Tx, Ty, 0.0) - Eye);
            R   : constant Ray := Make_Ray (Eye, Dir);
         begin
            if Intersect (S, R, 0.0, Infinity, Hit) then
               Hits := Hits + 1;
               Hand_Hit (0.1, 0.4, 6.0, GetX (Dir), GetY (Dir), GetZ (Dir),
                         T_Hand, P_Hand, N_Hand);
               Assert_Near (Hit.T, T_Hand, 1.0E-9, "t");
               Assert_Near (Hit.Point, P_Hand, 1.0E-9, "hit point");
               Assert_Near (To_Vector (Hit.Normal), N_Hand, 1.0E-9,
                            "normal by the inverse transpose");
            end if;
         end;
      end loop;
      Assert (Hits > 500, "too few rays hit the ellipsoid:" & Hits'Image);
   end Test_Transformed_Sphere;

   procedure Test_Same_T (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  The book's open question: is t the same in both spaces when the
      --  object-space direction is not normalized?  Yes: the world point at
      --  t is the placement of the object point at the same t.  With the
      --  direction normalized, t changes by the factor |D'|.
      M     : constant Transformation := Placement;
      R     : constant Ray :=
        Make_Ray (P (0.1, 0.4, 6.0), Normalize (V (0.05, -0.1, -1.0)));
      Local : constant Ray :=
        Make_Ray (Apply_Inverse (M, R.Origin),
                  Apply_Inverse (M, R.Direction));
      Unit  : constant Ray :=
        Make_Ray (Local.Origin, Normalize (Local.Direction));
      T_Local, T_Unit : LARGE_FLOAT;
      Hit   : Hit_Record;
   begin
      Assert (Intersect_Unit_Sphere (Local, 0.0, Infinity, T_Local),
              "hits in object space");
      Assert (Intersect ((M, White), R, 0.0, Infinity, Hit),
              "hits in world space");
      Assert_Near (T_Local, Hit.T, 1.0E-12,
                   "t is the same in both spaces");
      Assert_Near (Apply (M, Point_At (Local, T_Local)), Point_At (R, Hit.T),
                   1.0E-12, "the object point maps to the world point");
      Assert (Intersect_Unit_Sphere (Unit, 0.0, Infinity, T_Unit),
              "hits with a normalized object-space direction");
      Assert_Near (T_Unit, T_Local * Length (Local.Direction), 1.0E-12,
                   "normalizing scales t by |D'|");
      Assert (abs (T_Unit - Hit.T) > 0.1,
              "so the normalized t is not the world t");
   end Test_Same_T;

   procedure Test_Shaded_Pixels (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W      : constant := 64;
      H      : constant := 48;
      Albedo : constant RGB_Color := (0.9, 0.6, 0.3);
      Light  : constant Point_Light :=
        (Position => P (-3.0, 4.0, 5.0), Intensity => (100.0, 80.0, 60.0));
      Ambient : constant RGB_Color := (0.05, 0.04, 0.03);
      S      : constant Scene :=
        (Sphere_Count => 1, Spheres => [1 => (Placement, Albedo)],
         Light => Light, Ambient => Ambient, Background => (0.1, 0.2, 0.3),
         Shadows => True);
      Aspect : constant LARGE_FLOAT := LARGE_FLOAT (W) / LARGE_FLOAT (H);
      Camera : constant Pinhole_Camera :=
        Look_At (Default_Position, Default_Target, Default_Up, 40.0, Aspect);
      Canvas : Graphics.Image_Canvases.Image_Canvas;
      Half_H : constant LARGE_FLOAT := Tan (20.0 * MyPI / 180.0);
      Checked : Natural := 0;
   begin
      Canvas.Initialize (W, H);
      Render (S, Camera, Canvas, Samples_Per_Pixel => 1);
      for Y in 0 .. H - 1 loop
         for X in 0 .. W - 1 loop
            declare
               --  The camera at (0, 0, 5) looking down -z, by hand: the ray
               --  through the pixel centre.
               U   : constant LARGE_FLOAT :=
                 (LARGE_FLOAT (X) + 0.5) / LARGE_FLOAT (W);
               Vv  : constant LARGE_FLOAT :=
                 (LARGE_FLOAT (Y) + 0.5) / LARGE_FLOAT (H);
               Dir : constant Vector3D := Normalize
                 (V ((2.0 * U - 1.0) * Half_H * Aspect,
                     (1.0 - 2.0 * Vv) * Half_H, -1.0));
               Qx, Qy, Qz, Ex, Ey, Ez, QA, QB, QC : LARGE_FLOAT;
               Expected : RGB_Color := S.Background;
               T_Hand   : LARGE_FLOAT;
               P_Hand   : Point3D;
               N_Hand   : Vector3D;
               Got      : constant Byte_RGB :=
                 To_Display (Canvas.Picture.Get (X, Y), (0.0, Clamp_Tone));
               Want     : Byte_RGB;
            begin
               To_Local (-Cx, -Cy, 5.0 - Cz, Qx, Qy, Qz);
               To_Local (GetX (Dir), GetY (Dir), GetZ (Dir), Ex, Ey, Ez);
               QA := (Ex / A_Axis) ** 2 + (Ey / B_Axis) ** 2
                 + (Ez / C_Axis) ** 2;
               QB := 2.0 * (Qx * Ex / A_Axis ** 2 + Qy * Ey / B_Axis ** 2
                            + Qz * Ez / C_Axis ** 2);
               QC := (Qx / A_Axis) ** 2 + (Qy / B_Axis) ** 2
                 + (Qz / C_Axis) ** 2 - 1.0;
               --  Skip pixels within a hair of the silhouette, where the
               --  hit/miss decision may differ by rounding.
               if QB * QB - 4.0 * QA * QC > 1.0E-6 then
                  Hand_Hit (0.0, 0.0, 5.0, GetX (Dir), GetY (Dir),
                            GetZ (Dir), T_Hand, P_Hand, N_Hand);
                  declare
                     L  : constant Vector3D := Light.Position - P_Hand;
                     Cs : constant LARGE_FLOAT := N_Hand * Normalize (L);
                  begin
                     --  A convex object never shadows itself where the
                     --  light is in front of the surface.
                     Expected := Albedo * Ambient;
                     if Cs > 0.0 then
                        Expected := Expected + Albedo * Light.Intensity
                          * (Cs / (MyPI * Length_Squared (L)));
                     end if;
                  end;
                  Checked := Checked + 1;
               elsif QB * QB - 4.0 * QA * QC > -1.0E-6 then
                  goto Next_Pixel;
               end if;
               Want := To_Display (Expected, (0.0, Clamp_Tone));
               Assert (abs (Integer (Got.R) - Integer (Want.R)) <= 1
                       and then abs (Integer (Got.G) - Integer (Want.G)) <= 1
                       and then abs (Integer (Got.B) - Integer (Want.B)) <= 1,
                       "pixel" & X'Image & Y'Image & ": got"
                       & Got.R'Image & Got.G'Image & Got.B'Image
                       & ", expected" & Want.R'Image & Want.G'Image
                       & Want.B'Image);
               <<Next_Pixel>>
            end;
         end loop;
      end loop;
      Assert (Checked > 300, "too few pixels on the ellipsoid:"
              & Checked'Image);
   end Test_Shaded_Pixels;

   procedure Test_Shadow (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  A small sphere between the light and the top of a big one: the
      --  top point gets the ambient term only.
      S : constant Scene :=
        (Sphere_Count => 2,
         Spheres => [1 => Make_Sphere (Origin, 1.0, White),
                     2 => Make_Sphere (P (0.0, 3.0, 0.0), 0.5, White)],
         Light => (P (0.0, 10.0, 0.0), Gray (100.0)),
         Ambient => Gray (0.1), Background => Black, Shadows => True);
      Top : constant Hit_Record :=
        (T => 1.0, Point => P (0.0, 1.0, 0.0),
         Normal | Geometric_Normal => ConstructNormal3D (0.0, 1.0, 0.0),
         UV => Origin_2D, others => <>);
      Lit : constant Scene := (S with delta Shadows => False);
   begin
      Assert (Nearly_Equal (Shade (S, Top, White), Gray (0.1), 1.0E-12),
              "a shadowed point gets the ambient term only");
      --  Unshadowed: 0.1 + 100 · cos 0 / (pi · 9²).
      Assert (Nearly_Equal (Shade (Lit, Top, White),
                            Gray (0.1 + 100.0 / (MyPI * 81.0)), 1.0E-12),
              "E = I cos(theta) / r², L = rho / pi · E");
   end Test_Shadow;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Unit_Sphere'Access, "unit sphere");
      Register_Routine (T, Test_Transformed_Sphere'Access,
                        "transformed sphere vs the world-space ellipsoid");
      Register_Routine (T, Test_Same_T'Access,
                        "t is the same in object and world space");
      Register_Routine (T, Test_Shaded_Pixels'Access,
                        "shaded pixels vs hand computation");
      Register_Routine (T, Test_Shadow'Access, "shadow ray, point light");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Sphere_Tracer.Tests;
