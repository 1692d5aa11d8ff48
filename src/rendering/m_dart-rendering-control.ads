with M_Dart.Colors; use M_Dart.Colors;
with M_Dart.StdTypes; use M_Dart.StdTypes;

--  Interrupting a render and resuming it (book chapter 3's graphics layer
--  made to survive Ctrl-C).
--
--  A render (Rendering.Render) asks this package, once per tile, whether
--  it should stop: after Request_Stop the workers finish the tiles they
--  are rendering, take no new one, and Render returns with the picture
--  rendered so far (tiles not done are black, or keep their earlier
--  passes).  Request_Stop is what the tool's SIGINT/SIGTERM handler and
--  the preview window's close button call.
--
--  A progressive render can also be made resumable (Make_Resumable):
--  Render then keeps a copy of every pixel's running sums and of the
--  number of passes each tile has had, saves them to a state file at pass
--  ends (at most every Save_Every seconds) and when it is stopped, and
--  removes the file when it completes.  Load reads such a file back: the
--  next Render starts from it, rendering in the first pass only the tiles
--  that had not had it, so the final picture is bit for bit the one an
--  uninterrupted render gives (each pixel adds the same samples in the
--  same order; the sums are stored as their exact 64-bit values).
--
--  There is one such control per process (the tool renders one picture at
--  a time); Reset returns it to its initial state.  Not for use by two
--  renders at once.
--
--  The state file (binary, little-endian):
--     "MDART-STATE 1" LF, key (64 characters) LF,
--     width, height, tile size, samples per pass, tile count: 32-bit each,
--     the passes of each tile: 32-bit each,
--     per pixel, row by row: Σ w·L (R, G, B), Σ L (R, G, B), Σ w, Σ |w|,
--     IEEE 64-bit each.

package M_Dart.Rendering.Control is

   procedure Request_Stop;
   --  Ask the running render (and the next one) to stop at the next tile.
   --  Safe to call from any task and from an interrupt handler.

   function Stop_Requested return Boolean;
   --  Whether Request_Stop was called since the last Reset.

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
   --  settings or another version).  The picture size and tiling are
   --  checked when the render starts (State_Error then too).

   function Is_Resumable return Boolean;
   function Is_Loaded return Boolean;
   --  Whether Make_Resumable, Load were called since the last Reset.

   function Path return String;
   --  The state file of Make_Resumable.

   function Saved return Boolean;
   --  Whether the last render saved its state (it was stopped, or a
   --  checkpoint was written and it did not complete).

   function Passes_Loaded return Natural;
   --  The passes every tile of the loaded state had (the fewest).

   --  For Rendering.Render (the package comment says when it calls what).

   procedure Start
     (Width, Height, Tile_Size, Samples_Per_Pass, Tiles : Positive);
   --  A resumable render begins: with a loaded state, check that it is of
   --  this size and tiling (State_Error if not); without one, make an
   --  empty state.

   function Tile_Passes (Tile : Natural) return Natural;
   --  The passes tile Tile has in the state.

   procedure Get_Sums
     (Pixel : Natural; Sum, Plain : out RGB_Color;
      Weights, Spread : out LARGE_FLOAT);
   procedure Put_Sums
     (Pixel : Natural; Sum, Plain : RGB_Color;
      Weights, Spread : LARGE_FLOAT);
   procedure Put_Tile_Passes (Tile : Natural; Passes : Natural);
   --  Read and write the state's sums of pixel Y · Width + X and passes of a
   --  tile.

   function Save_Due return Boolean;
   --  Whether a save is due now (Save_Every elapsed since the last save).

   procedure Save;
   --  Write the state file atomically (Images.Write_File_Atomically);
   --  Images.Output_Error if it cannot be written.

   procedure Completed;
   --  The render completed: remove the state file if there is one.

end M_Dart.Rendering.Control;
