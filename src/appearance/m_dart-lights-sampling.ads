with M_Dart.Rays;
with M_Dart.Materials;
with M_Dart.Images;
private with Ada.Containers.Vectors;
private with M_Dart.Distributions;
private with M_Dart.Lights.Environments;

--  The lights of a scene as Monte Carlo integrators sample them (book
--  chapters 10 and 11; pbrt's Light and LightSampler): next-event
--  estimation picks a light and a point or direction on it, and multiple
--  importance sampling asks how likely light sampling was to choose a
--  direction that BSDF sampling found.
--
--  A Light_Set holds every light that can be sampled, numbered 1 .. Count
--  (the numbers are the Rays.Emitter_Id of hits on area lights):
--
--    point, spot, directional  the lights of scene-format section 7, in
--                      the order of the scene (delta lights: a single
--                      direction from each point, no area);
--    area lights       emissive surfaces, each a list of world-space parts
--                      (parallelograms, triangles, ellipses — disks and
--                      annuli under any affine map — and spheres) of one
--                      emissive occurrence in the scene: a rectangle, disk,
--                      sphere or triangle is one part, a box six, a mesh
--                      one per emissive triangle;
--    environment       the `environment` (constant or image), at most one.
--
--  Ambient lights are not in the set: they are uniform, not sampled (the
--  integrators add them, with ambient occlusion when asked).
--
--  Sampling strategies, by part (pdf: the density per steradian at the
--  reference point P):
--
--    sphere            by solid angle: a direction uniform in the cone of
--                      the sphere seen from P, pdf 1 / (2 pi (1 - cos
--                      theta_max)) (when P is inside, uniform by area);
--    rectangle         by solid angle: spherical rectangle sampling
--                      (Urena, Fajardo and King 2013), pdf 1 / Omega, when
--                      the solid angle Omega is at least Min_Solid_Angle
--                      and the rectangle near (Spherical_Spread), else by
--                      area;
--    anything else     by area: a part chosen in proportion to its area
--                      (a sheared parallelogram, a triangle, an ellipse, or
--                      every part of a light of several parts), a point
--                      uniform on it, pdf d² / (|cos theta_y| · A) with A
--                      the light's total area and theta_y the angle at the
--                      light between its normal and the direction to P.
--
--  Lights are chosen in proportion to their power (an alias table): 4 pi I
--  for a point light, 2 pi (1 - (cos a_in + cos a_out) / 2) I for a spot, pi
--  R² E for a directional light and 4 pi² R² L_mean for the environment
--  (R: the radius of the scene's bounding sphere), pi A L (twice that when
--  two-sided) for an area light (L the mean of a textured emission); each
--  times its color's luminance.
--
--  A set is built once when a scene is prepared (M_Dart.Scenes.Lighting:
--  Clear, Add_* , Finish) and then only read: Sample, Sample_Light and the
--  pdfs allocate nothing and may be called from any number of tasks.

package M_Dart.Lights.Sampling is

   type Light_Set is limited private;
   type Light_Set_Access is access Light_Set;
   --  A scene owns one set (Scenes.World.Light_Set).

   type Sampled_Kind is
     (Point_Light, Spot_Light, Directional_Light, Area_Light,
      Environment_Light);

   function Count (Set : Light_Set) return Natural;
   --  The number of lights, after Finish.

   function Kind (Set : Light_Set; Light : Positive) return Sampled_Kind
     with Pre => Light <= Count (Set);

   function Is_Delta (Set : Light_Set; Light : Positive) return Boolean is
     (Kind (Set, Light) in Point_Light | Spot_Light | Directional_Light)
     with Pre => Light <= Count (Set);
   --  Whether the light comes from a single direction (no BSDF sample can
   --  hit it).

   function Is_Area_Light (Set : Light_Set; Id : Rays.Emitter_Id)
     return Boolean;
   --  Whether Id (a hit's Emitter) is an area light of the set; False for
   --  No_Emitter, Not_Sampled and any other number.

   function Environment_Index (Set : Light_Set) return Natural;
   --  The environment's number, 0 when there is none (or it is black).

   function Power (Set : Light_Set; Light : Positive) return LARGE_FLOAT
     with Pre => Light <= Count (Set);
   --  The weight of Light in the choice by power (see the package comment).

   function Selection_Probability (Set : Light_Set; Light : Positive)
     return LARGE_FLOAT
     with Pre  => Light <= Count (Set),
          Post => Selection_Probability'Result in 0.0 .. 1.0;
   --  The probability that Sample chooses Light: its power over the total.

   function Area (Set : Light_Set; Light : Positive) return LARGE_FLOAT
     with Pre => Light <= Count (Set) and then Kind (Set, Light) = Area_Light;
   --  The total area of an area light's parts (world units²).

   --------------
   -- Emission --
   --------------

   type Emission is record
      Radiance  : RGB_Color := Black;
      --  W/m²/sr, leaving the front (and, two-sided, the back).
      Two_Sided : Boolean := False;
      Textured  : Boolean := False;
      --  The emitted color is a texture: Radiance is its mean (for the
      --  light's power), the radiance at a sampled point is the one of the
      --  surface there (Light_Sample.Textured).
   end record;
   --  What an emissive surface gives off.

   function Emission_Of (M : Materials.Material) return Emission;
   --  An `emissive` material's Color · Strength, not textured; black for
   --  other kinds.  (M_Dart.Scenes.Lighting gives a textured one the
   --  mean of its texture, Textures.Mean, and Textured.)

   function Emitted
     (M : Materials.Material; Geometric_Normal : Normal3D;
      Towards : Vector3D) return RGB_Color;
   --  The radiance an emissive surface of material M sends in the
   --  direction Towards (leaving the surface; any length): Color ·
   --  Strength on the front side (Towards · Geometric_Normal > 0, the
   --  normal as Hit_Record gives it) or on both sides when Two_Sided; black
   --  behind a one-sided one and for every other kind (Materials.Emitted
   --  with the side worked out).

   function Environment_Radiance (Set : Light_Set; Direction : Vector3D)
     return RGB_Color
     with Pre => abs (Length (Direction) - 1.0) < 1.0E-6;
   --  The radiance the environment sends back along the unit Direction
   --  (black without an environment): what a ray that escapes sees.

   --------------
   -- Building --
   --------------

   procedure Clear (Set : in out Light_Set)
     with Post => Count (Set) = 0;
   --  Empty the set, freeing what it held.

   procedure Add_Light (Set : in out Light_Set; L : Light)
     with Pre => L.Kind /= Ambient;
   --  A point, spot or directional light.

   procedure Begin_Area_Light (Set : in out Light_Set; Id : out Positive);
   --  Open a new area light, whose number is Id; its parts follow (at
   --  least one), then End_Area_Light.

   procedure Add_Parallelogram
     (Set    : in out Light_Set;
      Corner : Point3D;
      Edge1, Edge2 : Vector3D;
      Front  : Normal3D;
      Light  : Emission)
     with Pre => Length_Squared (Edge1 ** Edge2) > 0.0
                 and then abs (Length (Front) - 1.0) < 1.0E-6;
   --  The points Corner + a Edge1 + b Edge2, a and b in [0, 1], emitting on
   --  the side of the unit normal Front.  A rectangle (Edge1 ⟂ Edge2 to
   --  1e-9) alone in its light is sampled by solid angle.

   procedure Add_Triangle
     (Set        : in out Light_Set;
      P1, P2, P3 : Point3D;
      Front      : Normal3D;
      Light      : Emission)
     with Pre => Length_Squared ((P2 - P1) ** (P3 - P1)) > 0.0
                 and then abs (Length (Front) - 1.0) < 1.0E-6;

   procedure Add_Ellipse
     (Set          : in out Light_Set;
      Center       : Point3D;
      Axis1, Axis2 : Vector3D;
      Hole         : LARGE_FLOAT;
      Front        : Normal3D;
      Light        : Emission)
     with Pre => Length_Squared (Axis1 ** Axis2) > 0.0
                 and then Hole >= 0.0 and then Hole < 1.0
                 and then abs (Length (Front) - 1.0) < 1.0E-6;
   --  The points Center + r (cos phi Axis1 + sin phi Axis2) with r in
   --  [Hole, 1]: a disk (Hole 0) or annulus of radius |Axis| when the axes
   --  are orthogonal and of one length, its image under an affine map
   --  otherwise.

   procedure Add_Sphere
     (Set    : in out Light_Set;
      Center : Point3D;
      Radius : LARGE_FLOAT;
      Light  : Emission)
     with Pre => Radius > 0.0;
   --  Emitting outwards (and inwards too when two-sided).  A sphere alone
   --  in its light is sampled by solid angle.

   procedure End_Area_Light (Set : in out Light_Set);
   --  Close the light opened by Begin_Area_Light.

   function Part_Count (Set : Light_Set) return Natural;
   --  The parts of every area light so far (what a scene preparation may
   --  limit: see Max_Parts).

   Max_Parts : constant := 2 ** 22;
   --  The most parts a scene prepares (4 194 304 emissive triangles);
   --  emitters past that are left to BSDF sampling.

   procedure Set_Environment
     (Set       : in out Light_Set;
      Color     : RGB_Color;
      Picture   : Images.Image;
      Intensity : LARGE_FLOAT;
      Rotate_Y  : LARGE_FLOAT)
     with Pre => Intensity >= 0.0;
   --  The environment: Picture (equirectangular) times Intensity, turned
   --  by Rotate_Y degrees about +y, or Color times Intensity when Picture
   --  is empty (see M_Dart.Lights.Environments).  It becomes a light of
   --  the set unless it is black.

   procedure Finish (Set : in out Light_Set; Scene_Radius : LARGE_FLOAT)
     with Pre => Scene_Radius > 0.0;
   --  Number the lights and build the choice by power; Scene_Radius is the
   --  radius of a sphere around the scene's finite objects (for the power
   --  of the directional lights and the environment, and of lights without
   --  falloff).

   --------------
   -- Sampling --
   --------------

   type Light_Sample is record
      Light    : Natural := 0;
      --  The light sampled.
      Wi       : Vector3D := ConstructVector3D (0.0, 0.0, 1.0);
      --  The unit direction from the reference point towards the light.
      Distance : LARGE_FLOAT := 0.0;
      --  To the sampled point of the light along Wi; Rays.Infinity for
      --  directional lights and the environment.  A shadow ray tests
      --  (0, Distance) shortened by its offsets.
      Point    : Point3D := Origin;
      --  The sampled point (area, point and spot lights).
      Normal   : Normal3D := ConstructNormal3D (0.0, 0.0, 1.0);
      --  The light's unit geometric normal there (area lights).
      Li       : RGB_Color := Black;
      --  The radiance arriving along -Wi (area lights, environment); for a
      --  delta light the irradiance on a surface facing it (Illuminate:
      --  I · color / r², falloff and spot cone included).
      Pdf      : LARGE_FLOAT := 0.0;
      --  The density per steradian of Wi (delta lights: 1), including the
      --  probability of choosing the light when Sample chose it.
      Is_Delta : Boolean := False;
      --  A point, spot or directional light: no density, weigh by 1 / Pdf
      --  only.
      Textured : Boolean := False;
      --  An area light whose emission is a texture: Li is only its mean,
      --  and the caller looks up the radiance of the surface at Point
      --  (M_Dart.Integrators.Area_Lighting.Light_Contribution traces the
      --  shadow ray to the light's surface and takes its emission there).
   end record;
   --  One light sample at a reference point: its contribution to the light
   --  reflected there is f · Li · |cos theta| / Pdf (for a delta light,
   --  f · Li · |cos theta| / Pdf as well, Pdf then being the probability).

   Min_Solid_Angle : constant := 1.0E-3;
   --  Below this solid angle (sr) a rectangle is sampled by area (the
   --  spherical construction loses precision and gains nothing there).

   Spherical_Spread : constant := 3.0;
   --  A rectangle is sampled by solid angle only where the squared
   --  distances from the shading point to its nearest and farthest points
   --  differ by more than this factor (bounds from the rectangle's
   --  extent): farther away, the density by area varies by less than
   --  3 ** 1.5 = 5.2 over the rectangle and costs a fraction of the
   --  spherical construction (four arc cosines, a sine and a cosine).
   --  Measured on the Cornell box at 16 spp against 1024 spp: always by
   --  solid angle RMSE 0.0242 in 3.9 s of CPU, with this rule 0.0247 in
   --  3.2 s, always by area 0.0247 in 3.1 s — the spherical construction
   --  pays only near a large light.

   procedure Sample_Light
     (Set    : Light_Set;
      Light  : Positive;
      P      : Point3D;
      U, V   : LARGE_FLOAT;
      Result : out Light_Sample;
      Found  : out Boolean)
     with Pre => Light <= Count (Set) and then U in 0.0 .. 1.0
                 and then V in 0.0 .. 1.0;
   --  A sample of Light seen from P for the uniform numbers (U, V), its Pdf
   --  not including any choice of light.  Found is False when the sample
   --  brings nothing (P behind a one-sided emitter, outside a spot's cone,
   --  at the light itself); Result is then undefined.

   procedure Sample
     (Set      : Light_Set;
      P        : Point3D;
      U_Select : LARGE_FLOAT;
      U, V     : LARGE_FLOAT;
      Result   : out Light_Sample;
      Found    : out Boolean)
     with Pre => U_Select >= 0.0 and then U_Select < 1.0
                 and then U in 0.0 .. 1.0 and then V in 0.0 .. 1.0;
   --  Choose a light by power with U_Select, then Sample_Light; Result.Pdf
   --  includes the probability of the choice.  Found is False also when the
   --  set has no light of non-zero power.

   function Area_Pdf
     (Set            : Light_Set;
      Light          : Positive;
      P              : Point3D;
      Y              : Point3D;
      Normal_Y       : Normal3D;
      With_Selection : Boolean := True) return LARGE_FLOAT
     with Pre  => Light <= Count (Set)
                  and then Kind (Set, Light) = Area_Light,
          Post => Area_Pdf'Result >= 0.0;
   --  The density per steradian with which sampling Light from P returns
   --  the direction towards Y, a point of the light where a ray from P
   --  first meets it (as a BSDF sample found it), with Normal_Y the
   --  geometric normal there; times Selection_Probability when
   --  With_Selection (the density of Sample), not (that of Sample_Light).

   function Environment_Pdf
     (Set            : Light_Set;
      Direction      : Vector3D;
      With_Selection : Boolean := True) return LARGE_FLOAT
     with Pre  => abs (Length (Direction) - 1.0) < 1.0E-6,
          Post => Environment_Pdf'Result >= 0.0;
   --  The same for the environment and the unit Direction of an escaping
   --  ray (0 without an environment).

private

   type Part_Kind is (Parallelogram, Rectangle, Triangle, Ellipse, Sphere);
   --  Rectangle: a parallelogram with orthogonal edges.

   type Part is record
      Kind         : Part_Kind := Parallelogram;
      Origin       : Point3D := M_Dart.Math3D.Origin;
      --  Corner (parallelogram, rectangle), P1 (triangle), centre.
      Edge1, Edge2 : Vector3D := Zero_Vector;
      --  The edges (parallelogram, rectangle), P2 − P1 and P3 − P1
      --  (triangle), the axes (ellipse).
      Hole         : LARGE_FLOAT := 0.0;
      --  Ellipse: the inner radius over the outer.
      Radius       : LARGE_FLOAT := 0.0;
      --  Sphere.
      Front        : Normal3D := ConstructNormal3D (0.0, 0.0, 1.0);
      --  Unit; the side that emits (spheres: outwards, computed per point).
      Area         : LARGE_FLOAT := 0.0;
      Light        : Emission;
      Length1, Length2 : LARGE_FLOAT := 0.0;
      Unit1, Unit2, Unit_Normal : Vector3D := Zero_Vector;
      --  Rectangles: the edges' lengths, the edges over them and
      --  Unit1 × Unit2, computed once when the set is made (Setup needs
      --  them for every sample).
   end record;

   package Part_Vectors is new Ada.Containers.Vectors (Positive, Part);

   type Part_Array is array (Positive range <>) of Part;
   type Part_Array_Access is access Part_Array;
   type Weights_Access is access Distributions.Weight_Array;

   type Light_Record is record
      Kind       : Sampled_Kind := Point_Light;
      Source     : Light;
      --  Point, spot and directional lights.
      First_Part : Positive := 1;
      Last_Part  : Natural := 0;
      --  Area lights: their parts, and their area CDF in the same places.
      Area       : LARGE_FLOAT := 0.0;
      Power      : LARGE_FLOAT := 0.0;
   end record;

   package Light_Vectors is new Ada.Containers.Vectors
     (Positive, Light_Record);

   type Light_Array is array (Positive range <>) of Light_Record;
   type Light_Array_Access is access Light_Array;

   type Light_Set is limited record
      Building    : Light_Vectors.Vector;
      Pending     : Part_Vectors.Vector;
      --  While building; emptied by Finish.
      Open        : Natural := 0;
      --  The area light being built (0: none).
      Lights      : Light_Array_Access;
      Parts       : Part_Array_Access;
      Part_CDF    : Weights_Access;
      --  Per area light, over its parts: Distributions.Find_Interval's
      --  form on the slice First_Part .. Last_Part.
      Choice      : Distributions.Alias_Table;
      --  By power.
      Environment : Environments.Environment_Map;
      Env_Index   : Natural := 0;
   end record;

end M_Dart.Lights.Sampling;
