with Ada.Calendar;
with Ada.Exceptions;
with Ada.Strings.Unbounded;
with Ada.Text_IO;
with M_Dart.Images.Files;

package body M_Dart.Graphics.Checkpoints is

   use type Ada.Calendar.Time;

   Count : Natural := 0 with Atomic;
   Running : Boolean := False;
   --  Whether Start was called and Stop not yet (main task only).

   task Writer is
      entry Start
        (Frame     : Live_Canvases.Frame_Access;
         Path      : String;
         Transform : Display_Transform;
         Every     : Duration);
      entry Stop;
   end Writer;

   task body Writer is
      Target  : Live_Canvases.Frame_Access;
      Output  : Ada.Strings.Unbounded.Unbounded_String;
      Display : Display_Transform;
      Period  : Duration := 1.0;
      Next    : Ada.Calendar.Time;
      Failed  : Boolean;
   begin
      loop
         select
            accept Start
              (Frame     : Live_Canvases.Frame_Access;
               Path      : String;
               Transform : Display_Transform;
               Every     : Duration)
            do
               Target := Frame;
               Output := Ada.Strings.Unbounded.To_Unbounded_String (Path);
               Display := Transform;
               Period := Every;
            end Start;
         or
            terminate;
         end select;
         Next := Ada.Calendar.Clock + Period;
         Failed := False;
         loop
            select
               accept Stop;
               exit;
            or
               delay until Next;
               begin
                  Images.Files.Write
                    (Target.Take.Picture,
                     Ada.Strings.Unbounded.To_String (Output), Display);
                  Count := Count + 1;
               exception
                  when E : others =>
                     if not Failed then
                        Ada.Text_IO.Put_Line
                          (Ada.Text_IO.Standard_Error,
                           "mdart: warning: checkpoint not written: "
                           & Ada.Exceptions.Exception_Message (E));
                        Failed := True;
                     end if;
               end;
               Next := Next + Period;
               if Next < Ada.Calendar.Clock then
                  Next := Ada.Calendar.Clock + Period;
               end if;
            end select;
         end loop;
      end loop;
   end Writer;

   procedure Start
     (Frame     : Live_Canvases.Frame_Access;
      Path      : String;
      Transform : Display_Transform;
      Every     : Duration) is
   begin
      if Running then
         Stop;
      end if;
      Count := 0;
      Writer.Start (Frame, Path, Transform, Every);
      Running := True;
   end Start;

   procedure Stop is
   begin
      if Running then
         Writer.Stop;
         Running := False;
      end if;
   end Stop;

   function Written return Natural is (Count);

end M_Dart.Graphics.Checkpoints;
