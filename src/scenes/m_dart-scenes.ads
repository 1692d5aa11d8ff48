with Ada.Containers.Vectors;
with Ada.Strings.Unbounded;
with M_Dart.StdTypes;       use M_Dart.StdTypes;
with M_Dart.Math3D;         use M_Dart.Math3D;
with M_Dart.Colors;         use M_Dart.Colors;
with M_Dart.Rays;           use M_Dart.Rays;
with M_Dart.Materials;
with M_Dart.Lights;
with M_Dart.Cameras;
with M_Dart.Random;
with M_Dart.Objects.Groups;

--  The world a renderer draws: objects, lights, materials, the camera and
--  the settings, as a scene file (M_Dart.Scene_Files) or a program builds
--  it.

package M_Dart.Scenes is

   package Material_Vectors is new Ada.Containers.Vectors
     (Positive, Materials.Material, Materials."=");
   package Light_Vectors is new Ada.Containers.Vectors
     (Positive, Lights.Light, Lights."=");
   package String_Vectors is new Ada.Containers.Vectors
     (Positive, Ada.Strings.Unbounded.Unbounded_String,
      Ada.Strings.Unbounded."=");

   type Integrator_Kind is
     (Ray_Cast, Whitted, Area_Light, Path, Ambient_Occlusion, Radiosity);
   --  The scene language's raycast, whitted, arealight, path, ao, radiosity.
   --  Ray_Cast is the one implemented now (chapter 7's model extended:
   --  ambient, Lambert and Phong from point, directional and spot lights,
   --  hard shadows); a scene asking for another is rendered with it and a
   --  warning.

   type Sampler_Kind is
     (Random_Sampler, Regular, Jittered, N_Rooks, Multi_Jittered,
      Hammersley, Sobol);
   type Filter_Kind is (Box_Filter, Tent, Gaussian, Mitchell);

   type Acceleration_Kind is (BVH, Grid, None);
   --  How the renderer finds the objects a ray meets (book chapter 14):
   --  a bounding volume hierarchy, the book's uniform grid, or testing
   --  every object (`settings { acceleration bvh|grid|none }`).

   type Environment_Description is record
      Present   : Boolean := False;
      Color     : RGB_Color := Black;
      Image     : Ada.Strings.Unbounded.Unbounded_String;
      --  An equirectangular picture ("" for none), path as resolved.
      Intensity : LARGE_FLOAT := 1.0;
      Rotate_Y  : LARGE_FLOAT := 0.0;
      --  Degrees.
   end record;
   --  `environment { ... }`: what rays that escape see, and (with the
   --  integrators of chapter 11) a light.

   type Camera_Description is record
      Position       : Point3D  := Cameras.Default_Position;
      Look_At        : Point3D  := Cameras.Default_Target;
      Up             : Vector3D := Cameras.Default_Up;
      Fov            : LARGE_FLOAT := Cameras.Default_Fov;
      --  Vertical field of view, degrees.
      Aperture       : LARGE_FLOAT := 0.0;
      --  Lens radius; 0: a pinhole.
      Focus_Distance : LARGE_FLOAT := 0.0;
      --  0: the distance from Position to Look_At.
   end record;
   --  `camera perspective { ... }` as written; Make_Camera turns it into a
   --  camera for a given image size.

   function Make_Camera
     (Description : Camera_Description; Aspect : LARGE_FLOAT)
      return Cameras.Perspective_Camera
     with Pre => Aspect > 0.0;

   type Settings_Record is record
      Width            : Positive := 800;
      Height           : Positive := 600;
      Samples          : Positive := 16;
      --  Per pixel.
      Sampler          : Sampler_Kind := Multi_Jittered;
      Filter           : Filter_Kind := Box_Filter;
      Filter_Radius    : LARGE_FLOAT := 0.5;
      --  Pixels.
      Integrator       : Integrator_Kind := Ray_Cast;
      --  The scene language's default is path once the path tracer exists;
      --  until then the most complete integrator there is.
      Max_Depth        : Natural := 8;
      Russian_Roulette : Natural := 3;
      Background       : RGB_Color := Black;
      --  The radiance of rays that escape.
      Tone             : Tone_Mapper := ACES;
      Exposure         : LARGE_FLOAT := 0.0;
      --  Stops.
      Output           : Ada.Strings.Unbounded.Unbounded_String :=
        Ada.Strings.Unbounded.To_Unbounded_String ("render.png");
      Seed             : Random.Unsigned_64 := 1;
      Acceleration     : Acceleration_Kind := BVH;
      Patch_Size       : LARGE_FLOAT := 0.25;
      Iterations       : Positive := 64;
      Tolerance        : LARGE_FLOAT := 1.0E-3;
      Final_Gather     : Boolean := True;
      --  The radiosity { ... } block.
   end record;
   --  `settings { ... }` with the defaults of scene-format section 9.

   type World is record
      Root      : Objects.Groups.Group_Access := Objects.Groups.Create;
      --  Every rendered object.
      Materials : Material_Vectors.Vector;
      --  Indexed by Rays.Material_Id; No_Material means
      --  Materials.Default_Material.
      Lights    : Light_Vectors.Vector;
      Camera      : Camera_Description;
      Settings    : Settings_Record;
      Environment : Environment_Description;
      Warnings    : String_Vectors.Vector;
      --  Complete "file:line:column: warning: ..." lines about features
      --  read but not yet rendered as written.
   end record;

   function Add_Material
     (W : in out World; M : Materials.Material) return Material_Id;
   --  Store M and return its id.

   function Material_Of (W : World; Id : Material_Id)
     return Materials.Material;
   --  The material of Id; the default matte for No_Material.
   --
   --  Renderers read the vectors of a World with Element, never with
   --  "for ... of" or indexing (Constant_Reference): those update the
   --  container's tampering counters, a write to memory that every task
   --  shares, which costs the second processor its speed.

   function Ambient_Light (W : World) return RGB_Color;
   --  The sum of the radiance of every ambient light.

end M_Dart.Scenes;
