with Ada.Characters.Handling;
with Ada.Containers.Ordered_Maps;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with M_Dart.Bounding_Boxes;
with M_Dart.Cameras;
with M_Dart.Lights;
with M_Dart.Math3D;
with M_Dart.Objects.Groups;
with M_Dart.StdTypes;

package body Scene_Summary is

   use type M_Dart.StdTypes.LARGE_FLOAT;

   package Count_Maps is new Ada.Containers.Ordered_Maps
     (Unbounded_String, Positive);

   function Trim (N : Natural) return String is
     (Ada.Strings.Fixed.Trim (N'Image, Ada.Strings.Left));

   function Fixed_Number (X : M_Dart.StdTypes.LARGE_FLOAT) return String
     with Pre => abs X < 1.0E15;
   --  X with three decimals.

   function Number (X : M_Dart.StdTypes.LARGE_FLOAT) return String is
     (if abs X < 1.0E15 then Fixed_Number (X)
      else Ada.Strings.Fixed.Trim (X'Image, Ada.Strings.Left));
   --  X with three decimals; beyond 10^15 (a huge scene, fuzzed bounds)
   --  in exponent form, as three decimals would overflow.

   function Fixed_Number (X : M_Dart.StdTypes.LARGE_FLOAT) return String is
      Rounded : constant Long_Long_Integer :=
        Long_Long_Integer (X * 1000.0);
      Whole   : constant String :=
        Ada.Strings.Fixed.Trim (Long_Long_Integer'Image (abs Rounded / 1000),
                                Ada.Strings.Left);
      Part    : constant String :=
        Long_Long_Integer'Image (1000 + abs Rounded mod 1000);
   begin
      return (if Rounded < 0 then "-" else "") & Whole & "."
        & Part (Part'Last - 2 .. Part'Last);
   end Fixed_Number;

   function Point (P : M_Dart.Math3D.Point3D) return String is
     ("(" & Number (M_Dart.Math3D.GetX (P)) & ", "
      & Number (M_Dart.Math3D.GetY (P)) & ", "
      & Number (M_Dart.Math3D.GetZ (P)) & ")");

   procedure Add (Map : in out Count_Maps.Map; Kind : String) is
      Key : constant Unbounded_String := To_Unbounded_String (Kind);
   begin
      if Map.Contains (Key) then
         Map.Replace (Key, Map.Element (Key) + 1);
      else
         Map.Insert (Key, 1);
      end if;
   end Add;

   function Listing (Map : Count_Maps.Map) return String is
      Result : Unbounded_String;
   begin
      for C in Map.Iterate loop
         if Length (Result) > 0 then
            Append (Result, ", ");
         end if;
         Append (Result, Count_Maps.Key (C) & " "
                 & Trim (Count_Maps.Element (C)));
      end loop;
      return To_String (Result);
   end Listing;

   function Summary (W : M_Dart.Scenes.World) return String is
      use M_Dart;
      Kinds      : Count_Maps.Map;
      Light_Kinds : Count_Maps.Map;
      Primitives, Triangles : Natural := 0;
      Root       : constant Objects.Groups.Group_Access := W.Root;
      Box        : Bounding_Boxes.Bounding_Box := Bounding_Boxes.Empty;
      Infinite   : Natural := 0;
      LF         : constant Character := ASCII.LF;
   begin
      for I in 1 .. Root.Length loop
         Add (Kinds, Root.Child (I).Kind_Name);
         if Bounding_Boxes.Is_Finite (Root.Child (I).Bounds) then
            Box := Bounding_Boxes.Union (Box, Root.Child (I).Bounds);
         else
            Infinite := Infinite + 1;
         end if;
      end loop;
      Root.Count_Primitives (Primitives, Triangles);
      for L of W.Lights loop
         Add (Light_Kinds,
              Ada.Characters.Handling.To_Lower (Lights.Light_Kind'Image
                                                  (L.Kind)));
      end loop;
      return
        "objects: " & Trim (Root.Length)
        & (if Root.Length > 0 then " (" & Listing (Kinds) & ")" else "") & LF
        & "primitives: " & Trim (Primitives) & LF
        & "triangles: " & Trim (Triangles) & LF
        & "lights: " & Trim (Natural (W.Lights.Length))
        & (if W.Lights.Is_Empty then "" else " (" & Listing (Light_Kinds)
           & ")") & LF
        & "materials: " & Trim (Natural (W.Materials.Length)) & LF
        & "bounds: "
        & (if Bounding_Boxes.Is_Empty (Box) then "none"
           else Point (Box.Min) & " .. " & Point (Box.Max))
        & (if Infinite > 0 then " and" & Infinite'Image & " infinite"
           & (if Infinite = 1 then " object" else " objects") else "") & LF
        & "camera: "
        & Ada.Characters.Handling.To_Lower (W.Camera.Kind'Image) & " at "
        & Point (W.Camera.Position)
        & " looking at " & Point (W.Camera.Look_At)
        & (case W.Camera.Kind is
              when Cameras.Perspective | Cameras.Fisheye =>
                 ", fov " & Number (W.Camera.Fov),
              when Cameras.Orthographic =>
                 (if W.Camera.Width > 0.0
                  then ", width " & Number (W.Camera.Width) else ""),
              when Cameras.Spherical => "") & LF
        & "picture: " & Trim (W.Settings.Width) & "x"
        & Trim (W.Settings.Height) & ", " & Trim (W.Settings.Samples)
        & " spp, output " & To_String (W.Settings.Output);
   end Summary;

end Scene_Summary;
