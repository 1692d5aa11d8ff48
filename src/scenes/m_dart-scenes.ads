with Ada.Containers.Vectors;
with Ada.Strings.Unbounded;
with M_Dart.StdTypes;       use M_Dart.StdTypes;
with M_Dart.Math3D;         use M_Dart.Math3D;
with M_Dart.Colors;         use M_Dart.Colors;
with M_Dart.Rays;           use M_Dart.Rays;
with M_Dart.Materials;
with M_Dart.Textures;
with M_Dart.Lights;
with M_Dart.Lights.Sampling;
with M_Dart.Images;
with M_Dart.Cameras;
with M_Dart.Random;
with M_Dart.Samplers;
with M_Dart.Filters;
with M_Dart.Objects.Groups;

--  The world a renderer draws: objects, lights, materials, the camera and
--  the settings, as a scene file (M_Dart.Scene_Files) or a program builds
--  it.

package M_Dart.Scenes is

   use type Cameras.Projection;

   package Material_Vectors is new Ada.Containers.Vectors
     (Positive, Materials.Material, Materials."=");
   package Light_Vectors is new Ada.Containers.Vectors
     (Positive, Lights.Light, Lights."=");
   package String_Vectors is new Ada.Containers.Vectors
     (Positive, Ada.Strings.Unbounded.Unbounded_String,
      Ada.Strings.Unbounded."=");

   package Picture_Vectors is new Ada.Containers.Vectors
     (Positive, M_Dart.Textures.Picture, M_Dart.Textures."=");

   type Input_Kind is
     (Scene_File, Included_File, Mesh_File, Material_Library, Picture_File);
   --  What a file the scene loader read is: the scene file itself, a file
   --  it includes (directly or not), an OBJ or PLY mesh, an MTL library of
   --  an OBJ mesh, a picture (image texture, normal or bump map,
   --  environment image).

   type Input_File is record
      Name : Ada.Strings.Unbounded.Unbounded_String;
      --  The path the loader opened (relative to the current folder or
      --  absolute).
      Kind : Input_Kind := Scene_File;
   end record;

   package Input_File_Vectors is
     new Ada.Containers.Vectors (Positive, Input_File);

   type Integrator_Kind is
     (Ray_Cast, Whitted, Area_Light, Path, Ambient_Occlusion, Radiosity);
   --  The scene language's raycast, whitted, arealight, path, ao, radiosity.
   --  Ray_Cast: direct light from point, directional and spot lights with
   --  hard shadows, through the BSDFs (M_Dart.Integrators.Ray_Cast);
   --  Whitted: that plus recursive mirror reflection and refraction
   --  (M_Dart.Integrators.Whitted); Area_Light: direct light from every
   --  light, area lights and the environment included, soft shadows
   --  (M_Dart.Integrators.Area_Lighting); Ambient_Occlusion: the ambient
   --  occlusion alone (M_Dart.Integrators.Ambient_Occlusion); Path: the
   --  path tracer (M_Dart.Integrators.Path_Tracing); Radiosity: the
   --  finite-element solution (M_Dart.Radiosity.Display).

   subtype Sampler_Kind is Samplers.Sampler_Kind;
   --  The scene language's samplers (M_Dart.Samplers).
   subtype Filter_Kind is Filters.Filter_Kind;
   --  The scene language's filters (M_Dart.Filters); its values, here too:
   function Box_Filter return Filter_Kind renames Filters.Box_Filter;
   function Tent return Filter_Kind renames Filters.Tent;
   function Gaussian return Filter_Kind renames Filters.Gaussian;
   function Mitchell return Filter_Kind renames Filters.Mitchell;

   type Form_Factor_Method is (Ray_Cast_Form_Factors, Hemicube);
   --  How radiosity computes its form factors (`form_factor raycast|
   --  hemicube` in the radiosity block; M_Dart.Radiosity.Form_Factors).

   type Radiosity_Solver is (Progressive, Gauss_Seidel);
   --  How radiosity solves its system (`solver progressive|gauss_seidel`;
   --  M_Dart.Radiosity.Solvers).

   type Radiosity_Solution is abstract tagged limited null record;
   --  A solved radiosity system: M_Dart.Radiosity.Solution is the one type
   --  derived from it (declared here so that a World can hold one without
   --  depending on the radiosity packages).
   type Radiosity_Solution_Access is access all Radiosity_Solution'Class;
   type Radiosity_Holder is record
      Solution : Radiosity_Solution_Access;
      --  null until the world is solved (M_Dart.Radiosity.Solvers.
      --  Ensure_Solved) or a solution is loaded (M_Dart.Radiosity.Files).
   end record;
   type Radiosity_Holder_Access is access Radiosity_Holder;

   type Acceleration_Kind is (BVH, Grid, None);
   --  How the renderer finds the objects a ray meets (book chapter 14):
   --  a bounding volume hierarchy, the book's uniform grid, or testing
   --  every object (`settings { acceleration bvh|grid|none }`).

   type Environment_Description is record
      Present   : Boolean := False;
      Color     : RGB_Color := Black;
      Image     : Ada.Strings.Unbounded.Unbounded_String;
      --  An equirectangular picture ("" for none), path as resolved.
      Picture   : Images.Image;
      --  That picture, decoded when the scene is loaded (empty for none).
      Intensity : LARGE_FLOAT := 1.0;
      Rotate_Y  : LARGE_FLOAT := 0.0;
      --  Degrees.
   end record;
   --  `environment { ... }`: what rays that escape see, and a light
   --  (M_Dart.Lights.Environments has the mapping of the picture).

   type Camera_Description is record
      Kind           : Cameras.Projection := Cameras.Perspective;
      Position       : Point3D  := Cameras.Default_Position;
      Look_At        : Point3D  := Cameras.Default_Target;
      Up             : Vector3D := Cameras.Default_Up;
      Fov            : LARGE_FLOAT := Cameras.Default_Fov;
      --  Degrees: the vertical field of view of a perspective camera, the
      --  angle across the image circle of a fisheye (its default is
      --  Cameras.Default_Fisheye_Fov).
      Width          : LARGE_FLOAT := 0.0;
      --  Orthographic: the visible width in scene units; 0: what the
      --  default perspective camera (fov 40) sees at the distance of
      --  Look_At, 2 d tan 20° · aspect.
      Aperture       : LARGE_FLOAT := 0.0;
      --  Lens radius; 0: a pinhole.
      Focus_Distance : LARGE_FLOAT := 0.0;
      --  0: the distance from Position to Look_At.
   end record;
   --  `camera KIND { ... }` as written; Make_Camera turns it into a
   --  camera for a given image size.

   function Make_Camera
     (Description : Camera_Description; Aspect : LARGE_FLOAT)
      return Cameras.Camera
     with Pre => Aspect > 0.0,
          Post => Make_Camera'Result.Kind = Description.Kind;

   type Settings_Record is record
      Width            : Positive := 800;
      Height           : Positive := 600;
      Samples          : Positive := 16;
      --  Per pixel.
      Sampler          : Sampler_Kind := Samplers.Multi_Jittered;
      Filter           : Filter_Kind := Box_Filter;
      Filter_Radius    : LARGE_FLOAT := 0.5;
      --  Pixels.
      Integrator       : Integrator_Kind := Path;
      --  The scene language's default: the path tracer.
      Max_Depth        : Natural := 8;
      Russian_Roulette : Natural := 3;
      Clamp            : LARGE_FLOAT := 0.0;
      --  The path tracer's firefly clamp: a sample's radiance is scaled
      --  down to at most Clamp in its largest component (biased); 0: off.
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
      Form_Factor      : Form_Factor_Method := Ray_Cast_Form_Factors;
      Solver           : Radiosity_Solver := Progressive;
      Subdivide        : Natural := 1;
      --  Passes of adaptive subdivision (0: none).
      Gather_Rays      : Positive := 16;
      --  Final-gather rays per camera sample.
      --  The radiosity { ... } block.
   end record;
   --  `settings { ... }` with the defaults of scene-format section 9.

   type World is record
      Root      : Objects.Groups.Group_Access := Objects.Groups.Create;
      --  Every rendered object.
      Materials : Material_Vectors.Vector;
      --  Indexed by Rays.Material_Id; No_Material means
      --  Materials.Default_Material.  Add with Add_Material only.
      Bumpy     : Boolean := False;
      --  Some material has a bump or normal map (kept by Add_Material):
      --  else Apply_Bump has nothing to look up.
      Lights    : Light_Vectors.Vector;
      Textures  : M_Dart.Textures.Table;
      --  Indexed by Textures.Texture_Id (the materials' textures).
      Texture_Files    : String_Vectors.Vector;
      Texture_Pictures : Picture_Vectors.Vector;
      --  The pictures of the image textures, decoded once per file (the
      --  path as resolved, and its texels, in the same place).
      Camera      : Camera_Description;
      Settings    : Settings_Record;
      Environment : Environment_Description;
      Warnings    : String_Vectors.Vector;
      --  Complete "file:line:column: warning: ..." lines about features
      --  read but not yet rendered as written.
      Inputs      : Input_File_Vectors.Vector;
      --  Every file the scene loader read, once each, in the order first
      --  read: the scene, its includes, then the meshes, their MTL
      --  libraries and the pictures as the statements name them
      --  (Input_Digest).
      Light_Set   : M_Dart.Lights.Sampling.Light_Set_Access :=
        new M_Dart.Lights.Sampling.Light_Set;
      --  The lights as integrators sample them (area lights and the
      --  environment included), built from the rest of the world by
      --  M_Dart.Scenes.Lighting.Prepare, which Rendering.Render calls
      --  before it traces any ray.  Copies of a World share it, as they
      --  share Root.
      Radiosity   : Radiosity_Holder_Access := new Radiosity_Holder;
      --  The radiosity solution of the world once solved or loaded
      --  (Rendering.Render solves it first for `integrator radiosity`);
      --  shared by copies, as Light_Set.
   end record;

   procedure Add_Input
     (W : in out World; Name : String; Kind : Input_Kind);
   --  Record that the loader read the file Name (nothing when Name is
   --  recorded already).

   subtype Digest_Text is String (1 .. 64);
   --  A SHA-256 digest in lowercase hexadecimal.

   function Input_Digest
     (W : World; Data_Only : Boolean := False) return Digest_Text;
   --  The SHA-256 of every file of W.Inputs, in order: for each its kind,
   --  its name (relative to the scene file's folder when it is inside
   --  it, so that the same files seen from another current folder give
   --  the same digest), its size and its bytes as they are on disk now (a
   --  file that can no longer be read counts as a marker "unreadable").
   --  Data_Only: only the meshes, libraries and pictures, not the scene
   --  language's files.  What a partial render, a state file and a
   --  radiosity solution record, so that one made before any input file
   --  changed is refused.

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

   function Material_At
     (W : World; Hit : Hit_Record;
      F : M_Dart.Textures.Footprint := M_Dart.Textures.No_Footprint)
     return Materials.Material;
   --  The material of the surface at Hit: Material_Of (W, Hit.Material)
   --  with each textured color (Color, Specular_Color, Reflection_Color)
   --  replaced by its texture's value at Hit.Object_Point and Hit.UV,
   --  image textures filtered over the footprint F (none: level 0 of
   --  their mip pyramid).  What every integrator shades with
   --  (M_Dart.BRDFs.For_Material takes its Color as the color at the
   --  point).

   function Camera_Cone (W : World) return M_Dart.Textures.Ray_Cone;
   --  The ray cone of one pixel of W's camera (W.Settings.Height pixels
   --  high): (Cameras.Pixel_Base, Cameras.Pixel_Spread).

   function Cone_Footprint
     (Cone : M_Dart.Textures.Ray_Cone; R : Ray; Hit : Hit_Record)
      return M_Dart.Textures.Footprint;
   --  The footprint of the cone Cone of ray R at its hit Hit:
   --  w = Width_At (Cone, d) / max (|cos θ|, 1/1000), d the hit's distance
   --  (Hit.T · |R.Direction|), θ the angle between the ray and the
   --  geometric normal (the beam stretched along the surface; taken
   --  isotropically), moved to object space by the inverse of
   --  Hit.Placement (its scale along (1, 1, 1)), and in units of u:
   --  w / |Hit.DPDU|.  No_Footprint for a cone of width 0 there.

   function Pixel_Footprint
     (W : World; Camera_Ray : Ray; Hit : Hit_Record)
      return M_Dart.Textures.Footprint;
   --  Cone_Footprint (Camera_Cone (W), Camera_Ray, Hit): one pixel of W's
   --  camera at the hit of a camera ray.

   function Needs_Footprint (W : World; Hit : Hit_Record) return Boolean;
   --  Whether the material at Hit has an image texture among its colors
   --  (Textures.Has_Image), the only textures a footprint changes: callers
   --  compute footprints only then.

   function Material_At
     (W : World; Hit : Hit_Record; R : Ray;
      Cone : M_Dart.Textures.Ray_Cone)
     return Materials.Material;
   --  Material_At (W, Hit, Cone_Footprint (Cone, R, Hit)) for the hit of
   --  ray R carrying Cone; the footprint is computed only when the
   --  material has an image texture (Needs_Footprint).

   function Material_At
     (W : World; Hit : Hit_Record; Camera_Ray : Ray)
     return Materials.Material;
   --  Material_At (W, Hit, Camera_Ray, Camera_Cone (W)) for the hit of a
   --  camera ray (the cone is made only when the material needs it).

   procedure Apply_Bump (W : World; Hit : in out Hit_Record);
   --  Bump mapping: when the material of Hit has a Bump texture, tilt
   --  Hit.Normal N to N - grad h, grad h the gradient along the surface
   --  (central differences over Bump_Step in the ray's space, along the
   --  two tangents S and T of the normal map's frame below) of the height
   --  h = Bump_Scale · Value of the texture, evaluated at the object-space
   --  points those steps reach (through Hit.Placement) and at the (u, v)
   --  they reach: a step s along a unit tangent e moves (u, v) by the
   --  solution (du, dv) of du · dP/du + dv · dP/dv = s e projected on the
   --  tangent plane (Hit.DPDU, Hit.DPDV; a DPDV of Zero_Vector is taken
   --  as N x dP/du, as long as dP/du), so image and checker2d textures
   --  read by (u, v) bump as well as 3-D ones.  The result has unit
   --  length, and is kept on the side of the geometric normal where N was
   --  (else N is left as it was).  A Normal_Map is
   --  applied first: its color c gives the normal 2c - 1 in the frame
   --  (S, T, N) of M_Dart.Frames.From_Normal_And_Tangent (N, Hit.DPDU)
   --  (S along dP/du, T = N x S, towards increasing v on a surface whose
   --  normal is dP/du x dP/dv), kept on the same side as N.  Nothing else
   --  changes.  The integrators call it on every hit before they shade.

   Bump_Step : constant := 1.0E-4;
   --  The finite-difference step of Apply_Bump, in scene units.

   function Ambient_Light (W : World) return RGB_Color;
   --  The sum of the radiance of every ambient light.

end M_Dart.Scenes;
