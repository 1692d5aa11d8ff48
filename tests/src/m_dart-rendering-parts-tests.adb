with Ada.Exceptions;
with Ada.Streams;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded;    use Ada.Strings.Unbounded;
with Interfaces;
with AUnit.Test_Cases;         use AUnit.Test_Cases;
with M_Dart.Colors;            use M_Dart.Colors;
with M_Dart.Graphics.Image_Canvases;
with M_Dart.Images.PFM;
with M_Dart.Scene_Files;
with M_Dart.Scenes;
with Test_Support;             use Test_Support;

package body M_Dart.Rendering.Parts.Tests is

   use AUnit.Test_Cases.Registration;
   use type Images.Byte_Array;
   use type Interfaces.Unsigned_64;
   use type Ada.Streams.Stream_Element_Offset;

   type Case_Type is new Test_Case with null record;
   type Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Partial renders"));

   subtype Canvas is Graphics.Image_Canvases.Image_Canvas;

   Width  : constant := 40;
   Height : constant := 30;

   Scene_Text : constant String :=
     "settings { resolution 40 30  samples 4  sampler multijittered"
     & "  filter gaussian 1.5  background (0.2, 0.3, 0.5) }" & ASCII.LF
     & "camera perspective { position (0, 0.5, 5)  look_at (0, 0, 0)"
     & "  fov 40  aperture 0.1  focus_distance 5 }" & ASCII.LF
     & "plane { normal (0, 1, 0)  distance -1"
     & "  material matte { color (0.5, 0.6, 0.7) } }" & ASCII.LF
     & "sphere { center (0.3, 0, 0)  radius 1"
     & "  material phong { color (0.8, 0.4, 0.2)  specular 0.5"
     & "  exponent 30 } }" & ASCII.LF
     & "light point { position (-3, 4, 3)  intensity 40 }" & ASCII.LF
     & "light directional { direction (0.3, -1, -0.2)  intensity 1 }"
     & ASCII.LF;
   --  A lit sphere over a plane, through a thin lens and a Gaussian
   --  filter wider than a pixel (samples land in neighbouring pixels'
   --  areas: a region must still give each pixel its own samples only).

   function Load (Integrator : Scenes.Integrator_Kind) return Scenes.World is
   begin
      return W : Scenes.World do
         Scene_Files.Load_String (Scene_Text, "parts.mdart", W);
         W.Settings.Integrator := Integrator;
      end return;
   end Load;

   function Render_Region
     (W : Scenes.World; R : Pixel_Region; Threads : Positive;
      Tile_Size : Positive; Passes : Natural := 0; Side : Natural := 0)
      return Images.Image
   is
      C      : Canvas;
      Stats  : Statistics;
      Unused : AOV_Pictures;
   begin
      if Side > 0 then
         C.Initialize (Side, Side);
      else
         C.Initialize (Width, Height);
      end if;
      Render (W, C, Stats, (Time_Limit => 0.0, Passes => Passes), No_AOVs,
              Unused, Threads, Tile_Size, Region => R);
      return C.Picture;
   end Render_Region;

   function Inside (R : Pixel_Region; X, Y : Natural) return Boolean is
     (X in R.X0 .. R.X1 - 1 and then Y in R.Y0 .. R.Y1 - 1);

   function Image (R : Pixel_Region) return String is
     (R.X0'Image & R.Y0'Image & R.X1'Image & R.Y1'Image);

   procedure Assert_Region
     (Whole, Part : Images.Image; R : Pixel_Region; What : String) is
   begin
      for Y in 0 .. Height - 1 loop
         for X in 0 .. Width - 1 loop
            if Inside (R, X, Y) then
               if Part.Get (X, Y) /= Whole.Get (X, Y) then
                  Assert (False, What & ": region" & Image (R) & ", pixel"
                          & X'Image & Y'Image & " is not the whole"
                          & " render's");
               end if;
            elsif Part.Get (X, Y) /= Black then
               Assert (False, What & ": region" & Image (R) & ", pixel"
                       & X'Image & Y'Image & " outside it was rendered");
            end if;
         end loop;
      end loop;
   end Assert_Region;

   type Region_List is array (Positive range <>) of Pixel_Region;

   Shapes : constant Region_List :=
     [(0, 0, Width, Height), (3, 5, 17, 29), (31, 0, 40, 1),
      (0, 29, 40, 30), (20, 15, 21, 16), (33, 2, 40, 30)];
   --  The whole picture given explicitly, a block across tile borders
   --  (of 32 and of 7), a row end, the last row, one pixel, a column band.

   procedure Test_Region_Is_The_Whole_Renders (T : in out Test_Case'Class)
   is
      pragma Unreferenced (T);
   begin
      for Kind in Scenes.Integrator_Kind range Scenes.Ray_Cast .. Scenes.Path
      loop
         if Kind in Scenes.Ray_Cast | Scenes.Path then
            declare
               W     : constant Scenes.World := Load (Kind);
               Whole : constant Images.Image :=
                 Render_Region (W, Whole_Image, 2, Default_Tile_Size);
               Lit   : Natural := 0;
            begin
               for Y in 0 .. Height - 1 loop
                  for X in 0 .. Width - 1 loop
                     if Whole.Get (X, Y) /= Black then
                        Lit := Lit + 1;
                     end if;
                  end loop;
               end loop;
               Assert (Lit > Width * Height * 9 / 10, Kind'Image
                       & ": nearly every pixel of the whole render is lit,"
                       & " got" & Lit'Image);
               for R of Shapes loop
                  Assert_Region
                    (Whole, Render_Region (W, R, 1, 7), R, Kind'Image
                     & ", 1 thread, tiles of 7");
               end loop;
               Assert_Region
                 (Whole, Render_Region (W, (3, 5, 17, 29), 2, 32),
                  (3, 5, 17, 29), Kind'Image & ", 2 threads, tiles of 32");
            end;
         end if;
      end loop;
      --  Progressive passes: a region of 2 passes of 4 is the whole
      --  render of 2 passes of 4.
      declare
         W     : constant Scenes.World := Load (Scenes.Path);
         Whole : constant Images.Image :=
           Render_Region (W, Whole_Image, 2, 16, Passes => 2);
      begin
         Assert_Region
           (Whole, Render_Region (W, (3, 5, 17, 29), 1, 5, Passes => 2),
            (3, 5, 17, 29), "path, 2 passes");
      end;
   end Test_Region_Is_The_Whole_Renders;

   procedure Test_Tiles_Cover_Once (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      for H in 1 .. 40 loop
         for N in 1 .. H loop
            declare
               Next : Natural := 0;
            begin
               for K in 0 .. N - 1 loop
                  declare
                     R : constant Pixel_Region :=
                       Tile_Region ((K, N), 7, H);
                     Rows : constant Natural := R.Y1 - R.Y0;
                  begin
                     Assert (R.X0 = 0 and then R.X1 = 7,
                             "a tile is a band of whole rows");
                     Assert (R.Y0 = Next, "tile" & K'Image & " of" & N'Image
                             & " (height" & H'Image & ") starts where the"
                             & " last ended");
                     Assert (Rows in H / N .. (H + N - 1) / N,
                             "tile rows differ by at most one:" & Rows'Image
                             & " of" & H'Image & " in" & N'Image);
                     Next := R.Y1;
                  end;
               end loop;
               Assert (Next = H, "the tiles end at the last row");
            end;
         end loop;
      end loop;
   end Test_Tiles_Cover_Once;

   procedure Test_Hash (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      --  FNV-1a 64 test vectors (Fowler, Noll, Vo).
      Assert (Hash ("") = FNV_Offset, "FNV-1a of nothing");
      Assert (Hex (Hash ("a")) = "af63dc4c8601ec8c", "FNV-1a of 'a': "
              & Hex (Hash ("a")));
      Assert (Hex (Hash ("foobar")) = "85944171f73967e8",
              "FNV-1a of 'foobar': " & Hex (Hash ("foobar")));
      Assert (Hash ("bar", Hash ("foo")) = Hash ("foobar"),
              "the hash continues");
   end Test_Hash;

   function Header_For
     (W : Scenes.World; R : Pixel_Region; Key : Hash_Value;
      Tile : Tile_Number := (0, 0)) return Part_Header is
   begin
      return
        (Version    => To_Unbounded_String (M_Dart.Version),
         Hash       => Key,
         Width      => Width,
         Height     => Height,
         Region     => R,
         Tile       => Tile,
         Samples    => W.Settings.Samples,
         Integrator => To_Unbounded_String (W.Settings.Integrator'Image),
         Sampler    => To_Unbounded_String (W.Settings.Sampler'Image),
         Seed       => Interfaces.Unsigned_64 (W.Settings.Seed),
         Frame      => 0,
         Display    => (Exposure => 0.5, Mapper => Reinhard),
         Scene      => To_Unbounded_String ("parts.mdart"));
   end Header_For;

   function Part_Path (Name : String) return String is
     (Scratch ("parts-" & Name & ".mdpart"));

   function Paths (Names : Path_List) return Path_List is
     (Names);

   function "+" (S : String) return Unbounded_String
     renames To_Unbounded_String;

   procedure Test_Merge_Is_The_Whole_Render (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      for Kind in Scenes.Integrator_Kind range Scenes.Ray_Cast .. Scenes.Path
      loop
         if Kind in Scenes.Ray_Cast | Scenes.Path then
            declare
               W     : constant Scenes.World := Load (Kind);
               Whole : constant Images.Image :=
                 Render_Region (W, Whole_Image, 2, Default_Tile_Size);
               Merged : Images.Image;
               Header : Part_Header;
               Blocks : constant Region_List :=
                 [(0, 0, 25, 10), (25, 0, 40, 10), (0, 10, 13, 30),
                  (13, 10, 40, 30)];
            begin
               --  Tiles 0 .. 3 of 4, written in another order.
               for K in reverse 0 .. 3 loop
                  declare
                     R : constant Pixel_Region :=
                       Tile_Region ((K, 4), Width, Height);
                  begin
                     Write (Part_Path ("tile" & K'Image),
                            Header_For (W, R, 42, (K, 4)),
                            Render_Region (W, R, 2, 16));
                  end;
               end loop;
               Merge (Paths ([+Part_Path ("tile 2"), +Part_Path ("tile 0"),
                              +Part_Path ("tile 3"), +Part_Path ("tile 1")]),
                      Merged, Header);
               Assert (Images.PFM.Encode (Merged) = Images.PFM.Encode (Whole),
                       Kind'Image & ": 4 tiles merged = the whole render,"
                       & " PFM bytes");
               Assert (Header.Display = (0.5, Reinhard),
                       "the display transform comes back exactly");
               Assert (Header.Tile = (2, 4)
                         and then Header.Region
                                  = Tile_Region ((2, 4), Width, Height),
                       "the first part's header comes back");
               --  Irregular blocks.
               for I in Blocks'Range loop
                  Write (Part_Path ("block" & I'Image),
                         Header_For (W, Blocks (I), 42),
                         Render_Region (W, Blocks (I), 1, 9));
               end loop;
               Merge (Paths ([+Part_Path ("block 1"), +Part_Path ("block 2"),
                              +Part_Path ("block 3"), +Part_Path ("block 4")]),
                      Merged, Header);
               Assert (Images.PFM.Encode (Merged) = Images.PFM.Encode (Whole),
                       Kind'Image & ": 4 irregular blocks merged = the whole"
                       & " render, PFM bytes");
            end;
         end if;
      end loop;
   end Test_Merge_Is_The_Whole_Render;

   procedure Expect_Refusal (Parts : Path_List; Words : String) is
      Merged : Images.Image;
      Header : Part_Header;
   begin
      Merge (Parts, Merged, Header);
      Assert (False, "merge should refuse (" & Words & ")");
   exception
      when E : Part_Error =>
         declare
            Message : constant String := Ada.Exceptions.Exception_Message (E);
            Start   : Positive := Words'First;
         begin
            for I in Words'First .. Words'Last + 1 loop
               if I > Words'Last or else Words (I) = '|' then
                  Assert (Ada.Strings.Fixed.Index
                            (Message, Words (Start .. I - 1)) > 0,
                          "the message should say '" & Words (Start .. I - 1)
                          & "': " & Message);
                  Start := I + 1;
               end if;
            end loop;
         end;
   end Expect_Refusal;
   --  Merge must raise Part_Error with every '|'-separated part of Words.

   procedure Test_Merge_Refuses (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W : constant Scenes.World := Load (Scenes.Ray_Cast);
      Blank : constant Images.Image := Images.Create (Width, Height);
   begin
      for K in 0 .. 3 loop
         Write (Part_Path ("r" & K'Image),
                Header_For (W, Tile_Region ((K, 4), Width, Height), 7,
                            (K, 4)),
                Blank);
      end loop;
      --  The same tile 1 from another scene (another hash).
      Write (Part_Path ("other"),
             Header_For (W, Tile_Region ((1, 4), Width, Height), 8, (1, 4)),
             Blank);
      --  A block across tiles 1 and 2.
      Write (Part_Path ("across"), Header_For (W, (5, 10, 20, 18), 7), Blank);
      --  Another sample count.
      declare
         H : Part_Header :=
           Header_For (W, Tile_Region ((1, 4), Width, Height), 7, (1, 4));
      begin
         H.Samples := 9;
         Write (Part_Path ("spp"), H, Blank);
      end;

      Expect_Refusal
        ([+Part_Path ("r 0"), +Part_Path ("other"), +Part_Path ("r 2"),
          +Part_Path ("r 3")],
         "parts-other.mdpart|another scene|hash");
      Expect_Refusal
        ([+Part_Path ("r 0"), +Part_Path ("r 1"), +Part_Path ("r 3")],
         "do not cover|0,15,40,22|missing tile 2/4");
      Expect_Refusal
        ([+Part_Path ("r 0"), +Part_Path ("r 1"), +Part_Path ("r 2"),
          +Part_Path ("r 3"), +Part_Path ("across")],
         "parts-across.mdpart|overlaps|parts-r 1.mdpart|5,10,20,15");
      Expect_Refusal
        ([+Part_Path ("r 0"), +Part_Path ("spp"), +Part_Path ("r 2"),
          +Part_Path ("r 3")],
         "samples per pixel 9 instead of 4");
      Expect_Refusal
        ([+Part_Path ("r 0"), +Part_Path ("r 1"), +Part_Path ("r 2"),
          +Part_Path ("r 3"), +Part_Path ("r 3")],
         "overlaps");
      --  Broken files.
      declare
         Good : constant Images.Byte_Array :=
           Images.Read_File (Part_Path ("r 0"));
         Text : constant String := "P6 this is no part";
         Other : Images.Byte_Array (1 .. Text'Length);
      begin
         for I in Text'Range loop
            Other (Ada.Streams.Stream_Element_Offset (I)) :=
              Character'Pos (Text (I));
         end loop;
         Images.Write_File_Atomically
           (Part_Path ("short"), Good (Good'First .. Good'Last - 5));
         Images.Write_File_Atomically (Part_Path ("alien"), Other);
         Expect_Refusal ([1 => +Part_Path ("short")],
                         "parts-short.mdpart: error|bytes of pixels");
         Expect_Refusal ([1 => +Part_Path ("alien")],
                         "parts-alien.mdpart: error|MDPART");
         Expect_Refusal ([1 => +Part_Path ("absent")],
                         "parts-absent.mdpart: error|cannot be read");
      end;
   end Test_Merge_Refuses;

   ----------------
   -- Cost tiles --
   ----------------

   type Cost_Case is new Test_Case with null record;
   type Cost_Access is access all Cost_Case;
   overriding procedure Register_Tests (T : in out Cost_Case);
   overriding function Name (T : Cost_Case) return AUnit.Message_String is
     (AUnit.Format ("Cost tiles"));

   procedure Test_Balanced_Cover (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
   begin
      for Step in 1 .. 4 loop
         for H in 1 .. 40 loop
            declare
               Costs : Cost_Profile ((H - 1) / Step + 1);
               Total, Most : Long_Long_Integer := 0;
            begin
               Costs.Step := Step;
               Costs.Height := H;
               for B in Costs.Band'Range loop
                  --  Uneven, with zeros (a row costs at least 1).
                  Costs.Band (B) := Long_Long_Integer ((B * 37 + H) mod 11);
               end loop;
               for Row in 0 .. H - 1 loop
                  Total := Total + Row_Cost (Costs, Row);
                  Most := Long_Long_Integer'Max (Most, Row_Cost (Costs, Row));
               end loop;
               for N in 1 .. H loop
                  declare
                     Next : Natural := 0;
                     NN   : constant Long_Long_Integer := Long_Long_Integer (N);
                  begin
                     for K in 0 .. N - 1 loop
                        declare
                           R : constant Pixel_Region :=
                             Balanced_Tile_Region ((K, N), 5, Costs);
                           Cost : Long_Long_Integer := 0;
                        begin
                           Assert (R.X0 = 0 and then R.X1 = 5
                                   and then R.Y0 = Next
                                   and then R.Y1 > R.Y0,
                                   "tile" & K'Image & " of" & N'Image
                                   & " (height" & H'Image & ", step"
                                   & Step'Image & ") is the band of rows"
                                   & " after the last, not empty:"
                                   & Image (R));
                           for Row in R.Y0 .. R.Y1 - 1 loop
                              Cost := Cost + Row_Cost (Costs, Row);
                           end loop;
                           --  Each boundary is the row boundary nearest its
                           --  goal (k/N of the total), so within half the
                           --  dearest row of it when no row costs more than
                           --  a tile should: a band is within one row.
                           if Most * NN <= Total then
                              Assert (abs (Cost * NN - Total) <= Most * NN,
                                      "tile" & K'Image & " of" & N'Image
                                      & " (height" & H'Image & ") costs"
                                      & Cost'Image & ", more than one row"
                                      & " (" & Most'Image & ") from the"
                                      & " share" & Long_Long_Integer'Image
                                        (Total / NN));
                           end if;
                           Next := R.Y1;
                        end;
                     end loop;
                     Assert (Next = H, "the tiles end at the last row");
                  end;
               end loop;
            end;
         end loop;
      end loop;
   end Test_Balanced_Cover;

   Top_Side : constant := 64;

   Top_Scene : constant String :=
     "settings { resolution 64 64  samples 1  background (0.1, 0.2, 0.3) }"
     & ASCII.LF
     & "camera orthographic { position (0, 0, 8)  look_at (0, 0, 0)"
     & "  width 8 }" & ASCII.LF
     & "rectangle { corner (-10, 2.1, 0)  edge1 (20, 0, 0)"
     & "  edge2 (0, 8, 0)  material matte { color 0.7 } }" & ASCII.LF
     & "light point { position (0, 0, 5)  intensity 10 }" & ASCII.LF
     & "light point { position (3, 3, 5)  intensity 10 }" & ASCII.LF;
   --  A square view of y in [-4, 4]; the rectangle fills the rows whose
   --  centres are above y = 2.1, rows 0 .. 14 (row r's centre is at
   --  y = 4 - 8 (r + 0.5) / 64), so the probes of rows 4 and 12 hit it and
   --  those of rows 20, 28, ... see the background.

   procedure Test_Top_Quarter (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W     : Scenes.World;
      Hit   : constant Long_Long_Integer :=
        Top_Side * (Pixel_Cost + 3 * Ray_Cost);
      Miss  : constant Long_Long_Integer := Top_Side * (Pixel_Cost + Ray_Cost);
      --  A row of probes on the rectangle: each traces its camera ray and
      --  one shadow ray per light; on the background, the camera ray only
      --  (no mesh: no traversal work).
      Expected : constant array (0 .. 4) of Natural := [0, 8, 18, 41, 64];
      --  The rows cost 19·64 (0 .. 15) and 7·64 (16 .. 63): 640·64 in all,
      --  160·64 per tile.  Boundary 1: 8 rows (152) is nearer 160 than 9
      --  (171); boundary 2: 16 rows and 2 (318 against 320) rather than 3
      --  (325); boundary 3: 16 and 25 (479 against 480).
   begin
      Scene_Files.Load_String (Top_Scene, "top.mdart", W);
      declare
         Costs : constant Cost_Profile :=
           Estimate_Costs (W, Top_Side, Top_Side);
         Whole : constant Images.Image :=
           Render_Region (W, Whole_Image, 2, Default_Tile_Size,
                          Side => Top_Side);
      begin
         Assert (Costs.Step = 8 and then Costs.Bands = 8,
                 "64 rows are probed in 8 bands of 8:" & Costs.Step'Image
                 & Costs.Bands'Image);
         for Row in 0 .. Top_Side - 1 loop
            Assert (Row_Cost (Costs, Row) = (if Row < 16 then Hit else Miss),
                    "row" & Row'Image & " costs"
                    & Row_Cost (Costs, Row)'Image & ", expected"
                    & Long_Long_Integer'Image
                      (if Row < 16 then Hit else Miss));
         end loop;
         for K in 0 .. 3 loop
            declare
               R     : constant Pixel_Region :=
                 Balanced_Tile_Region ((K, 4), Top_Side, Costs);
               Equal : constant Pixel_Region :=
                 Tile_Region ((K, 4), Top_Side, Top_Side);
               Part  : constant Images.Image :=
                 Render_Region (W, R, 1, 7, Side => Top_Side);
            begin
               Assert (R = (0, Expected (K), Top_Side, Expected (K + 1)),
                       "cost-balanced tile" & K'Image & "/4 is"
                       & Image (R) & ", expected rows" & Expected (K)'Image
                       & " .." & Expected (K + 1)'Image);
               Assert (K = 3 or else R /= Equal,
                       "tile" & K'Image & "/4 is not the equal-row band");
               for Y in 0 .. Top_Side - 1 loop
                  for X in 0 .. Top_Side - 1 loop
                     if Y in R.Y0 .. R.Y1 - 1
                       and then Part.Get (X, Y) /= Whole.Get (X, Y)
                     then
                        Assert (False, "pixel" & X'Image & Y'Image
                                & " of tile" & K'Image
                                & " is not the whole render's");
                     end if;
                  end loop;
               end loop;
            end;
         end loop;
      end;
   end Test_Top_Quarter;

   overriding procedure Register_Tests (T : in out Cost_Case) is
   begin
      Register_Routine (T, Test_Balanced_Cover'Access,
                        "balanced bands cover the rows once, each within"
                        & " one row's cost of its share");
      Register_Routine (T, Test_Top_Quarter'Access,
                        "geometry in the top quarter: analytic costs and"
                        & " bands, tiles = the whole render");
   end Register_Tests;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Region_Is_The_Whole_Renders'Access,
                        "a region's pixels are the whole render's");
      Register_Routine (T, Test_Tiles_Cover_Once'Access,
                        "tiles are bands covering the picture once");
      Register_Routine (T, Test_Hash'Access, "FNV-1a test vectors");
      Register_Routine (T, Test_Merge_Is_The_Whole_Render'Access,
                        "merged parts = the whole render, PFM bytes");
      Register_Routine (T, Test_Merge_Refuses'Access,
                        "merge refuses another scene, holes, overlaps,"
                        & " broken files");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Case_Access'(new Case_Type));
      Result.Add_Test (Cost_Access'(new Cost_Case));
      return Result;
   end Suite;

end M_Dart.Rendering.Parts.Tests;
