with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Math3D;   use M_Dart.Math3D;
with M_Dart.Rays;     use M_Dart.Rays;

--  Cameras (book chapters 7 and 9): how a point of the image becomes a ray.
--
--  The image is addressed by film coordinates (U, V) in [0, 1]²: U from the
--  left edge to the right, V from the top edge to the bottom, so that pixel
--  (X, Y) of a W × H picture covers [X/W, (X+1)/W] × [Y/H, (Y+1)/H].

package M_Dart.Cameras is

   type Perspective_Camera is private;
   --  A perspective camera: a pinhole (every ray starts at the eye) when its
   --  aperture is 0, else a thin lens with depth of field.

   subtype Pinhole_Camera is Perspective_Camera;
   --  The name of chapter 7, where the aperture is always 0.

   function Look_At
     (Position : Point3D;
      Target   : Point3D;
      Up       : Vector3D;
      Fov      : LARGE_FLOAT;
      Aspect   : LARGE_FLOAT) return Pinhole_Camera
     with Pre => Fov > 0.0 and then Fov < 180.0 and then Aspect > 0.0
                 and then Length_Squared (Target - Position) > 0.0
                 and then Length_Squared ((Target - Position) ** Up) > 0.0;
   --  A camera at Position looking at Target, Up giving the upward
   --  direction of the image (it need not be perpendicular to the view, only
   --  not parallel to it).  Fov is the vertical field of view in degrees;
   --  Aspect is width / height of the image.

   function Thin_Lens
     (Camera         : Perspective_Camera;
      Aperture       : LARGE_FLOAT;
      Focus_Distance : LARGE_FLOAT) return Perspective_Camera
     with Pre => Aperture >= 0.0 and then Focus_Distance > 0.0;
   --  The same camera with a lens of radius Aperture (scene units) focused
   --  at Focus_Distance along the view direction.  Aperture 0 is a pinhole.

   Default_Position : constant Point3D  := ConstructPoint3D (0.0, 0.0, 5.0);
   Default_Target   : constant Point3D  := Origin;
   Default_Up       : constant Vector3D := ConstructVector3D (0.0, 1.0, 0.0);
   Default_Fov      : constant LARGE_FLOAT := 40.0;
   --  The scene format's default camera: at (0, 0, 5) looking at the origin,
   --  y up, 40 degrees vertically.

   function Generate_Ray (Camera : Pinhole_Camera; U, V : LARGE_FLOAT)
     return Ray with Inline;
   --  The ray through film point (U, V) from the centre of the lens, with a
   --  unit direction.

   function Generate_Ray
     (Camera : Pinhole_Camera; U, V : LARGE_FLOAT; Lens_U, Lens_V : LARGE_FLOAT)
      return Ray;
   --  The ray through film point (U, V) from the point of the lens given by
   --  the unit-square sample (Lens_U, Lens_V), mapped to the lens disk by
   --  Shirley and Chiu's concentric mapping; for a pinhole the same as the
   --  ray from the centre.

   function Aperture (Camera : Perspective_Camera) return LARGE_FLOAT;

   function Eye (Camera : Pinhole_Camera) return Point3D;
   --  The camera's position.

private

   type Perspective_Camera is record
      Eye        : Point3D;
      Forward    : Vector3D;
      --  Unit vector towards the target.
      Right, Up  : Vector3D;
      --  Unit vectors of the image plane, scaled below by the half extents.
      Half_Width, Half_Height : LARGE_FLOAT;
      --  tan (fov / 2) · aspect and tan (fov / 2): the image plane at
      --  distance 1 spans [-Half_Width, Half_Width] × [-Half_Height, ...].
      Lens_Radius    : LARGE_FLOAT := 0.0;
      Focus_Distance : LARGE_FLOAT := 1.0;
   end record;

   function Eye (Camera : Perspective_Camera) return Point3D is (Camera.Eye);
   function Aperture (Camera : Perspective_Camera) return LARGE_FLOAT is
     (Camera.Lens_Radius);

end M_Dart.Cameras;
