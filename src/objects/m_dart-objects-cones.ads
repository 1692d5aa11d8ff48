--  Book chapter 8.5: the cone and the frustum (a cone cut off above its
--  apex), open or capped.
--
--  Internally the unit cone of radius 1 at y = 0 narrowing linearly to the
--  radius Ratio = Top_Radius / Base_Radius at y = 1 (0 for a cone with its
--  apex at y = 1), placed by a frame from Base to Top (as for the
--  cylinder, x and z scaled by Base_Radius).  (u, v) and dP/du as for the
--  cylinder, the top cap's position scaled by its own radius (its (u, v)
--  is (½, ½) when that is 0).  The normal is outward, the gradient of
--  x² + z² − s (y)², s the radius at height y; at the apex it is the
--  axis.  Only a capped cone is closed (the apex needs no cap).

with M_Dart.Transformations;

package M_Dart.Objects.Cones is

   type Cone is new Object with private;

   function Create
     (Base        : Point3D;
      Base_Radius : LARGE_FLOAT;
      Top         : Point3D;
      Top_Radius  : LARGE_FLOAT;
      Open        : Boolean) return Object_Access
     with Pre => Base_Radius >= 0.0 and then Top_Radius >= 0.0
                 and then LARGE_FLOAT'Max (Base_Radius, Top_Radius) > 0.0
                 and then Distance (Base, Top) > 0.0;
   --  Scene defaults: base (0, 0, 0) radius 1, top (0, 1, 0) radius 0,
   --  capped.  A Top_Radius above Base_Radius is allowed (a frustum
   --  widening upwards), and so is a Base_Radius of 0 (a cone with its
   --  apex at Base): it is then made from Top to Base, so that u runs the
   --  other way round the axis, while v is still 0 at Base.

   overriding function Intersect
     (Obj : Cone; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      Hit : in out Hit_Record) return Boolean;
   overriding function Bounds (Obj : Cone) return Bounding_Box;
   overriding function Is_Closed (Obj : Cone) return Boolean;
   overriding procedure Crossings
     (Obj : Cone; R : Ray; T_Min, T_Max : LARGE_FLOAT;
      List : in out Crossing_List);
   overriding function Contains (Obj : Cone; P : Point3D) return Boolean;
   overriding function Kind_Name (Obj : Cone) return String is ("cone");

   function Unit_Placement (Obj : Cone)
     return Transformations.Transformation;
   --  The frame from the unit cone (radius 1 at y = 0, Top_Ratio at
   --  y = 1) to the cone's space (what radiosity's meshing tessellates).

   function Top_Ratio (Obj : Cone) return LARGE_FLOAT;
   --  The radius at y = 1 of the unit cone (>= 0; above 1 for a frustum
   --  widening upwards).

   function Is_Open (Obj : Cone) return Boolean;
   --  Whether it has no caps.

private
   type Cone is new Object with record
      Frame : Transformations.Transformation;
      Ratio : LARGE_FLOAT;
      Open  : Boolean;
      Flipped : Boolean;
      --  The frame goes from Top to Base (Base_Radius = 0).
      Box   : Bounding_Box;
   end record;

   function Unit_Placement (Obj : Cone)
     return Transformations.Transformation is (Obj.Frame);
   function Top_Ratio (Obj : Cone) return LARGE_FLOAT is (Obj.Ratio);
   function Is_Open (Obj : Cone) return Boolean is (Obj.Open);
end M_Dart.Objects.Cones;
