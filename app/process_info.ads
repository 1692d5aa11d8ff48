--  What the operating system knows about this process, for the render
--  statistics.

package Process_Info is

   function Peak_Memory_Bytes return Long_Long_Integer;
   --  The peak resident set size (VmHWM of /proc/self/status), or 0 where
   --  it cannot be read.

end Process_Info;
