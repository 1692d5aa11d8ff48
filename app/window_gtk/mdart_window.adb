with Ada.Calendar;
with Ada.Environment_Variables;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded;
with Ada.Text_IO;
with Interfaces;
with Cairo;
with Cairo.Image_Surface;
with Cairo.Pattern;
with Cairo.Surface;
with Glib;
with Glib.Main;
with Gtk.Drawing_Area;
with Gtk.Main;
with Gtk.Widget;
with Gtk.Window;
with M_Dart.Images;
with M_Dart.Rendering.Control;

--  The GtkAda window.  Everything GTK does happens in the task Gui: it
--  initializes GTK (Init_Check, so that a missing display is a message,
--  not an exit), builds the window, and runs the main loop, where a
--  timeout every 100 ms takes a snapshot of the frame buffer when it has
--  changed, copies it into a Cairo image surface and asks for a redraw.
--  The main task talks to it only through the protected Link.

package body Mdart_Window is

   use type Ada.Calendar.Time;
   use type Glib.Gint;
   use type Cairo.Cairo_Surface;
   use type Interfaces.Unsigned_32;

   protected Link is
      procedure Set_Opened (OK : Boolean);
      entry Wait_Opened (OK : out Boolean);
      procedure Close_At (Deadline : Ada.Calendar.Time);
      function Close_Due return Boolean;
      function Closing return Boolean;
   private
      Known    : Boolean := False;
      Result   : Boolean := False;
      Asked    : Boolean := False;
      Deadline : Ada.Calendar.Time := Ada.Calendar.Clock;
   end Link;

   protected body Link is
      procedure Set_Opened (OK : Boolean) is
      begin
         Known := True;
         Result := OK;
      end Set_Opened;

      entry Wait_Opened (OK : out Boolean) when Known is
      begin
         OK := Result;
      end Wait_Opened;

      procedure Close_At (Deadline : Ada.Calendar.Time) is
      begin
         Asked := True;
         Link.Deadline := Deadline;
      end Close_At;

      function Close_Due return Boolean is
        (Asked and then Ada.Calendar.Clock >= Deadline);

      function Closing return Boolean is (Asked);
   end Link;

   --  The state of the Gui task (used by it alone, from its callbacks).
   Frame   : M_Dart.Graphics.Live_Canvases.Frame_Access;
   Display : M_Dart.Colors.Display_Transform;
   Name    : Ada.Strings.Unbounded.Unbounded_String;
   Window  : Gtk.Window.Gtk_Window;
   Area    : Gtk.Drawing_Area.Gtk_Drawing_Area;
   Surface : Cairo.Cairo_Surface := Cairo.Null_Surface;
   Shown   : Natural := Natural'Last;
   --  The frame version on the surface.
   Ended   : Boolean := False;
   --  The window is gone.

   function Title (S : M_Dart.Graphics.Live_Canvases.Snapshot)
     return String
   is
      Percent : constant String :=
        (if S.Finished then "done"
         elsif S.Total > 0
         then Ada.Strings.Fixed.Trim
                (Long_Long_Integer'Image
                   (Long_Long_Integer (S.Done) * 100
                    / Long_Long_Integer (S.Total)), Ada.Strings.Left) & "%"
         else "starting");
   begin
      return "mdart: " & Ada.Strings.Unbounded.To_String (Name) & " ("
        & Percent & ")";
   end Title;

   procedure Update is
      S : constant M_Dart.Graphics.Live_Canvases.Snapshot := Frame.Take;
   begin
      if S.Version = Shown or else S.Picture.Width = 0 then
         return;
      end if;
      declare
         R      : constant M_Dart.Images.Byte_Raster :=
           M_Dart.Images.To_Raster (S.Picture, Display);
         W      : constant Natural := R.Width;
         H      : constant Natural := R.Height;
      begin
         if Surface = Cairo.Null_Surface then
            Surface := Cairo.Image_Surface.Create
              (Cairo.Image_Surface.Cairo_Format_RGB24,
               Glib.Gint (W), Glib.Gint (H));
         end if;
         Cairo.Surface.Flush (Surface);
         declare
            Stride : constant Natural :=
              Natural (Cairo.Image_Surface.Get_Stride (Surface)) / 4;
            type Words is array (0 .. Stride * H - 1) of Interfaces.Unsigned_32;
            Data   : Words
              with Import,
                   Address => Cairo.Image_Surface.Get_Data_Generic (Surface);
         begin
            for Y in 0 .. H - 1 loop
               for X in 0 .. W - 1 loop
                  Data (Y * Stride + X) :=
                    Interfaces.Shift_Left
                      (Interfaces.Unsigned_32 (R.Sample (X, Y, 1)), 16)
                    or Interfaces.Shift_Left
                      (Interfaces.Unsigned_32 (R.Sample (X, Y, 2)), 8)
                    or Interfaces.Unsigned_32 (R.Sample (X, Y, 3));
               end loop;
            end loop;
         end;
         Cairo.Surface.Mark_Dirty (Surface);
      end;
      Shown := S.Version;
      Window.Set_Title (Title (S));
      Area.Queue_Draw;
   end Update;

   function Draw
     (Self : access Gtk.Widget.Gtk_Widget_Record'Class;
      Cr   : Cairo.Cairo_Context) return Boolean
   is
      use type Glib.Gdouble;
   begin
      Cairo.Set_Source_Rgb (Cr, 0.0, 0.0, 0.0);
      Cairo.Paint (Cr);
      if Surface = Cairo.Null_Surface then
         return True;
      end if;
      declare
         AW : constant Glib.Gdouble :=
           Glib.Gdouble (Self.Get_Allocated_Width);
         AH : constant Glib.Gdouble :=
           Glib.Gdouble (Self.Get_Allocated_Height);
         W  : constant Glib.Gdouble :=
           Glib.Gdouble (Cairo.Image_Surface.Get_Width (Surface));
         H  : constant Glib.Gdouble :=
           Glib.Gdouble (Cairo.Image_Surface.Get_Height (Surface));
         S  : constant Glib.Gdouble := Glib.Gdouble'Min (AW / W, AH / H);
      begin
         --  Scaled to fit, kept in proportion, centred.
         Cairo.Translate (Cr, (AW - W * S) / 2.0, (AH - H * S) / 2.0);
         Cairo.Scale (Cr, S, S);
         Cairo.Set_Source_Surface (Cr, Surface, 0.0, 0.0);
         if S >= 1.0 then
            Cairo.Pattern.Set_Filter
              (Cairo.Get_Source (Cr), Cairo.Pattern.Cairo_Filter_Nearest);
         end if;
         Cairo.Paint (Cr);
      end;
      return True;
   end Draw;

   procedure Destroyed (Self : access Gtk.Widget.Gtk_Widget_Record'Class) is
      pragma Unreferenced (Self);
   begin
      if not Link.Closing then
         --  The user closed the window during the render: stop it, as
         --  Ctrl-C does.
         M_Dart.Rendering.Control.Request_Stop;
      end if;
      Ended := True;
      Gtk.Main.Main_Quit;
   end Destroyed;

   function Tick return Boolean is
   begin
      if Ended then
         return False;
      end if;
      Update;
      if Link.Close_Due then
         Window.Destroy;
         return False;
      end if;
      return True;
   end Tick;

   task Gui is
      entry Start
        (Target    : M_Dart.Graphics.Live_Canvases.Frame_Access;
         Transform : M_Dart.Colors.Display_Transform;
         Caption   : String);
   end Gui;

   procedure Show;
   --  Make the window and run GTK's main loop until it is closed.

   task body Gui is
   begin
      select
         accept Start
           (Target    : M_Dart.Graphics.Live_Canvases.Frame_Access;
            Transform : M_Dart.Colors.Display_Transform;
            Caption   : String)
         do
            Frame := Target;
            Display := Transform;
            Name := Ada.Strings.Unbounded.To_Unbounded_String (Caption);
         end Start;
      or
         terminate;
      end select;
      if not Ada.Environment_Variables.Exists ("NO_AT_BRIDGE") then
         --  No accessibility bus: its warnings would go to the terminal.
         Ada.Environment_Variables.Set ("NO_AT_BRIDGE", "1");
      end if;
      if (not Ada.Environment_Variables.Exists ("DISPLAY")
          and then not Ada.Environment_Variables.Exists ("WAYLAND_DISPLAY"))
        or else not Gtk.Main.Init_Check
      then
         Link.Set_Opened (False);
      else
         Show;
      end if;
   exception
      when others =>
         Link.Set_Opened (False);
         Ended := True;
   end Gui;

   procedure Show is
      Unused : Glib.Main.G_Source_Id;
   begin
      declare
         S     : constant M_Dart.Graphics.Live_Canvases.Snapshot :=
           Frame.Take;
         W     : constant Positive := Positive'Max (1, S.Picture.Width);
         H     : constant Positive := Positive'Max (1, S.Picture.Height);
         Side  : constant Positive := Positive'Max (W, H);
         Zoom  : constant Positive := Positive'Max (1, 512 / Side);
         --  Small pictures are shown a whole number of times larger.
         Fit   : constant Float :=
           Float'Min (1.0, 1024.0 / Float (Side));
         --  Large ones smaller.
      begin
         Gtk.Window.Gtk_New (Window);
         Window.Set_Title (Title (S));
         if Zoom > 1 then
            Window.Set_Default_Size
              (Glib.Gint (W * Zoom), Glib.Gint (H * Zoom));
         else
            Window.Set_Default_Size
              (Glib.Gint (Float (W) * Fit), Glib.Gint (Float (H) * Fit));
         end if;
         Gtk.Drawing_Area.Gtk_New (Area);
         Window.Add (Area);
         Area.On_Draw (Draw'Access);
         Window.On_Destroy (Destroyed'Access);
         Window.Show_All;
      end;
      Unused := Glib.Main.Timeout_Add (100, Tick'Access);
      Link.Set_Opened (True);
      Gtk.Main.Main;
      if Surface /= Cairo.Null_Surface then
         Cairo.Surface.Destroy (Surface);
         Surface := Cairo.Null_Surface;
      end if;
   end Show;

   Started : Boolean := False;
   Is_Open : Boolean := False;

   function Available return Boolean is (True);

   procedure Open
     (Frame     : M_Dart.Graphics.Live_Canvases.Frame_Access;
      Transform : M_Dart.Colors.Display_Transform;
      Title     : String;
      Opened    : out Boolean) is
   begin
      Opened := False;
      if Started then
         return;
      end if;
      Started := True;
      Gui.Start (Frame, Transform, Title);
      Link.Wait_Opened (Opened);
      Is_Open := Opened;
      if not Opened then
         Ada.Text_IO.Put_Line
           (Ada.Text_IO.Standard_Error,
            "mdart: --preview: cannot open a window (no usable display"
            & (if Ada.Environment_Variables.Exists ("DISPLAY")
               then " at DISPLAY=" & Ada.Environment_Variables.Value ("DISPLAY")
               else ": DISPLAY is not set")
            & "); rendering without it");
      end if;
   end Open;

   procedure Close (Hold : Duration) is
   begin
      if not Is_Open then
         return;
      end if;
      Link.Close_At (Ada.Calendar.Clock + Hold);
      while not Gui'Terminated loop
         if M_Dart.Rendering.Control.Stop_Requested then
            --  Ctrl-C or SIGTERM while the finished picture is shown.
            Link.Close_At (Ada.Calendar.Clock);
         end if;
         delay 0.02;
      end loop;
      Is_Open := False;
   end Close;

end Mdart_Window;
