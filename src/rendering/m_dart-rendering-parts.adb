with Ada.Exceptions;
with Ada.Streams;
with Ada.Strings.Fixed;
with Ada.Unchecked_Conversion;
with M_Dart.StdTypes; use M_Dart.StdTypes;
with M_Dart.Bounding_Boxes;
with M_Dart.Cameras;
with M_Dart.Integrators.Dispatch;
with M_Dart.Lights;
with M_Dart.Math3D;
with M_Dart.Rays;
with M_Dart.Samplers;
with M_Dart.Scenes.Lighting;

package body M_Dart.Rendering.Parts is

   use Ada.Strings.Unbounded;
   use type Interfaces.Unsigned_64;
   use type Interfaces.Unsigned_32;
   use type Ada.Streams.Stream_Element;
   use type Colors.Display_Transform;
   use type Ada.Streams.Stream_Element_Offset;

   subtype Offset is Ada.Streams.Stream_Element_Offset;

   FNV_Prime : constant Hash_Value := 16#0000_0100_0000_01B3#;

   function Hash (Data : String; Start : Hash_Value := FNV_Offset)
     return Hash_Value
   is
      H : Hash_Value := Start;
   begin
      for C of Data loop
         H := (H xor Hash_Value (Character'Pos (C))) * FNV_Prime;
      end loop;
      return H;
   end Hash;

   function Hex (H : Hash_Value) return String is
      Digits_Of : constant String := "0123456789abcdef";
      Result    : String (1 .. 16);
      V         : Hash_Value := H;
   begin
      for I in reverse Result'Range loop
         Result (I) := Digits_Of (Natural (V and 15) + 1);
         V := Interfaces.Shift_Right (V, 4);
      end loop;
      return Result;
   end Hex;

   function Tile_Region
     (Tile : Tile_Number; Width, Height : Positive) return Pixel_Region
   is
      function Row (K : Natural) return Natural is
        (Natural (Long_Long_Integer (K) * Long_Long_Integer (Height)
                  / Long_Long_Integer (Tile.Count)));
   begin
      return (0, Row (Tile.Index), Width, Row (Tile.Index + 1));
   end Tile_Region;

   ----------------
   -- Tile costs --
   ----------------

   function Probe_Step (Width, Height : Positive) return Positive is
      Step : Positive := 8;
   begin
      while Long_Long_Integer ((Width + Step - 1) / Step)
        * Long_Long_Integer ((Height + Step - 1) / Step) > Max_Probes
      loop
         Step := Step * 2;
      end loop;
      return Step;
   end Probe_Step;

   function Estimate_Costs
     (W : Scenes.World; Width, Height : Positive) return Cost_Profile
   is
      use type Scenes.Integrator_Kind;
      Probe  : Scenes.World := W;
      Step   : constant Positive := Probe_Step (Width, Height);
      Camera : constant Cameras.Camera :=
        Scenes.Make_Camera
          (W.Camera, LARGE_FLOAT (Width) / LARGE_FLOAT (Height));
      Sampler : Samplers.Pixel_Sampler :=
        Samplers.Create (Samplers.Random_Sampler, 1, W.Settings.Seed);
      Result : Cost_Profile ((Height - 1) / Step + 1);
      Band   : Natural;
      Heavy  : Natural := 0;
      Boxes  : array (1 .. Max_Meshes) of Bounding_Boxes.Bounding_Box;
      Depth  : array (1 .. Max_Meshes) of Long_Long_Integer;
      --  The members of W.Root with triangles: bounds and ⌈log₂ (1 +
      --  triangles)⌉, the depth of their hierarchy.

      function Work
        (R : Rays.Ray; T_Max : LARGE_FLOAT := Rays.Infinity)
         return Long_Long_Integer
      is
         Sum : Long_Long_Integer := 0;
         T0, T1 : LARGE_FLOAT;
      begin
         for I in 1 .. Heavy loop
            if Bounding_Boxes.Hit (Boxes (I), R, 0.0, T_Max, T0, T1) then
               Sum := Sum + Depth (I);
            end if;
         end loop;
         return Sum;
      end Work;
      --  The traversal work of R up to T_Max: the depth of each mesh whose
      --  bounds it crosses.

      function Shadow_Work
        (R : Rays.Ray; Otherwise : Long_Long_Integer) return Long_Long_Integer
      is
         use type Lights.Light_Kind;
         use Math3D;
         Hit   : Rays.Hit_Record;
         Sum   : Long_Long_Integer := 0;
         Count : Long_Long_Integer := 0;
      begin
         if Heavy = 0 or else not W.Root.Intersect (R, 0.0, Rays.Infinity, Hit)
         then
            return Otherwise;
         end if;
         for I in 1 .. Natural (W.Lights.Length) loop
            declare
               L : constant Lights.Light := W.Lights.Element (I);
            begin
               if L.Kind in Lights.Point | Lights.Spot then
                  Sum := Sum + Work (Rays.Make_Ray (Hit.Point,
                                     L.Position - Hit.Point), 1.0);
                  Count := Count + 1;
               elsif L.Kind = Lights.Directional then
                  Sum := Sum + Work (Rays.Make_Ray (Hit.Point, -L.Direction));
                  Count := Count + 1;
               end if;
            end;
         end loop;
         return (if Count = 0 then Otherwise else (Sum + Count - 1) / Count);
      end Shadow_Work;
      --  The mean work of the segments from R's first hit to the point,
      --  spot and directional lights (what the shadow rays of its pixel
      --  cross, for lights of a position or direction); Otherwise when R
      --  hits nothing or there are no such lights (area lights, an
      --  environment).
   begin
      for I in 1 .. W.Root.Length loop
         exit when Heavy = Max_Meshes;
         declare
            Objects, Triangles : Natural := 0;
            D : Long_Long_Integer := 0;
         begin
            W.Root.Child (I).Count_Primitives (Objects, Triangles);
            if Triangles > 0 then
               while 2 ** Natural (D) < Long_Long_Integer (Triangles) + 1 loop
                  D := D + 1;
               end loop;
               Heavy := Heavy + 1;
               Boxes (Heavy) := W.Root.Child (I).Bounds;
               Depth (Heavy) := D;
            end if;
         end;
      end loop;
      Result.Step := Step;
      Result.Height := Height;
      if Probe.Settings.Integrator = Scenes.Radiosity then
         --  Its solution is made (or read) by the render; the probe
         --  casts rays instead.
         Probe.Settings.Integrator := Scenes.Ray_Cast;
      end if;
      Scenes.Lighting.Prepare (Probe);
      for B in Result.Band'Range loop
         Band := B - 1;
         declare
            Y   : constant Natural :=
              Natural'Min (Band * Step + Step / 2, Height - 1);
            Sum : Long_Long_Integer := 0;
         begin
            for Column in 0 .. (Width - 1) / Step loop
               declare
                  X        : constant Natural :=
                    Natural'Min (Column * Step + Step / 2, Width - 1);
                  Columns  : constant Positive :=
                    Natural'Min (Step, Width - Column * Step);
                  U        : constant LARGE_FLOAT :=
                    (LARGE_FLOAT (X) + 0.5) / LARGE_FLOAT (Width);
                  V        : constant LARGE_FLOAT :=
                    (LARGE_FLOAT (Y) + 0.5) / LARGE_FLOAT (Height);
                  Counters : Integrators.Ray_Counters;
                  R        : Rays.Ray;
                  L        : Colors.RGB_Color;
                  Each     : Long_Long_Integer := 0;
                  Shadows  : Long_Long_Integer := 0;
               begin
                  if Cameras.Sees (Camera, U, V) then
                     Samplers.Start_Pixel_Sample (Sampler, X, Y, 0);
                     Samplers.Skip (Sampler, 4);
                     R := Cameras.Generate_Ray (Camera, U, V, 0.5, 0.5);
                     L := Integrators.Dispatch.Radiance
                       (Probe, R, Sampler, Counters);
                     pragma Unreferenced (L);
                     Each := Work (R);
                     Shadows :=
                       (if Counters.Shadow > 0 then Shadow_Work (R, Each)
                        else Each);
                  end if;
                  Sum := Sum + Long_Long_Integer (Columns)
                    * (Pixel_Cost
                       + (Counters.Camera + Counters.Secondary)
                         * (Ray_Cost + Each)
                       + Counters.Shadow * (Ray_Cost + Shadows));
               end;
            end loop;
            Result.Band (B) := Sum;
         end;
      end loop;
      return Result;
   end Estimate_Costs;

   function Balanced_Tile_Region
     (Tile : Tile_Number; Width : Positive; Costs : Cost_Profile)
      return Pixel_Region
   is
      N      : constant Long_Long_Integer := Long_Long_Integer (Tile.Count);
      Height : constant Positive := Costs.Height;
      Total  : Long_Long_Integer := 0;
      Above  : Long_Long_Integer := 0;
      --  The cost of the rows above row R.
      R      : Natural := 0;
      First  : Natural := 0;
      --  The first row of Tile.
   begin
      for Row in 0 .. Height - 1 loop
         Total := Total + Row_Cost (Costs, Row);
      end loop;
      for K in 1 .. Tile.Count - 1 loop
         declare
            Goal : constant Long_Long_Integer := Long_Long_Integer (K) * Total;
            --  What Above · N should be at the boundary above tile K.
         begin
            --  At least one row for tile K - 1 ...
            Above := Above + Row_Cost (Costs, R);
            R := R + 1;
            --  ... then down to the row boundary nearest the goal, leaving
            --  one row for each tile from K on.
            while R < Height - (Tile.Count - K)
              and then Above * N < Goal
              and then abs ((Above + Row_Cost (Costs, R)) * N - Goal)
                       <= abs (Above * N - Goal)
            loop
               Above := Above + Row_Cost (Costs, R);
               R := R + 1;
            end loop;
            if K = Tile.Index then
               First := R;
            elsif K = Tile.Index + 1 then
               return (0, First, Width, R);
            end if;
         end;
      end loop;
      return (0, First, Width, Height);
   end Balanced_Tile_Region;

   function Img (N : Long_Long_Integer) return String is
     (Ada.Strings.Fixed.Trim (N'Image, Ada.Strings.Left));

   function Img (N : Natural) return String is
     (Img (Long_Long_Integer (N)));

   function Region_Text (R : Pixel_Region) return String is
     (Img (R.X0) & "," & Img (R.Y0) & "," & Img (R.X1) & "," & Img (R.Y1));

   function Tone_Word (T : Colors.Tone_Mapper) return String is
     (case T is
         when Colors.Clamp_Tone => "clamp",
         when Colors.Reinhard   => "reinhard",
         when Colors.ACES       => "aces");

   function Float_Text (X : LARGE_FLOAT) return String is
      function To_Bits is new Ada.Unchecked_Conversion
        (LARGE_FLOAT, Interfaces.Unsigned_64);
   begin
      return Hex (To_Bits (X));
   end Float_Text;
   --  The exact bits of X (exposure), as 16 hexadecimal digits.

   function Header_Text (H : Part_Header) return String is
      LF : constant Character := ASCII.LF;
   begin
      return "MDPART" & Format_Version'Image & LF
        & "version=" & To_String (H.Version) & LF
        & "hash=" & Hex (H.Hash) & LF
        & "width=" & Img (H.Width) & LF
        & "height=" & Img (H.Height) & LF
        & "region=" & Region_Text (H.Region) & LF
        & "tile=" & Img (H.Tile.Index) & "/" & Img (H.Tile.Count) & LF
        & "spp=" & Img (H.Samples) & LF
        & "integrator=" & To_String (H.Integrator) & LF
        & "sampler=" & To_String (H.Sampler) & LF
        & "seed=" & Img (Long_Long_Integer (H.Seed mod 2 ** 62)) & LF
        & "frame=" & Img (H.Frame) & LF
        & "exposure_bits=" & Float_Text (H.Display.Exposure) & LF
        & "tone_map=" & Tone_Word (H.Display.Mapper) & LF
        & "scene=" & To_String (H.Scene) & LF
        & "end" & LF;
   end Header_Text;
   --  The seed is written modulo 2^62 (the command line takes seeds below
   --  2^31, scene files below 2^62).

   function To_Bits is new Ada.Unchecked_Conversion
     (SMALL_FLOAT, Interfaces.Unsigned_32);
   function From_Bits is new Ada.Unchecked_Conversion
     (Interfaces.Unsigned_32, SMALL_FLOAT);

   procedure Write
     (Path : String; Header : Part_Header; Picture : Images.Image)
   is
      Text : constant String := Header_Text (Header);
      R    : constant Pixel_Region := Header.Region;
      Count : constant Offset :=
        Offset (R.X1 - R.X0) * Offset (R.Y1 - R.Y0) * 12;
      Data : Images.Byte_Array (1 .. Offset (Text'Length) + Count);
      At_Byte : Offset := 1;

      procedure Put (F : LARGE_FLOAT) is
         B : Interfaces.Unsigned_32 := To_Bits (SMALL_FLOAT (F));
      begin
         for I in 0 .. 3 loop
            Data (At_Byte + Offset (I)) :=
              Ada.Streams.Stream_Element (B and 255);
            B := Interfaces.Shift_Right (B, 8);
         end loop;
         At_Byte := At_Byte + 4;
      end Put;
   begin
      for C of Text loop
         Data (At_Byte) := Character'Pos (C);
         At_Byte := At_Byte + 1;
      end loop;
      for Y in R.Y0 .. R.Y1 - 1 loop
         for X in R.X0 .. R.X1 - 1 loop
            declare
               C : constant Colors.RGB_Color := Picture.Get (X, Y);
            begin
               --  Get widens the stored 32-bit floats: exact both ways.
               Put (C.R);
               Put (C.G);
               Put (C.B);
            end;
         end loop;
      end loop;
      Images.Write_File_Atomically (Path, Data);
   end Write;

   procedure Read
     (Path : String; Header : out Part_Header; Pixels : out Images.Image)
   is
      function Load return Images.Byte_Array is
      begin
         return Images.Read_File (Path);
      exception
         when E : others =>
            raise Part_Error with Path & ": error: cannot be read ("
              & Ada.Exceptions.Exception_Message (E) & ")";
      end Load;

      Data : constant Images.Byte_Array := Load;
      At_Byte : Offset := Data'First;
      Line_Number : Natural := 0;
      Seen_End : Boolean := False;
      Has_Region, Has_Size : Boolean := False;

      procedure Fail (Message : String) with No_Return is
      begin
         raise Part_Error with Path & ": error: " & Message;
      end Fail;

      function Next_Line return String is
         Line : Unbounded_String;
      begin
         loop
            if At_Byte > Data'Last then
               Fail ("the header ends before its 'end' line");
            end if;
            exit when Data (At_Byte) = 10;
            Append (Line, Character'Val (Data (At_Byte)));
            if Length (Line) > 4096 then
               Fail ("header line" & Line_Number'Image & " is too long");
            end if;
            At_Byte := At_Byte + 1;
         end loop;
         At_Byte := At_Byte + 1;
         Line_Number := Line_Number + 1;
         return To_String (Line);
      end Next_Line;

      function Number (Key, Text : String; Low : Natural := 0)
        return Natural
      is
      begin
         if Text'Length = 0 or else Text'Length > 9
           or else (for some C of Text => C not in '0' .. '9')
         then
            raise Constraint_Error;
         end if;
         return N : constant Natural := Natural'Value (Text) do
            if N < Low then
               raise Constraint_Error;
            end if;
         end return;
      exception
         when Constraint_Error =>
            Fail ("header line" & Line_Number'Image & ": " & Key
                  & " must be a whole number" & (if Low > 0 then " >=" &
                  Low'Image else "") & ", got '" & Text & "'");
      end Number;

      function Numbers (Key, Text : String; Count : Positive)
        return Pixel_Region
      is
         Values : array (1 .. 4) of Natural := [others => 0];
         Start  : Positive := Text'First;
         Got    : Natural := 0;
      begin
         for I in Text'First .. Text'Last + 1 loop
            if I > Text'Last or else Text (I) = ','
              or else (Count = 2 and then Text (I) = '/')
            then
               Got := Got + 1;
               if Got > Count then
                  Fail ("header line" & Line_Number'Image & ": " & Key
                        & " has too many numbers");
               end if;
               Values (Got) := Number (Key, Text (Start .. I - 1));
               Start := I + 1;
            end if;
         end loop;
         if Got /= Count then
            Fail ("header line" & Line_Number'Image & ": " & Key
                  & " needs" & Count'Image & " numbers");
         end if;
         return (Values (1), Values (2), Values (3), Values (4));
      end Numbers;

      function Bits (Text : String) return Interfaces.Unsigned_64 is
         V : Interfaces.Unsigned_64 := 0;
      begin
         if Text'Length /= 16 then
            Fail ("header line" & Line_Number'Image
                  & ": expected 16 hexadecimal digits, got '" & Text & "'");
         end if;
         for C of Text loop
            V := Interfaces.Shift_Left (V, 4);
            case C is
               when '0' .. '9' =>
                  V := V + Character'Pos (C) - Character'Pos ('0');
               when 'a' .. 'f' =>
                  V := V + Character'Pos (C) - Character'Pos ('a') + 10;
               when others =>
                  Fail ("header line" & Line_Number'Image
                        & ": expected hexadecimal digits, got '"
                        & Text & "'");
            end case;
         end loop;
         return V;
      end Bits;

      function To_Float is new Ada.Unchecked_Conversion
        (Interfaces.Unsigned_64, LARGE_FLOAT);
      Magic : constant String := "MDPART ";
   begin
      Header := (others => <>);
      if Data'Length < 7
        or else (for some I in 0 .. 6 =>
                   Character'Val (Data (Data'First + Offset (I)))
                   /= Magic (Magic'First + I))
        or else Next_Line /= "MDPART" & Format_Version'Image
      then
         Fail ("not an M-DART partial render of version"
               & Format_Version'Image & " (no 'MDPART"
               & Format_Version'Image & "' first line)");
      end if;
      while not Seen_End loop
         declare
            Line : constant String := Next_Line;
            Eq   : constant Natural := Ada.Strings.Fixed.Index (Line, "=");
         begin
            if Line = "end" then
               Seen_End := True;
            elsif Eq = 0 then
               Fail ("header line" & Line_Number'Image
                     & ": expected key=value, got '" & Line & "'");
            else
               declare
                  Key   : constant String := Line (Line'First .. Eq - 1);
                  Value : constant String := Line (Eq + 1 .. Line'Last);
               begin
                  if Key = "version" then
                     Header.Version := To_Unbounded_String (Value);
                  elsif Key = "hash" then
                     Header.Hash := Bits (Value);
                  elsif Key = "width" then
                     Header.Width := Number (Key, Value, 1);
                     Has_Size := True;
                  elsif Key = "height" then
                     Header.Height := Number (Key, Value, 1);
                  elsif Key = "region" then
                     Header.Region := Numbers (Key, Value, 4);
                     Has_Region := True;
                  elsif Key = "tile" then
                     declare
                        T : constant Pixel_Region := Numbers (Key, Value, 2);
                     begin
                        Header.Tile := (T.X0, T.Y0);
                     end;
                  elsif Key = "spp" then
                     Header.Samples := Number (Key, Value, 1);
                  elsif Key = "integrator" then
                     Header.Integrator := To_Unbounded_String (Value);
                  elsif Key = "sampler" then
                     Header.Sampler := To_Unbounded_String (Value);
                  elsif Key = "seed" then
                     Header.Seed :=
                       Interfaces.Unsigned_64 (Long_Long_Integer'Value (Value));
                  elsif Key = "frame" then
                     Header.Frame := Number (Key, Value);
                  elsif Key = "exposure_bits" then
                     Header.Display.Exposure := To_Float (Bits (Value));
                     if not (abs Header.Display.Exposure <= 64.0) then
                        Fail ("header line" & Line_Number'Image
                              & ": the exposure is not a number of stops"
                              & " between -64 and 64");
                     end if;
                  elsif Key = "tone_map" then
                     declare
                        Known : Boolean := False;
                     begin
                        for T in Colors.Tone_Mapper loop
                           if Tone_Word (T) = Value then
                              Header.Display.Mapper := T;
                              Known := True;
                           end if;
                        end loop;
                        if not Known then
                           Fail ("header line" & Line_Number'Image
                                 & ": unknown tone_map '" & Value & "'");
                        end if;
                     end;
                  elsif Key = "scene" then
                     Header.Scene := To_Unbounded_String (Value);
                  end if;
                  --  Unknown keys are ignored (room for additions).
               end;
            end if;
         end;
      end loop;
      if not Has_Size or else not Has_Region then
         Fail ("the header lacks the width or the region");
      end if;
      declare
         R : constant Pixel_Region := Header.Region;
      begin
         if R.X0 >= R.X1 or else R.Y0 >= R.Y1
           or else R.X1 > Header.Width or else R.Y1 > Header.Height
         then
            Fail ("the region " & Region_Text (R) & " is empty or outside"
                  & " the picture of " & Img (Header.Width) & "x"
                  & Img (Header.Height));
         end if;
         if Header.Tile.Count > 0
           and then Header.Tile.Index >= Header.Tile.Count
         then
            Fail ("the tile " & Img (Header.Tile.Index) & "/"
                  & Img (Header.Tile.Count) & " does not exist");
         end if;
         declare
            W : constant Natural := R.X1 - R.X0;
            H : constant Natural := R.Y1 - R.Y0;
            Needed : constant Offset := Offset (W) * Offset (H) * 12;
         begin
            if Data'Last - At_Byte + 1 /= Needed then
               Fail ("expected" & Needed'Image & " bytes of pixels after the"
                     & " header, got" & Offset'Image (Data'Last - At_Byte + 1));
            end if;
            Pixels := Images.Create (W, H);
            for Y in 0 .. H - 1 loop
               for X in 0 .. W - 1 loop
                  declare
                     C : array (1 .. 3) of LARGE_FLOAT;
                  begin
                     for I in C'Range loop
                        declare
                           B : Interfaces.Unsigned_32 := 0;
                        begin
                           for J in reverse 0 .. 3 loop
                              B := Interfaces.Shift_Left (B, 8)
                                + Interfaces.Unsigned_32
                                    (Data (At_Byte + Offset (J)));
                           end loop;
                           At_Byte := At_Byte + 4;
                           C (I) := LARGE_FLOAT (From_Bits (B));
                        end;
                     end loop;
                     Pixels.Set (X, Y, (C (1), C (2), C (3)));
                  end;
               end loop;
            end loop;
         end;
      end;
   exception
      when Constraint_Error =>
         Fail ("a malformed header value (line" & Line_Number'Image & ")");
   end Read;

   procedure Merge
     (Paths : Path_List; Picture : out Images.Image;
      Header : out Part_Header)
   is
      type Header_Array is array (Paths'Range) of Part_Header;
      Headers : Header_Array;
      First   : constant Positive := Paths'First;

      function Name (I : Positive) return String is
        (To_String (Paths (I)));

      procedure Differ (I : Positive; What, A, B : String) with No_Return is
      begin
         raise Part_Error with Name (I) & ": error: not a part of the same"
           & " render as " & Name (First) & ": " & What & " " & B
           & " instead of " & A;
      end Differ;

      function Intersection (A, B : Pixel_Region) return Pixel_Region is
        ((Natural'Max (A.X0, B.X0), Natural'Max (A.Y0, B.Y0),
          Natural'Min (A.X1, B.X1), Natural'Min (A.Y1, B.Y1)));

      function Is_Empty (R : Pixel_Region) return Boolean is
        (R.X0 >= R.X1 or else R.Y0 >= R.Y1);

      Area : Long_Long_Integer := 0;
   begin
      Picture := Images.Create (0, 0);
      for I in Paths'Range loop
         declare
            Pixels : Images.Image;
            H      : Part_Header;
         begin
            Read (Name (I), H, Pixels);
            Headers (I) := H;
            if I = First then
               Picture := Images.Create (H.Width, H.Height);
            else
               declare
                  F : Part_Header renames Headers (First);
               begin
                  if H.Version /= F.Version then
                     Differ (I, "M-DART version", To_String (F.Version),
                             To_String (H.Version));
                  elsif H.Width /= F.Width or else H.Height /= F.Height then
                     Differ (I, "picture size",
                             Img (F.Width) & "x" & Img (F.Height),
                             Img (H.Width) & "x" & Img (H.Height));
                  elsif H.Frame /= F.Frame then
                     Differ (I, "frame", Img (F.Frame), Img (H.Frame));
                  elsif H.Samples /= F.Samples then
                     Differ (I, "samples per pixel", Img (F.Samples),
                             Img (H.Samples));
                  elsif H.Integrator /= F.Integrator then
                     Differ (I, "integrator", To_String (F.Integrator),
                             To_String (H.Integrator));
                  elsif H.Sampler /= F.Sampler then
                     Differ (I, "sampler", To_String (F.Sampler),
                             To_String (H.Sampler));
                  elsif H.Seed /= F.Seed then
                     Differ (I, "seed",
                             Img (Long_Long_Integer (F.Seed)),
                             Img (Long_Long_Integer (H.Seed)));
                  elsif H.Display /= F.Display then
                     Differ (I, "exposure or tone map",
                             Tone_Word (F.Display.Mapper),
                             Tone_Word (H.Display.Mapper));
                  elsif H.Hash /= F.Hash then
                     Differ (I, "scene and settings hash (another scene"
                             & " file or other settings)",
                             Hex (F.Hash), Hex (H.Hash));
                  end if;
               end;
            end if;
            --  Overlaps with the parts before.
            for J in First .. I - 1 loop
               declare
                  Both : constant Pixel_Region :=
                    Intersection (H.Region, Headers (J).Region);
               begin
                  if not Is_Empty (Both) then
                     raise Part_Error with Name (I) & ": error: overlaps "
                       & Name (J) & " in the region " & Region_Text (Both)
                       & " (X0,Y0,X1,Y1; X1 and Y1 exclusive)";
                  end if;
               end;
            end loop;
            Area := Area + Long_Long_Integer (H.Region.X1 - H.Region.X0)
              * Long_Long_Integer (H.Region.Y1 - H.Region.Y0);
            for Y in 0 .. Pixels.Height - 1 loop
               for X in 0 .. Pixels.Width - 1 loop
                  Picture.Set (H.Region.X0 + X, H.Region.Y0 + Y,
                               Pixels.Get (X, Y));
               end loop;
            end loop;
         end;
      end loop;
      Header := Headers (First);
      if Area = Long_Long_Integer (Header.Width)
        * Long_Long_Integer (Header.Height)
      then
         --  No overlaps and the whole area: an exact cover.
         return;
      end if;
      --  A hole: the first uncovered pixel in row order, the run of
      --  uncovered pixels right of it, and the rows below where that run
      --  is uncovered too.
      declare
         function Covered (X, Y : Natural) return Boolean is
           (for some H of Headers =>
              X in H.Region.X0 .. H.Region.X1 - 1
              and then Y in H.Region.Y0 .. H.Region.Y1 - 1);

         function Next_Edge (X, Y : Natural) return Natural is
            Edge : Natural := Header.Width;
         begin
            --  The nearest part's left edge at or right of X in row Y.
            for H of Headers loop
               if Y in H.Region.Y0 .. H.Region.Y1 - 1
                 and then H.Region.X0 >= X
               then
                  Edge := Natural'Min (Edge, H.Region.X0);
               end if;
            end loop;
            return Edge;
         end Next_Edge;

         function Skip_Covered (X, Y : Natural) return Natural is
            Position : Natural := X;
            Moved    : Boolean := True;
         begin
            --  Move right past the parts covering (Position, Y).
            while Moved and then Position < Header.Width loop
               Moved := False;
               for H of Headers loop
                  if Y in H.Region.Y0 .. H.Region.Y1 - 1
                    and then Position in H.Region.X0 .. H.Region.X1 - 1
                  then
                     Position := H.Region.X1;
                     Moved := True;
                  end if;
               end loop;
            end loop;
            return Position;
         end Skip_Covered;

         Hole : Pixel_Region;
         Found : Boolean := False;
         Missing_Tiles : Unbounded_String;
         Tiles_Of_One_Count : constant Boolean :=
           Headers (First).Tile.Count > 0
           and then (for all H of Headers =>
                       H.Tile.Count = Headers (First).Tile.Count);
      begin
         for Y in 0 .. Header.Height - 1 loop
            declare
               X : constant Natural := Skip_Covered (0, Y);
            begin
               if X < Header.Width then
                  Hole := (X, Y, Next_Edge (X, Y), Y + 1);
                  Found := True;
                  exit;
               end if;
            end;
         end loop;
         if not Found then
            raise Program_Error with "merge: area mismatch without a hole";
         end if;
         while Hole.Y1 < Header.Height
           and then (for all X in Hole.X0 .. Hole.X1 - 1 =>
                       not Covered (X, Hole.Y1))
         loop
            Hole.Y1 := Hole.Y1 + 1;
         end loop;
         if Tiles_Of_One_Count
           and then Headers (First).Tile.Count <= Header.Height
         then
            for K in 0 .. Headers (First).Tile.Count - 1 loop
               if not (for some H of Headers => H.Tile.Index = K) then
                  Append (Missing_Tiles,
                          (if Length (Missing_Tiles) = 0 then "" else ", ")
                          & Img (K) & "/"
                          & Img (Headers (First).Tile.Count));
               end if;
            end loop;
         end if;
         raise Part_Error with "mdart merge: error: the parts do not cover"
           & " the region " & Region_Text (Hole)
           & " (X0,Y0,X1,Y1; X1 and Y1 exclusive) of the "
           & Img (Header.Width) & "x" & Img (Header.Height) & " picture"
           & (if Length (Missing_Tiles) > 0
              then ": missing tile " & To_String (Missing_Tiles)
              else "");
      end;
   end Merge;

end M_Dart.Rendering.Parts;
