with Ada.Calendar;
with Ada.Environment_Variables;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded;
with Ada.Text_IO;
with Interfaces.C;

package body M_Dart.Graphics.Terminal_Views is

   use Ada.Strings.Unbounded;
   use type Ada.Calendar.Time;
   use type Interfaces.C.int;
   use type Interfaces.C.unsigned_short;

   ESC : constant Character := ASCII.ESC;
   Upper_Half : constant String :=
     Character'Val (16#E2#) & Character'Val (16#96#) & Character'Val (16#80#);
   --  U+2580 in UTF-8.
   Restore : constant String := ESC & "[0m" & ESC & "[?25h";

   type Winsize is record
      Rows, Columns, X_Pixels, Y_Pixels : Interfaces.C.unsigned_short;
   end record with Convention => C;

   function Ioctl
     (Fd : Interfaces.C.int; Request : Interfaces.C.unsigned_long;
      Size : access Winsize) return Interfaces.C.int
     with Import, Convention => C, External_Name => "ioctl";

   TIOCGWINSZ : constant := 16#5413#;

   function Number (Name : String; Default : Positive) return Positive is
   begin
      if Ada.Environment_Variables.Exists (Name) then
         return Positive'Value (Ada.Environment_Variables.Value (Name));
      end if;
      return Default;
   exception
      when Constraint_Error =>
         return Default;
   end Number;

   function Size return Terminal_Size is
      W : aliased Winsize := (others => 0);
   begin
      if Ioctl (1, TIOCGWINSZ, W'Access) = 0
        and then W.Rows > 0 and then W.Columns > 0
      then
         return (Positive (W.Columns), Positive (W.Rows));
      end if;
      return (Number ("COLUMNS", 80), Number ("LINES", 24));
   end Size;

   function Image (N : Natural) return String is
     (Ada.Strings.Fixed.Trim (N'Image, Ada.Strings.Left));

   function Draw
     (Picture   : Images.Byte_Raster;
      Room      : Terminal_Size;
      Status    : String) return String
   is
      W      : constant Positive := Picture.Width;
      H      : constant Positive := Picture.Height;
      Lines  : constant Positive := Positive'Max (1, Room.Lines - 2);
      --  One line for the status, one left free.
      Scale  : constant Long_Float :=
        Long_Float'Min (Long_Float (Room.Columns) / Long_Float (W),
                        Long_Float (2 * Lines) / Long_Float (H));
      Cells  : constant Positive :=
        Positive'Max (1, Natural (Long_Float'Floor (Long_Float (W) * Scale)));
      Rows   : constant Positive :=
        Positive'Max
          (1, Natural (Long_Float'Floor (Long_Float (H) * Scale)) / 2);
      --  Character rows: two pixel rows each.
      Result : Unbounded_String := To_Unbounded_String (ESC & "[H");
      type Color is array (1 .. 3) of Natural;
      Last_Fore, Last_Back : Color := [others => 256];

      function Pixel (Column, Pixel_Row : Natural) return Color is
         X : constant Natural :=
           Natural'Min (W - 1, (2 * Column + 1) * W / (2 * Cells));
         Y : constant Natural :=
           Natural'Min (H - 1, (2 * Pixel_Row + 1) * H / (4 * Rows));
      begin
         return [Natural (Picture.Sample (X, Y, 1)),
                 Natural (Picture.Sample (X, Y, 2)),
                 Natural (Picture.Sample (X, Y, 3))];
      end Pixel;

      function Code (Ground : String; C : Color) return String is
        (ESC & "[" & Ground & ";2;" & Image (C (1)) & ";" & Image (C (2))
         & ";" & Image (C (3)) & "m");
   begin
      for Row in 0 .. Rows - 1 loop
         for Column in 0 .. Cells - 1 loop
            declare
               Top    : constant Color := Pixel (Column, 2 * Row);
               Bottom : constant Color := Pixel (Column, 2 * Row + 1);
            begin
               if Top /= Last_Fore then
                  Append (Result, Code ("38", Top));
                  Last_Fore := Top;
               end if;
               if Bottom /= Last_Back then
                  Append (Result, Code ("48", Bottom));
                  Last_Back := Bottom;
               end if;
               Append (Result, Upper_Half);
            end;
         end loop;
         --  Reset before the line ends, so that no background color
         --  spills over the rest of the line.
         Append (Result, ESC & "[0m" & ESC & "[K" & ASCII.CR & ASCII.LF);
         Last_Fore := [others => 256];
         Last_Back := [others => 256];
      end loop;
      Append (Result, ESC & "[0m" & ESC & "[K" & Status);
      return To_String (Result);
   end Draw;

   Running : Boolean := False;
   --  Main task only.

   task Painter is
      entry Start
        (Frame     : Live_Canvases.Frame_Access;
         Transform : Display_Transform;
         Every     : Duration);
      entry Stop;
   end Painter;

   function Status_Line (S : Live_Canvases.Snapshot) return String is
     ("mdart: "
      & (if S.Finished then "done"
         elsif S.Total > 0
         then Image (Natural (Long_Long_Integer (S.Done) * 100
                              / Long_Long_Integer (S.Total))) & "%"
         else "starting")
      & (if S.Finished then "" else "  (Ctrl-C stops and saves)"));

   procedure Paint
     (Frame : Live_Canvases.Frame_Access; Transform : Display_Transform;
      Last : in out Natural)
   is
      S : constant Live_Canvases.Snapshot := Frame.Take;
   begin
      if S.Version /= Last and then S.Picture.Width > 0 then
         Ada.Text_IO.Put
           (Draw (Images.To_Raster (S.Picture, Transform), Size,
                  Status_Line (S)));
         Ada.Text_IO.Flush;
         Last := S.Version;
      end if;
   end Paint;

   task body Painter is
      Target  : Live_Canvases.Frame_Access;
      Display : Display_Transform;
      Period  : Duration := 0.25;
      Next    : Ada.Calendar.Time;
      Last    : Natural := Natural'Last;
   begin
      loop
         select
            accept Start
              (Frame     : Live_Canvases.Frame_Access;
               Transform : Display_Transform;
               Every     : Duration)
            do
               Target := Frame;
               Display := Transform;
               Period := Every;
            end Start;
         or
            terminate;
         end select;
         Ada.Text_IO.Put (ESC & "[?25l" & ESC & "[2J");
         Last := Natural'Last;
         Next := Ada.Calendar.Clock;
         loop
            select
               accept Stop do
                  Paint (Target, Display, Last);
                  Ada.Text_IO.Put (Restore & ASCII.LF);
                  Ada.Text_IO.Flush;
               end Stop;
               exit;
            or
               delay until Next;
               Paint (Target, Display, Last);
               Next := Next + Period;
               if Next < Ada.Calendar.Clock then
                  Next := Ada.Calendar.Clock + Period;
               end if;
            end select;
         end loop;
      end loop;
   end Painter;

   procedure Start
     (Frame     : Live_Canvases.Frame_Access;
      Transform : Display_Transform;
      Every     : Duration := 0.25) is
   begin
      if Running then
         Stop;
      end if;
      Painter.Start (Frame, Transform, Every);
      Running := True;
   end Start;

   procedure Stop is
   begin
      if Running then
         Painter.Stop;
         Running := False;
      end if;
   end Stop;

   procedure Restore_Now is
      function Write
        (Fd : Interfaces.C.int; Buffer : String; Count : Interfaces.C.size_t)
         return Interfaces.C.long
        with Import, Convention => C, External_Name => "write";
      Text : constant String := Restore & ASCII.LF;
      Unused : Interfaces.C.long;
   begin
      Unused := Write (1, Text, Text'Length);
   end Restore_Now;

   function Is_Running return Boolean is (Running);

end M_Dart.Graphics.Terminal_Views;
