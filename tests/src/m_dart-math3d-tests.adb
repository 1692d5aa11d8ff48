with AUnit.Test_Cases; use AUnit.Test_Cases;
with AUnit.Assertions;
with Test_Support;     use Test_Support;

package body M_Dart.Math3D.Tests is

   use AUnit.Test_Cases.Registration;

   type Case_Type is new Test_Case with null record;
   type Test_Case_Access is access all Case_Type;
   overriding procedure Register_Tests (T : in out Case_Type);
   overriding function Name (T : Case_Type) return AUnit.Message_String;

   overriding function Name (T : Case_Type) return AUnit.Message_String is
     (AUnit.Format ("Math3D"));

   Exact : constant := 0.0;

   procedure Test_Constructors (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      P : constant Point3D  := ConstructPoint3D (1.0, -2.0, 3.5);
      V : constant Vector3D := ConstructVector3D (4.0, 5.0, -6.0);
      N : constant Normal3D := ConstructNormal3D (0.0, 1.0, 0.0);
      Q : constant Point2D  := ConstructPoint2D (0.25, 0.75);
   begin
      Assert_Near (GetX (P), 1.0, Exact, "GetX point");
      Assert_Near (GetY (P), -2.0, Exact, "GetY point");
      Assert_Near (GetZ (P), 3.5, Exact, "GetZ point");
      Assert_Near (GetX (V), 4.0, Exact, "GetX vector");
      Assert_Near (GetY (V), 5.0, Exact, "GetY vector");
      Assert_Near (GetZ (V), -6.0, Exact, "GetZ vector");
      Assert_Near (GetY (N), 1.0, Exact, "GetY normal");
      Assert_Near (GetX (Q), 0.25, Exact, "GetX 2-D");
      Assert_Near (GetY (Q), 0.75, Exact, "GetY 2-D");
      Assert_Near (Get (P, Z_Axis), 3.5, Exact, "Get axis");
      Assert_Near (Get (V, X_Axis), 4.0, Exact, "Get axis vector");
      Assert_Near (GetX (Origin), 0.0, Exact, "origin");
   end Test_Constructors;

   procedure Test_Point_Operations (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      A : constant Point3D  := ConstructPoint3D (1.0, 2.0, 3.0);
      B : constant Point3D  := ConstructPoint3D (4.0, 6.0, 3.0);
      V : constant Vector3D := ConstructVector3D (0.5, -1.0, 2.0);
   begin
      Assert_Near (A + V, ConstructPoint3D (1.5, 1.0, 5.0), Exact, "P + V");
      Assert_Near (A - V, ConstructPoint3D (0.5, 3.0, 1.0), Exact, "P - V");
      Assert_Near (B - A, ConstructVector3D (3.0, 4.0, 0.0), Exact,
                   "P - P is the vector from the second to the first");
      Assert_Near (A * 2.0, ConstructPoint3D (2.0, 4.0, 6.0), Exact, "P * t");
      Assert_Near (2.0 * A, ConstructPoint3D (2.0, 4.0, 6.0), Exact, "t * P");
      --  A 3-4-5 triangle in the xy-plane.
      Assert_Near (Distance (A, B), 5.0, 1.0E-15, "Distance");
      Assert_Near (Distance_Squared (A, B), 25.0, Exact, "Distance_Squared");
      Assert_Near (Distance_Org (ConstructPoint3D (2.0, 3.0, 6.0)), 7.0,
                   1.0E-15, "Distance_Org (2, 3, 6)");
      Assert_Near (Distance_Squared_Org (A), 14.0, Exact,
                   "Distance_Squared_Org");
   end Test_Point_Operations;

   procedure Test_Vector_Operations (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      X : constant Vector3D := ConstructVector3D (1.0, 0.0, 0.0);
      Y : constant Vector3D := ConstructVector3D (0.0, 1.0, 0.0);
      Z : constant Vector3D := ConstructVector3D (0.0, 0.0, 1.0);
      U : constant Vector3D := ConstructVector3D (1.0, 2.0, 3.0);
      W : constant Vector3D := ConstructVector3D (4.0, 5.0, 6.0);
   begin
      Assert_Near (U + W, ConstructVector3D (5.0, 7.0, 9.0), Exact, "V + V");
      Assert_Near (U - W, ConstructVector3D (-3.0, -3.0, -3.0), Exact,
                   "V - V");
      Assert_Near (-U, ConstructVector3D (-1.0, -2.0, -3.0), Exact, "-V");
      Assert_Near (U * 3.0, ConstructVector3D (3.0, 6.0, 9.0), Exact,
                   "V * t");
      Assert_Near (0.5 * U, ConstructVector3D (0.5, 1.0, 1.5), Exact,
                   "t * V");
      Assert_Near (W / 2.0, ConstructVector3D (2.0, 2.5, 3.0), Exact,
                   "V / t");
      Assert_Near (U * W, 32.0, Exact, "dot product 4 + 10 + 18");
      --  (2·6 − 3·5, 3·4 − 1·6, 1·5 − 2·4) = (−3, 6, −3)
      Assert_Near (U ** W, ConstructVector3D (-3.0, 6.0, -3.0), Exact,
                   "cross product worked by hand");
      Assert_Near (X ** Y, Z, Exact, "right-handed: x ** y = z");
      Assert_Near (Y ** Z, X, Exact, "y ** z = x");
      Assert_Near (Z ** X, Y, Exact, "z ** x = y");
      Assert_Near (Length (ConstructVector3D (2.0, 3.0, 6.0)), 7.0, 1.0E-15,
                   "Length");
      Assert_Near (Length_Squared (U), 14.0, Exact, "Length_Squared");
      Assert_Near (Normalize (ConstructVector3D (0.0, 3.0, 4.0)),
                   ConstructVector3D (0.0, 0.6, 0.8), 1.0E-15, "Normalize");
      Assert_Near (Component_Product (U, W),
                   ConstructVector3D (4.0, 10.0, 18.0), Exact,
                   "component product");
   end Test_Vector_Operations;

   procedure Test_Normal_Operations (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      N : constant Normal3D := ConstructNormal3D (0.0, 2.0, 0.0);
      V : constant Vector3D := ConstructVector3D (1.0, -3.0, 2.0);
   begin
      Assert_Near (N * V, -6.0, Exact, "N * V");
      Assert_Near (V * N, -6.0, Exact, "V * N");
      Assert_Near (N * N, 4.0, Exact, "N * N");
      Assert_Near (-N, ConstructNormal3D (0.0, -2.0, 0.0), Exact, "-N");
      Assert_Near (Normalize (N), ConstructNormal3D (0.0, 1.0, 0.0),
                   Exact, "Normalize normal");
      Assert_Near (Length (N), 2.0, Exact, "Length normal");
      Assert_Near (Face_Forward (N, V), -N, Exact,
                   "Face_Forward flips towards V");
      Assert_Near (Face_Forward (N, -V), N, Exact,
                   "Face_Forward keeps a normal facing V");
      Assert_Near (ConstructPoint3D (1.0, 1.0, 1.0) + N,
                   ConstructPoint3D (1.0, 3.0, 1.0), Exact, "P + N");
      Assert_Near (To_Vector (N), ConstructVector3D (0.0, 2.0, 0.0), Exact,
                   "To_Vector");
      Assert_Near (To_Normal (V), ConstructNormal3D (1.0, -3.0, 2.0), Exact,
                   "To_Normal");
   end Test_Normal_Operations;

   procedure Test_Normalize_Zero (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Raised : Boolean := False;
   begin
      begin
         declare
            V : constant Vector3D := Normalize (Zero_Vector);
         begin
            Assert (not Is_Finite (V), "unreachable");
         end;
      exception
         when others =>
            Raised := True;
      end;
      AUnit.Assertions.Assert
        (Raised, "normalizing a zero vector must violate the precondition");
   end Test_Normalize_Zero;

   procedure Random_Vector
     (Source : in out Random_Source; V : out Vector3D)
   is
      X, Y, Z : LARGE_FLOAT;
   begin
      Uniform (Source, -10.0, 10.0, X);
      Uniform (Source, -10.0, 10.0, Y);
      Uniform (Source, -10.0, 10.0, Z);
      V := ConstructVector3D (X, Y, Z);
   end Random_Vector;

   procedure Test_Properties (T : in out Test_Case'Class) is
      pragma Unreferenced (T);
      Source : Random_Source := Make (20261214);
      A, B   : Vector3D;
   begin
      for I in 1 .. 5_000 loop
         Random_Vector (Source, A);
         Random_Vector (Source, B);
         declare
            C     : constant Vector3D := A ** B;
            Scale : constant LARGE_FLOAT := Length (A) * Length (B);
         begin
            Assert_Near (C * A / Scale, 0.0, 1.0E-12,
                         "cross product perpendicular to the left operand");
            Assert_Near (C * B / Scale, 0.0, 1.0E-12,
                         "cross product perpendicular to the right operand");
            Assert_Near (B ** A, -C, 1.0E-12, "anti-commutative");
            Assert_Near (Length (Normalize (A)), 1.0, 1.0E-14,
                         "Length (Normalize (V)) = 1");
            --  Lagrange's identity: |A × B|² = |A|²|B|² − (A·B)².
            Assert_Near (Length_Squared (C) / Scale ** 2,
                         1.0 - (A * B) ** 2 / Scale ** 2, 1.0E-12,
                         "Lagrange's identity");
         end;
      end loop;
   end Test_Properties;

   overriding procedure Register_Tests (T : in out Case_Type) is
   begin
      Register_Routine (T, Test_Constructors'Access, "constructors, Get");
      Register_Routine (T, Test_Point_Operations'Access, "point operations");
      Register_Routine (T, Test_Vector_Operations'Access,
                        "vector operations");
      Register_Routine (T, Test_Normal_Operations'Access,
                        "normal operations");
      Register_Routine (T, Test_Normalize_Zero'Access,
                        "Normalize of zero is a contract violation");
      Register_Routine (T, Test_Properties'Access,
                        "properties over 5000 random pairs");
   end Register_Tests;

   function Suite return AUnit.Test_Suites.Access_Test_Suite is
      Result : constant AUnit.Test_Suites.Access_Test_Suite :=
        new AUnit.Test_Suites.Test_Suite;
   begin
      Result.Add_Test (Test_Case_Access'(new Case_Type));
      return Result;
   end Suite;

end M_Dart.Math3D.Tests;
