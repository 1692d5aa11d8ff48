with Ada.Numerics;

--  Book section 2.1, "Standard Types": the base types every other package is
--  written in.  Change the types here, and only here, if a compiler has
--  different sizes or accuracy; the rest of M-DART does not depend on them.

package M_Dart.StdTypes is

   type Integer_16 is new Short_Integer;
   type Integer_32 is new Integer;
   type Integer_64 is new Long_Long_Integer;

   type Float_32 is new Float;
   type Float_64 is new Long_Float;
   type Float_96 is new Long_Long_Float;
   --  Float_96: the x87 extended type (64-bit mantissa) on x86; the name is
   --  the book's.

   subtype SMALL_INTEGER is Integer_16;
   subtype LARGE_INTEGER is Integer_32;
   subtype HUGE_INTEGER  is Integer_64;

   subtype SMALL_FLOAT is Float_32;
   --  Storage: frame buffers, mesh vertices.
   subtype LARGE_FLOAT is Float_64;
   --  Computation: all geometry and shading.
   subtype HUGE_FLOAT  is Float_96;

   MyPI       : constant LARGE_FLOAT := Ada.Numerics.Pi;
   MyPI2      : constant LARGE_FLOAT := 2.0 * MyPI;
   MyPI_Inv   : constant LARGE_FLOAT := 1.0 / MyPI;
   MyPI2_Inv  : constant LARGE_FLOAT := 1.0 / MyPI2;
   MyPI_Half  : constant LARGE_FLOAT := MyPI / 2.0;
   MyPI_Third : constant LARGE_FLOAT := MyPI / 3.0;
   MyPI_Quart : constant LARGE_FLOAT := MyPI / 4.0;

   --  The type-specific Put procedures of the book: print a value on standard
   --  output, without a line break, for debugging.  Integers print in decimal
   --  with no padding; floats in scientific notation with enough digits (9,
   --  17 and 21) that what is printed reads back as the same value.

   procedure Put (Item : Integer_16);
   procedure Put (Item : Integer_32);
   procedure Put (Item : Integer_64);
   procedure Put (Item : Float_32);
   procedure Put (Item : Float_64);
   procedure Put (Item : Float_96);

   function Image (Item : Float_64) return String;
   --  The text Put (Float_64) prints: scientific form with 17 significant
   --  digits and a leading space for non-negative values, e.g.
   --  " 1.0000000000000000E+00".

end M_Dart.StdTypes;
