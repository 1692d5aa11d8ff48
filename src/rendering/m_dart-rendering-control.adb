with Ada.Calendar;
with Ada.Directories;
with Ada.Exceptions;
with Ada.Streams;
with Ada.Strings.Unbounded;
with Ada.Unchecked_Conversion;
with Ada.Unchecked_Deallocation;
with Interfaces;
with M_Dart.Images;

package body M_Dart.Rendering.Control is

   use Ada.Strings.Unbounded;
   use type Ada.Calendar.Time;
   use type Ada.Streams.Stream_Element_Offset;
   use type Interfaces.Unsigned_64;

   Values_Per_Pixel : constant := 8;

   Max_Pixels : constant := Natural'Last / Values_Per_Pixel;
   --  The most pixels a state holds (its sums are indexed by Natural).

   type Value_Array is array (Natural range <>) of LARGE_FLOAT;
   type Value_Access is access Value_Array;
   type Count_Array is array (Natural range <>) of Natural;
   --  The passes of each pixel.
   type Count_Access is access Count_Array;
   procedure Free is new Ada.Unchecked_Deallocation (Value_Array, Value_Access);
   procedure Free is new Ada.Unchecked_Deallocation (Count_Array, Count_Access);

   Magic : constant String := "MDART-STATE 2" & ASCII.LF;

   type State_Record is record
      Resumable, Loaded, Was_Saved : Boolean := False;
      Path          : Unbounded_String;
      Key           : State_Key := [others => ' '];
      Every         : Duration := 0.0;
      Last_Save     : Ada.Calendar.Time := Ada.Calendar.Clock;
      Width, Height, Per_Pass : Natural := 0;
      Time          : Time_Spent;
      Sums          : Value_Access;
      Passes        : Count_Access;
   end record;

   State : State_Record;

   procedure Request_Stop is
   begin
      Stop_Flag := True;
   end Request_Stop;

   procedure Reset is
   begin
      Stop_Flag := False;
      Free (State.Sums);
      Free (State.Passes);
      State := (others => <>);
   end Reset;

   procedure Make_Resumable
     (State_Path : String; Key : State_Key; Save_Every : Duration) is
   begin
      State.Resumable := True;
      State.Path := To_Unbounded_String (State_Path);
      State.Key := Key;
      State.Every := Save_Every;
      State.Last_Save := Ada.Calendar.Clock;
   end Make_Resumable;

   function Is_Resumable return Boolean is (State.Resumable);
   function Is_Loaded return Boolean is (State.Loaded);
   function Path return String is (To_String (State.Path));
   function Saved return Boolean is (State.Was_Saved);

   function Spent return Time_Spent is (State.Time);

   function Whole_Passes return Natural is
      Fewest : Natural := Natural'Last;
   begin
      if State.Passes = null or else State.Passes'Length = 0 then
         return 0;
      end if;
      for P of State.Passes.all loop
         Fewest := Natural'Min (Fewest, P);
      end loop;
      return Fewest;
   end Whole_Passes;

   function Pixels_Ahead return Natural is
      Fewest : constant Natural := Whole_Passes;
      Ahead  : Natural := 0;
   begin
      if State.Passes /= null then
         for P of State.Passes.all loop
            if P > Fewest then
               Ahead := Ahead + 1;
            end if;
         end loop;
      end if;
      return Ahead;
   end Pixels_Ahead;

   function Pixel_Count return Natural is
     (if State.Passes = null then 0 else State.Passes'Length);

   function To_Bits is
     new Ada.Unchecked_Conversion (LARGE_FLOAT, Interfaces.Unsigned_64);
   function From_Bits is
     new Ada.Unchecked_Conversion (Interfaces.Unsigned_64, LARGE_FLOAT);

   procedure Load_File (State_Path : String; Key : State_Key);
   --  Load, once the file is known to exist.

   procedure Load (State_Path : String; Key : State_Key) is
   begin
      if not Ada.Directories.Exists (State_Path) then
         raise State_Error with State_Path
           & ": no state file to resume from (it is written when a render"
           & " with --checkpoint is interrupted or checkpointed)";
      end if;
      Load_File (State_Path, Key);
   exception
      when E : Images.Format_Error =>
         raise State_Error with Ada.Exceptions.Exception_Message (E);
   end Load;

   procedure Load_File (State_Path : String; Key : State_Key) is
      Data : constant Images.Byte_Array := Images.Read_File (State_Path);
      Next : Ada.Streams.Stream_Element_Offset := Data'First;

      procedure Fail (Why : String) with No_Return is
      begin
         raise State_Error with State_Path & ": " & Why;
      end Fail;

      function Text (Count : Natural) return String is
      begin
         if Data'Last - Next + 1 < Ada.Streams.Stream_Element_Offset (Count)
         then
            Fail ("not an M-DART state file (too short)");
         end if;
         return Result : String (1 .. Count) do
            for I in Result'Range loop
               Result (I) := Character'Val (Data (Next));
               Next := Next + 1;
            end loop;
         end return;
      end Text;

      function Unsigned (Bytes : Positive) return Interfaces.Unsigned_64 is
         Result : Interfaces.Unsigned_64 := 0;
      begin
         if Data'Last - Next + 1 < Ada.Streams.Stream_Element_Offset (Bytes)
         then
            Fail ("truncated state file");
         end if;
         for I in 0 .. Bytes - 1 loop
            Result := Result or Interfaces.Shift_Left
              (Interfaces.Unsigned_64 (Data (Next)), 8 * I);
            Next := Next + 1;
         end loop;
         return Result;
      end Unsigned;

      function Count return Natural is
         V : constant Interfaces.Unsigned_64 := Unsigned (4);
      begin
         if V > Interfaces.Unsigned_64 (Natural'Last) then
            Fail ("malformed state file (a count out of range)");
         end if;
         return Natural (V);
      end Count;

      function Finite return LARGE_FLOAT is
         Bits : constant Interfaces.Unsigned_64 := Unsigned (8);
      begin
         if (Interfaces.Shift_Right (Bits, 52) and 16#7FF#) = 16#7FF# then
            Fail ("malformed state file (a value that is not a number)");
         end if;
         return From_Bits (Bits);
      end Finite;
      --  The next 64-bit float, checked before it is one (an infinity or
      --  a NaN is refused).

      function Seconds return Duration is
         V : constant LARGE_FLOAT := Finite;
      begin
         if V < 0.0 or else V > 1.0E9 then
            Fail ("malformed state file (a time out of range)");
         end if;
         return Duration (V);
      end Seconds;
   begin
      if Text (Magic'Length) /= Magic then
         Fail ("not an M-DART state file");
      end if;
      if Text (Key_Length + 1) /= Key & ASCII.LF then
         Fail ("the state of another render (another scene, other"
               & " settings or another M-DART version): refused");
      end if;
      Free (State.Sums);
      Free (State.Passes);
      State.Loaded := False;
      State.Width := Count;
      State.Height := Count;
      State.Per_Pass := Count;
      if State.Width = 0 or else State.Height = 0
        or else State.Per_Pass = 0
        or else State.Per_Pass > Max_Samples_Per_Pixel
        or else State.Width > 2 ** 15 or else State.Height > 2 ** 15
        or else State.Width * State.Height > Max_Pixels
      then
         Fail ("malformed state file (bad size)");
      end if;
      State.Time.Total := Seconds;
      State.Time.Current_Pass := Seconds;
      State.Time.Last_Pass := Seconds;
      if Data'Last - Next + 1
        /= (4 + 8 * Values_Per_Pixel)
           * Ada.Streams.Stream_Element_Offset (State.Width)
           * Ada.Streams.Stream_Element_Offset (State.Height)
      then
         --  (Counted in 64 bits: 68 bytes a pixel overflow 32 bits from
         --  about 2**25 pixels.)
         Fail ("truncated or malformed state file (wrong length)");
      end if;
      State.Passes := new Count_Array (0 .. State.Width * State.Height - 1);
      for P of State.Passes.all loop
         P := Count;
         if P > Max_Samples_Per_Pixel / State.Per_Pass then
            Fail ("malformed state file (a pixel with too many passes)");
         end if;
      end loop;
      State.Sums := new Value_Array
        (0 .. Values_Per_Pixel * State.Width * State.Height - 1);
      for V of State.Sums.all loop
         V := Finite;
      end loop;
      State.Loaded := True;
   end Load_File;

   procedure Start (Width, Height, Samples_Per_Pass : Positive) is
   begin
      if Long_Long_Integer (Width) * Long_Long_Integer (Height)
        > Long_Long_Integer (Max_Pixels)
      then
         raise State_Error with Path & ": a picture of more than"
           & Max_Pixels'Image & " pixels cannot keep a state file";
      end if;
      State.Was_Saved := False;
      State.Last_Save := Ada.Calendar.Clock;
      if State.Loaded then
         if State.Width /= Width or else State.Height /= Height
           or else State.Per_Pass /= Samples_Per_Pass
         then
            raise State_Error with Path
              & ": the state of a render of another size or samples per"
              & " pass: refused";
         end if;
         return;
      end if;
      Free (State.Sums);
      Free (State.Passes);
      State.Width := Width;
      State.Height := Height;
      State.Per_Pass := Samples_Per_Pass;
      State.Time := (others => <>);
      State.Passes := new Count_Array'(0 .. Width * Height - 1 => 0);
      State.Sums := new Value_Array'
        (0 .. Values_Per_Pixel * Width * Height - 1 => 0.0);
   end Start;

   function Pixel_Passes (Pixel : Natural) return Natural is
     (State.Passes (Pixel));

   procedure Get_Sums
     (Pixel : Natural; Sum, Plain : out RGB_Color;
      Weights, Spread : out LARGE_FLOAT)
   is
      V : Value_Array renames State.Sums.all;
      I : constant Natural := Values_Per_Pixel * Pixel;
   begin
      Sum := (V (I), V (I + 1), V (I + 2));
      Plain := (V (I + 3), V (I + 4), V (I + 5));
      Weights := V (I + 6);
      Spread := V (I + 7);
   end Get_Sums;

   procedure Put_Sums
     (Pixel : Natural; Sum, Plain : RGB_Color;
      Weights, Spread : LARGE_FLOAT)
   is
      I : constant Natural := Values_Per_Pixel * Pixel;
   begin
      State.Sums (I .. I + 7) :=
        [Sum.R, Sum.G, Sum.B, Plain.R, Plain.G, Plain.B, Weights, Spread];
   end Put_Sums;

   procedure Put_Pixel_Passes (Pixel : Natural; Passes : Natural) is
   begin
      State.Passes (Pixel) := Passes;
   end Put_Pixel_Passes;

   procedure Put_Spent (Time : Time_Spent) is
   begin
      State.Time := Time;
   end Put_Spent;

   function Save_Due return Boolean is
     (State.Every > 0.0
      and then Ada.Calendar.Clock - State.Last_Save >= State.Every);

   procedure Save is
      Header : constant String := Magic & State.Key & ASCII.LF;
      Length : constant Ada.Streams.Stream_Element_Offset :=
        Ada.Streams.Stream_Element_Offset (Header'Length + 4 * 3 + 8 * 3)
        + 4 * Ada.Streams.Stream_Element_Offset (State.Passes'Length)
        + 8 * Ada.Streams.Stream_Element_Offset (State.Sums'Length);
      type Bytes_Access is access Images.Byte_Array;
      procedure Free is
        new Ada.Unchecked_Deallocation (Images.Byte_Array, Bytes_Access);
      Buffer : Bytes_Access := new Images.Byte_Array (1 .. Length);
      --  Megabytes: on the heap, not the stack.
      Data   : Images.Byte_Array renames Buffer.all;
      Next   : Ada.Streams.Stream_Element_Offset := 1;

      procedure Put (V : Interfaces.Unsigned_64; Bytes : Positive) is
      begin
         for I in 0 .. Bytes - 1 loop
            Data (Next) := Ada.Streams.Stream_Element
              (Interfaces.Shift_Right (V, 8 * I) and 16#FF#);
            Next := Next + 1;
         end loop;
      end Put;
   begin
      for C of Header loop
         Data (Next) := Character'Pos (C);
         Next := Next + 1;
      end loop;
      Put (Interfaces.Unsigned_64 (State.Width), 4);
      Put (Interfaces.Unsigned_64 (State.Height), 4);
      Put (Interfaces.Unsigned_64 (State.Per_Pass), 4);
      Put (To_Bits (LARGE_FLOAT (State.Time.Total)), 8);
      Put (To_Bits (LARGE_FLOAT (State.Time.Current_Pass)), 8);
      Put (To_Bits (LARGE_FLOAT (State.Time.Last_Pass)), 8);
      for P of State.Passes.all loop
         Put (Interfaces.Unsigned_64 (P), 4);
      end loop;
      for V of State.Sums.all loop
         Put (To_Bits (V), 8);
      end loop;
      Images.Write_File_Atomically (Path, Data);
      Free (Buffer);
      State.Was_Saved := True;
      State.Last_Save := Ada.Calendar.Clock;
   exception
      when others =>
         Free (Buffer);
         raise;
   end Save;

   procedure Completed is
   begin
      State.Was_Saved := False;
      if Length (State.Path) > 0 and then Ada.Directories.Exists (Path) then
         Ada.Directories.Delete_File (Path);
      end if;
   end Completed;

end M_Dart.Rendering.Control;
