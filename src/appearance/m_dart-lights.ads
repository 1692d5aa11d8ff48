with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Math3D;   use M_Dart.Math3D;
with M_Dart.Colors;   use M_Dart.Colors;

--  Lights of the scene language (scene-format section 7), in radiometric
--  units: a point light's intensity is its radiant intensity (W/sr), a
--  directional light's the irradiance (W/m²) on a surface facing it, an
--  ambient light's the radiance arriving from every direction.

package M_Dart.Lights is

   type Light_Kind is (Point, Directional, Spot, Ambient);
   type Falloff_Kind is (Quadratic, None);
   --  Quadratic: physical 1/r²; None: the same irradiance at any distance.

   type Light is record
      Kind      : Light_Kind := Point;
      Position  : Point3D := ConstructPoint3D (0.0, 5.0, 5.0);
      --  Point lights.
      Direction : Vector3D := ConstructVector3D (0.0, -1.0, 0.0);
      --  Directional lights: the unit direction the light travels.
      Color     : RGB_Color := White;
      Intensity : LARGE_FLOAT := 10.0;
      Falloff   : Falloff_Kind := Quadratic;
      Target        : Point3D := Origin;
      Angle         : LARGE_FLOAT := 30.0;
      Falloff_Angle : LARGE_FLOAT := 25.0;
      --  Spot lights: the cone towards Target, full intensity within
      --  Falloff_Angle of its axis, fading smoothly to none at Angle
      --  (degrees).
      Occlusion : Boolean := False;
      Samples   : Positive := 16;
      Reach     : LARGE_FLOAT := LARGE_FLOAT'Last;
      --  Ambient lights: ambient occlusion with Samples cosine-weighted
      --  rays reaching Reach (the scene language's `distance`).
   end record;
   --  One light of any kind; the fields a kind does not use are ignored.

   type Incident_Light is record
      Direction  : Vector3D;
      --  Unit vector from the shaded point towards the light.
      Distance   : LARGE_FLOAT;
      --  To the light (LARGE_FLOAT'Last for a directional light).
      Irradiance : RGB_Color;
      --  On a surface facing the light; multiply by cos theta.
   end record;

   function Illuminate (L : Light; P : Point3D) return Incident_Light
     with Pre => L.Kind /= Ambient;
   --  The light arriving at P from L (before shadowing): for a point light
   --  I · color / r² (or I · color without falloff), for a directional one
   --  I · color; a spot light as a point light times its smooth falloff
   --  between the two angles.  A light exactly at P gives zero.

   function Ambient_Radiance (L : Light) return RGB_Color is
     (L.Color * L.Intensity) with Pre => L.Kind = Ambient;

end M_Dart.Lights;
