with M_Dart.Scenes;

--  The summary `mdart check` prints of a loaded scene.

package Scene_Summary is

   function Summary (W : M_Dart.Scenes.World) return String;
   --  Several lines: the top-level objects by kind, the primitive objects
   --  and triangles they hold (instances counted with their geometry), the
   --  lights by kind, the materials, the world bounds, the camera and the
   --  picture settings.

end Scene_Summary;
