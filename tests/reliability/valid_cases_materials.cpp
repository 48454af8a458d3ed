// Conformance cases about materials, textures, images and samplers, and the material and
// texture extensions Tessera supports (KHR_texture_transform, KHR_materials_emissive_strength,
// KHR_materials_unlit, EXT_texture_webp) or falls back from (KHR_texture_basisu).
#include "valid_asset.hpp"

namespace tessera::corpus {
namespace {

const json kNearest = {{"magFilter", 9728}, {"minFilter", 9728}};

// The textured quad sampling u = 0.25 (red) or 0.75 (blue) of a PNG "red | blue" image.
Asset png_textured(glm::vec2 uv, json sampler = kNearest) {
    Asset a = textured(base_colour(0), uv);
    texture(a, {{"uri", data_uri("image/png", image_bytes("png"))}}, sampler);
    return a;
}

void image_cases(const Add& add) {
    {
        Asset a = png_textured({0.25f, 0.5f});
        a.expect.albedo = kRed;
        add("image_png_data_uri", "an image as a data URI (image/png), base colour sRGB-decoded", a, false);
    }
    {
        Asset a = png_textured({0.75f, 0.5f});
        a.expect.albedo = kBlue;
        add("image_png_data_uri_blue", "u = 0.75 samples the image's second texel (row 0 is the image's top)", a, false);
    }
    {
        Asset a = textured(base_colour(0), {0.25f, 0.5f});
        a.files["red blue.png"] = image_bytes("png");
        texture(a, {{"uri", "red%20blue.png"}}, kNearest);
        a.expect.albedo = kRed;
        add("image_external_percent_encoded", "an external image whose URI is percent-encoded ('red%20blue.png')", a, false);
    }
    {
        Asset a = textured(base_colour(0), {0.75f, 0.5f});
        const int v = a.view(image_bytes("png"));
        texture(a, {{"bufferView", v}, {"mimeType", "image/png"}}, kNearest);
        a.expect.albedo = kBlue;
        add("image_buffer_view", "an image in a bufferView with mimeType", a, false);
        add("image_buffer_view_glb", "an image in a bufferView of a GLB's BIN chunk", a, true);
    }
    for (const auto& [format, mime] : {std::pair{"jpg", "image/jpeg"}, std::pair{"bmp", "image/bmp"}}) {
        Asset a = textured(base_colour(0), {0.25f, 0.5f});
        texture(a, {{"uri", data_uri(mime, image_bytes(format, 3, 8, false))}}, kNearest);
        a.expect.albedo = kRed;
        add(std::string("image_") + format, std::string("an image as ") + mime + " (decoded by OpenImageIO)", a, false);
    }
    {
        Asset a = png_textured({0.75f, 0.5f});
        a.doc["images"][0]["uri"] = data_uri("image/png", image_bytes("png", 3, 16));
        a.expect.albedo = kBlue;
        add("image_png_16bit", "a 16-bit PNG", a, false);
    }
    {
        Asset a = png_textured({0.25f, 0.5f});
        a.doc["images"][0]["uri"] = data_uri("image/png", image_bytes("png", 4));
        a.expect.albedo = kRed;
        add("image_png_rgba", "an RGBA PNG (alpha kept unassociated)", a, false);
    }
    for (int channels : {1, 2}) {
        Asset a = png_textured({0.25f, 0.5f});
        a.doc["images"][0]["uri"] = data_uri("image/png", image_bytes("png", channels));
        a.expect.albedo = "128,128,128";
        add(channels == 1 ? "image_png_grey" : "image_png_grey_alpha", channels == 1 ? "a greyscale PNG" : "a grey + alpha PNG", a, false);
    }
    {  // the image's name and no mimeType on a data URI of the generic type
        Asset a = png_textured({0.75f, 0.5f});
        a.doc["images"][0]["uri"] = data_uri("application/octet-stream", image_bytes("png"));
        a.doc["images"][0]["name"] = "red | blue";
        a.expect.albedo = kBlue;
        add("image_data_uri_generic_type", "an image data URI typed application/octet-stream: the format is read from its bytes", a, false);
    }
    for (bool required : {true, false}) {  // EXT_texture_webp (one colour: lossy WebP is exact on flat colour), PNG fallback
        Asset a = textured(base_colour(0), {0.75f, 0.5f});
        const int webp = a.push("images", {{"uri", data_uri("image/webp", image_bytes("webp", 3, 8, false))}});
        json tex = {{"extensions", {{"EXT_texture_webp", {{"source", webp}}}}}, {"sampler", a.push("samplers", kNearest)}};
        if (!required) tex["source"] = a.push("images", {{"uri", data_uri("image/png", image_bytes("png"))}});
        a.push("textures", tex);
        a.uses("EXT_texture_webp", required);
        a.expect.albedo = kRed;  // the WebP's colour, not the fallback's blue
        add(required ? "webp_required" : "webp_with_png_fallback",
            required ? "EXT_texture_webp required, no fallback source" : "EXT_texture_webp with a PNG fallback in source", a, false);
    }
    {  // KHR_texture_basisu (not supported, optional): the PNG fallback is drawn
        Asset a = textured(base_colour(0), {0.25f, 0.5f});
        const int ktx = a.push("images", {{"uri", data_uri("image/ktx2", Bytes{0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb})}});
        json tex = {{"extensions", {{"KHR_texture_basisu", {{"source", ktx}}}}}, {"sampler", a.push("samplers", kNearest)}};
        tex["source"] = a.push("images", {{"uri", data_uri("image/png", image_bytes("png"))}});
        a.push("textures", tex);
        a.uses("KHR_texture_basisu", false);
        a.expect.albedo = kRed;
        a.expect.warning = "'KHR_texture_basisu' is not supported";
        add("basisu_with_png_fallback", "KHR_texture_basisu used, not required: its KTX2 image is skipped for the PNG source", a, false);
    }
    {  // a texture without source: left out, the factor is drawn
        Asset a = textured({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"baseColorFactor", {0.5, 0.5, 0.5, 1}}}}});
        a.push("textures", json::object());
        a.expect.albedo = "188,188,188";
        a.expect.warning = "textures[0]: no image";
        add("texture_without_source", "a texture without source (an extension could supply it): the material's factor", a, false);
    }
    {  // an image no reader decodes: left out with a warning
        Asset a = textured({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}});
        texture(a, {{"uri", data_uri("image/png", Bytes{0x89, 'P', 'N', 'G', 1, 2, 3, 4})}});
        a.expect.albedo = "255,255,255";
        a.expect.warning = "cannot decode";
        add("image_undecodable", "an image whose bytes cannot be decoded: the texture is left out, the factor (white) drawn", a, false);
    }
}

void sampler_cases(const Add& add) {
    const int wraps[] = {10497, 33071, 33648};
    const char* wrap_names[] = {"repeat", "clamp", "mirrored_repeat"};
    // u = 1.25: REPEAT gives 0.25 (red), CLAMP_TO_EDGE the last texel (blue), MIRRORED_REPEAT 0.75 (blue).
    const char* expect[] = {kRed, kBlue, kBlue};
    for (int i = 0; i < 3; ++i) {
        Asset a = png_textured({1.25f, 0.5f}, {{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", wraps[i]}, {"wrapT", wraps[i]}});
        a.expect.albedo = expect[i];
        add(std::string("sampler_wrap_") + wrap_names[i], std::string("sampler wrapS/wrapT ") + wrap_names[i] + " at u = 1.25", a, false);
    }
    const int mins[] = {9728, 9729, 9984, 9985, 9986, 9987};
    for (int m : mins) {
        Asset a = png_textured({0.75f, 0.5f}, {{"magFilter", 9729}, {"minFilter", m}});
        a.expect.albedo = kBlue;  // at a texel centre every filter gives that texel
        add("sampler_min_filter_" + std::to_string(m), "sampler minFilter " + std::to_string(m) + ", magFilter LINEAR", a, false);
    }
    {
        Asset a = png_textured({0.25f, 0.5f}, nullptr);
        a.expect.albedo = kRed;
        add("texture_without_sampler", "a texture without sampler: repeat, auto filtering", a, false);
    }
    {
        Asset a = png_textured({0.25f, 0.5f}, json::object());
        a.expect.albedo = kRed;
        add("sampler_empty", "a sampler with no fields", a, false);
    }
}

void texture_transform_cases(const Add& add) {
    struct Case {
        const char* name;
        json transform;
        glm::vec2 uv;
        const char* expect;
    };
    const Case cases[] = {
        {"offset", {{"offset", {0.5, 0}}}, {0.25f, 0.5f}, kBlue},
        {"scale", {{"scale", {3, 1}}}, {0.25f, 0.5f}, kBlue},
        {"rotation", {{"rotation", 1.5707963267948966}}, {0.25f, 0.75f}, kBlue},
        {"identity", json::object(), {0.25f, 0.5f}, kRed},
        {"all", {{"offset", {0.25, 0}}, {"rotation", 0.0}, {"scale", {1, 1}}}, {0.5f, 0.5f}, kBlue},
        {"texcoord_0", {{"texCoord", 0}, {"offset", {0.5, 0}}}, {0.25f, 0.5f}, kBlue},
    };
    for (const Case& c : cases) {
        Asset a = textured(base_colour(0, {{"extensions", {{"KHR_texture_transform", c.transform}}}}), c.uv);
        texture(a, {{"uri", data_uri("image/png", image_bytes("png"))}}, kNearest);
        a.uses("KHR_texture_transform", std::string(c.name) != "identity");
        a.expect.albedo = c.expect;
        add(std::string("texture_transform_") + c.name, std::string("KHR_texture_transform: ") + c.transform.dump(), a, false);
    }
}

void material_cases_proper(const Add& add) {
    {
        Asset a = textured({{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 0.6, 1}}}}});
        a.expect.albedo = "124,170,203";
        add("material_base_color_factor", "baseColorFactor, linear (stored as sRGB bytes)", a, false);
    }
    {
        Asset a = base();
        a.expect.albedo = "255,255,255";
        add("material_default", "a primitive without material: the default material (white, metallic 1, roughness 1)", a, false);
    }
    {
        Asset a = textured(json::object());
        a.expect.albedo = "255,255,255";
        add("material_empty", "a material with no fields: every default", a, false);
    }
    {
        Asset a = textured({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"baseColorFactor", {0.5, 1, 1, 1}}}}}, {0.25f, 0.5f});
        texture(a, {{"uri", data_uri("image/png", image_bytes("png"))}}, kNearest);
        a.expect.albedo = "146,100,50";
        add("material_texture_times_factor", "the base colour texture times baseColorFactor", a, false);
    }
    {
        Asset a = textured({{"emissiveFactor", {0.25, 0.5, 1.0}}});
        a.expect.emissive = "0.25,0.5,1";
        add("material_emissive_factor", "emissiveFactor", a, false);
    }
    for (bool required : {true, false}) {
        Asset a = textured({{"emissiveFactor", {0.25, 0.5, 1.0}}, {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}});
        a.uses("KHR_materials_emissive_strength", required);
        a.expect.emissive = "1,2,4";
        add(required ? "emissive_strength_required" : "emissive_strength", "KHR_materials_emissive_strength multiplies emissiveFactor", a, false);
    }
    {
        Asset a = textured({{"emissiveFactor", {1, 1, 1}}, {"emissiveTexture", {{"index", 0}}}}, {0.75f, 0.5f});
        texture(a, {{"uri", data_uri("image/png", image_bytes("png"))}}, kNearest);
        a.expect.emissive = "0.0123,0.0452,0.716";
        add("material_emissive_texture", "emissiveTexture (sRGB) times emissiveFactor", a, false);
    }
    for (bool textured_unlit : {false, true}) {
        json m = {{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1, 1}}}}, {"extensions", {{"KHR_materials_unlit", json::object()}}}};
        if (textured_unlit) m["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
        Asset a = textured(m, {0.75f, 0.5f});
        if (textured_unlit) texture(a, {{"uri", data_uri("image/png", image_bytes("png"))}}, kNearest);
        a.uses("KHR_materials_unlit", true);
        a.expect.albedo = "0,0,0";
        a.expect.emissive = textured_unlit ? "0.00617,0.0113,0.716" : "0.5,0.25,1";
        add(textured_unlit ? "unlit_textured" : "unlit", "KHR_materials_unlit: the base colour drawn as it is, unlit", a, false);
    }
    {
        Asset a = textured({{"doubleSided", true}});
        a.doc["nodes"][1]["rotation"] = {0, 1, 0, 0};  // turned away: only its back faces the camera
        a.expect.coverage = "same";
        add("material_double_sided_back", "doubleSided: the back of a turned quad is drawn", a, false);
    }
    for (const char* mode : {"OPAQUE", "MASK", "BLEND"}) {
        json m = {{"alphaMode", mode}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.9}}}}};
        if (std::string(mode) == "MASK") m["alphaCutoff"] = 0.25;
        Asset a = textured(m);
        // A blended surface is not in the G-buffer: the blend pass draws it over the lit frame.
        if (std::string(mode) == "BLEND") a.expect.coverage = "blended";
        add(std::string("alpha_mode_") + mode, std::string("alphaMode ") + mode + " with alpha 0.9", a, false);
    }
    {  // alpha 0.1 under the default cutoff 0.5: every fragment is cut out
        Asset a = textured({{"alphaMode", "MASK"}, {"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.1}}}}});
        a.expect.coverage = "none";
        add("alpha_mode_MASK_below_cutoff", "alphaMode MASK with alpha 0.1 under the default alphaCutoff 0.5: nothing drawn", a, false);
    }
    {
        Asset a = textured({{"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.5}}}});
        add("material_metallic_roughness_factors", "metallicFactor and roughnessFactor", a, false);
    }
    {  // normal, occlusion and metallic-roughness textures referencing the same image
        Asset a = textured({{"pbrMetallicRoughness", {{"metallicRoughnessTexture", {{"index", 0}}}}},
                            {"normalTexture", {{"index", 0}, {"scale", 0.5}}},
                            {"occlusionTexture", {{"index", 0}, {"strength", 0.5}}}});
        texture(a, {{"uri", data_uri("image/png", image_bytes("png"))}});
        add("material_all_texture_slots", "normalTexture (scale), occlusionTexture (strength), metallicRoughnessTexture", a, false);
    }
    {
        Asset a = textured({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"texCoord", 1}}}}}}, {0.25f, 0.5f});
        texture(a, {{"uri", data_uri("image/png", image_bytes("png"))}}, kNearest);
        a.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = a.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"];
        a.expect.albedo = kRed;
        a.expect.warning = "only TEXCOORD_0 is supported";
        add("texcoord_1", "baseColorTexture.texCoord 1 (TEXCOORD_0 used, with a warning)", a, false);
    }
    {  // two primitives, two materials
        Asset a;
        camera_node(a);
        const int m0 = a.push("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 1}}}}});
        const int m1 = a.push("materials", {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 1, 1}}}}});
        json p0 = quad_primitive(a, {{"material", m0}});
        json p1 = p0;
        p0["indices"] = a.accessor(bytes_of(std::vector<std::uint16_t>{0, 1, 2}), kUShort, "SCALAR", 3);
        p1["indices"] = a.accessor(bytes_of(std::vector<std::uint16_t>{0, 2, 3}), kUShort, "SCALAR", 3);
        p1["material"] = m1;
        a.node({{"mesh", a.mesh(json::array({p0, p1}))}});
        add("two_primitives_two_materials", "a mesh of two primitives with different materials", a, false);
    }
}

}  // namespace

void material_cases(const Add& add) {
    image_cases(add);
    sampler_cases(add);
    texture_transform_cases(add);
    material_cases_proper(add);
}

}  // namespace tessera::corpus
