with Ada.Text_IO;

package body M_Dart.StdTypes is

   package Int16_IO is new Ada.Text_IO.Integer_IO (Integer_16);
   package Int32_IO is new Ada.Text_IO.Integer_IO (Integer_32);
   package Int64_IO is new Ada.Text_IO.Integer_IO (Integer_64);
   package F32_IO is new Ada.Text_IO.Float_IO (Float_32);
   package F64_IO is new Ada.Text_IO.Float_IO (Float_64);
   package F96_IO is new Ada.Text_IO.Float_IO (Float_96);

   procedure Put (Item : Integer_16) is
   begin
      Int16_IO.Put (Item, Width => 0);
   end Put;

   procedure Put (Item : Integer_32) is
   begin
      Int32_IO.Put (Item, Width => 0);
   end Put;

   procedure Put (Item : Integer_64) is
   begin
      Int64_IO.Put (Item, Width => 0);
   end Put;

   procedure Put (Item : Float_32) is
   begin
      F32_IO.Put (Item, Fore => 2, Aft => 8, Exp => 3);
   end Put;

   procedure Put (Item : Float_64) is
   begin
      Ada.Text_IO.Put (Image (Item));
   end Put;

   procedure Put (Item : Float_96) is
   begin
      F96_IO.Put (Item, Fore => 2, Aft => 20, Exp => 4);
   end Put;

   function Image (Item : Float_64) return String is
      Buffer : String (1 .. 40);
   begin
      F64_IO.Put (Buffer, Item, Aft => 16, Exp => 3);
      for I in Buffer'Range loop
         if Buffer (I) /= ' ' then
            return (if I > Buffer'First and then Item >= 0.0
                    then " " else "") & Buffer (I .. Buffer'Last);
         end if;
      end loop;
      return Buffer;
   end Image;

end M_Dart.StdTypes;
