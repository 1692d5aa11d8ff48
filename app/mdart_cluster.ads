with Mdart_Commands;

--  The commands that spread a render over machines (issue 12,
--  docs/partial-renders.md): merging partial renders, and submitting a
--  render to a batch system.  Each parses its own options from the command
--  line (after the command word) and returns the exit status: 0 success,
--  1 bad input or a failed output or submission, 2 bad command-line use.

package Mdart_Cluster is

   subtype Status is Mdart_Commands.Status;

   function Merge return Status;
   --  mdart merge -o PICTURE PART...: put the partial renders (MDPART
   --  files of mdart render --tile/--region) together and write the
   --  picture in the format of its extension, with the exposure and tone
   --  map the parts record.  Refuses parts of different renders, overlaps
   --  and holes, each with a message naming them.

   function Submit return Status;
   --  mdart submit SCENE --engine slurm --tasks N [-o OUT] [--partition P]
   --  [--time HH:MM:SS] [--dry-run] [render options]: write a Slurm job
   --  array script (task i renders tile i/N; with --frames, task i renders
   --  tile i mod N of frame A + i / N) and a merge script, submit both
   --  with sbatch (the merge with --dependency=afterok on the array) and
   --  print the job ids.  --dry-run only writes the scripts.  Every option
   --  that is not submit's own goes, with its value, in order and
   --  shell-quoted, to each task's mdart render, after render's parser
   --  has accepted it; those a task cannot take (--tile, --region,
   --  --frame, --threads, --time-limit, --aov, --preview, --checkpoint,
   --  --resume, --save-radiosity, --stats) are refused (status 2).

end Mdart_Cluster;
