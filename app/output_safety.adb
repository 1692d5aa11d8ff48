with Ada.Strings.Fixed;
with GNAT.OS_Lib;
with M_Dart.Limits;

package body Output_Safety is

   function Same_File (A, B : String) return Boolean;
   --  Whether A and B both exist and are the same file (by their
   --  absolute paths with links resolved).

   function Same_File (A, B : String) return Boolean is
      use GNAT.OS_Lib;
   begin
      return Is_Regular_File (A) and then Is_Regular_File (B)
        and then Normalize_Pathname (A, Resolve_Links => True)
                 = Normalize_Pathname (B, Resolve_Links => True);
   end Same_File;

   function Refusal (Output, Scene : String) return String is
   begin
      if Output = "" then
         return "";
      elsif GNAT.OS_Lib.Is_Directory (Output) then
         return "mdart render: -o " & Output & " is a folder: give a file"
           & " name (e.g. " & Output
           & (if Output (Output'Last) = '/' then "" else "/")
           & "render.png)";
      elsif Scene /= "" and then Same_File (Output, Scene) then
         return "mdart render: -o " & Output & " is the scene file itself:"
           & " it would be overwritten (give a picture name, e.g."
           & " render.png)";
      else
         return "";
      end if;
   end Refusal;

   function Size_Refusal (Width, Height : Positive) return String is
      use M_Dart.Limits;
      Pixels : constant Long_Long_Integer :=
        Long_Long_Integer (Width) * Long_Long_Integer (Height);
      function Image (N : Long_Long_Integer) return String is
        (Ada.Strings.Fixed.Trim (N'Image, Ada.Strings.Left));
      Size   : constant String :=
        "a picture of " & Image (Long_Long_Integer (Width)) & "x"
        & Image (Long_Long_Integer (Height)) & " (" & Image (Pixels)
        & " pixels, about"
        & Long_Long_Integer'Image
            ((Pixels * Bytes_Per_Pixel + 2 ** 29) / 2 ** 30)
        & " GB of memory)";
   begin
      if Problem /= "" then
         return "mdart render: error: " & Problem;
      elsif Exceeds (Picture_Pixels, Pixels) then
         return "mdart render: error: " & Size
           & " is larger than the limit of " & Image (Value (Picture_Pixels))
           & " pixels; " & Hint (Picture_Pixels);
      elsif Exceeds (Memory_Bytes, Pixels * Bytes_Per_Pixel) then
         return "mdart render: error: " & Size & " needs more than the"
           & " memory limit of " & Image (Value (Memory_Bytes)) & " bytes; "
           & Hint (Memory_Bytes);
      end if;
      return "";
   end Size_Refusal;

end Output_Safety;
