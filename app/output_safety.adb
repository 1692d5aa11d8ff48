with Ada.Strings.Fixed;
with GNAT.OS_Lib;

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
      Pixels : constant Long_Long_Integer :=
        Long_Long_Integer (Width) * Long_Long_Integer (Height);
      Value  : GNAT.OS_Lib.String_Access :=
        GNAT.OS_Lib.Getenv ("M_DART_MAX_PIXELS");
      Given  : constant String := Value.all;
      Limit  : Long_Long_Integer := Default_Max_Pixels;
      function Image (N : Long_Long_Integer) return String is
        (Ada.Strings.Fixed.Trim (N'Image, Ada.Strings.Left));
   begin
      GNAT.OS_Lib.Free (Value);
      if Given /= "" then
         begin
            Limit := Long_Long_Integer'Value (Given);
         exception
            when Constraint_Error =>
               return "mdart render: error: M_DART_MAX_PIXELS=" & Given
                 & " is not a whole number";
         end;
      end if;
      if Pixels <= Limit then
         return "";
      end if;
      return "mdart render: error: a picture of " & Image
        (Long_Long_Integer (Width)) & "x" & Image (Long_Long_Integer (Height))
        & " (" & Image (Pixels) & " pixels, about"
        & Long_Long_Integer'Image
            ((Pixels * Bytes_Per_Pixel + 2 ** 29) / 2 ** 30)
        & " GB of memory) is larger than the limit of " & Image (Limit)
        & " pixels; set M_DART_MAX_PIXELS to raise it";
   end Size_Refusal;

end Output_Safety;
