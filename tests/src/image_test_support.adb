with Ada.Exceptions;
with Ada.Streams;
with Ada.Strings.Fixed;
with M_Dart.StdTypes;

package body Image_Test_Support is

   use Ada.Streams;
   use type Byte;

   subtype Offset is Stream_Element_Offset;

   function To_Bytes (S : String) return Byte_Array is
   begin
      return B : Byte_Array (1 .. S'Length) do
         for I in S'Range loop
            B (Offset (I - S'First + 1)) := Character'Pos (S (I));
         end loop;
      end return;
   end To_Bytes;

   function Bytes (Values : Byte_Array) return Byte_Array is
   begin
      return B : Byte_Array (1 .. Values'Length) do
         B := Values;
      end return;
   end Bytes;

   function Random_Below
     (Source : in out Random_Source; N : Positive) return Natural
   is
      U : M_Dart.StdTypes.LARGE_FLOAT;
   begin
      Uniform (Source, 0.0, M_Dart.StdTypes.LARGE_FLOAT (N), U);
      return Natural'Min (N - 1, Natural (M_Dart.StdTypes.LARGE_FLOAT'Floor
                                            (U)));
   end Random_Below;

   procedure Assert_Shape
     (R : Byte_Raster; W, H : Natural; C : Channel_Count; What : String) is
   begin
      Assert (R.Width = W and then R.Height = H and then R.Channels = C,
              What & ": got" & R.Width'Image & " x" & R.Height'Image & " x"
              & R.Channels'Image & ", expected" & W'Image & " x" & H'Image
              & " x" & C'Image);
   end Assert_Shape;

   procedure Assert_Samples
     (R : Byte_Raster; W, H : Natural; C : Channel_Count;
      Expected : Byte_Array; What : String)
   is
      I : Offset := Expected'First;
   begin
      for Y in 0 .. H - 1 loop
         for X in 0 .. W - 1 loop
            for K in 1 .. C loop
               if R.Sample (X, Y, K) /= Byte (Expected (I)) then
                  Assert (False, What & ": pixel (" & X'Image & "," & Y'Image
                          & ") channel" & K'Image & " is"
                          & R.Sample (X, Y, K)'Image & ", expected"
                          & Expected (I)'Image);
               end if;
               I := I + 1;
            end loop;
         end loop;
      end loop;
   end Assert_Samples;

   procedure Assert_Pixels
     (R : Byte_Raster; W, H : Natural; C : Channel_Count;
      Expected : Byte_Array; What : String) is
   begin
      Assert_Shape (R, W, H, C, What);
      Assert_Samples (R, W, H, C, Expected, What);
   end Assert_Pixels;

   procedure Expect_Format_Error
     (Data : Byte_Array; Words : String; What : String) is
   begin
      declare
         P : constant Picture := Decode (Data, File_Name);
      begin
         Assert (False, What & ": decoded a" & Natural'Image (Width (P))
                 & " x" & Natural'Image (Height (P))
                 & " picture, expected Format_Error (" & Words & ")");
      end;
   exception
      when E : Format_Error =>
         declare
            Message : constant String := Ada.Exceptions.Exception_Message (E);
            Prefix  : constant Natural :=
              Ada.Strings.Fixed.Index (Message, File_Name & ": byte ");
         begin
            Assert ((if Name_At_Start then Prefix = 1 else Prefix > 0),
                    What & ": the message '" & Message
                    & "' does not start with the file name and offset");
            Assert (Ada.Strings.Fixed.Index (Message, Words) > 0,
                    What & ": the message '" & Message & "' lacks '" & Words
                    & "'");
         end;
   end Expect_Format_Error;

   procedure Expect_Decoded_Or_Refused (Data : Byte_Array; Mutation : Positive)
   is
   begin
      declare
         P : constant Picture := Decode (Data, "fz");
      begin
         Assert (Width (P) > 0, "mutation" & Mutation'Image
                 & ": decoded an empty picture");
      end;
   exception
      when Format_Error =>
         null;
      when E : others =>
         Assert (False, "mutation" & Mutation'Image & ": "
                 & Ada.Exceptions.Exception_Information (E));
   end Expect_Decoded_Or_Refused;

end Image_Test_Support;
