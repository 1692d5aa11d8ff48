with Ada.Command_Line;
with Ada.Interrupts;
with Ada.Interrupts.Names;
with Ada.Strings.Fixed;
with Ada.Strings.Unbounded; use Ada.Strings.Unbounded;
with Interfaces.C;
with GNAT.SHA256;
with M_Dart;
with M_Dart.Graphics.Checkpoints;
with M_Dart.Graphics.Terminal_Views;
with Mdart_Window;

package body Mdart_Live is

   function To_Preview (Text : String) return Preview_Kind is
   begin
      if Text = "window" then
         return Window_Preview;
      elsif Text = "terminal" then
         return Terminal_Preview;
      end if;
      raise Constraint_Error;
   end To_Preview;

   procedure Write_Error (Text : String) is
      function Write
        (Fd : Interfaces.C.int; Buffer : String; Count : Interfaces.C.size_t)
         return Interfaces.C.long
        with Import, Convention => C, External_Name => "write";
      Unused : Interfaces.C.long;
   begin
      Unused := Write (2, Text, Text'Length);
   end Write_Error;
   --  Straight to file descriptor 2, without Text_IO (which an interrupt
   --  handler may not call: it could block).

   procedure Exit_Now (Status : Interfaces.C.int)
     with Import, Convention => C, External_Name => "_exit", No_Return;

   protected Catcher is
      procedure Handle with Interrupt_Handler;
   private
      Count : Natural := 0;
   end Catcher;

   protected body Catcher is
      procedure Handle is
      begin
         Count := Count + 1;
         if Count = 1 then
            M_Dart.Rendering.Control.Request_Stop;
            Write_Error
              (ASCII.CR & ASCII.LF & "mdart: interrupted: stopping at the"
               & " next sample (interrupt again to quit at once,"
               & " writing nothing)" & ASCII.CR & ASCII.LF);
         else
            if M_Dart.Graphics.Terminal_Views.Is_Running then
               M_Dart.Graphics.Terminal_Views.Restore_Now;
            end if;
            Write_Error ("mdart: interrupted again: quitting" & ASCII.LF);
            Exit_Now (130);
         end if;
      end Handle;
   end Catcher;

   Installed : Boolean := False;

   procedure Install_Handlers is
   begin
      if Installed then
         return;
      end if;
      Ada.Interrupts.Attach_Handler
        (Catcher.Handle'Access, Ada.Interrupts.Names.SIGINT);
      Ada.Interrupts.Attach_Handler
        (Catcher.Handle'Access, Ada.Interrupts.Names.SIGTERM);
      Installed := True;
   end Install_Handlers;

   function Key
     (Inputs : String; Arguments : String)
      return M_Dart.Rendering.Control.State_Key
   is
      Context : GNAT.SHA256.Context := GNAT.SHA256.Initial_Context;
   begin
      GNAT.SHA256.Update (Context, "M-DART " & M_Dart.Version & ASCII.LF);
      GNAT.SHA256.Update (Context, "inputs " & Inputs);
      GNAT.SHA256.Update (Context, ASCII.LF & Arguments);
      return GNAT.SHA256.Digest (Context);
   end Key;

   function Is_Volatile (Word : String) return Boolean is
     (Word = "--preview" or else Word = "--preview-hold"
      or else Word = "--checkpoint" or else Word = "--resume"
      or else Word = "--quiet" or else Word = "-q"
      or else Word = "--threads" or else Word = "--stats");

   function Settings_Words (Scene_Path : String) return String is
      use Ada.Command_Line;
      Result : Unbounded_String;
      Skip   : Boolean := False;
   begin
      for I in 2 .. Argument_Count loop
         declare
            Word  : constant String := Argument (I);
            Equal : constant Natural := Ada.Strings.Fixed.Index (Word, "=");
            Name  : constant String :=
              (if Equal > 0 then Word (Word'First .. Equal - 1) else Word);
         begin
            if Skip then
               Skip := False;
               --  A volatile option's value; --preview's is optional.
               if Argument (I - 1) = "--preview"
                 and then Word /= "window" and then Word /= "terminal"
               then
                  Append (Result, Word & ASCII.LF);
               end if;
            elsif Is_Volatile (Name) then
               Skip := Equal = 0 and then Name /= "--resume"
                 and then Name /= "--quiet" and then Name /= "-q";
            elsif Word /= Scene_Path then
               Append (Result, Word & ASCII.LF);
            end if;
         end;
      end loop;
      return To_String (Result);
   end Settings_Words;

   Terminal_On : Boolean := False;
   Window_On   : Boolean := False;

   procedure Start_Viewers
     (Canvas     : M_Dart.Graphics.Live_Canvases.Live_Canvas;
      Preview    : Preview_Kind;
      Title      : String;
      Checkpoint : Duration;
      Output     : String) is
   begin
      case Preview is
         when No_Preview =>
            null;
         when Window_Preview =>
            Mdart_Window.Open
              (Canvas.Frame, Canvas.Transform, Title, Window_On);
         when Terminal_Preview =>
            M_Dart.Graphics.Terminal_Views.Start
              (Canvas.Frame, Canvas.Transform);
            Terminal_On := True;
      end case;
      if Checkpoint > 0.0 then
         M_Dart.Graphics.Checkpoints.Start
           (Canvas.Frame, Output, Canvas.Transform, Checkpoint);
      end if;
   end Start_Viewers;

   procedure Stop_Checkpoints is
   begin
      M_Dart.Graphics.Checkpoints.Stop;
   end Stop_Checkpoints;

   procedure Stop_Viewers (Hold : Duration) is
   begin
      M_Dart.Graphics.Checkpoints.Stop;
      if Terminal_On then
         M_Dart.Graphics.Terminal_Views.Stop;
         Terminal_On := False;
      end if;
      if Window_On then
         Mdart_Window.Close (Hold);
         Window_On := False;
      end if;
   end Stop_Viewers;

end Mdart_Live;
