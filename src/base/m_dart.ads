--  M-DART: the ray tracing system of "The M-DART Project: the development of
--  a ray tracing system in the Ada programming language".
--
--  Every package of the library is a child of this root.  The children
--  follow the chapters of the book: StdTypes (2.1), the graphics layer (3),
--  Math3D, Matrices and Transformations (4), Colors (5), Rays (6), the
--  sphere tracer (7), and so on; docs/architecture.md has the map.

package M_Dart with Pure is

   Version : constant String := "0.1.0";
   --  The version printed by `mdart --version` and written into files.

end M_Dart;
