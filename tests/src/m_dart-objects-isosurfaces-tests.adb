with Ada.Exceptions;
with Ada.Numerics.Generic_Elementary_Functions;
with AUnit.Test_Cases;      use AUnit.Test_Cases;
with M_Dart.Objects.Spheres;
with M_Dart.Scenes;
with M_Dart.Scene_Files;
with Test_Support;          use Test_Support;
with Shape_Checks;          use Shape_Checks;

package body M_Dart.Objects.Isosurfaces.Tests is

   use AUnit.Test_Cases.Registration;

   package Elementary is
     new Ada.Numerics.Generic_Elementary_Functions (LARGE_FLOAT);
   use Elementary;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Isosurfaces"));

   function C (X : LARGE_FLOAT) return Instruction is ((Push_Constant, X));
   function Op (O : Opcode) return Instruction is ((O, 0.0));

   Sphere_Code : constant Program :=
     [Op (Push_X), Op (Push_X), Op (Multiply), Op (Push_Y), Op (Push_Y),
      Op (Multiply), Op (Add), Op (Push_Z), Op (Push_Z), Op (Multiply),
      Op (Add)];
   --  x*x + y*y + z*z.

   Cube : constant Bounding_Box :=
     Make (P (-1.5, -1.5, -1.5), P (1.5, 1.5, 1.5));

   procedure Test_Machine (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Src : Random_Source := Make (951);
      --  sin (x) * pow (y, 2) - min (z, x) / atan2 (y, 2) + sqrt (abs z)
      Code : constant Program :=
        [Op (Push_X), Op (Sin), Op (Push_Y), C (2.0), Op (Pow), Op (Multiply),
         Op (Push_Z), Op (Push_X), Op (Min), Op (Push_Y), C (2.0),
         Op (Atan2), Op (Divide), Op (Subtract), Op (Push_Z),
         Op (Abs_Value), Op (Sqrt), Op (Add)];
   begin
      Assert (Stack_Need (Code) = 4, "stack need" & Stack_Need (Code)'Image);
      Assert (Stack_Need ([Op (Add)]) = -1, "an empty stack");
      Assert (Stack_Need ([Op (Push_X), Op (Push_Y)]) = -1, "two results");
      for I in 1 .. 200 loop
         declare
            X, Y, Z : LARGE_FLOAT;
         begin
            Uniform (Src, -3.0, 3.0, X);
            Uniform (Src, -3.0, 3.0, Y);
            Uniform (Src, -3.0, 3.0, Z);
            Assert_Near
              (Evaluate (Code, P (X, Y, Z)),
               Sin (X) * Y * Y - LARGE_FLOAT'Min (Z, X) / Arctan (Y, 2.0)
               + Sqrt (abs Z), 1.0E-12, "point" & I'Image);
         end;
      end loop;
      --  Outside the domains: total, no exception.
      Assert (Evaluate ([C (1.0), C (0.0), Op (Divide)], Origin)
              = LARGE_FLOAT'Last, "1 / 0");
      Assert (Evaluate ([C (-4.0), Op (Sqrt)], Origin) = 2.0, "sqrt (-4)");
      Assert (Evaluate ([C (-2.0), C (0.5), Op (Pow)], Origin) = 0.0,
              "pow (-2, 0.5)");
      Assert (Evaluate ([C (0.0), Op (Log)], Origin) < -1.0E299, "log 0");
   end Test_Machine;

   procedure Test_Sphere (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  |grad f| = 2 |p| <= 2 sqrt (3 · 1.5²) = 5.2 in the cube.
      Iso    : constant Object_Access := Create (Sphere_Code, 1.0, Cube, 5.2);
      Ball   : constant Object_Access := Spheres.Create;
      Src    : Random_Source := Make (952);
      Hits   : Natural := 0;
   begin
      Expect_Hit (Iso, Make_Ray (P (0.0, 0.0, 5.0), V (0.0, 0.0, -1.0)),
                  4.0, P (0.0, 0.0, 1.0), N (0.0, 0.0, 1.0), "down z",
                  Tolerance => 1.0E-6);
      for I in 1 .. 2_000 loop
         declare
            R      : constant Ray := Random_Ray (Src, Origin, 1.0);
            H1, H2 : Hit_Record;
            A      : constant Boolean :=
              Iso.Intersect (R, Ray_Epsilon, Infinity, H1);
            B      : constant Boolean :=
              Ball.Intersect (R, Ray_Epsilon, Infinity, H2);
            Where  : constant String := "ray" & I'Image;
         begin
            if A and B then
               Hits := Hits + 1;
               Assert_Near (H1.T, H2.T, 1.0E-6, Where & ": t");
               Assert_Near (H1.Normal, H2.Normal, 1.0E-5, Where & ": normal");
               Check_Record (H1, R, Where);
            elsif A /= B then
               --  Only a ray grazing the sphere may differ.
               declare
                  W : constant Vector3D := R.Origin - Origin;
                  D : constant Vector3D := Normalize (R.Direction);
                  Closest : constant LARGE_FLOAT :=
                    Length (W - D * (W * D));
               begin
                  Assert (abs (Closest - 1.0) < 1.0E-6, Where
                          & ": the isosurface " & (if A then "hits" else
                            "misses") & " where the sphere does not");
               end;
            end if;
         end;
      end loop;
      Assert (Hits > 500, "too few hits:" & Hits'Image);
      Check_Crossings (Iso, 953, 300, 1.0, "sphere isosurface");
   end Test_Sphere;

   procedure Test_Clipped (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      --  f = y, threshold 0: the half-space y < 0, clipped by [-1, 1]³.
      Half : constant Object_Access :=
        Create ([Op (Push_Y)], 0.0,
                Make (P (-1.0, -1.0, -1.0), P (1.0, 1.0, 1.0)), 1.0);
   begin
      Expect_Hit (Half, Make_Ray (P (0.2, 3.0, 0.1), V (0.0, -1.0, 0.0)),
                  3.0, P (0.2, 0.0, 0.1), N (0.0, 1.0, 0.0), "the plane",
                  Tolerance => 1.0E-9);
      Expect_Hit (Half, Make_Ray (P (-4.0, -0.5, 0.0), V (1.0, 0.0, 0.0)),
                  3.0, P (-1.0, -0.5, 0.0), N (-1.0, 0.0, 0.0),
                  "the box's face", Tolerance => 1.0E-9);
      Expect_Crossings (Half, Make_Ray (P (-4.0, -0.5, 0.0),
                                        V (1.0, 0.0, 0.0)),
                        [3.0, 5.0], "through the box", 1.0E-9);
      Check_Crossings (Half, 961, 300, 1.0, "clipped half-space");
   end Test_Clipped;

   ------------------
   -- Scene files  --
   ------------------

   procedure Expect_Error (Text : String; Message : String) is
      W : Scenes.World;
   begin
      Scene_Files.Load_String (Text, "t.mdart", W);
      Assert (False, "no error for: " & Text & "; expected: " & Message);
   exception
      when E : Scene_Files.Scene_Error =>
         Assert (Ada.Exceptions.Exception_Message (E) = Message,
                 "for: " & Text & ASCII.LF & "   expected: " & Message
                 & ASCII.LF & "   got:      "
                 & Ada.Exceptions.Exception_Message (E));
   end Expect_Error;

   procedure Test_Scenes (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      W   : Scenes.World;
      Hit : Hit_Record;
   begin
      --  A sphere of radius r = 0.8 (a let value) moved by translate.
      Scene_Files.Load_String
        ("let r = 0.8" & ASCII.LF
         & "isosurface { function x*x + y*y + z*z - r*r + 1  threshold 1"
         & "  bounds box { min -1 max 1 }  lipschitz 4  translate (0, 2, 0)"
         & " }", "t.mdart", W);
      Assert (W.Root.Intersect (Make_Ray (P (0.0, 2.0, 5.0),
                                          V (0.0, 0.0, -1.0)),
                                0.0, Infinity, Hit), "no hit");
      Assert_Near (Hit.T, 4.2, 1.0E-6, "t");
      Assert_Near (Hit.Normal, N (0.0, 0.0, 1.0), 1.0E-5, "normal");
      --  A torus twisted about y, every function of the language.
      Scene_Files.Load_String
        ("isosurface { function pow (sqrt (pow (x * cos (y) - z * sin (y), 2)"
         & " + pow (x * sin (y) + z * cos (y), 2)) - 1, 2) + y * y"
         & " + 0 * (tan (0) + asin (0) + acos (1) + atan (0) + atan2 (0, 1)"
         & " + abs (0) + min (0, 1, 2) + max (0, 0) + exp (0) - log (1)"
         & " + floor (0.5) + ceil (-0.5) + radians (0) + degrees (0) + pi)"
         & "  threshold 0.0625  bounds box { min (-1.5, -0.5, -1.5) max"
         & " (1.5, 0.5, 1.5) }  lipschitz 4 }", "t.mdart", W);
      Assert (W.Root.Intersect (Make_Ray (P (5.0, 0.0, 0.0),
                                          V (-1.0, 0.0, 0.0)),
                                0.0, Infinity, Hit), "torus: no hit");
      Assert_Near (Hit.T, 3.75, 1.0E-6, "torus: t");
      Expect_Error ("isosurface { function x threshold 0 }",
                    "t.mdart:1:1: error: the isosurface needs 'lipschitz N':"
                    & " a bound on how fast its function changes (|f(p) - "
                    & "f(q)| <= N |p - q| within its bounds), which the ray "
                    & "marching relies on");
      Expect_Error ("isosurface { lipschitz 1 }",
                    "t.mdart:1:1: error: the isosurface needs 'function "
                    & "EXPRESSION' (an expression in x, y and z)");
      Expect_Error ("isosurface { function x + w  lipschitz 1 }",
                    "t.mdart:1:27: error: unknown name 'w' in the "
                    & "isosurface's function (its variables are x, y and z)"
                    & " (did you mean 'x'?)");
      Expect_Error ("isosurface { function (x, y)  lipschitz 1 }",
                    "t.mdart:1:25: error: the function of an isosurface is "
                    & "a number of x, y and z: it has no vectors");
      Expect_Error ("isosurface { function atan2 (x)  lipschitz 1 }",
                    "t.mdart:1:23: error: atan2 takes 2 arguments, not 1");
      Expect_Error ("isosurface { function x  lipschitz 0 }",
                    "t.mdart:1:36: error: 'lipschitz' must be positive, "
                    & "not 0");
      Expect_Error ("isosurface { function x  lipschitz 1  bounds box { min"
                    & " 1 max 0 } }",
                    "t.mdart:1:46: error: the bounds' 'min' (1, 1, 1) must "
                    & "be below its 'max' (0, 0, 0) on every axis");
   end Test_Scenes;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Machine'Access,
                        "Isosurfaces: the stack machine against Ada");
      Register_Routine (T, Test_Sphere'Access,
                        "Isosurfaces: x² + y² + z² = 1 against the sphere");
      Register_Routine (T, Test_Clipped'Access,
                        "Isosurfaces: a solid clipped by its box is closed");
      Register_Routine (T, Test_Scenes'Access,
                        "Isosurfaces: scene syntax and errors");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Objects.Isosurfaces.Tests;
