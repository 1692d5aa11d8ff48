with M_Dart.Colors; use M_Dart.Colors;
with M_Dart.StdTypes; use M_Dart.StdTypes;

--  Interrupting a render and resuming it (book chapter 3's graphics layer
--  made to survive Ctrl-C).
--
--  A render (Rendering.Render) reads the stop flag before every sample:
--  after Request_Stop each worker abandons the pixel it is in (the
--  samples it has taken of it in this pass are dropped: the pixel keeps
--  the passes it had), takes no further pixel or tile, and Render returns
--  with the picture rendered so far (every pixel resolved with the whole
--  passes it has had; black if none).  The latency is one sample per
--  worker.  Request_Stop is what the tool's SIGINT/SIGTERM handler and the
--  preview window's close button call.
--
--  A progressive render can also be made resumable (Make_Resumable):
--  Render then keeps a copy of every pixel's running sums and of the
--  number of passes each pixel has had, saves them to a state file at
--  pass ends (at most every Save_Every seconds) and when it is stopped,
--  and removes the file when it completes.  The granularity of the state
--  is the pixel-pass: each pixel has had some whole passes (a stopped
--  render's pixels differ by one pass at most: those the current pass had
--  reached, in any order the workers took them).  Load reads such a file
--  back: the next Render starts at the fewest passes a pixel has and
--  renders in each pass only the pixels that have not had it, so the
--  final picture is bit for bit the one an uninterrupted render gives
--  (each pixel adds the same samples in the same order; the sums are
--  stored as their exact 64-bit values).  The state also holds the
--  rendering time already spent, so that a resumed render's time limit
--  counts the time of the earlier runs (Time_Spent).
--
--  There is one such control per process (the tool renders one picture at
--  a time); Reset returns it to its initial state.  Not for use by two
--  renders at once.
--
--  The state file (binary, little-endian):
--     "MDART-STATE 2" LF, key (64 characters) LF,
--     width, height, samples per pass: 32-bit each,
--     the Time_Spent (Total, Current_Pass, Last_Pass), in seconds: IEEE
--     64-bit each (finite, 0 or more),
--     the passes of each pixel, row by row: 32-bit each (at most
--     Rendering.Max_Samples_Per_Pixel / samples per pass),
--     per pixel, row by row: Σ w·L (R, G, B), Σ L (R, G, B), Σ w, Σ |w|,
--     IEEE 64-bit each (finite).

package M_Dart.Rendering.Control is

   procedure Request_Stop;
   --  Ask the running render (and the next one) to stop before its next
   --  sample.  Safe to call from any task and from an interrupt handler.

   function Stop_Requested return Boolean with Inline;
   --  Whether Request_Stop was called since the last Reset: one read of an
   --  atomic Boolean, cheap enough for every sample.

   procedure Reset;
   --  No stop requested, not resumable, no state loaded.

   State_Error : exception;
   --  A state file that cannot be read or does not belong to this render;
   --  the message says which file and why.

   Key_Length : constant := 64;

   subtype State_Key is String (1 .. Key_Length);
   --  What identifies a render: a hash of the scene, the settings and the
   --  M-DART version (the tool computes it).

   procedure Make_Resumable
     (State_Path : String; Key : State_Key; Save_Every : Duration);
   --  The next render keeps its state and saves it to State_Path at the end
   --  of a pass when Save_Every seconds or more have passed since the last
   --  save (Save_Every = 0: only when stopped), and when it is stopped.  It
   --  removes State_Path when it completes.  Only a progressive render
   --  (Rendering.Is_Progressive) keeps sums; a single-pass one ignores this.

   procedure Load (State_Path : String; Key : State_Key)
     with Pre => Is_Resumable;
   --  Read the state of an interrupted render from State_Path: the next
   --  render continues it.  State_Error when the file is missing,
   --  malformed, or was written for another key (another scene, other
   --  settings or another version).  The picture size and samples per pass
   --  are checked when the render starts (State_Error then too).

   function Is_Resumable return Boolean;
   function Is_Loaded return Boolean;
   --  Whether Make_Resumable, Load were called since the last Reset.

   function Path return String;
   --  The state file of Make_Resumable.

   function Saved return Boolean;
   --  Whether the last render saved its state (it was stopped, or a
   --  checkpoint was written and it did not complete).

   type Time_Spent is record
      Total        : Duration := 0.0;
      --  Seconds of rendering counted against the render's time limit, in
      --  all the runs so far.
      Current_Pass : Duration := 0.0;
      --  Of which spent on the pass under way when the state was saved (0
      --  when it was saved at the end of a pass).
      Last_Pass    : Duration := 0.0;
      --  How long the last whole pass took (0 if none is whole yet).
   end record;
   --  The time a resumable render has spent, as Rendering.Render keeps it
   --  for a resumed render's time limit (Pass_Plan.Time_Limit).

   function Spent return Time_Spent;
   --  The time of the loaded state (all 0 without one).

   function Whole_Passes return Natural;
   function Pixels_Ahead return Natural;
   function Pixel_Count return Natural;
   --  Where the state is: the passes every one of its Pixel_Count pixels
   --  has had, and how many have had more (0 without a state).

   --  For Rendering.Render (the package comment says when it calls what).

   procedure Start (Width, Height, Samples_Per_Pass : Positive);
   --  A resumable render begins: with a loaded state, check that it is of
   --  this size and samples per pass (State_Error if not); without one,
   --  make an empty state.  State_Error too for a picture of 2**28 pixels
   --  or more, which no state holds.

   function Pixel_Passes (Pixel : Natural) return Natural;
   --  The passes pixel Y · Width + X has in the state.

   procedure Get_Sums
     (Pixel : Natural; Sum, Plain : out RGB_Color;
      Weights, Spread : out LARGE_FLOAT);
   procedure Put_Sums
     (Pixel : Natural; Sum, Plain : RGB_Color;
      Weights, Spread : LARGE_FLOAT);
   procedure Put_Pixel_Passes (Pixel : Natural; Passes : Natural);
   procedure Put_Spent (Time : Time_Spent);
   --  Read and write the state's sums and passes of pixel Y · Width + X,
   --  and its time.

   function Save_Due return Boolean;
   --  Whether a save is due now (Save_Every elapsed since the last save).

   procedure Save;
   --  Write the state file atomically (Images.Write_File_Atomically);
   --  Images.Output_Error if it cannot be written.

   procedure Completed;
   --  The render completed: remove the state file if there is one.

private

   Stop_Flag : Boolean := False with Atomic;

   function Stop_Requested return Boolean is (Stop_Flag);

end M_Dart.Rendering.Control;
