with Fuzz_Support;
with M_Dart.Images;
with M_Dart.Images.Files;

--  AFL++ harness: a picture (PNG, Radiance HDR, PFM or PPM), by its
--  extension (afl-fuzz -f NAME.png, .hdr, .pfm or .ppm).
procedure Fuzz_Image is
   procedure Load (Path : String) is
      Img : constant M_Dart.Images.Image := M_Dart.Images.Files.Read (Path);
      pragma Unreferenced (Img);
   begin
      null;
   end Load;
   function Clean (Name : String) return Boolean is
     (Name = "M_DART.IMAGES.FORMAT_ERROR");
   procedure Run is new Fuzz_Support.Run (Load, Clean);
begin
   Run;
end Fuzz_Image;
