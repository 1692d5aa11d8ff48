with Ada.Numerics.Generic_Elementary_Functions;
with M_Dart.Colors;

package body M_Dart.Sampling_Demonstration is

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);

   function F (X, Y : LARGE_FLOAT) return LARGE_FLOAT is
     (0.5 * (1.0 + Elementary.Sin (X * X * Y * Y)));

   function Render
     (Extent           : LARGE_FLOAT;
      Width, Height    : Positive;
      Samples_Per_Axis : Positive := 1;
      Seed             : Random.Unsigned_64 := 1) return Images.Byte_Raster
   is
      N       : constant LARGE_FLOAT := LARGE_FLOAT (Samples_Per_Axis);
      Pixel_W : constant LARGE_FLOAT := Extent / LARGE_FLOAT (Width);
      Pixel_H : constant LARGE_FLOAT := Extent / LARGE_FLOAT (Height);
   begin
      return Picture : Images.Byte_Raster :=
        Images.Create (Width, Height, Channels => 1)
      do
         for Row in 0 .. Height - 1 loop
            for Column in 0 .. Width - 1 loop
               declare
                  G     : Random.Generator :=
                    Random.Sample_Stream (Seed, Column, Row, 0);
                  Sum   : LARGE_FLOAT := 0.0;
                  JX, JY : LARGE_FLOAT := 0.5;
                  --  Rows count from the top; y from the bottom.
                  Y0    : constant LARGE_FLOAT :=
                    LARGE_FLOAT (Height - 1 - Row) * Pixel_H;
                  X0    : constant LARGE_FLOAT :=
                    LARGE_FLOAT (Column) * Pixel_W;
               begin
                  for I in 0 .. Samples_Per_Axis - 1 loop
                     for J in 0 .. Samples_Per_Axis - 1 loop
                        if Samples_Per_Axis > 1 then
                           Random.Next_Float (G, JX);
                           Random.Next_Float (G, JY);
                        end if;
                        Sum := Sum + F
                          (X0 + Pixel_W * (LARGE_FLOAT (I) + JX) / N,
                           Y0 + Pixel_H * (LARGE_FLOAT (J) + JY) / N);
                     end loop;
                  end loop;
                  Picture.Set_Sample
                    (Column, Row, 1, Colors.To_Byte (Sum / (N * N)));
               end;
            end loop;
         end loop;
      end return;
   end Render;

end M_Dart.Sampling_Demonstration;
