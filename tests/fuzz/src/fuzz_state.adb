with Fuzz_Support;
with M_Dart.Colors;
with M_Dart.Rendering.Control;
with M_Dart.StdTypes;

--  AFL++ harness: the state file of an interrupted render (.mdstate,
--  M_Dart.Rendering.Control), loaded for the key of 64 '0' digits (the
--  seeds of make_seeds.py carry it) and started as a render of 4 × 3
--  pixels of 1 sample per pass, as `mdart render --resume` does; every
--  pixel's passes and sums are then read back.
procedure Fuzz_State is
   package Control renames M_Dart.Rendering.Control;

   Key : constant Control.State_Key := [others => '0'];

   procedure Load (Path : String) is
      Sum, Plain      : M_Dart.Colors.RGB_Color;
      Weights, Spread : M_Dart.StdTypes.LARGE_FLOAT;
      Passes          : Natural := 0;
   begin
      Control.Reset;
      Control.Make_Resumable (Path, Key, 0.0);
      Control.Load (Path, Key);
      Control.Start (4, 3, 1);
      for Pixel in 0 .. 4 * 3 - 1 loop
         Passes := Natural'Max (Passes, Control.Pixel_Passes (Pixel));
         Control.Get_Sums (Pixel, Sum, Plain, Weights, Spread);
      end loop;
      Control.Reset;
   end Load;

   function Clean (Name : String) return Boolean is
     (Name = "M_DART.RENDERING.CONTROL.STATE_ERROR");
   procedure Run is new Fuzz_Support.Run (Load, Clean);
begin
   Run;
end Fuzz_State;
