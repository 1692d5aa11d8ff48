with Ada.Characters.Handling;
with Ada.Containers;
with Ada.Directories;
with Ada.Strings.Fixed;
with Ada.Real_Time;
with Ada.Unchecked_Conversion;
with Ada.Unchecked_Deallocation;
with GNATCOLL.Mmap;
with Interfaces;
with M_Dart.Limits;

package body M_Dart.Mesh_Files is

   use Ada.Strings.Unbounded;
   use Objects.Meshes;
   use type Interfaces.Unsigned_32;
   use type Interfaces.Unsigned_64;
   use type Ada.Containers.Count_Type;

   LF : constant Character := Character'Val (10);

   ----------------------
   -- Messages         --
   ----------------------

   function Decimal (N : Long_Long_Integer) return String is
      Text : constant String := N'Image;
   begin
      return (if N < 0 then Text else Text (Text'First + 1 .. Text'Last));
   end Decimal;
   --  N in decimal, without the leading blank of 'Image.

   procedure Fail_At_Line (Path : String; Line : Natural; What : String)
     with No_Return;
   --  Mesh_Error "Path:Line: What".

   procedure Fail_At_Line (Path : String; Line : Natural; What : String) is
   begin
      raise Mesh_Error with Path & ":" & Decimal (Long_Long_Integer (Line))
        & ": " & What;
   end Fail_At_Line;

   procedure Fail_At_Byte (Path : String; Offset : Natural; What : String)
     with No_Return;
   --  Mesh_Error "Path: byte Offset: What" (Offset from 0).

   procedure Fail_At_Byte (Path : String; Offset : Natural; What : String) is
   begin
      raise Mesh_Error with Path & ": byte "
        & Decimal (Long_Long_Integer (Offset)) & ": " & What;
   end Fail_At_Byte;

   function Out_Of_Range (What : String; Index : Long_Long_Integer;
                          Defined : Natural) return String is
     (What & " index " & Decimal (Index) & " out of range ("
      & Decimal (Long_Long_Integer (Defined)) & " defined)");
   --  The message for a bad index: "vertex index 9 out of range (4
   --  defined)".

   --------------------
   -- Mapped files   --
   --------------------

   function Is_File (Path : String) return Boolean;
   --  Whether Path names an existing ordinary file (False also for names
   --  the system refuses, such as names with control characters).

   function Is_File (Path : String) return Boolean is
      use type Ada.Directories.File_Kind;
   begin
      return Ada.Directories.Exists (Path)
        and then Ada.Directories.Kind (Path) = Ada.Directories.Ordinary_File;
   exception
      when others =>
         return False;
   end Is_File;

   procedure Read_Mapped
     (Path : String; Parse : not null access procedure (Text : String));
   --  Call Parse with the whole content of the file Path, memory-mapped.
   --  Mesh_Error when it is missing or cannot be read.

   procedure Read_Mapped
     (Path : String; Parse : not null access procedure (Text : String))
   is
      use GNATCOLL.Mmap;
      File   : Mapped_File := Invalid_Mapped_File;
      Region : Mapped_Region := Invalid_Mapped_Region;
   begin
      if not Is_File (Path) then
         raise Mesh_Error with Path & ": file not found";
      end if;
      begin
         File := Open_Read (Path);
      exception
         when others =>
            raise Mesh_Error with Path & ": cannot open the file";
      end;
      if Length (File) = 0 then
         Close (File);
         Parse ("");
         return;
      elsif Length (File) > File_Size (Natural'Last) then
         Close (File);
         raise Mesh_Error with Path & ": file too large";
      end if;
      Read (File, Region, Advice => Use_Sequential);
      declare
         Text : constant String (1 .. Natural (Data_Size (Region)))
           with Import, Address => Data_Address (Region);
      begin
         Parse (Text);
      end;
      Free (Region);
      Close (File);
   exception
      when others =>
         if Region /= Invalid_Mapped_Region then
            Free (Region);
         end if;
         if File /= Invalid_Mapped_File then
            Close (File);
         end if;
         raise;
   end Read_Mapped;

   function Folder_Of (Path : String) return String;
   --  The folder part of Path with its final '/', or "" (the current
   --  folder).

   function Folder_Of (Path : String) return String is
   begin
      for I in reverse Path'Range loop
         if Path (I) = '/' then
            return Path (Path'First .. I);
         end if;
      end loop;
      return "";
   end Folder_Of;

   function Extension_Of (Path : String) return String;
   --  The text after the last '.' of the file name in Path, in lower
   --  case ("" without one).

   function Extension_Of (Path : String) return String is
   begin
      for I in reverse Path'Range loop
         exit when Path (I) = '/';
         if Path (I) = '.' then
            return Ada.Characters.Handling.To_Lower
              (Path (I + 1 .. Path'Last));
         end if;
      end loop;
      return "";
   end Extension_Of;

   function Resolve (Folder, Name : String) return String is
     (if Name'Length > 0 and then Name (Name'First) = '/' then Name
      else Folder & Name);
   --  Name, relative to Folder unless it is absolute.

   ---------------------
   -- Lexical helpers --
   ---------------------

   function Is_Blank (C : Character) return Boolean is
     (C = ' ' or else C = Character'Val (9) or else C = Character'Val (13)
      or else C = Character'Val (11) or else C = Character'Val (12))
     with Inline;
   --  Space, tab, and the carriage return of CR LF line ends.

   function Is_Digit (C : Character) return Boolean is
     (C in '0' .. '9') with Inline;

   Powers_Of_Ten : constant array (0 .. 22) of LARGE_FLOAT :=
     [1.0E0, 1.0E1, 1.0E2, 1.0E3, 1.0E4, 1.0E5, 1.0E6, 1.0E7, 1.0E8, 1.0E9,
      1.0E10, 1.0E11, 1.0E12, 1.0E13, 1.0E14, 1.0E15, 1.0E16, 1.0E17,
      1.0E18, 1.0E19, 1.0E20, 1.0E21, 1.0E22];
   --  Exact in double precision.

   procedure Scan_Float
     (Text : String; First, Last : Positive; Value : out LARGE_FLOAT;
      OK : out Boolean);
   --  The decimal number Text (First .. Last): [sign] digits [. digits]
   --  [e [sign] digits], with digits on at least one side of the point.
   --  Correctly rounded when it has at most 15 significant digits and a
   --  decimal exponent within +-22 (every number a modelling tool writes);
   --  within an ulp or so otherwise.  OK is False when the text is not a
   --  number or its value overflows.

   procedure Scan_Float
     (Text : String; First, Last : Positive; Value : out LARGE_FLOAT;
      OK : out Boolean)
   is
      I          : Positive := First;
      Negative   : Boolean := False;
      Mantissa   : Interfaces.Unsigned_64 := 0;
      Kept       : Natural := 0;
      --  Significant digits in Mantissa.
      Exponent   : Integer := 0;
      Exact      : Boolean := True;
      Any_Digit  : Boolean := False;
      Exp_Value  : Integer := 0;
      Exp_Negative : Boolean := False;

      procedure Digit (C : Character; Fraction : Boolean) is
         D : constant Interfaces.Unsigned_64 := Character'Pos (C) - 48;
      begin
         Any_Digit := True;
         if Mantissa = 0 and then D = 0 then
            --  A leading zero: no significant digit yet.
            if Fraction and then Exponent > -1_000_000 then
               Exponent := Exponent - 1;
            end if;
         elsif Kept < 19 then
            Mantissa := Mantissa * 10 + D;
            Kept := Kept + 1;
            if Fraction then
               Exponent := Exponent - 1;
            end if;
         else
            --  A digit beyond what 64 bits hold.
            Exact := Exact and then D = 0;
            if not Fraction and then Exponent < 1_000_000 then
               Exponent := Exponent + 1;
            end if;
         end if;
      end Digit;
   begin
      Value := 0.0;
      OK := False;
      if Text (I) = '-' or else Text (I) = '+' then
         Negative := Text (I) = '-';
         I := I + 1;
      end if;
      while I <= Last and then Is_Digit (Text (I)) loop
         Digit (Text (I), False);
         I := I + 1;
      end loop;
      if I <= Last and then Text (I) = '.' then
         I := I + 1;
         while I <= Last and then Is_Digit (Text (I)) loop
            Digit (Text (I), True);
            I := I + 1;
         end loop;
      end if;
      if not Any_Digit then
         return;
      end if;
      if I <= Last and then (Text (I) = 'e' or else Text (I) = 'E') then
         I := I + 1;
         if I <= Last and then (Text (I) = '-' or else Text (I) = '+') then
            Exp_Negative := Text (I) = '-';
            I := I + 1;
         end if;
         if I > Last or else not Is_Digit (Text (I)) then
            return;
         end if;
         while I <= Last and then Is_Digit (Text (I)) loop
            if Exp_Value < 100_000 then
               Exp_Value := Exp_Value * 10 + (Character'Pos (Text (I)) - 48);
            end if;
            I := I + 1;
         end loop;
         Exponent := Exponent + (if Exp_Negative then -Exp_Value
                                 else Exp_Value);
      end if;
      if I <= Last then
         return;
      end if;
      if Mantissa = 0 then
         Value := 0.0;
      elsif Exact and then Mantissa <= 2 ** 53
        and then Exponent in -22 .. 22
      then
         --  One correctly rounded operation on two exact values.
         Value := (if Exponent >= 0
                   then LARGE_FLOAT (Mantissa) * Powers_Of_Ten (Exponent)
                   else LARGE_FLOAT (Mantissa) / Powers_Of_Ten (-Exponent));
      elsif Exponent + Kept > 310 then
         return;
      elsif Exponent + Kept < -330 then
         Value := 0.0;
      else
         declare
            V : constant HUGE_FLOAT :=
              HUGE_FLOAT (Mantissa) * HUGE_FLOAT'(10.0) ** Exponent;
         begin
            if V > HUGE_FLOAT (LARGE_FLOAT'Last) then
               return;
            end if;
            Value := LARGE_FLOAT (V);
         end;
      end if;
      if Negative then
         Value := -Value;
      end if;
      OK := True;
   end Scan_Float;

   procedure Scan_Integer
     (Text : String; First, Last : Positive;
      Value : out Long_Long_Integer; OK : out Boolean);
   --  The decimal integer Text (First .. Last), with an optional sign; OK
   --  is False when it is not one or has more than 15 digits.

   procedure Scan_Integer
     (Text : String; First, Last : Positive;
      Value : out Long_Long_Integer; OK : out Boolean)
   is
      I        : Positive := First;
      Negative : Boolean := False;
   begin
      Value := 0;
      OK := False;
      if Text (I) = '-' or else Text (I) = '+' then
         Negative := Text (I) = '-';
         I := I + 1;
      end if;
      if I > Last or else Last - I >= 15 then
         return;
      end if;
      while I <= Last loop
         if not Is_Digit (Text (I)) then
            return;
         end if;
         Value := Value * 10
           + Long_Long_Integer (Character'Pos (Text (I)) - 48);
         I := I + 1;
      end loop;
      if Negative then
         Value := -Value;
      end if;
      OK := True;
   end Scan_Integer;

   function Fits_Single (Value : LARGE_FLOAT) return Boolean is
     (abs Value <= LARGE_FLOAT (SMALL_FLOAT'Last));
   --  Whether Value can be stored as a mesh coordinate.

   ----------------------------------
   -- Lines and tokens of text     --
   ----------------------------------

   type Line_Cursor is record
      Next : Positive := 1;
      --  The next character of the line to look at.
      Last : Natural := 0;
      --  The last character of the line (before its LF).
   end record;
   --  A position inside one line of a mapped text.

   procedure Next_Line
     (Text : String; Pos : in out Positive; Cursor : out Line_Cursor)
     with Pre => Pos in Text'Range;
   --  The line that starts at Pos; Pos moves to the start of the next one
   --  (past Text'Last at the end).

   procedure Next_Line
     (Text : String; Pos : in out Positive; Cursor : out Line_Cursor)
   is
      Stop : Natural := Pos;
   begin
      while Stop <= Text'Last and then Text (Stop) /= LF loop
         Stop := Stop + 1;
      end loop;
      Cursor := (Next => Pos, Last => Stop - 1);
      Pos := Stop + 1;
   end Next_Line;

   procedure Next_Token
     (Text : String; Cursor : in out Line_Cursor; First, Last : out Natural)
     with Inline;
   --  The next blank-separated token of the line as Text (First .. Last);
   --  Last < First when the line has no more (a '#' starting a token
   --  begins a comment that runs to the end of the line).

   procedure Next_Token
     (Text : String; Cursor : in out Line_Cursor; First, Last : out Natural)
   is
      I : Natural := Cursor.Next;
   begin
      while I <= Cursor.Last and then Is_Blank (Text (I)) loop
         I := I + 1;
      end loop;
      First := I;
      if I > Cursor.Last or else Text (I) = '#' then
         Last := First - 1;
         Cursor.Next := Cursor.Last + 1;
         return;
      end if;
      while I <= Cursor.Last and then not Is_Blank (Text (I)) loop
         I := I + 1;
      end loop;
      Last := I - 1;
      Cursor.Next := I;
   end Next_Token;

   procedure Rest_Of_Line
     (Text : String; Cursor : in out Line_Cursor; First, Last : out Natural);
   --  The rest of the line without its leading and trailing blanks (a
   --  name that may hold spaces); Last < First when it is empty.

   procedure Rest_Of_Line
     (Text : String; Cursor : in out Line_Cursor; First, Last : out Natural)
   is
   begin
      First := Cursor.Next;
      Last := Cursor.Last;
      while First <= Last and then Is_Blank (Text (First)) loop
         First := First + 1;
      end loop;
      while Last >= First and then Is_Blank (Text (Last)) loop
         Last := Last - 1;
      end loop;
      Cursor.Next := Cursor.Last + 1;
   end Rest_Of_Line;

   package Integer_Vectors is
     new Ada.Containers.Vectors (Natural, Integer);

   function Next_Keyword
     (Text   : String;
      Pos    : in out Positive;
      Line   : in out Natural;
      Cursor : out Line_Cursor;
      First  : out Natural;
      Last   : out Natural) return Boolean;
   --  The next line of Text from Pos that has a token (blank and comment
   --  lines are skipped): True with its first token, the keyword, at Text
   --  (First .. Last) and Cursor after it; False at the end of Text.  Line
   --  counts every line read; Pos moves to the start of the next line.

   function Next_Keyword
     (Text   : String;
      Pos    : in out Positive;
      Line   : in out Natural;
      Cursor : out Line_Cursor;
      First  : out Natural;
      Last   : out Natural) return Boolean is
   begin
      Cursor := (Next => Pos, Last => Pos - 1);
      First := Pos;
      Last := Pos - 1;
      while Pos <= Text'Last loop
         Line := Line + 1;
         Next_Line (Text, Pos, Cursor);
         Next_Token (Text, Cursor, First, Last);
         if Last >= First then
            return True;
         end if;
      end loop;
      return False;
   end Next_Keyword;


   ---------
   -- MTL --
   ---------

   procedure Load_MTL
     (Path : String; Materials : in out Material_Vectors.Vector);
   --  Append the materials of the MTL file Path.

   procedure Load_MTL
     (Path : String; Materials : in out Material_Vectors.Vector)
   is
      Folder : constant String := Folder_Of (Path);

      procedure Parse (Text : String) is
         Pos     : Positive := 1;
         Line    : Natural := 0;
         Cursor  : Line_Cursor;
         F, L    : Natural;
         Current : Natural := 0;
         --  The index of the material being defined; 0 before newmtl.

         procedure Fail (What : String) with No_Return;
         procedure Fail (What : String) is
         begin
            Fail_At_Line (Path, Line, What);
         end Fail;

         function Number (First, Last : Natural) return LARGE_FLOAT is
            Value : LARGE_FLOAT;
            OK    : Boolean;
         begin
            if Last < First then
               Fail ("missing number");
            end if;
            Scan_Float (Text, First, Last, Value, OK);
            if not OK then
               Fail ("bad number '" & Text (First .. Last) & "'");
            end if;
            return Value;
         end Number;

         function Next_Number return LARGE_FLOAT is
            First, Last : Natural;
         begin
            Next_Token (Text, Cursor, First, Last);
            return Number (First, Last);
         end Next_Number;

         function Color return RGB_Color is
            Red : constant LARGE_FLOAT := Next_Number;
            First, Last : Natural;
         begin
            Next_Token (Text, Cursor, First, Last);
            if Last < First then
               --  One number: a gray.
               return (Red, Red, Red);
            end if;
            return (Red, Number (First, Last), Next_Number);
         end Color;

         procedure Need_Material (Key : String) is
         begin
            if Current = 0 then
               Fail ("'" & Key & "' before 'newmtl'");
            end if;
         end Need_Material;
      begin
         while Next_Keyword (Text, Pos, Line, Cursor, F, L) loop
            declare
               Key : String renames Text (F .. L);
            begin
               if Key = "newmtl" then
                  Rest_Of_Line (Text, Cursor, F, L);
                  if L < F then
                     Fail ("'newmtl' without a name");
                  end if;
                  Materials.Append
                    (Mesh_Material'(Name   => To_Unbounded_String
                                                (Text (F .. L)),
                                    others => <>));
                  Current := Materials.Last_Index;
               elsif Key in "Kd" | "Ks" | "Ke" | "Ns" | "d" | "Tr" | "Ni"
                              | "map_Kd" | "map_Bump" | "map_bump" | "bump"
               then
                  --  The properties of the material being defined.
                  Need_Material (Key);
                  if Key = "Kd" then
                     Materials (Current).Diffuse := Color;
                  elsif Key = "Ks" then
                     Materials (Current).Specular := Color;
                  elsif Key = "Ke" then
                     Materials (Current).Emission := Color;
                  elsif Key = "Ns" then
                     Materials (Current).Shininess := Next_Number;
                  elsif Key = "d" then
                     Materials (Current).Opacity := Next_Number;
                  elsif Key = "Tr" then
                     Materials (Current).Opacity := 1.0 - Next_Number;
                  elsif Key = "Ni" then
                     Materials (Current).IOR := Next_Number;
                  else
                     --  map_Kd, map_Bump: options (-bm 1, -s 1 1 1, ...)
                     --  come first, the file name is the last token; the
                     --  number after -bm is the bump map's scale.
                     declare
                        First, Last : Natural;
                        After_BM    : Boolean := False;
                        Scale       : LARGE_FLOAT := 1.0;
                     begin
                        L := F - 1;
                        loop
                           Next_Token (Text, Cursor, First, Last);
                           exit when Last < First;
                           if After_BM then
                              Scale := Number (First, Last);
                           end if;
                           After_BM := Text (First .. Last) = "-bm";
                           F := First;
                           L := Last;
                        end loop;
                        if L < F or else After_BM then
                           Fail ("'" & Key & "' without a file name");
                        end if;
                        if Key = "map_Kd" then
                           Materials (Current).Diffuse_Map :=
                             To_Unbounded_String
                               (Resolve (Folder, Text (F .. L)));
                        else
                           Materials (Current).Bump_Map :=
                             To_Unbounded_String
                               (Resolve (Folder, Text (F .. L)));
                           Materials (Current).Bump_Scale := Scale;
                        end if;
                     end;
                  end if;
               end if;
               --  Other statements (illum, Ka, map_Ks, ...) are skipped.
            end;
         end loop;
      end Parse;
   begin
      Read_Mapped (Path, Parse'Access);
   end Load_MTL;

   ---------
   -- OBJ --
   ---------

   type Corner_Key is record
      V, T, N : Integer := -1;
   end record;
   --  An OBJ face corner: zero-based indices into the file's positions,
   --  texture coordinates and normals (-1: none).

   type Table_Entry is record
      Key   : Corner_Key;
      Value : Integer := -1;
      --  The mesh vertex of Key; -1: a free entry.
   end record;

   type Table_Array is array (Natural range <>) of Table_Entry;
   type Table_Access is access Table_Array;
   procedure Free is
     new Ada.Unchecked_Deallocation (Table_Array, Table_Access);

   function Hash (K : Corner_Key) return Interfaces.Unsigned_64 is
     (Interfaces.Unsigned_64 (K.V + 1) * 16#9E37_79B9_7F4A_7C15#
      + Interfaces.Unsigned_64 (K.T + 1) * 16#C2B2_AE3D_27D4_EB4F#
      + Interfaces.Unsigned_64 (K.N + 1) * 16#1656_67B1_9E37_79F9#);
   --  Multiplicative hashing; the table uses the high bits.

   procedure Load_OBJ
     (Path      : String;
      Data      : in out Mesh_Data;
      Materials : in out Material_Vectors.Vector;
      Libraries : in out Name_Vectors.Vector);
   --  Read the OBJ file Path into the empty Data and Materials; append
   --  the names of the MTL files read to Libraries.

   procedure Per_Vertex
     (Into    : in out Float_Vectors.Vector;
      Entries : Integer_Vectors.Vector;
      From    : Float_Vectors.Vector;
      Size    : Positive);
   --  Append to Into, for each mesh vertex, the Size numbers of its entry
   --  in From (entry E: From (Size * E .. Size * E + Size - 1)), zeros for
   --  the entry -1 (none): the uvs or normals of the vertices.

   procedure Per_Vertex
     (Into    : in out Float_Vectors.Vector;
      Entries : Integer_Vectors.Vector;
      From    : Float_Vectors.Vector;
      Size    : Positive) is
   begin
      Into.Reserve_Capacity
        (Ada.Containers.Count_Type (Size) * Entries.Length);
      for E of Entries loop
         for C in 0 .. Size - 1 loop
            Into.Append
              (if E < 0 then 0.0 else Float_Vectors.Element (From, Size * E + C));
         end loop;
      end loop;
   end Per_Vertex;

   procedure Load_OBJ
     (Path      : String;
      Data      : in out Mesh_Data;
      Materials : in out Material_Vectors.Vector;
      Libraries : in out Name_Vectors.Vector)
   is
      Folder : constant String := Folder_Of (Path);

      Positions, Texture, Normals : Float_Vectors.Vector;
      --  As the file lists them (v, vt, vn).
      Vertex_Texture, Vertex_Normal : Integer_Vectors.Vector;
      --  For each mesh vertex, its entry in Texture and Normals (-1: none).
      Any_Texture, Any_Normal, Any_Slot : Boolean := False;
      Slot : Natural := 0;

      Table : Table_Access := new Table_Array (0 .. 2 ** 12 - 1);
      Bits  : Natural := 12;
      Used  : Natural := 0;
      --  The corners seen so far: an open-addressing hash table, at most
      --  half full.

      function Slot_Of (K : Corner_Key) return Natural is
        (Natural (Interfaces.Shift_Right (Hash (K), 64 - Bits)));

      procedure Grow is
         Old : Table_Access := Table;
         I   : Natural;
      begin
         Bits := Bits + 1;
         Table := new Table_Array (0 .. 2 ** Bits - 1);
         for E of Old.all loop
            if E.Value >= 0 then
               I := Slot_Of (E.Key);
               while Table (I).Value >= 0 loop
                  I := (I + 1) mod Table'Length;
               end loop;
               Table (I) := E;
            end if;
         end loop;
         Free (Old);
      end Grow;

      function Vertex_Of (K : Corner_Key) return Natural is
         I : Natural := Slot_Of (K);
      begin
         loop
            if Table (I).Value < 0 then
               declare
                  Vertex : constant Natural := Natural (Vertex_Texture.Length);
               begin
                  Table (I) := (K, Vertex);
                  Used := Used + 1;
                  for C in 0 .. 2 loop
                     Data.Positions.Append
                       (Float_Vectors.Element (Positions, 3 * K.V + C));
                  end loop;
                  Vertex_Texture.Append (K.T);
                  Vertex_Normal.Append (K.N);
                  Any_Texture := Any_Texture or else K.T >= 0;
                  Any_Normal := Any_Normal or else K.N >= 0;
                  if 2 * Used > Table'Length then
                     Grow;
                  end if;
                  return Vertex;
               end;
            elsif Table (I).Key = K then
               return Table (I).Value;
            end if;
            I := (I + 1) mod Table'Length;
         end loop;
      end Vertex_Of;

      procedure Parse (Text : String) is
         Pos    : Positive := 1;
         Line   : Natural := 0;
         Cursor : Line_Cursor;
         F, L   : Natural;

         procedure Fail (What : String) with No_Return;
         procedure Fail (What : String) is
         begin
            Fail_At_Line (Path, Line, What);
         end Fail;

         procedure Read_Coordinates
           (Into : in out Float_Vectors.Vector; Needed, Wanted : Positive)
         is
            --  Append Wanted numbers of the line to Into; those after the
            --  first Needed may be absent (0).  More are ignored (the w of
            --  v and vt, the colours some tools add to v).
            First, Last : Natural;
            Value       : LARGE_FLOAT;
            OK          : Boolean;
         begin
            for I in 1 .. Wanted loop
               Next_Token (Text, Cursor, First, Last);
               if Last < First then
                  if I <= Needed then
                     Fail ("'" & Text (F .. L) & "' needs" & Needed'Image
                           & " numbers");
                  end if;
                  Value := 0.0;
               else
                  Scan_Float (Text, First, Last, Value, OK);
                  if not OK then
                     Fail ("bad number '" & Text (First .. Last) & "'");
                  elsif not Fits_Single (Value) then
                     Fail ("number out of range '" & Text (First .. Last)
                           & "'");
                  end if;
               end if;
               Into.Append (SMALL_FLOAT (Value));
            end loop;
         end Read_Coordinates;

         function Resolve_Index
           (First, Last : Natural; Defined : Natural; What : String)
           return Integer
         is
            --  The zero-based entry of the OBJ index Text (First .. Last)
            --  among Defined entries (negative indices count back from the
            --  last one); -1 for an empty index.
            Value : Long_Long_Integer;
            OK    : Boolean;
         begin
            if Last < First then
               return -1;
            end if;
            Scan_Integer (Text, First, Last, Value, OK);
            if not OK then
               Fail ("bad " & What & " index '" & Text (First .. Last) & "'");
            elsif Value > 0 and then Value <= Long_Long_Integer (Defined) then
               return Integer (Value - 1);
            elsif Value < 0 and then -Value <= Long_Long_Integer (Defined)
            then
               return Integer (Long_Long_Integer (Defined) + Value);
            else
               Fail (Out_Of_Range (What, Value, Defined));
            end if;
         end Resolve_Index;

         function Corner (First, Last : Natural) return Corner_Key is
            --  A face corner v, v/vt, v//vn or v/vt/vn.
            Slash_1, Slash_2 : Natural := 0;
            K : Corner_Key;
         begin
            for I in First .. Last loop
               if Text (I) = '/' then
                  if Slash_1 = 0 then
                     Slash_1 := I;
                  elsif Slash_2 = 0 then
                     Slash_2 := I;
                  else
                     Fail ("bad face corner '" & Text (First .. Last) & "'");
                  end if;
               end if;
            end loop;
            K.V := Resolve_Index
              (First, (if Slash_1 = 0 then Last else Slash_1 - 1),
               Natural (Positions.Length) / 3, "vertex");
            if K.V < 0 then
               Fail ("bad face corner '" & Text (First .. Last) & "'");
            end if;
            if Slash_1 /= 0 then
               K.T := Resolve_Index
                 (Slash_1 + 1, (if Slash_2 = 0 then Last else Slash_2 - 1),
                  Natural (Texture.Length) / 2, "texture");
            end if;
            if Slash_2 /= 0 then
               K.N := Resolve_Index
                 (Slash_2 + 1, Last, Natural (Normals.Length) / 3, "normal");
            end if;
            return K;
         end Corner;

         procedure Read_Face is
            First, Last : Natural;
            Count       : Natural := 0;
            Start, Previous, Current : Natural := 0;
         begin
            loop
               Next_Token (Text, Cursor, First, Last);
               exit when Last < First;
               Current := Vertex_Of (Corner (First, Last));
               Count := Count + 1;
               if Count = 1 then
                  Start := Current;
               elsif Count >= 3 then
                  --  A polygon is fanned from its first corner.
                  Data.Triangles.Append (Start);
                  Data.Triangles.Append (Previous);
                  Data.Triangles.Append (Current);
                  Data.Slots.Append (Slot);
               end if;
               Previous := Current;
            end loop;
            if Count < 3 then
               Fail ("face with" & Count'Image
                     & " vertices (3 or more needed)");
            end if;
         end Read_Face;

         procedure Use_Material is
         begin
            Rest_Of_Line (Text, Cursor, F, L);
            if L < F then
               Fail ("'usemtl' without a name");
            end if;
            Any_Slot := True;
            for I in Materials.First_Index .. Materials.Last_Index loop
               if Materials (I).Name = Text (F .. L) then
                  Slot := I;
                  return;
               end if;
            end loop;
            --  A material no library defines: a slot of its own, with the
            --  defaults (the scene may give the mesh a material anyway).
            Materials.Append
              (Mesh_Material'(Name   => To_Unbounded_String (Text (F .. L)),
                              others => <>));
            Slot := Materials.Last_Index;
         end Use_Material;

         procedure Material_Libraries is
            First, Last : Natural;
         begin
            loop
               Next_Token (Text, Cursor, First, Last);
               exit when Last < First;
               declare
                  Library : constant String :=
                    Resolve (Folder, Text (First .. Last));
               begin
                  if not Is_File (Library) then
                     Fail ("material library '" & Library & "' not found");
                  end if;
                  Load_MTL (Library, Materials);
                  Libraries.Append
                    (Ada.Strings.Unbounded.To_Unbounded_String (Library));
               end;
            end loop;
         end Material_Libraries;
      begin
         while Next_Keyword (Text, Pos, Line, Cursor, F, L) loop
            declare
               Key : String renames Text (F .. L);
            begin
               if Key = "v" then
                  Read_Coordinates (Positions, 3, 3);
                  if Limits.Exceeds (Limits.Mesh_Elements,
                                     Long_Long_Integer (Positions.Length / 3))
                  then
                     Fail ("more than"
                           & Limits.Value (Limits.Mesh_Elements)'Image
                           & " vertices; "
                           & Limits.Hint (Limits.Mesh_Elements));
                  end if;
               elsif Key = "f" then
                  Read_Face;
                  if Limits.Exceeds
                       (Limits.Mesh_Elements,
                        Long_Long_Integer (Data.Triangles.Length / 3))
                  then
                     Fail ("more than"
                           & Limits.Value (Limits.Mesh_Elements)'Image
                           & " faces (triangles); "
                           & Limits.Hint (Limits.Mesh_Elements));
                  end if;
               elsif Key = "vn" then
                  Read_Coordinates (Normals, 3, 3);
               elsif Key = "vt" then
                  Read_Coordinates (Texture, 1, 2);
               elsif Key = "usemtl" then
                  Use_Material;
               elsif Key = "mtllib" then
                  Material_Libraries;
               end if;
               --  o, g, s, l, p and the rest are skipped.
            end;
         end loop;
      end Parse;
   begin
      Read_Mapped (Path, Parse'Access);
      Free (Table);
      if Any_Texture then
         Per_Vertex (Data.UVs, Vertex_Texture, Texture, 2);
      end if;
      if Any_Normal then
         --  A vertex without a normal gets a zero one, which the mesh
         --  replaces by the area-weighted normal of its faces.
         Per_Vertex (Data.Normals, Vertex_Normal, Normals, 3);
      end if;
      if not Any_Slot then
         Data.Slots.Clear;
      end if;
   exception
      when others =>
         Free (Table);
         raise;
   end Load_OBJ;

   ---------
   -- PLY --
   ---------

   type Scalar_Kind is
     (Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64);

   C_Name : constant array (Scalar_Kind) of String (1 .. 6) :=
     ["char  ", "uchar ", "short ", "ushort", "int   ", "uint  ", "float ",
      "double"];
   --  The PLY names of each kind besides its own ("int8" for Int8...),
   --  blank-padded.

   Kind_Size : constant array (Scalar_Kind) of Positive :=
     [Int8 | UInt8 => 1, Int16 | UInt16 => 2, Int32 | UInt32 | Float32 => 4,
      Float64 => 8];

   type Role is (Other, X, Y, Z, NX, NY, NZ, U, V, Indices);
   --  What a property means to the loader.

   type Property is record
      Is_List    : Boolean := False;
      Count_Kind : Scalar_Kind := UInt8;
      Kind       : Scalar_Kind := Float32;
      Meaning    : Role := Other;
   end record;

   Max_Properties : constant := 64;
   Max_Elements   : constant := 32;

   type Property_Array is array (1 .. Max_Properties) of Property;

   type Element_Kind is (Vertex_Element, Face_Element, Strip_Element,
                         Other_Element);

   type Element is record
      Name_First, Name_Last : Natural := 0;
      --  The name, in the header text.
      Kind       : Element_Kind := Other_Element;
      Count      : Natural := 0;
      Properties : Property_Array;
      Last       : Natural := 0;
      --  The number of properties.
      Line       : Positive := 1;
      --  Its header line.
   end record;

   type Element_Array is array (1 .. Max_Elements) of Element;

   type PLY_Format is (ASCII, Little_Endian, Big_Endian);

   function To_Float_32 is new Ada.Unchecked_Conversion
     (Interfaces.Unsigned_32, Interfaces.IEEE_Float_32);
   function To_Float_64 is new Ada.Unchecked_Conversion
     (Interfaces.Unsigned_64, Interfaces.IEEE_Float_64);

   procedure Load_PLY (Path : String; Data : in out Mesh_Data);
   --  Read the PLY file Path into the empty Data.

   procedure Load_PLY (Path : String; Data : in out Mesh_Data) is

      procedure Parse (Text : String) is
         Elements : Element_Array;
         Element_Count : Natural := 0;
         Format   : PLY_Format := ASCII;
         Pos      : Positive := 1;
         Line     : Natural := 0;
         Cursor   : Line_Cursor;
         F, L     : Natural;
         Vertex_Total : Natural := 0;
         Has_Vertex : Boolean := False;
         Current_Element : Natural := 0;
         Current_Item    : Natural := 0;
         --  What is being read, for messages.

         procedure Fail_Header (What : String) with No_Return;
         procedure Fail_Header (What : String) is
         begin
            Fail_At_Line (Path, Line, "bad header: " & What);
         end Fail_Header;

         procedure Fail_Data (Where : Natural; What : String)
           with No_Return;
         --  An error in the data at Text (Where) (binary) or on the
         --  current line (ASCII).
         procedure Fail_Data (Where : Natural; What : String) is
         begin
            if Format = ASCII then
               Fail_At_Line (Path, Line, What);
            else
               Fail_At_Byte (Path, Where - Text'First, What);
            end if;
         end Fail_Data;

         function Element_Name (E : Element) return String is
           (Text (E.Name_First .. E.Name_Last));

         procedure Truncated (Where : Natural) with No_Return;
         procedure Truncated (Where : Natural) is
            E : Element renames Elements (Current_Element);
         begin
            Fail_Data (Where, "truncated data in element '"
                       & Element_Name (E) & "' (item"
                       & Positive'Image (Current_Item) & " of"
                       & E.Count'Image & ")");
         end Truncated;

         function Kind_Of (First, Last : Natural) return Scalar_Kind is
            Name : String renames Text (First .. Last);
         begin
            for K in Scalar_Kind loop
               if Name = Ada.Strings.Fixed.Trim (C_Name (K), Ada.Strings.Right)
                 or else Name = Ada.Characters.Handling.To_Lower (K'Image)
               then
                  return K;
               end if;
            end loop;
            if Last < First then
               Fail_Header ("missing property type");
            else
               Fail_Header ("unknown property type '" & Name & "'");
            end if;
         end Kind_Of;

         procedure Read_Header_Line is
            --  One header line after the first, already in Cursor, its
            --  keyword at Text (F .. L).
            Key : String renames Text (F .. L);
         begin
            if Key = "format" then
               Next_Token (Text, Cursor, F, L);
               if Text (F .. L) = "ascii" then
                  Format := ASCII;
               elsif Text (F .. L) = "binary_little_endian" then
                  Format := Little_Endian;
               elsif Text (F .. L) = "binary_big_endian" then
                  Format := Big_Endian;
               else
                  Fail_Header ("unknown format '" & Text (F .. L) & "'");
               end if;
            elsif Key = "comment" or else Key = "obj_info" then
               null;
            elsif Key = "element" then
               if Element_Count = Max_Elements then
                  Fail_Header ("more than" & Max_Elements'Image
                               & " elements");
               end if;
               Element_Count := Element_Count + 1;
               declare
                  E     : Element renames Elements (Element_Count);
                  Count : Long_Long_Integer;
                  OK    : Boolean;
               begin
                  Next_Token (Text, Cursor, F, L);
                  if L < F then
                     Fail_Header ("element without a name");
                  end if;
                  E.Name_First := F;
                  E.Name_Last := L;
                  E.Line := Line;
                  E.Kind :=
                    (if Text (F .. L) = "vertex" then Vertex_Element
                     elsif Text (F .. L) = "face" then Face_Element
                     elsif Text (F .. L) = "tristrips" then Strip_Element
                     else Other_Element);
                  Next_Token (Text, Cursor, F, L);
                  if L < F then
                     Fail_Header ("element '" & Element_Name (E)
                                  & "' without a count");
                  end if;
                  Scan_Integer (Text, F, L, Count, OK);
                  if not OK or else Count < 0
                    or else Count > Long_Long_Integer (Natural'Last)
                  then
                     --  Smaller counts are checked against the file's
                     --  size, Limits.Mesh_Elements and the memory once
                     --  the header is read.
                     Fail_Header ("bad element count '" & Text (F .. L)
                                  & "'");
                  end if;
                  E.Count := Natural (Count);
                  if E.Kind = Vertex_Element then
                     if Has_Vertex then
                        Fail_Header ("two 'vertex' elements");
                     end if;
                     Has_Vertex := True;
                     Vertex_Total := E.Count;
                  end if;
               end;
            elsif Key = "property" then
               if Element_Count = 0 then
                  Fail_Header ("property before any element");
               end if;
               declare
                  E : Element renames Elements (Element_Count);
                  P : Property;
               begin
                  if E.Last = Max_Properties then
                     Fail_Header ("more than" & Max_Properties'Image
                                  & " properties");
                  end if;
                  Next_Token (Text, Cursor, F, L);
                  if Text (F .. L) = "list" then
                     P.Is_List := True;
                     Next_Token (Text, Cursor, F, L);
                     P.Count_Kind := Kind_Of (F, L);
                     if P.Count_Kind in Float32 | Float64 then
                        Fail_Header ("list count type '" & Text (F .. L)
                                     & "' is not an integer type");
                     end if;
                     Next_Token (Text, Cursor, F, L);
                  end if;
                  P.Kind := Kind_Of (F, L);
                  Next_Token (Text, Cursor, F, L);
                  if L < F then
                     Fail_Header ("property without a name");
                  end if;
                  declare
                     Name : String renames Text (F .. L);
                  begin
                     case E.Kind is
                        when Vertex_Element =>
                           P.Meaning :=
                             (if P.Is_List then Other
                              elsif Name = "x" then X
                              elsif Name = "y" then Y
                              elsif Name = "z" then Z
                              elsif Name = "nx" then NX
                              elsif Name = "ny" then NY
                              elsif Name = "nz" then NZ
                              elsif Name = "u" or else Name = "s"
                                or else Name = "texture_u"
                                or else Name = "texture_s" then U
                              elsif Name = "v" or else Name = "t"
                                or else Name = "texture_v"
                                or else Name = "texture_t" then V
                              else Other);
                        when Face_Element | Strip_Element =>
                           if Name = "vertex_indices"
                             or else Name = "vertex_index"
                           then
                              if not P.Is_List then
                                 Fail_Header ("'" & Name & "' is not a list");
                              elsif P.Kind in Float32 | Float64 then
                                 Fail_Header ("'" & Name
                                              & "' items are not integers");
                              end if;
                              P.Meaning := Indices;
                           end if;
                        when Other_Element =>
                           null;
                     end case;
                  end;
                  E.Last := E.Last + 1;
                  E.Properties (E.Last) := P;
               end;
            else
               Fail_Header ("unknown keyword '" & Key & "'");
            end if;
         end Read_Header_Line;

         function Has (E : Element; Meaning : Role) return Boolean is
           (for some I in 1 .. E.Last => E.Properties (I).Meaning = Meaning);

         --  Reading values --

         function Read_Binary (Kind : Scalar_Kind) return LARGE_FLOAT is
            --  The binary value at Pos, which moves past it.
            Size : constant Positive := Kind_Size (Kind);
            Bits : Interfaces.Unsigned_64 := 0;
         begin
            if Pos > Text'Last or else Text'Last - Pos + 1 < Size then
               Truncated (Pos);
            end if;
            for I in 0 .. Size - 1 loop
               Bits := Bits or Interfaces.Shift_Left
                 (Interfaces.Unsigned_64
                    (Character'Pos
                       (Text (if Format = Little_Endian then Pos + I
                              else Pos + Size - 1 - I))),
                  8 * I);
            end loop;
            Pos := Pos + Size;
            case Kind is
               when UInt8 | UInt16 | UInt32 =>
                  return LARGE_FLOAT (Bits);
               when Int8 =>
                  return LARGE_FLOAT (Bits) - (if Bits >= 2 ** 7 then 2.0 ** 8
                                               else 0.0);
               when Int16 =>
                  return LARGE_FLOAT (Bits)
                    - (if Bits >= 2 ** 15 then 2.0 ** 16 else 0.0);
               when Int32 =>
                  return LARGE_FLOAT (Bits)
                    - (if Bits >= 2 ** 31 then 2.0 ** 32 else 0.0);
               when Float32 =>
                  return LARGE_FLOAT
                    (To_Float_32 (Interfaces.Unsigned_32 (Bits)));
               when Float64 =>
                  return LARGE_FLOAT (To_Float_64 (Bits));
            end case;
         end Read_Binary;

         function Read_ASCII (Kind : Scalar_Kind) return LARGE_FLOAT is
            --  The next number of the text (on this line or after).
            First, Last : Natural;
            Value       : LARGE_FLOAT;
            Whole       : Long_Long_Integer;
            OK          : Boolean;
         begin
            loop
               Next_Token (Text, Cursor, First, Last);
               exit when Last >= First;
               if Pos > Text'Last then
                  Truncated (Pos);
               end if;
               Line := Line + 1;
               Next_Line (Text, Pos, Cursor);
            end loop;
            if Kind in Float32 | Float64 then
               Scan_Float (Text, First, Last, Value, OK);
            else
               Scan_Integer (Text, First, Last, Whole, OK);
               Value := LARGE_FLOAT (Whole);
            end if;
            if not OK then
               Fail_Data (First, "bad number '" & Text (First .. Last) & "'");
            end if;
            return Value;
         end Read_ASCII;

         function Read_Value (Kind : Scalar_Kind) return LARGE_FLOAT is
           (if Format = ASCII then Read_ASCII (Kind) else Read_Binary (Kind))
           with Inline;

         function Read_Count (P : Property) return Natural is
            Where : constant Natural := Pos;
            Count : constant LARGE_FLOAT := Read_Value (P.Count_Kind);
         begin
            --  Every item takes at least one byte: a longer list cannot
            --  be in the file.
            if Count < 0.0 or else Count > LARGE_FLOAT (Text'Length) then
               Fail_Data (Where, "bad list length "
                            & Decimal (Long_Long_Integer (Count)));
            end if;
            return Natural (Count);
         end Read_Count;

         function Read_Index (Kind : Scalar_Kind; Restart : Boolean)
           return Integer
         is
            --  A vertex index of a face or strip; -1 is a strip restart
            --  when Restart.
            Where : constant Natural := Pos;
            Value : constant LARGE_FLOAT := Read_Value (Kind);
         begin
            if Restart and then Value = -1.0 then
               return -1;
            elsif Value < 0.0 or else Value >= LARGE_FLOAT (Vertex_Total)
            then
               Fail_Data (Where, Out_Of_Range
                 ("vertex", Long_Long_Integer (Value), Vertex_Total));
            end if;
            return Integer (Value);
         end Read_Index;

         procedure Add_Triangle (First, Second, Third : Natural) is
         begin
            Data.Triangles.Append (First);
            Data.Triangles.Append (Second);
            Data.Triangles.Append (Third);
         end Add_Triangle;

         procedure Read_Polygon (P : Property) is
            --  A face: a polygon, fanned from its first corner.
            Where : constant Natural := Pos;
            Count : constant Natural := Read_Count (P);
            Start, Previous, Current : Natural := 0;
         begin
            if Count < 3 then
               Fail_Data (Where, "face with" & Count'Image
                            & " vertices (3 or more needed)");
            end if;
            for K in 1 .. Count loop
               Current := Read_Index (P.Kind, Restart => False);
               if K = 1 then
                  Start := Current;
               elsif K >= 3 then
                  Add_Triangle (Start, Previous, Current);
               end if;
               Previous := Current;
            end loop;
         end Read_Polygon;

         procedure Read_Strip (P : Property) is
            --  Triangle strips separated by -1: the K-th triangle of a
            --  strip (from 0) is its corners K, K + 1, K + 2, the first two
            --  swapped when K is odd so that all keep one orientation.
            --  Triangles with a repeated corner (the usual joints) are
            --  left out.
            Count      : constant Natural := Read_Count (P);
            In_Strip   : Natural := 0;
            A, B, C    : Integer := 0;
         begin
            for K in 1 .. Count loop
               C := Read_Index (P.Kind, Restart => True);
               if C < 0 then
                  In_Strip := 0;
               else
                  In_Strip := In_Strip + 1;
                  if In_Strip >= 3 and then A /= B and then B /= C
                    and then A /= C
                  then
                     if In_Strip mod 2 = 1 then
                        Add_Triangle (A, B, C);
                     else
                        Add_Triangle (B, A, C);
                     end if;
                  end if;
                  A := B;
                  B := C;
               end if;
            end loop;
         end Read_Strip;

         function Word_At (Where : Positive) return Interfaces.Unsigned_32
         is (Interfaces.Unsigned_32 (Character'Pos (Text (Where)))
             or Interfaces.Shift_Left
                  (Interfaces.Unsigned_32 (Character'Pos (Text (Where + 1))),
                   8)
             or Interfaces.Shift_Left
                  (Interfaces.Unsigned_32 (Character'Pos (Text (Where + 2))),
                   16)
             or Interfaces.Shift_Left
                  (Interfaces.Unsigned_32 (Character'Pos (Text (Where + 3))),
                   24))
           with Inline, Pre => Where + 3 <= Text'Last;
         --  The little-endian 32-bit word at Text (Where).

         procedure Read_Vertices_Fast (E : Element; Item : in out Natural)
           with Pre => Format = Little_Endian and then E.Kind = Vertex_Element;
         --  The common case read directly: every property a float32 and
         --  none a list.  Reads items Item + 1 .. E.Count while they are in
         --  the file and finite, leaving Item at the last one read (the
         --  general loop takes over from there, and reports what stopped
         --  this one).

         procedure Read_Vertices_Fast (E : Element; Item : in out Natural) is
            Stride : constant Natural := 4 * E.Last;
            Offset : array (Role) of Natural := [others => 0];
            With_Normals : constant Boolean :=
              Has (E, NX) and then Has (E, NY) and then Has (E, NZ);
            With_UVs : constant Boolean := Has (E, U) and then Has (E, V);

            function Value (Meaning : Role) return SMALL_FLOAT is
              (SMALL_FLOAT (To_Float_32 (Word_At (Pos + Offset (Meaning)))))
              with Inline;

            function Finite (F : SMALL_FLOAT) return Boolean is
              (F = F and then abs F <= SMALL_FLOAT'Last) with Inline;
         begin
            for I in 1 .. E.Last loop
               if E.Properties (I).Is_List
                 or else E.Properties (I).Kind /= Float32
               then
                  return;
               end if;
               Offset (E.Properties (I).Meaning) := 4 * (I - 1);
            end loop;
            while Item < E.Count and then Pos <= Text'Last
              and then Text'Last - Pos + 1 >= Stride
            loop
               declare
                  PX : constant SMALL_FLOAT := Value (X);
                  PY : constant SMALL_FLOAT := Value (Y);
                  PZ : constant SMALL_FLOAT := Value (Z);
               begin
                  exit when not (Finite (PX) and then Finite (PY)
                                 and then Finite (PZ));
                  if With_Normals then
                     exit when not (Finite (Value (NX))
                                    and then Finite (Value (NY))
                                    and then Finite (Value (NZ)));
                  end if;
                  if With_UVs then
                     exit when not (Finite (Value (U))
                                    and then Finite (Value (V)));
                  end if;
                  Data.Positions.Append (PX);
                  Data.Positions.Append (PY);
                  Data.Positions.Append (PZ);
                  if With_Normals then
                     Data.Normals.Append (Value (NX));
                     Data.Normals.Append (Value (NY));
                     Data.Normals.Append (Value (NZ));
                  end if;
                  if With_UVs then
                     Data.UVs.Append (Value (U));
                     Data.UVs.Append (Value (V));
                  end if;
               end;
               Pos := Pos + Stride;
               Item := Item + 1;
            end loop;
         end Read_Vertices_Fast;

         procedure Read_Triangles_Fast (E : Element; Item : in out Natural)
           with Pre => Format = Little_Endian and then E.Kind = Face_Element;
         --  The common case read directly: the element is only a list of
         --  uchar count and int or uint indices, and every face a
         --  triangle.  As Read_Vertices_Fast, it stops at the first face
         --  that is anything else (or out of range, or not in the file)
         --  and leaves it to the general loop.

         procedure Read_Triangles_Fast (E : Element; Item : in out Natural)
         is
            P : Property renames E.Properties (1);
            Limit : constant Interfaces.Unsigned_32 :=
              Interfaces.Unsigned_32 (Vertex_Total);
            A, B, C : Interfaces.Unsigned_32;
         begin
            if E.Last /= 1 or else P.Meaning /= Indices
              or else P.Count_Kind /= UInt8
              or else P.Kind not in Int32 | UInt32
            then
               return;
            end if;
            while Item < E.Count and then Pos <= Text'Last
              and then Text'Last - Pos + 1 >= 13
              and then Text (Pos) = Character'Val (3)
            loop
               --  As unsigned, a negative int is above Limit too.
               A := Word_At (Pos + 1);
               B := Word_At (Pos + 5);
               C := Word_At (Pos + 9);
               exit when A >= Limit or else B >= Limit or else C >= Limit;
               Data.Triangles.Append (Natural (A));
               Data.Triangles.Append (Natural (B));
               Data.Triangles.Append (Natural (C));
               Pos := Pos + 13;
               Item := Item + 1;
            end loop;
         end Read_Triangles_Fast;

         procedure Read_Element (E : Element) is
            Values : array (Role) of LARGE_FLOAT := [others => 0.0];
            With_Normals : constant Boolean :=
              E.Kind = Vertex_Element
              and then Has (E, NX) and then Has (E, NY) and then Has (E, NZ);
            With_UVs : constant Boolean :=
              E.Kind = Vertex_Element and then Has (E, U) and then Has (E, V);
            Done : Natural := 0;
            --  The items read by a fast path.
         begin
            --  Room for what the header announces (no more than the file
            --  can hold), so that the vectors do not grow by copies.
            if E.Kind = Vertex_Element then
               Data.Positions.Reserve_Capacity
                 (Ada.Containers.Count_Type
                    (3 * Natural'Min (E.Count, Text'Length)));
               if With_Normals then
                  Data.Normals.Reserve_Capacity
                    (Ada.Containers.Count_Type
                       (3 * Natural'Min (E.Count, Text'Length)));
               end if;
               if With_UVs then
                  Data.UVs.Reserve_Capacity
                    (Ada.Containers.Count_Type
                       (2 * Natural'Min (E.Count, Text'Length)));
               end if;
               if Format = Little_Endian then
                  Read_Vertices_Fast (E, Done);
               end if;
            elsif E.Kind = Face_Element then
               Data.Triangles.Reserve_Capacity
                 (Data.Triangles.Length + Ada.Containers.Count_Type
                    (3 * Natural'Min (E.Count, Text'Length)));
               if Format = Little_Endian then
                  Read_Triangles_Fast (E, Done);
               end if;
            end if;
            for Item in Done + 1 .. E.Count loop
               Current_Item := Item;
               for I in 1 .. E.Last loop
                  declare
                     P     : Property renames E.Properties (I);
                     Where : constant Natural := Pos;
                  begin
                     if P.Meaning = Indices then
                        if E.Kind = Strip_Element then
                           Read_Strip (P);
                        else
                           Read_Polygon (P);
                        end if;
                     elsif P.Is_List then
                        for K in 1 .. Read_Count (P) loop
                           Values (Other) := Read_Value (P.Kind);
                        end loop;
                     else
                        Values (P.Meaning) := Read_Value (P.Kind);
                        if P.Meaning /= Other
                          and then not
                            (Values (P.Meaning) = Values (P.Meaning)
                             and then Fits_Single (Values (P.Meaning)))
                        then
                           Fail_Data (Where, "bad coordinate (not a finite"
                                      & " single-precision number)");
                        end if;
                     end if;
                  end;
               end loop;
               if E.Kind = Vertex_Element then
                  Data.Positions.Append (SMALL_FLOAT (Values (X)));
                  Data.Positions.Append (SMALL_FLOAT (Values (Y)));
                  Data.Positions.Append (SMALL_FLOAT (Values (Z)));
                  if With_Normals then
                     Data.Normals.Append (SMALL_FLOAT (Values (NX)));
                     Data.Normals.Append (SMALL_FLOAT (Values (NY)));
                     Data.Normals.Append (SMALL_FLOAT (Values (NZ)));
                  end if;
                  if With_UVs then
                     Data.UVs.Append (SMALL_FLOAT (Values (U)));
                     Data.UVs.Append (SMALL_FLOAT (Values (V)));
                  end if;
               end if;
            end loop;
         end Read_Element;

         Has_Format : Boolean := False;
      begin
         --  The header.
         Line := 1;
         if Text'Length = 0 then
            Fail_Header ("not a PLY file (the first line is not 'ply')");
         end if;
         Next_Line (Text, Pos, Cursor);
         Next_Token (Text, Cursor, F, L);
         if Text (F .. L) /= "ply" then
            Fail_Header ("not a PLY file (the first line is not 'ply')");
         end if;
         loop
            if not Next_Keyword (Text, Pos, Line, Cursor, F, L) then
               Fail_Header ("no 'end_header' line");
            end if;
            exit when Text (F .. L) = "end_header";
            if (for some C of Text (F .. L) =>
                  Character'Pos (C) not in 32 .. 126)
            then
               Fail_Header ("no 'end_header' line");
            end if;
            Has_Format := Has_Format or else Text (F .. L) = "format";
            Read_Header_Line;
         end loop;
         if not Has_Format then
            Fail_Header ("no 'format' line");
         elsif not Has_Vertex then
            Fail_Header ("no 'vertex' element");
         end if;
         for I in 1 .. Element_Count loop
            declare
               E : Element renames Elements (I);
            begin
               case E.Kind is
                  when Vertex_Element =>
                     for R in X .. Z loop
                        if not Has (E, R) then
                           Fail_At_Line
                             (Path, E.Line, "bad header: element 'vertex'"
                              & " has no '"
                              & Ada.Characters.Handling.To_Lower (R'Image)
                              & "' property");
                        end if;
                     end loop;
                  when Face_Element | Strip_Element =>
                     if not Has (E, Indices) then
                        Fail_At_Line
                          (Path, E.Line, "bad header: element '"
                           & Element_Name (E)
                           & "' has no 'vertex_indices' list");
                     end if;
                  when Other_Element =>
                     null;
               end case;
            end;
         end loop;

         --  The counts against the limit, the file's size and memory,
         --  before anything is allocated.
         declare
            Left   : constant Long_Long_Integer :=
              Long_Long_Integer (Text'Last) - Long_Long_Integer (Pos) + 1;
            --  The bytes after the header.
            Needed : Long_Long_Integer := 0;
            Memory : Long_Long_Integer := 0;
            Record_Size : Long_Long_Integer;
         begin
            for I in 1 .. Element_Count loop
               declare
                  E : Element renames Elements (I);
                  Count : constant Long_Long_Integer :=
                    Long_Long_Integer (E.Count);
               begin
                  --  The smallest record: in ascii, one character and a
                  --  separator per property; in binary, every scalar and
                  --  every list's count (the list may be empty).
                  Record_Size := 0;
                  for J in 1 .. E.Last loop
                     Record_Size := Record_Size
                       + (if Format = ASCII then 2
                          elsif E.Properties (J).Is_List
                          then Long_Long_Integer
                                 (Kind_Size (E.Properties (J).Count_Kind))
                          else Long_Long_Integer
                                 (Kind_Size (E.Properties (J).Kind)));
                  end loop;
                  Needed := Needed + Count * Record_Size;
                  if Needed - (if Format = ASCII then 1 else 0) > Left then
                     Fail_At_Line
                       (Path, E.Line, "element '" & Element_Name (E)
                        & "' declares" & E.Count'Image & " items, which"
                        & " need at least" & Needed'Image & " bytes (with"
                        & " the elements before it), but the file has"
                        & Left'Image & " bytes after its header");
                  end if;
                  if E.Kind /= Other_Element
                    and then Limits.Exceeds (Limits.Mesh_Elements, Count)
                  then
                     Fail_At_Line
                       (Path, E.Line, "element '" & Element_Name (E)
                        & "' declares" & E.Count'Image & " items, more than"
                        & " the limit of"
                        & Limits.Value (Limits.Mesh_Elements)'Image & "; "
                        & Limits.Hint (Limits.Mesh_Elements));
                  end if;
                  --  Positions, normals, UVs as 64-bit floats, a triangle
                  --  (at least one per face) as three 32-bit indices.
                  Memory := Memory + Count
                    * (case E.Kind is
                          when Vertex_Element => 64,
                          when Face_Element | Strip_Element => 12,
                          when Other_Element => 0);
               end;
            end loop;
            if Limits.Exceeds (Limits.Memory_Bytes, Memory) then
               Fail_At_Line
                 (Path, Elements (1).Line, "the mesh needs about"
                  & Memory'Image & " bytes of memory, more than the limit"
                  & " of" & Limits.Value (Limits.Memory_Bytes)'Image & "; "
                  & Limits.Hint (Limits.Memory_Bytes));
            end if;
         end;

         --  The data.
         Cursor := (Next => Pos, Last => Pos - 1);
         for I in 1 .. Element_Count loop
            Current_Element := I;
            Read_Element (Elements (I));
         end loop;
      end Parse;
   begin
      Read_Mapped (Path, Parse'Access);
   end Load_PLY;

   ----------
   -- Load --
   ----------

   protected Load_Time is
      procedure Add (Seconds : Duration);
      function Total return Duration;
   private
      Sum : Duration := 0.0;
   end Load_Time;
   --  The time of every Load so far.

   protected body Load_Time is
      procedure Add (Seconds : Duration) is
      begin
         Sum := Sum + Seconds;
      end Add;

      function Total return Duration is (Sum);
   end Load_Time;

   function Total_Load_Seconds return Duration is (Load_Time.Total);

   procedure Load
     (Path      : String;
      Data      : out Objects.Meshes.Mesh_Data;
      Materials : out Material_Vectors.Vector;
      Stats     : out Load_Statistics)
   is
      use type Ada.Real_Time.Time;
      Start     : constant Ada.Real_Time.Time := Ada.Real_Time.Clock;
      Extension : constant String := Extension_Of (Path);
      Libraries : Name_Vectors.Vector;

      function Elapsed return Duration is
        (Ada.Real_Time.To_Duration (Ada.Real_Time.Clock - Start));
   begin
      Data.Positions.Clear;
      Data.Normals.Clear;
      Data.UVs.Clear;
      Data.Triangles.Clear;
      Data.Slots.Clear;
      Materials.Clear;
      if Extension = "obj" then
         Load_OBJ (Path, Data, Materials, Libraries);
      elsif Extension = "ply" then
         Load_PLY (Path, Data);
      else
         raise Mesh_Error with Path & ": unknown mesh format (expected .obj"
           & " or .ply)";
      end if;
      if Triangle_Count (Data) = 0 then
         raise Mesh_Error with Path & ": empty mesh (no triangles)";
      end if;
      Stats := (Vertices  => Vertex_Count (Data),
                Triangles => Triangle_Count (Data),
                Seconds   => Elapsed,
                Libraries => Libraries);
      Load_Time.Add (Stats.Seconds);
   exception
      when others =>
         Load_Time.Add (Elapsed);
         raise;
   end Load;

end M_Dart.Mesh_Files;
