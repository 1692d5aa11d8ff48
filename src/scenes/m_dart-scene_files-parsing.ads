with Ada.Containers.Indefinite_Hashed_Maps;
with Ada.Containers.Indefinite_Hashed_Sets;
with Ada.Containers.Indefinite_Vectors;
with Ada.Containers.Vectors;
with Ada.Strings.Hash;
with M_Dart.StdTypes;       use M_Dart.StdTypes;
with M_Dart.Math3D;         use M_Dart.Math3D;
with M_Dart.Colors;         use M_Dart.Colors;
with M_Dart.Rays;           use M_Dart.Rays;
with M_Dart.Objects;
with M_Dart.Scenes;
with M_Dart.Scene_Files.Lexer; use M_Dart.Scene_Files.Lexer;

--  The parser's state and the parts every statement uses: the token
--  cursor, messages, the evaluation of expressions (docs/scene-format.md,
--  section 3) and the one namespace of `let`, `material`, `texture` and
--  `define` names.  The statements themselves are in the children
--  (Statements, Shapes, Looks, Setup).
--
--  Expressions are evaluated as they are parsed: a `for` loop parses its
--  body once per pass, with the loop variable bound to the pass's value.

private package M_Dart.Scene_Files.Parsing is

   ------------
   -- Values --
   ------------

   subtype Value_Size is Positive range 1 .. 3;
   --  The number of components of a value.

   type Value is record
      Size    : Value_Size := 1;
      --  1: a number (in X), 2: a pair (X, Y), 3: a vector (X, Y, Z).
      X, Y, Z : LARGE_FLOAT := 0.0;
   end record;
   --  What an expression evaluates to; every component is finite.

   function Number_Value (N : LARGE_FLOAT) return Value is
     ((Size => 1, X => N, Y => 0.0, Z => 0.0));
   --  The number N as a value.

   function Image (N : LARGE_FLOAT) return String;
   --  A short decimal form for messages: "3", "-0.25", "1.5e-07".
   function Image (V : Value) return String;
   --  "3", "(1, 2)", "(1, 2, 3)".

   -------------
   -- Symbols --
   -------------

   type Symbol_Kind is
     (Value_Symbol, Material_Symbol, Texture_Symbol, Object_Symbol);
   --  What a name stands for: a `let` or `for` value, a material, a
   --  texture or a `define`d object.

   type Symbol is record
      Kind     : Symbol_Kind := Value_Symbol;
      Val      : Value;
      --  Value_Symbol (a `let` or a `for` variable).
      Material : Material_Id := No_Material;
      --  Material_Symbol.
      Texture  : Natural := 0;
      --  Texture_Symbol: its M_Dart.Textures.Texture_Id in the world's
      --  table.
      Object   : Objects.Object_Access;
      --  Object_Symbol (a `define`).
      Where    : Positive := 1;
      --  The token that named it in its definition.
   end record;

   package Symbol_Maps is new Ada.Containers.Indefinite_Hashed_Maps
     (String, Symbol, Ada.Strings.Hash, "=");
   --  The namespace: every defined name and what it stands for.
   package Name_Vectors is new Ada.Containers.Indefinite_Vectors
     (Positive, String);
   --  Names in order.
   package Name_Sets is new Ada.Containers.Indefinite_Hashed_Sets
     (String, Ada.Strings.Hash, "=");
   --  Sets of strings (the warnings given).

   type Placed_Object is record
      Object   : Objects.Object_Access;
      At_Token : Positive := 1;
      --  The token of its kind, for messages about it.
   end record;

   package Object_Lists is
     new Ada.Containers.Vectors (Positive, Placed_Object);
   --  The objects of a block (the scene, a group, a CSG) as they are read.

   package Seen_Maps is new Ada.Containers.Indefinite_Hashed_Maps
     (String, Positive, Ada.Strings.Hash, "=");
   --  The parameters of one block given so far, with their tokens.

   ------------
   -- Parser --
   ------------

   --  The most passes of `for` bodies, all loops together, in one scene,
   --  and the deepest nesting of expressions, objects, loops and textures
   --  are M_Dart.Limits.Loop_Passes and .Nesting_Depth.

   type Parser is limited record
      Stream      : Token_Stream;
      Pos         : Positive := 1;
      --  The current token.
      World       : Scenes.World;
      Symbols     : Symbol_Maps.Map;
      Defined     : Name_Vectors.Vector;
      --  The names of Symbols in the order of their definition, so that a
      --  loop pass can forget its own.
      Warned      : Name_Sets.Set;
      --  Warnings already given (a loop gives each one once).
      Settings_At, Camera_At, Environment_At : Natural := 0;
      --  The tokens of the statements that may appear once (0: none yet).
      Passes      : Natural := 0;
      Depth       : Natural := 0;
      Time        : Animation_Time;
      --  The values of the predefined names `clock` and `frame`.
   end record;

   ----------------
   -- Word lists --
   ----------------

   --  The parser names its sets of words (parameters, kinds, choices) by
   --  strings of names separated by spaces.

   procedure For_Each_Word
     (List : String; Action : not null access procedure (Word : String));
   --  Call Action with each name of List, in order.
   function Word_Number (List, Word : String) return Natural;
   --  The place of Word in List (1 for the first name), 0 if it is not one.
   function Contains_Word (List, Word : String) return Boolean;
   --  Whether Word is one of the names of List.

   ------------
   -- Tokens --
   ------------

   function Current (P : Parser) return Token is
     (P.Stream.Tokens.Element (P.Pos));
   --  The current token.
   function Kind (P : Parser) return Token_Kind is (Current (P).Kind);
   --  Its kind.
   function Peek_Kind (P : Parser; Ahead : Positive := 1) return Token_Kind;
   --  The kind of the token Ahead places after the current one
   --  (End_Of_Input past the end).
   procedure Advance (P : in out Parser);
   --  To the next token (never past End_Of_Input).

   function Text (P : Parser; Index : Positive) return String;
   --  The text of the identifier or string at Index ("" otherwise).
   function Current_Text (P : Parser) return String is (Text (P, P.Pos));
   --  The text of the current token.
   function Is_Word (P : Parser; Word : String) return Boolean;
   --  Whether the current token is the identifier Word.
   function Is_Word_At (P : Parser; Index : Positive; Word : String)
     return Boolean;
   --  Whether the token at Index is the identifier Word.

   function Describe (P : Parser; Index : Positive) return String;
   --  The token at Index for messages: "'radius'", "'('", "the number 3",
   --  "the string ""x""", "the end of the file".

   procedure Expect (P : in out Parser; K : Token_Kind; Context : String);
   --  Consume a token of kind K, else fail with "expected 'K' Context, got
   --  ...".
   function Expect_Identifier (P : in out Parser; What : String)
     return String;
   --  Consume an identifier and return its text, else fail "expected
   --  What, got ...".

   --------------
   -- Messages --
   --------------

   procedure Fail (P : Parser; Index : Positive; Message : String)
     with No_Return;
   --  Raise Scene_Error "FILE:LINE:COL: error: Message" at the token.
   procedure Fail_Here (P : Parser; Message : String) with No_Return;
   --  At the current token.
   procedure Warn (P : in out Parser; Index : Positive; Message : String);
   --  Add "FILE:LINE:COL: warning: Message" to World.Warnings, once.

   function Line_Of (P : Parser; Index : Positive; From : Positive)
     return String;
   --  Where the token at Index is, for a message about the token at From:
   --  "line 3" in the same file, else "FILE:3".

   function Suggestion (Word : String; Candidates : String) return String;
   --  " (did you mean 'X'?)" with X the candidate closest to Word by edit
   --  distance (transpositions count once), when it is close enough; ""
   --  otherwise.  Candidates: names separated by spaces.

   function Suggestion
     (Word : String; Candidates : Name_Vectors.Vector) return String;

   function Closest (Word : String; Candidates : String) return String;
   --  The candidate Suggestion would name, or "".

   procedure Once
     (P : Parser; Seen : in out Seen_Maps.Map; Name : String;
      Index : Positive);
   --  Record that the parameter Name was given at Index; fail if it was
   --  given before ("'radius' is given twice (first at line 3)").

   function Block_Open (P : in out Parser; What : String) return Positive;
   --  At the identifier that names a block's kind: consume it and the '{'
   --  that must follow, and return the kind's token.
   function Block_Continues (P : Parser; Opened : Positive; What : String)
     return Boolean;
   --  False at the '}' that ends the block opened at Opened; fail at the
   --  end of the file ("missing '}': the What at line 3 is not closed").
   function Parameter_Name (P : in out Parser; What : String) return String;
   --  Consume the identifier that names a parameter of What.
   procedure Unknown_Parameter
     (P : Parser; Index : Positive; What : String; Valid : String)
     with No_Return;
   --  "unknown parameter 'x' for What (did you mean 'y'?)": Valid lists
   --  the parameters, separated by spaces.

   function No_Other_Parameter
     (P : in out Parser; Name : String; Name_At : Positive) return Boolean;
   --  False: the default for a block that has no parameters beyond its
   --  Valid ones (see Parameters).

   generic
      with procedure Own
        (P : in out Parser; Name : String; Name_At : Positive);
      --  Read the value of Name, one of the block's Valid parameters,
      --  already checked to be given once; Name_At is its token.
      with function Other
        (P : in out Parser; Name : String; Name_At : Positive)
         return Boolean is No_Other_Parameter;
      --  For a Name outside Valid: read its value and return True, or
      --  return False for an unknown parameter.
   procedure Parameters
     (P      : in out Parser;
      Opened : Positive;
      What   : String;
      A_What : String;
      Valid  : String;
      Seen   : in out Seen_Maps.Map;
      Listed : String := "");
   --  The loop every block of parameters follows: from the current token
   --  (after the block's '{') through its closing '}', each parameter
   --  name (Parameter_Name (P, What)) then its value, read by Own or
   --  Other.  Opened: the token that opened the block, What its name in
   --  messages ("the What at line 3 is not closed").  A name neither Own
   --  nor Other reads fails with "unknown parameter 'x' for A_What (did
   --  you mean 'y'?)", the suggestion taken from Listed ("": Valid).  Seen
   --  records the parameters given, for the caller's own checks.

   procedure Check_Only_One
     (P : Parser; First_At : Natural; This_Is, One, Has : String);
   --  At a statement a scene may have once (settings, camera,
   --  environment), whose first is at First_At (0: none yet): fail if this
   --  is not the first ("the scene has Has already (at line 3)"), or if it
   --  is the first met again by a later pass of a loop ("This_Is in a loop
   --  that makes more than one pass: a scene has at most one One").

   procedure Ignore (X : LARGE_FLOAT) is null;
   procedure Ignore (V : Vector3D) is null;
   procedure Ignore (C : RGB_Color) is null;
   procedure Ignore (S : String) is null;
   --  For a value read and checked but not rendered yet, as in
   --  Ignore (Positive_Number (P, Name)).

   generic
      with procedure Item (P : in out Parser; Number : Positive);
   procedure List (P : in out Parser; Name : String);
   --  `[ item, item, ... ]` (a trailing comma allowed) for the parameter
   --  Name: Item is called at the start of each item with its number.

   function File_Exists (Path : String) return Boolean;
   --  Whether Path names an ordinary file (False for any name the system
   --  refuses).

   function Path_Of (P : Parser; Index : Positive; Written : String)
     return String;
   --  The file name Written, found in the file of the token Index,
   --  resolved from that file's folder.

   -----------------
   -- Expressions --
   -----------------

   function Starts_Value (P : Parser) return Boolean;
   --  Whether the current token can begin an expression: a number, '(',
   --  '-', pi, a function or a value name.

   function Expression (P : in out Parser) return Value;
   --  The full expression at the current token.
   function Term (P : in out Parser) return Value;
   --  A single operand: a number, name, call or parenthesized expression,
   --  with an optional unary minus.  Parameters that take two values in a
   --  row read the first as a term, so `rotate axis (0, 1, 0) -30` is
   --  the axis and -30, not their difference.

   function Number (P : in out Parser; Name : String) return LARGE_FLOAT;
   --  An expression that must be a number; Name (the parameter) is used
   --  in messages.
   function Number_Term (P : in out Parser; Name : String)
     return LARGE_FLOAT;
   --  The same for a single term.
   function Positive_Number (P : in out Parser; Name : String)
     return LARGE_FLOAT;
   --  A number > 0.
   function Non_Negative (P : in out Parser; Name : String)
     return LARGE_FLOAT;
   --  A number >= 0.
   function Whole_Number
     (P : in out Parser; Name : String; Low, High : LARGE_FLOAT;
      As_Term : Boolean := False) return LARGE_FLOAT;
   --  An integral number in Low .. High.
   function Vector (P : in out Parser; Name : String;
                    As_Term : Boolean := False) return Vector3D;
   --  An expression that must be a 3-vector; a number n means (n, n, n).
   function Point (P : in out Parser; Name : String) return Point3D;
   --  A vector seen as a point.
   function Nonzero_Vector (P : in out Parser; Name : String;
                            As_Term : Boolean := False) return Vector3D;
   --  A vector with at least one non-zero component.
   function Pair (P : in out Parser; Name : String) return Value;
   --  An expression that must be a pair (u, v); a number n means (n, n).
   function Boolean_Value (P : in out Parser; Name : String) return Boolean;
   --  `true` or `false`.
   function String_Value (P : in out Parser; Name : String) return String;
   --  A string literal.
   function Choice (P : in out Parser; Name : String; Choices : String)
     return String;
   --  An identifier among Choices (names separated by spaces).

   ----------------
   -- Namespace  --
   ----------------

   procedure Check_New_Name
     (P : Parser; Index : Positive; For_Value : Boolean := False);
   --  Fail unless the identifier at Index may be defined: not reserved,
   --  not yet defined ("redefinition of 'x': it is already defined at
   --  line 3").  The names of functions are reserved For_Value (a `let` or
   --  `for` name) only: a material may be called `floor`.
   function New_Name (P : in out Parser; For_Value : Boolean := False)
     return Positive;
   --  At the keyword of a statement that defines a name (let, for,
   --  material, texture, define): consume it and the name, which must be
   --  new (Check_New_Name), and return the name's token.
   procedure Expect_Kind
     (P : Parser; Kinds : String; Expected : String; Hint : String := "");
   --  Fail unless the current token is one of the names of Kinds:
   --  "expected Expected, got ... (did you mean 'x'?)Hint".
   procedure Define (P : in out Parser; Index : Positive; S : Symbol);
   --  Check_New_Name, then bind the name at Index to S (S.Where := Index).
   function Mark (P : Parser) return Natural;
   --  The number of names defined so far.
   procedure Release (P : in out Parser; To : Natural);
   --  Forget the names defined after Mark returned To.
   function Names_Of (P : Parser; K : Symbol_Kind) return Name_Vectors.Vector;
   --  The defined names of kind K, for suggestions.

   procedure Enter (P : in out Parser);
   --  One level deeper (an expression, object, loop or texture); fail
   --  beyond Limits.Nesting_Depth.
   function Enter_Level (P : in out Parser) return Boolean;
   --  Enter, as a function for declarations (returns True).
   procedure Leave (P : in out Parser);
   --  Back one level.

   function Finite (X : LARGE_FLOAT) return Boolean is
     (abs X <= LARGE_FLOAT'Last);
   --  Neither infinite nor NaN.

end M_Dart.Scene_Files.Parsing;
