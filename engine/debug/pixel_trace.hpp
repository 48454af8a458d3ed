#pragma once
// `tessera trace`: one pixel followed through every stage, RenderDoc's pixel history and more.
// The frame is rendered as usual; then each stage's arithmetic for that pixel is redone step by
// step, as the lecture states it, and checked against what the shader wrote (a difference means
// the shader and the lecture disagree -- a bug worth finding in a lab).
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "pipeline/settings.hpp"
#include "scene/scene.hpp"

namespace tessera::debug {

struct FragmentRecord {
    std::string mesh;
    std::uint32_t instance = 0, triangle = 0;
    glm::vec3 barycentrics{0.0f};  // perspective-correct, for the triangle's vertices 0, 1, 2
    float depth = 0.0f;            // window depth
    bool front_facing = true;
    bool clipped = false;          // crossed the near or far plane; this is the part that is left
    std::string outcome;           // "passed", "depth", "culled", "fill-rule tie"
    std::string detail;
};

struct SsaoSampleRecord {
    glm::vec3 kernel, rotated, view_position;
    int pixel_x = -1, pixel_y = -1;  // where it projects; -1 if behind the camera
    float scene_depth = 0.0f;        // view z of the surface stored there
    float range = 0.0f;              // the range-check weight
    bool occluded = false;
    std::string note;                // why it counts for nothing, when it does
};

struct BlurTapRecord {
    int x, y;
    float ao, weight;
};

struct LightRecord {
    std::string name;
    glm::vec3 n, l, v, h;
    float n_dot_l = 0.0f, attenuation = 0.0f;
    glm::vec3 irradiance{0.0f}, diffuse{0.0f}, specular{0.0f}, contribution{0.0f};
};

struct PixelTrace {
    int x = 0, y = 0;
    std::string scene, camera;
    std::vector<FragmentRecord> fragments;
    bool covered = false;
    glm::vec3 position{0.0f}, normal{0.0f}, albedo{0.0f}, emissive{0.0f};
    // SSAO
    bool ssao = false;
    std::string ssao_method;
    glm::vec3 noise{0.0f}, tangent{0.0f}, bitangent{0.0f};
    std::vector<SsaoSampleRecord> samples;
    float ao_traced = 1.0f, ao_shader = 1.0f;
    // Blur
    std::string blur;
    std::vector<BlurTapRecord> taps;
    float ao_blurred = 1.0f;
    // Lighting and composite
    glm::vec3 ambient{0.0f};
    std::vector<LightRecord> lights;
    // --ao-apply all: the sum before the AO (the lighting's input) multiplies it.
    bool ao_on_all = false;
    float ao_applied = 1.0f;
    glm::vec3 unoccluded{0.0f};
    glm::vec3 lit_traced{0.0f}, lit_shader{0.0f};
    glm::u8vec4 final{0, 0, 0, 255};
    std::vector<std::string> mismatches;  // stages whose shader output differs from the trace
};

// Renders the frame and traces pixel (x, y). Throws InputError if it is outside the image.
PixelTrace trace_pixel(const Scene& scene, const RenderSettings& settings, int x, int y);

std::string trace_text(const PixelTrace& t);
std::string trace_json(const PixelTrace& t);

}  // namespace tessera::debug
