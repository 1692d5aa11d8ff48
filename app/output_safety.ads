--  The rules that keep `mdart render -o FILE` from destroying what it
--  should not (issue 13, "nothing lost"): the output may not be the scene
--  file itself (nor any file the same as it, by another name) nor an
--  existing folder.
package Output_Safety is

   function Refusal (Output, Scene : String) return String;
   --  "" when Output may be written; otherwise why not, as one line
   --  starting with "mdart render: -o ".  Scene is the scene file's path
   --  ("" for the built-in scene).  Output naming the same file as Scene
   --  (compared by absolute path with symbolic links resolved, so
   --  "./a.mdart", "a.mdart" and a link to it match)
   --  or an existing folder is refused.

   --  The largest picture render makes is M_Dart.Limits.Picture_Pixels
   --  (by default 2^28, 268 million pixels, e.g. 16384 x 16384, about
   --  20 GB of buffers; the environment variable M_DART_MAX_PIXELS raises
   --  or lowers it), and its buffers must fit Limits.Memory_Bytes.

   Bytes_Per_Pixel : constant := 80;
   --  The memory a rendered pixel costs, all buffers together (the
   --  accumulated samples and weights, the picture, the encoded file):
   --  the estimate behind the limit's message.

   function Size_Refusal (Width, Height : Positive) return String;
   --  "" when a picture of Width x Height pixels is within the limits
   --  (Limits.Picture_Pixels, and Bytes_Per_Pixel a pixel within
   --  Limits.Memory_Bytes) and every M_DART_MAX_... variable is valid;
   --  otherwise one line "mdart render: error: ..." giving the size, the
   --  memory it would need and the variable that raises the limit (or
   --  the invalid variable).  Checked before any allocation.

end Output_Safety;
