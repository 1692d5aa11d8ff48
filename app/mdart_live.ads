pragma Unreserve_All_Interrupts;
--  GNAT keeps SIGINT for itself otherwise: the handler below needs it.

with M_Dart.Graphics.Live_Canvases;
with M_Dart.Rendering.Control;

--  What `mdart render` adds around a render to make it watchable and
--  interruptible (issue 11): the SIGINT/SIGTERM handler, the previews
--  (window, terminal), the checkpoints and the state file for --resume.
--  The library parts are M_Dart.Rendering.Control (stop, state),
--  M_Dart.Graphics.Live_Canvases (the frame buffer), .Terminal_Views,
--  .Checkpoints, and Mdart_Window (GtkAda or none).

package Mdart_Live is

   type Preview_Kind is (No_Preview, Window_Preview, Terminal_Preview);

   function To_Preview (Text : String) return Preview_Kind;
   --  "window" or "terminal" (as `--preview` gives them); Constraint_Error
   --  otherwise.

   procedure Install_Handlers;
   --  From now on the first SIGINT or SIGTERM asks the render to stop
   --  (Control.Request_Stop) and says so on standard error; a second one
   --  restores the terminal and exits at once with status 130, writing
   --  nothing.

   function State_Path (Output : String) return String is
     (Output & ".mdstate");
   --  The state file of a render whose picture is Output.

   function Key
     (Inputs : String; Arguments : String)
      return M_Dart.Rendering.Control.State_Key;
   --  The SHA-256 (hexadecimal) of the M-DART version, Inputs (the digest
   --  of every file the scene loader read, Scenes.Input_Digest: the scene,
   --  its includes, meshes, pictures) and Arguments (the command-line
   --  words that decide the picture, one per line): what a state file
   --  must match to be resumed.

   function Settings_Words (Scene_Path : String) return String;
   --  The words of the command line after `render`, one per line, but the
   --  scene's path and the volatile options with their values: the
   --  Arguments of Key.

   function Is_Volatile (Word : String) return Boolean;
   --  Whether a command-line option does not change the picture (the
   --  previews, --checkpoint, --resume, --quiet, --threads, --stats), so
   --  it is left out of the key with its value.

   procedure Start_Viewers
     (Canvas     : M_Dart.Graphics.Live_Canvases.Live_Canvas;
      Preview    : Preview_Kind;
      Title      : String;
      Checkpoint : Duration;
      Output     : String);
   --  Open the preview asked for (a window that cannot be opened is one
   --  message, and the render goes on) and start writing checkpoints of
   --  Output every Checkpoint seconds (0: none).

   procedure Stop_Checkpoints;
   --  No more checkpoints (before the final picture is written, so that no
   --  checkpoint replaces it).

   procedure Stop_Viewers (Hold : Duration);
   --  Stop the checkpoints and the terminal preview (terminal restored);
   --  keep the window Hold seconds more, then close it.

end Mdart_Live;
