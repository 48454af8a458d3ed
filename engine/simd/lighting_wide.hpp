#pragma once
// The vectorised deferred lighting: shaders_cpp/lighting.cpp's lighting_fragment for W pixels
// at a time, operation for operation, so it matches the shader bit for bit. Blinn-Phong's
// pow() is the one step with no exact vector form: each active lane calls the same libm
// powf the shader calls. The lighting pass checks it against the shader on every frame.
#include <cstdint>

#include "simd/isa.hpp"

namespace tessera::simd {

// shaders::ViewLight, as plain numbers.
struct LightWide {
    int type = 0;  // 0 point, 1 spot, 2 directional (ViewLight::Type's order)
    float position[3] = {}, direction[3] = {}, intensity[3] = {};
    float range = 0.0f, cos_inner = 1.0f, cos_outer = 0.0f;
};

struct LightingWideFrame {
    const float* position = nullptr;       // RGBA32F, view space; w = 0 for background
    const float* normal = nullptr;         // RGB32F
    const std::uint8_t* albedo = nullptr;  // RGBA8, sRGB-encoded
    const float* srgb_to_linear = nullptr; // 256 entries
    const float* emissive = nullptr;       // RGB32F, or null for none
    const float* ao = nullptr;             // R32F, or null for 1
    int width = 0, height = 0;
    const LightWide* lights = nullptr;
    int light_count = 0;
    float ambient[3] = {};
    float shininess = 32.0f, specular = 0.04f;
    float* out = nullptr;                  // RGB32F radiance; background 0
};

// Rows [row_begin, row_end) of the frame. Needs width * height * 4 < 2^31.
void lighting_wide_rows(Isa isa, const LightingWideFrame& f, int row_begin, int row_end);

}  // namespace tessera::simd
