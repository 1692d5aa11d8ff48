with Ada.Text_IO;
with M_Dart.StdTypes;        use M_Dart.StdTypes;
with M_Dart.Math3D;          use M_Dart.Math3D;
with M_Dart.Colors;          use M_Dart.Colors;
with M_Dart.Transformations; use M_Dart.Transformations;
with M_Dart.Cameras;
with M_Dart.Graphics.File_Canvases;
with M_Dart.Sphere_Tracer;   use M_Dart.Sphere_Tracer;

--  Book chapter 7, "A Simple Sphere Tracer".
--
--  7.2: renders the unit sphere, seen from the default camera at (0, 0, 5)
--  and lit by a point light, to ch07_unit_sphere.png.
--  7.3: renders the same unit sphere placed by a transformation — scaled
--  unevenly into an ellipsoid, rotated and moved — to ch07_transformed.png.
--  The ray is moved into the sphere's space by the inverse transformation;
--  the sphere itself never moves.

procedure Ch07_Sphere_Tracer is
   Width  : constant := 400;
   Height : constant := 300;

   Camera : constant M_Dart.Cameras.Pinhole_Camera :=
     M_Dart.Cameras.Look_At
       (Position => M_Dart.Cameras.Default_Position,
        Target   => M_Dart.Cameras.Default_Target,
        Up       => M_Dart.Cameras.Default_Up,
        Fov      => M_Dart.Cameras.Default_Fov,
        Aspect   => LARGE_FLOAT (Width) / LARGE_FLOAT (Height));

   Light : constant Point_Light :=
     (Position => ConstructPoint3D (-3.0, 4.0, 5.0), Intensity => Gray (150.0));

   procedure Render_To (S : Scene; Path : String) is
      Canvas : M_Dart.Graphics.File_Canvases.File_Canvas;
   begin
      Canvas.Initialize (Width, Height, Path, Transform => (0.0, Clamp_Tone));
      Render (S, Camera, Canvas, Samples_Per_Pixel => 4);
      Canvas.Finish;
      Ada.Text_IO.Put_Line ("wrote " & Path);
   end Render_To;

   Unit : constant Scene :=
     (Sphere_Count => 1,
      Spheres      => [1 => (Identity, (0.9, 0.5, 0.2))],
      Light        => Light,
      Ambient      => Gray (0.05),
      Background   => (0.1, 0.1, 0.15),
      Shadows      => True);

   --  Scale first, then rotate, then translate: the rightmost factor of a
   --  product is applied first.
   Placement : constant Transformation :=
     Translation (ConstructVector3D (0.4, 0.2, 0.0))
     * Rotation_Z (Degrees_To_Radians (30.0))
     * Scaling (ConstructVector3D (1.6, 0.7, 0.9));

   Transformed : constant Scene :=
     (Unit with delta Spheres => [1 => (Placement, (0.9, 0.5, 0.2))]);
begin
   Render_To (Unit, "ch07_unit_sphere.png");
   Render_To (Transformed, "ch07_transformed.png");
end Ch07_Sphere_Tracer;
