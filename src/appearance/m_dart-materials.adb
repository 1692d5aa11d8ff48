package body M_Dart.Materials is

   function Defaults (Kind : Material_Kind) return Material is
      Base : constant Material := (others => <>);
   begin
      case Kind is
         when Matte | Phong | Reflective =>
            return (Base with delta Kind => Kind);
         when Mirror =>
            return (Base with delta Kind => Mirror, Color => White);
         when Glossy =>
            return (Base with delta Kind => Glossy, Exponent => 100.0);
         when Glass =>
            return (Base with delta Kind => Glass, Color => White);
         when Metal =>
            return (Base with delta Kind => Metal, Color => Gray (0.9));
         when Plastic =>
            return (Base with delta Kind => Plastic, Roughness => 0.1);
         when Emissive =>
            return (Base with delta Kind => Emissive, Color => White);
      end case;
   end Defaults;

   function Diffuse_Approximation (M : Material) return Material is
   begin
      case M.Kind is
         when Matte | Phong =>
            return M;
         when Reflective =>
            return (M with delta Kind => Phong);
         when Glossy | Plastic =>
            return (M with delta Kind => Phong, Specular_Color => White,
                    Specular => 0.5);
         when Metal =>
            return (M with delta Kind => Phong, Specular_Color => M.Color,
                    Color => M.Color * 0.3, Specular => 0.8,
                    Exponent => 1.0 / LARGE_FLOAT'Max (M.Roughness, 0.01)
                                ** 2);
         when Mirror | Glass =>
            return (M with delta Kind => Phong, Color => M.Color * 0.2,
                    Specular => 0.8, Exponent => 200.0);
         when Emissive =>
            return (M with delta Kind => Matte);
      end case;
   end Diffuse_Approximation;

end M_Dart.Materials;
