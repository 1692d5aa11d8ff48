--  The appearance of a scene (docs/scene-format.md, sections 5 to 7):
--  materials, textures (read, and stood for by a constant color until
--  textures are rendered), lights and the environment.

package M_Dart.Scene_Files.Parsing.Looks is

   Material_Kinds : constant String :=
     "matte phong reflective mirror glossy glass metal plastic emissive";
   Texture_Kinds  : constant String :=
     "checker checker2d image noise turbulence marble wood granite gradient";

   procedure Material_Statement (P : in out Parser);
   --  `material NAME KIND { ... }`, at `material`.
   function Material_Use (P : in out Parser) return Material_Id;
   --  After `material` inside an object: a material's name, or an inline
   --  `KIND { ... }` (added to the world).

   procedure Texture_Statement (P : in out Parser);
   --  `texture NAME KIND { ... }`, at `texture`.

   function Color (P : in out Parser; Name : String) return RGB_Color;
   --  A color parameter: a color (a vector, or a number n for (n, n, n)),
   --  a texture's name or an inline texture; no component negative.
   function Plain_Color (P : in out Parser; Name : String) return RGB_Color;
   --  A color that cannot be a texture (lights, backgrounds).

   procedure Light_Statement (P : in out Parser);
   --  `light KIND { ... }`, at `light`.
   procedure Environment_Statement (P : in out Parser);
   --  `environment { ... }`, at `environment`.

end M_Dart.Scene_Files.Parsing.Looks;
