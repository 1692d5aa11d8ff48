--  The commands of the mdart tool.  Each parses its own options from the
--  command line (after the command word) and returns the exit status:
--  0 success, 1 bad input or failed output, 2 bad command-line use.

with GNATCOLL.Strings;

package Mdart_Commands is

   subtype Status is Integer range 0 .. 130;
   --  130: the render was interrupted (SIGINT, SIGTERM, preview closed).

   function Render return Status;
   --  mdart render [SCENE.mdart] [-o FILE] [--resolution WxH] [--spp N]
   --               [--seed N] [--integrator NAME] [--sampler KIND]
   --               [--threads N]
   --               [--tone-map clamp|reinhard|aces] [--exposure STOPS]
   --               [--quiet] [--preview [window|terminal]]
   --               [--checkpoint SECONDS] [--resume]
   --  Without a scene, the built-in scene of book chapter 7.  Options
   --  override the scene's settings.

   function Valid_Render_Options
     (Words : GNATCOLL.Strings.XString_Array) return Boolean;
   --  Whether mdart render accepts the words Words (options and their
   --  values); when not, Opt_Parse's one line on standard error.

   function Check return Status;
   --  mdart check SCENE.mdart: parse and validate the scene and print a
   --  summary (objects by kind, triangles, lights, materials, bounds,
   --  camera) without rendering.

end Mdart_Commands;
