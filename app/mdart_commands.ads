--  The commands of the mdart tool.  Each parses its own options from the
--  command line (after the command word) and returns the exit status:
--  0 success, 1 bad input or failed output, 2 bad command-line use.

package Mdart_Commands is

   subtype Status is Integer range 0 .. 2;

   function Render return Status;
   --  mdart render [-o FILE] [--resolution WxH] [--spp N] [--seed N]
   --               [--tone-map clamp|reinhard|aces] [--exposure STOPS]
   --               [--quiet]

end Mdart_Commands;
