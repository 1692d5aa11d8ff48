--  How a scene is rendered (docs/scene-format.md, sections 8 and 9): the
--  camera and the settings.

package M_Dart.Scene_Files.Parsing.Setup is

   procedure Settings_Statement (P : in out Parser);
   --  `settings { ... }`, at `settings`; at most one per scene.

   procedure Camera_Statement (P : in out Parser);
   --  `camera KIND { ... }`, at `camera`; at most one per scene.

end M_Dart.Scene_Files.Parsing.Setup;
