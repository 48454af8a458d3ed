#include "simd/lighting_wide_inputs.hpp"

#include "core/color.hpp"

namespace tessera::simd {

LightingWideFrame lighting_wide_frame(const LightingImages& images, const shaders::LightingUniforms& u,
                                      std::vector<LightWide>& lights) {
    using Type = shaders::ViewLight::Type;
    lights.clear();
    for (const shaders::ViewLight& l : u.lights) {
        LightWide x;
        x.type = l.type == Type::Point ? 0 : (l.type == Type::Spot ? 1 : 2);
        for (int c = 0; c < 3; ++c) {
            x.position[c] = l.position[c];
            x.direction[c] = l.direction[c];
            x.intensity[c] = l.intensity[c];
        }
        x.range = l.range;
        x.cos_inner = l.cos_inner;
        x.cos_outer = l.cos_outer;
        lights.push_back(x);
    }
    LightingWideFrame f;
    f.position = &images.position.data()->x;
    f.normal = &images.normal.data()->x;
    f.albedo = &images.albedo.data()->x;
    f.srgb_to_linear = srgb8_to_linear_table();
    f.emissive = images.emissive ? &images.emissive->data()->x : nullptr;
    f.ao = images.ao ? images.ao->data() : nullptr;
    f.width = images.position.width();
    f.height = images.position.height();
    f.lights = lights.data();
    f.light_count = static_cast<int>(lights.size());
    for (int c = 0; c < 3; ++c) f.ambient[c] = u.ambient[c];
    f.shininess = u.shininess;
    f.specular = u.specular;
    f.out = &images.out.data()->x;
    return f;
}

}  // namespace tessera::simd
