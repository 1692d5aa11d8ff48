with Ada.Numerics.Generic_Elementary_Functions;
with M_Dart.Textures.Perlin;

package body M_Dart.Textures is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   type Level_Store is access Level_Array;
   type Texel_Store is access Texel_Array;
   --  Where Make_Picture builds a pyramid (then read through the access
   --  to constant types; never freed).

   function Make_Picture
     (Width, Height : Positive; Texels : Texel_Array) return Picture
   is
      function Count return Positive is
         N    : Positive := 1;
         W, H : Positive := 1;
      begin
         W := Width;
         H := Height;
         while W > 1 or else H > 1 loop
            W := (W + 1) / 2;
            H := (H + 1) / 2;
            N := N + 1;
         end loop;
         return N;
      end Count;
      Levels : constant Level_Store :=
        new Level_Array (0 .. Count - 1);
      Total  : Natural := 0;
   begin
      for L in Levels'Range loop
         Levels (L) :=
           (Width  => (if L = 0 then Width else (Levels (L - 1).Width + 1) / 2),
            Height => (if L = 0 then Height
                       else (Levels (L - 1).Height + 1) / 2),
            Offset => Total);
         Total := Total + Levels (L).Width * Levels (L).Height;
      end loop;
      declare
         All_Texels : constant Texel_Store :=
           new Texel_Array (0 .. Total - 1);
      begin
         All_Texels (0 .. Width * Height - 1) := Texels;
         for L in 1 .. Levels'Last loop
            declare
               Up   : Level_Record renames Levels (L - 1);
               Here : Level_Record renames Levels (L);
               function Above (X, Y : Natural) return RGB_Color is
                 (All_Texels (Up.Offset
                              + Natural'Min (Y, Up.Height - 1) * Up.Width
                              + Natural'Min (X, Up.Width - 1)));
            begin
               for Y in 0 .. Here.Height - 1 loop
                  for X in 0 .. Here.Width - 1 loop
                     All_Texels (Here.Offset + Y * Here.Width + X) :=
                       0.25 * (Above (2 * X, 2 * Y)
                               + Above (2 * X + 1, 2 * Y)
                               + Above (2 * X, 2 * Y + 1)
                               + Above (2 * X + 1, 2 * Y + 1));
                  end loop;
               end loop;
            end;
         end loop;
         return (Width  => Width, Height => Height,
                 Texels => Texel_Access (All_Texels),
                 Levels => Level_Access (Levels));
      end;
   end Make_Picture;

   function Wrap (I, N : Integer) return Natural is
     (I mod N) with Inline;

   function Texel (Pic : Picture; X, Y : Integer) return RGB_Color is
     (Pic.Texels (Pic.Texels'First
                  + Wrap (Y, Pic.Height) * Pic.Width
                  + Wrap (X, Pic.Width)));

   function Cell (V : LARGE_FLOAT) return Integer is
     (if V >= -1.0E9 and then V <= 1.0E9
      then Integer (LARGE_FLOAT'Floor (V)) else 0)
     with Inline;
   --  floor (V); 0 for values beyond ±10⁹ and NaN (no exception, no
   --  index out of the picture).

   function Level_Texel (Pic : Picture; Level : Natural; X, Y : Integer)
      return RGB_Color
   is
      L : Level_Record renames Pic.Levels (Level);
   begin
      return Pic.Texels (Pic.Texels'First + L.Offset
                         + Wrap (Y, L.Height) * L.Width
                         + Wrap (X, L.Width));
   end Level_Texel;

   function Repeat (S : LARGE_FLOAT) return LARGE_FLOAT is
     (if S >= -1.0E9 and then S <= 1.0E9 then S - LARGE_FLOAT'Floor (S)
      else 0.0)
     with Inline;
   --  S in [0, 1) (repeat first, so that the texel units stay small);
   --  NaN and coordinates beyond ±10⁹ read as 0.

   function Bilinear_At
     (Pic : Picture; Level : Natural; S, T : LARGE_FLOAT) return RGB_Color
   is
      L  : Level_Record renames Pic.Levels (Level);
      XC : constant LARGE_FLOAT := Repeat (S) * LARGE_FLOAT (L.Width) - 0.5;
      YC : constant LARGE_FLOAT :=
        (1.0 - Repeat (T)) * LARGE_FLOAT (L.Height) - 0.5;
      X0 : constant Integer := Cell (XC);
      Y0 : constant Integer := Cell (YC);
      FX : constant LARGE_FLOAT := XC - LARGE_FLOAT (X0);
      FY : constant LARGE_FLOAT := YC - LARGE_FLOAT (Y0);
   begin
      return (1.0 - FY)
          * ((1.0 - FX) * Level_Texel (Pic, Level, X0, Y0)
             + FX * Level_Texel (Pic, Level, X0 + 1, Y0))
        + FY
          * ((1.0 - FX) * Level_Texel (Pic, Level, X0, Y0 + 1)
             + FX * Level_Texel (Pic, Level, X0 + 1, Y0 + 1));
   end Bilinear_At;

   function Lookup_Level
     (Pic : Picture; S, T : LARGE_FLOAT; Level : LARGE_FLOAT)
      return RGB_Color
   is
      Last    : constant Natural := Level_Count (Pic) - 1;
      Clamped : constant LARGE_FLOAT :=
        (if Level >= 0.0 and then Level <= LARGE_FLOAT (Last) then Level
         elsif Level > LARGE_FLOAT (Last) then LARGE_FLOAT (Last)
         else 0.0);
      L0      : constant Natural :=
        Natural'Min (Natural (LARGE_FLOAT'Floor (Clamped)), Last);
      F       : constant LARGE_FLOAT := Clamped - LARGE_FLOAT (L0);
   begin
      if F <= 0.0 or else L0 = Last then
         return Bilinear_At (Pic, L0, S, T);
      end if;
      return (1.0 - F) * Bilinear_At (Pic, L0, S, T)
        + F * Bilinear_At (Pic, L0 + 1, S, T);
   end Lookup_Level;

   function Level_Of (Pic : Picture; Texels : LARGE_FLOAT)
      return LARGE_FLOAT is
     (if Texels > 1.0 and then Texels <= 1.0E30
      then LARGE_FLOAT'Min (Elementary.Log (Texels, 2.0),
                            LARGE_FLOAT (Level_Count (Pic) - 1))
      elsif Texels > 1.0E30 then LARGE_FLOAT (Level_Count (Pic) - 1)
      else 0.0);

   function Lookup
     (Pic : Picture; S, T : LARGE_FLOAT; Filter : Filter_Kind)
      return RGB_Color
   is
      X  : constant LARGE_FLOAT := Repeat (S) * LARGE_FLOAT (Pic.Width);
      Y  : constant LARGE_FLOAT :=
        (1.0 - Repeat (T)) * LARGE_FLOAT (Pic.Height);
   begin
      case Filter is
         when Nearest =>
            return Texel (Pic, Cell (X), Cell (Y));
         when Bilinear =>
            declare
               XC : constant LARGE_FLOAT := X - 0.5;
               YC : constant LARGE_FLOAT := Y - 0.5;
               X0 : constant Integer := Cell (XC);
               Y0 : constant Integer := Cell (YC);
               FX : constant LARGE_FLOAT := XC - LARGE_FLOAT (X0);
               FY : constant LARGE_FLOAT := YC - LARGE_FLOAT (Y0);
            begin
               return (1.0 - FY)
                   * ((1.0 - FX) * Texel (Pic, X0, Y0)
                      + FX * Texel (Pic, X0 + 1, Y0))
                 + FY
                   * ((1.0 - FX) * Texel (Pic, X0, Y0 + 1)
                      + FX * Texel (Pic, X0 + 1, Y0 + 1));
            end;
      end case;
   end Lookup;

   function Default (Kind : Texture_Kind) return Texture is
     ((Kind     => Kind,
       Octaves  => (if Kind in Turbulence | Marble then 6 else 1),
       Strength => (if Kind = Wood then 1.0 else 5.0),
       others   => <>));

   procedure Add
     (T : in out Table; Tex : Texture; Id : out Texture_Id) is
   begin
      T.Append (Tex);
      Id := Natural (T.Length);
   end Add;

   function Longitude (X, Z : LARGE_FLOAT) return LARGE_FLOAT is
     (if X = 0.0 and then Z = 0.0 then 0.5
      else 0.5 + Elementary.Arctan (X, Z) * MyPI2_Inv);

   function Map
     (Mapping : Mapping_Kind; Q : Point3D; UV : Point2D) return Point2D
   is
      X : constant LARGE_FLOAT := GetX (Q);
      Y : constant LARGE_FLOAT := GetY (Q);
      Z : constant LARGE_FLOAT := GetZ (Q);
      function Unit (C : LARGE_FLOAT) return LARGE_FLOAT is
        ((C + 1.0) * 0.5);
   begin
      case Mapping is
         when UV_Map =>
            return UV;
         when Planar =>
            return ConstructPoint2D (X, Y);
         when Spherical =>
            declare
               R : constant LARGE_FLOAT :=
                 Elementary.Sqrt (X * X + Y * Y + Z * Z);
            begin
               return ConstructPoint2D
                 (Longitude (X, Z),
                  (if R = 0.0 then 0.5
                   else Elementary.Arccos
                     (LARGE_FLOAT'Max (-1.0, LARGE_FLOAT'Min (1.0, -Y / R)))
                   * MyPI_Inv));
            end;
         when Cylindrical =>
            return ConstructPoint2D (Longitude (X, Z), Y);
         when Box =>
            if abs X >= abs Y and then abs X >= abs Z then
               return ConstructPoint2D
                 ((if X >= 0.0 then Unit (-Z) else Unit (Z)), Unit (Y));
            elsif abs Y >= abs Z then
               return ConstructPoint2D
                 (Unit (X), (if Y >= 0.0 then Unit (-Z) else Unit (Z)));
            else
               return ConstructPoint2D
                 ((if Z >= 0.0 then Unit (X) else Unit (-X)), Unit (Y));
            end if;
      end case;
   end Map;

   Nudge : constant LARGE_FLOAT := 1.0E-6;
   --  Added before the checker's floors: a floor lying exactly on a cell
   --  boundary (a plane at y = 0) is in one cell, not in both by rounding.

   function Mix (A, B : RGB_Color; T : LARGE_FLOAT) return RGB_Color is
     ((1.0 - T) * A + T * B) with Inline;

   function Footprint_Texels
     (Tex : Texture; Q : Point3D; F : Footprint) return LARGE_FLOAT
   is
      W     : constant LARGE_FLOAT := LARGE_FLOAT (Tex.Pic.Width);
      H     : constant LARGE_FLOAT := LARGE_FLOAT (Tex.Pic.Height);
      Big   : constant LARGE_FLOAT := LARGE_FLOAT'Max (W, H);
      Diag  : constant LARGE_FLOAT := 1.0 / Elementary.Sqrt (3.0);
      K     : constant LARGE_FLOAT :=
        Length (Apply_Inverse (Tex.Pattern,
                               ConstructVector3D (Diag, Diag, Diag)));
      X     : constant LARGE_FLOAT := GetX (Q);
      Y     : constant LARGE_FLOAT := GetY (Q);
      Z     : constant LARGE_FLOAT := GetZ (Q);
      Tiny  : constant LARGE_FLOAT := 1.0E-12;
   begin
      if F.Width <= 0.0 then
         return 0.0;
      end if;
      case Tex.Mapping is
         when UV_Map =>
            return Big * (if F.UV_Width > 0.0 then F.UV_Width else F.Width);
         when Planar =>
            return F.Width * K * Big;
         when Spherical =>
            declare
               R : constant LARGE_FLOAT :=
                 LARGE_FLOAT'Max
                   (Tiny, Elementary.Sqrt (X * X + Y * Y + Z * Z));
            begin
               return F.Width * K
                 * LARGE_FLOAT'Max (W * MyPI2_Inv, H * MyPI_Inv) / R;
            end;
         when Cylindrical =>
            declare
               R : constant LARGE_FLOAT :=
                 LARGE_FLOAT'Max (Tiny, Elementary.Sqrt (X * X + Z * Z));
            begin
               return F.Width * K * LARGE_FLOAT'Max (W * MyPI2_Inv / R, H);
            end;
         when Box =>
            return F.Width * K * Big * 0.5;
      end case;
   end Footprint_Texels;

   function Has_Image (T : Table; Id : Texture_Id) return Boolean is
   begin
      if Id = No_Texture or else Id > Natural (T.Length) then
         return False;
      end if;
      declare
         Tex : constant Texture := T.Element (Id);
      begin
         return Tex.Kind = Image or else Has_Image (T, Tex.Child_1)
           or else Has_Image (T, Tex.Child_2);
      end;
   end Has_Image;

   function Evaluate
     (T : Table; Id : Texture_Id; P : Point3D; UV : Point2D;
      F : Footprint := No_Footprint)
      return RGB_Color
   is
      Tex : constant Texture := T.Element (Id);
      Q   : constant Point3D := Apply_Inverse (Tex.Pattern, P);
      X   : constant LARGE_FLOAT := GetX (Q);
      Y   : constant LARGE_FLOAT := GetY (Q);
      Z   : constant LARGE_FLOAT := GetZ (Q);

      function First return RGB_Color is
        (if Tex.Child_1 = No_Texture then Tex.Color_1
         else Evaluate (T, Tex.Child_1, P, UV, F));
      function Second return RGB_Color is
        (if Tex.Child_2 = No_Texture then Tex.Color_2
         else Evaluate (T, Tex.Child_2, P, UV, F));
      function Blend (F : LARGE_FLOAT) return RGB_Color is
        (Mix (First, Second, LARGE_FLOAT'Max (0.0, LARGE_FLOAT'Min (1.0, F))));
   begin
      case Tex.Kind is
         when Checker =>
            return
              (if (Cell (X / Tex.Size + Nudge) + Cell (Y / Tex.Size + Nudge)
                   + Cell (Z / Tex.Size + Nudge)) mod 2 = 0
               then First else Second);
         when Checker_2D =>
            return
              (if (Cell (GetX (UV) * Tex.Scale_U + Nudge)
                   + Cell (GetY (UV) * Tex.Scale_V + Nudge)) mod 2 = 0
               then First else Second);
         when Gradient =>
            return Blend ((To_Vector (Q) * Tex.Direction)
                          / (Tex.Direction * Tex.Direction));
         when Noise =>
            return Blend (0.5 * (1.0 + Perlin.FBm (Q, Tex.Octaves)));
         when Turbulence =>
            return Blend (Perlin.Turbulence (Q, Tex.Octaves));
         when Marble =>
            return Blend
              (0.5 * (1.0 + Elementary.Sin
                 (X + Tex.Strength
                      * Perlin.Turbulence (Q, Tex.Octaves))));
         when Wood =>
            declare
               G : constant LARGE_FLOAT :=
                 Tex.Rings * Elementary.Sqrt (X * X + Z * Z)
                 + Tex.Strength * Perlin.Noise (Q);
            begin
               return Blend (G - LARGE_FLOAT'Floor (G));
            end;
         when Granite =>
            return Blend
              (2.0 * Perlin.Turbulence
                 (ConstructPoint3D (4.0 * X, 4.0 * Y, 4.0 * Z), 6));
         when Image =>
            declare
               ST : constant Point2D := Map (Tex.Mapping, Q, UV);
            begin
               if Tex.Filter = Bilinear and then F.Width > 0.0
                 and then Level_Count (Tex.Pic) > 0
               then
                  return Lookup_Level
                    (Tex.Pic, GetX (ST), GetY (ST),
                     Level_Of (Tex.Pic, Footprint_Texels (Tex, Q, F)));
               end if;
               return Lookup (Tex.Pic, GetX (ST), GetY (ST), Tex.Filter);
            end;
      end case;
   end Evaluate;

   function Mean (T : Table; Id : Texture_Id) return RGB_Color is
      Tex : constant Texture := T.Element (Id);
   begin
      if Tex.Kind = Image then
         return (if Level_Count (Tex.Pic) > 0
                 then Level_Texel (Tex.Pic, Level_Count (Tex.Pic) - 1, 0, 0)
                 else Black);
      end if;
      return 0.5 * ((if Tex.Child_1 = No_Texture then Tex.Color_1
                     else Mean (T, Tex.Child_1))
                    + (if Tex.Child_2 = No_Texture then Tex.Color_2
                       else Mean (T, Tex.Child_2)));
   end Mean;

   function Value
     (T : Table; Id : Texture_Id; P : Point3D; UV : Point2D)
      return LARGE_FLOAT is
     (Average (Evaluate (T, Id, P, UV)));

end M_Dart.Textures;
