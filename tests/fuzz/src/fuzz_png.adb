with Ada.Streams;            use Ada.Streams;
with Ada.Unchecked_Deallocation;
with Interfaces;             use Interfaces;
with GNATCOLL.Coders.ZLib;
with GNATCOLL.Coders.ZLib.Thin;
with Fuzz_Support;
with M_Dart.Images;
with M_Dart.Images.PNG;

--  AFL++ harness: a PNG file whose checksums are repaired first, so that
--  mutants get past the checks and reach the decompressor, the filters
--  and the palette code.  Before decoding, the harness (and only the
--  harness: the production reader checks everything) recomputes
--
--  * the zlib stream's Adler-32, when the IDAT chunks hold a complete
--    deflate stream (inflated here without its header and checksum) with
--    its four trailer bytes after it: they are set to the Adler-32 of
--    what it inflates to;
--  * every chunk's CRC-32, for the chunks whose length field fits in the
--    file.
--
--  Anything else (lengths, types, the IHDR fields, the compressed bytes)
--  reaches the decoder exactly as AFL++ wrote it.
procedure Fuzz_PNG is

   package ZLib renames GNATCOLL.Coders.ZLib;
   package Thin renames GNATCOLL.Coders.ZLib.Thin;
   use type Thin.ULong;

   type Bytes_Access is access Stream_Element_Array;
   procedure Free is new Ada.Unchecked_Deallocation
     (Stream_Element_Array, Bytes_Access);

   type Offsets is array (Stream_Element_Offset range <>)
     of Stream_Element_Offset;
   type Offsets_Access is access Offsets;
   procedure Free is new Ada.Unchecked_Deallocation (Offsets, Offsets_Access);

   Max_Inflated : constant := 2 ** 24;
   --  The harness gives up repairing the Adler-32 of a stream that
   --  inflates to more than this (the decoder then sees it as written).

   function Get_32 (D : Stream_Element_Array; P : Stream_Element_Offset)
      return Unsigned_32 is
     (Shift_Left (Unsigned_32 (D (P)), 24)
      or Shift_Left (Unsigned_32 (D (P + 1)), 16)
      or Shift_Left (Unsigned_32 (D (P + 2)), 8) or Unsigned_32 (D (P + 3)));

   procedure Put_32 (D : in out Stream_Element_Array;
                     P : Stream_Element_Offset; V : Unsigned_32) is
   begin
      D (P)     := Stream_Element (Shift_Right (V, 24) and 255);
      D (P + 1) := Stream_Element (Shift_Right (V, 16) and 255);
      D (P + 2) := Stream_Element (Shift_Right (V, 8) and 255);
      D (P + 3) := Stream_Element (V and 255);
   end Put_32;

   function Chunk_Fits (D : Stream_Element_Array; P : Stream_Element_Offset)
      return Boolean is
     (D'Last - P + 1 >= 12
      and then Get_32 (D, P) <= Unsigned_32 (D'Last - P + 1 - 12));
   --  Whether a whole chunk (length, type, data, CRC) starts at P.

   procedure Repair_Adler (D : in out Stream_Element_Array) is
      --  The IDAT payloads, concatenated, with the file index of each byte.
      Total : Stream_Element_Offset := 0;
      P     : Stream_Element_Offset := D'First + 8;
   begin
      while Chunk_Fits (D, P) loop
         if D (P + 4 .. P + 7) = [73, 68, 65, 84] then  --  "IDAT"
            Total := Total + Stream_Element_Offset (Get_32 (D, P));
         end if;
         P := P + 12 + Stream_Element_Offset (Get_32 (D, P));
      end loop;
      if Total < 2 + 4 + 1 then
         return;
      end if;
      declare
         Z     : Bytes_Access := new Stream_Element_Array (1 .. Total);
         Where : Offsets_Access := new Offsets (1 .. Total);
         N     : Stream_Element_Offset := 0;
         Coder : ZLib.Coder_Type;
         Out_Buf : Stream_Element_Array (1 .. 4096);
         Next, Used, Last : Stream_Element_Offset;
         Produced : Stream_Element_Offset := 0;
         Adler : Thin.ULong := 1;
         Ok    : Boolean := False;
      begin
         P := D'First + 8;
         while Chunk_Fits (D, P) loop
            if D (P + 4 .. P + 7) = [73, 68, 65, 84] then
               for I in 1 .. Stream_Element_Offset (Get_32 (D, P)) loop
                  N := N + 1;
                  Z (N) := D (P + 7 + I);
                  Where (N) := P + 7 + I;
               end loop;
            end if;
            P := P + 12 + Stream_Element_Offset (Get_32 (D, P));
         end loop;
         --  Inflate the raw deflate data after the two header bytes.
         ZLib.Inflate_Init (Coder, Header => ZLib.None);
         Next := 3;
         begin
            loop
               ZLib.Transcode (Coder, Z (Next .. Total), Used, Out_Buf, Last);
               if Last >= Out_Buf'First then
                  Adler := Thin.adler32
                    (Adler, Out_Buf (Out_Buf'First)'Address,
                     Thin.UInt (Last - Out_Buf'First + 1));
                  Produced := Produced + (Last - Out_Buf'First + 1);
               end if;
               if ZLib.Finished (Coder) then
                  Next := Used + 1;
                  Ok := True;
                  exit;
               end if;
               exit when Produced > Max_Inflated
                 or else (Used < Next and then Last < Out_Buf'First);
               Next := Used + 1;
            end loop;
         exception
            when ZLib.ZLib_Error =>
               Ok := False;
         end;
         ZLib.Close (Coder);
         if Ok and then Total - Next + 1 >= 4 then
            declare
               Sum : Stream_Element_Array (1 .. 4);
            begin
               Put_32 (Sum, 1, Unsigned_32 (Adler and 16#FFFF_FFFF#));
               for I in Sum'Range loop
                  D (Where (Next + I - 1)) := Sum (I);
               end loop;
            end;
         end if;
         Free (Z);
         Free (Where);
      end;
   end Repair_Adler;
   --  The Adler-32 trailer of the IDAT stream set to the right value.

   procedure Repair_CRCs (D : in out Stream_Element_Array) is
      P : Stream_Element_Offset := D'First + 8;
      L : Stream_Element_Offset;
   begin
      while Chunk_Fits (D, P) loop
         L := Stream_Element_Offset (Get_32 (D, P));
         Put_32 (D, P + 8 + L,
                 Unsigned_32
                   (Thin.crc32 (0, D (P + 4)'Address, Thin.UInt (L + 4))
                    and 16#FFFF_FFFF#));
         P := P + 12 + L;
      end loop;
   end Repair_CRCs;
   --  Every whole chunk's CRC set to the CRC-32 of its type and data.

   procedure Load (Path : String) is
      Data : Bytes_Access := new Stream_Element_Array'
        (M_Dart.Images.Read_File (Path));
   begin
      if Data'Length >= 8 then
         Repair_Adler (Data.all);
         Repair_CRCs (Data.all);
      end if;
      declare
         Img : constant M_Dart.Images.Byte_Raster :=
           M_Dart.Images.PNG.Decode (Data.all, Path);
         pragma Unreferenced (Img);
      begin
         null;
      end;
      Free (Data);
   exception
      when others =>
         Free (Data);
         raise;
   end Load;

   function Clean (Name : String) return Boolean is
     (Name = "M_DART.IMAGES.FORMAT_ERROR");
   procedure Run is new Fuzz_Support.Run (Load, Clean);
begin
   Run;
end Fuzz_PNG;
