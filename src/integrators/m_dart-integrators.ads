--  Integrators (book chapters 6 and 10–12): what a ray brings back.  Each
--  child computes the radiance arriving along a camera ray in a
--  Scenes.World; M_Dart.Rendering calls it for every pixel sample.

package M_Dart.Integrators with Pure is
end M_Dart.Integrators;
