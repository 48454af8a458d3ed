#pragma once
// Everything `tessera render` can be told, with the documented defaults.
#include <cstdint>
#include <string>
#include <vector>

#include "raster/tile_size.hpp"
#include "shaders_cpp/ao_apply.hpp"
#include "shaders_cpp/ssao_kernel.hpp"

namespace tessera {

enum class BlurMode { Box4, Bilateral, None };

// Standard: OpenGL depth (near -> 0, far -> 1, GL_LESS). Reversed: near -> 1, far -> 0 in
// the float depth buffer, GL_GREATER; far more uniform precision (docs/numerics.md).
enum class DepthMode { Standard, Reversed };

// Kernel: the lecture's SSAO (a sample kernel compared with the depth buffer). Gtao: the
// horizon-based method of Jimenez et al. 2016, "Practical Realtime Strategies for Accurate
// Indirect Occlusion", as the state-of-the-art comparison. RayMarch: cosine-distributed rays
// marched through the depth buffer (shaders_cpp/ssao_raymarch.hpp), built to converge to the
// ray-traced AO as far as a depth buffer allows (docs/error-vs-runtime.md).
enum class AoMethod { Kernel, Gtao, RayMarch };
// Its name on the command line and in reports: "kernel", "gtao", "raymarch".
const char* ao_method_name(AoMethod method);

// What textures are read with: each texture's own sampler (the file's minFilter and
// magFilter), or one filter for every texture, to compare them (docs/error-vs-runtime.md,
// "Texture filtering"). Trilinear is LINEAR_MIPMAP_LINEAR, bilinear LINEAR without mipmaps.
enum class TextureFilter { Sampler, Nearest, Bilinear, Trilinear };

// What the lighting reflects with (--brdf): auto is glTF's metallic-roughness BRDF for a scene
// with any material that is not a rough dielectric, and the lecture's Blinn-Phong otherwise
// (the Cornell box); either can be asked for (docs/pipeline.md, "Lighting").
enum class BrdfChoice { Auto, BlinnPhong, MetallicRoughness };

struct SsaoSettings {
    bool enabled = true;
    AoMethod method = AoMethod::Kernel;
    int samples = 16;       // kernel samples; for GTAO and the ray march the depth taps (slices x 2 x steps, rays x steps)
    bool noise = true;      // the 4x4 rotation noise texture; false = one fixed rotation
    bool half_resolution = false;  // AO at every other pixel, then upsampled by depth
    // Scene units (metres). 0.1 m suits room-sized scenes such as the Cornell box (0.56 m)
    // and matches ../shared/tools/glref's defaults, so the two can be compared directly.
    float radius = 0.1f;
    float bias = 0.0025f;
    shaders::KernelShape kernel = shaders::KernelShape::Biased;
    // Moves the centre point toward the camera by this fraction of its distance before
    // sampling (XeGTAO's fix for self-occlusion at grazing angles). 0 = the lecture's SSAO.
    float center_offset = 0.0f;
    // The ray march's thickness model: how deep, behind what the depth buffer shows, a surface
    // is taken to be, in scene units; 0 = the radius.
    float thickness = 0.0f;
    std::uint64_t seed = 1;
};

struct RenderSettings {
    int width = 1280;
    int height = 720;
    unsigned threads = 0;   // threads, the calling one included (ThreadPool); 0 = everything on the calling thread, one pixel at a time
    // Tiles wide and short, 2048x16 (at most a course's image wide, so in practice bands of
    // 16 rows): the G-buffer writes some 50 bytes a pixel into row-major images, and its
    // stores stream best along long rows. At 1280x720 the Cornell box's G-buffer takes 0.88x
    // the time of 128x128 tiles on 1 thread and 0.81x on 2 (docs/performance.md, step 26).
    // The image is the same for any tile size.
    raster::TileSize tile{2048, 16};
    int camera = -1;        // index into Scene::cameras; -1 = the first (or the default camera)
    bool cull_back_faces = true;
    DepthMode depth = DepthMode::Standard;
    // Model-view matrices composed in double, so geometry far from the origin keeps its
    // precision in view space (docs/numerics.md, case 8). Off only to show the error.
    bool camera_relative = true;
    SsaoSettings ssao;
    BlurMode blur = BlurMode::Box4;
    TextureFilter texture_filter = TextureFilter::Sampler;
    // Anisotropic filtering: up to this many probes along a pixel's footprint in the texture
    // (EXT_texture_filter_anisotropic); 1 = isotropic, as glTF's samplers are.
    int anisotropy = 1;
    BrdfChoice brdf = BrdfChoice::Auto;
    float exposure = 1.0f;
    float ambient = 0.5f;
    // What the blurred AO darkens: the ambient term (physically right), or the whole lighting
    // result (the lecture's last step). shaders_cpp/ao_apply.hpp says why both exist.
    shaders::AoApply ao_apply = shaders::AoApply::Ambient;
    // Refuse (with InputError) a frame whose memory, estimated before anything is allocated,
    // exceeds this. 0 = the default: 3/4 of physical memory, at most 8 GiB.
    std::uint64_t memory_budget = 0;
    // Scenes with more triangles (counting every instance) are refused.
    std::uint64_t max_triangles = 200'000'000;
    // Run every shader's scalar instantiation (one pixel at a time) at any thread count; off,
    // worker threads run the lane instantiation (the same source, the same bits).
    bool scalar_shaders = false;
    // The lane instantiation worker threads run: "auto" (the widest this CPU has), or an
    // instruction set by name (simd::isa_name: "avx512x16", "avx2x8", "sse2x4") it must have.
    std::string lanes = "auto";
    // --break-pixel: stop a debugger at this pixel's shader in this stage ("" = every stage).
    int break_x = -1, break_y = -1;
    std::string break_stage;
    // The buffers the caller wants; empty = every output the settings allow.
    std::vector<std::string> outputs;
};

// Names accepted by --outputs, in pipeline order.
const std::vector<std::string>& all_output_names();

// Checks ranges (size, tile, samples, ...) and throws InputError naming the option.
void validate(const RenderSettings& s);

// The memory budget in bytes that applies (resolving 0 to the default).
std::uint64_t effective_memory_budget(const RenderSettings& s);


}  // namespace tessera
