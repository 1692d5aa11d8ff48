with Ada.Command_Line;
with Ada.Numerics;
with Ada.Text_IO;            use Ada.Text_IO;
with M_Dart.StdTypes;        use M_Dart.StdTypes;
with M_Dart.Math3D;          use M_Dart.Math3D;
with M_Dart.Transformations; use M_Dart.Transformations;

--  The book's chapter 4 names, used from outside the library, with the
--  results the book's formulas give worked out by hand.  Prints each check
--  and exits with status 1 if any is wrong.

procedure Book_Names is
   Failures : Natural := 0;

   procedure Check (What : String; Got, Want : LARGE_FLOAT) is
   begin
      if abs (Got - Want) <= 1.0E-12 then
         Put_Line ("ok    " & What);
      else
         Put_Line ("WRONG " & What & ": got" & Got'Image & ", want"
                   & Want'Image);
         Failures := Failures + 1;
      end if;
   end Check;

   P1 : constant Point3D  := ConstructPoint3D (1.0, 2.0, 2.0);
   P2 : constant Point3D  := ConstructPoint3D (4.0, 6.0, 2.0);
   X  : constant Vector3D := ConstructVector3D (1.0, 0.0, 0.0);
   Y  : constant Vector3D := ConstructVector3D (0.0, 1.0, 0.0);
   Z  : constant Vector3D := X ** Y;
   V  : constant Vector3D := P2 - P1;
   Q  : constant Point3D  :=
     Apply (Translation (ConstructVector3D (1.0, 0.0, 0.0))
            * Rotation_Z (MyPI_Half), ConstructPoint3D (1.0, 0.0, 0.0));
begin
   Put ("P1 = ");
   Put (P1);
   New_Line;
   Check ("Distance_Org (1, 2, 2) = 3", Distance_Org (P1), 3.0);
   Check ("Distance_Squared_Org (1, 2, 2) = 9", Distance_Squared_Org (P1),
          9.0);
   Check ("Distance (P1, P2) = 5", Distance (P1, P2), 5.0);
   Check ("Distance_Squared (P1, P2) = 25", Distance_Squared (P1, P2), 25.0);
   Check ("GetZ (X ** Y) = 1", GetZ (Z), 1.0);
   Check ("X * Y = 0", X * Y, 0.0);
   Check ("Length (P2 - P1) = 5", Length (V), 5.0);
   Check ("Length_Squared (P2 - P1) = 25", Length_Squared (V), 25.0);
   Check ("GetX (Normalize (P2 - P1)) = 0.6", GetX (Normalize (V)), 0.6);
   Check ("GetY (Normalize (P2 - P1)) = 0.8", GetY (Normalize (V)), 0.8);
   Check ("rotate (1,0,0) by 90 degrees about z, move by x: x = 1",
          GetX (Q), 1.0);
   Check ("... y = 1", GetY (Q), 1.0);
   Check ("MyPI2 = 2 pi", MyPI2, 2.0 * Ada.Numerics.Pi);
   if Failures > 0 then
      Ada.Command_Line.Set_Exit_Status (1);
   end if;
end Book_Names;
