with M_Dart.Graphics.Live_Canvases;

--  Checkpoints: a task that rewrites the picture file every few seconds
--  with what a live canvas's frame buffer holds, so that a long render
--  killed without warning still leaves its picture so far.  Each write is
--  atomic (Images.Files.Write writes a temporary file and renames it): a
--  reader never sees a half-written file.

package M_Dart.Graphics.Checkpoints is

   procedure Start
     (Frame     : Live_Canvases.Frame_Access;
      Path      : String;
      Transform : Display_Transform;
      Every     : Duration)
     with Pre => Every > 0.0;
   --  Write Frame's picture to Path (format by extension) every Every
   --  seconds until Stop.  A write that fails is reported once on standard
   --  error; the render goes on.

   procedure Stop;
   --  End the writing (at once if none is due; waits for a write under
   --  way).  Nothing happens if Start was not called.

   function Written return Natural;
   --  The checkpoints written since Start.

end M_Dart.Graphics.Checkpoints;
