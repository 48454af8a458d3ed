// Conformance cases about geometry: accessor component types and `normalized`
// (KHR_mesh_quantization), strides and offsets, sparse accessors, accessors without a
// bufferView, index types, primitive modes.
#include "valid_asset.hpp"

namespace tessera::corpus {
namespace {

int size_of(int component) {
    switch (component) {
        case kByte: case kUByte: return 1;
        case kShort: case kUShort: return 2;
        default: return 4;
    }
}

bool is_signed(int component) { return component == kByte || component == kShort; }

double max_of(int component) {
    switch (component) {
        case kByte: return 127;
        case kUByte: return 255;
        case kShort: return 32767;
        case kUShort: return 65535;
        default: return 4294967295.0;
    }
}

// `values` (already integers) as `component`s, `n` per element, each element padded to a
// multiple of 4 bytes (spec 3.6.2.4: vertex attribute elements are 4-byte aligned).
Bytes pack(const std::vector<double>& values, int component, int n, int& stride) {
    const int cs = size_of(component);
    stride = (cs * n + 3) / 4 * 4;
    Bytes out;
    for (std::size_t e = 0; e < values.size() / static_cast<std::size_t>(n); ++e) {
        Bytes el(static_cast<std::size_t>(stride), 0);
        for (int c = 0; c < n; ++c) {
            const double v = values[e * static_cast<std::size_t>(n) + static_cast<std::size_t>(c)];
            const auto iv = static_cast<std::int64_t>(v);
            if (component == kFloat) {
                const float f = static_cast<float>(v);
                std::memcpy(&el[static_cast<std::size_t>(c * cs)], &f, 4);
            } else {
                for (int k = 0; k < cs; ++k) el[static_cast<std::size_t>(c * cs + k)] = static_cast<std::uint8_t>((iv >> (8 * k)) & 0xff);
            }
        }
        out.insert(out.end(), el.begin(), el.end());
    }
    return out;
}

// The quad with POSITION stored as `component` (normalized or not), and the node transform
// that turns the stored integers back into the base quad, exactly (KHR_mesh_quantization's
// way: quantized positions, dequantized by the node).
Asset quantized_positions(int component, bool normalized, bool required) {
    Asset a;
    camera_node(a);
    const double unit = normalized ? max_of(component) : 1.0;
    std::vector<double> v;
    for (std::size_t i = 0; i < kQuad.size(); ++i) {
        const double q = kQuad[i];
        v.push_back(i % 3 == 2 ? 0.0 : (is_signed(component) ? (q > 0 ? unit : -unit) : (q > 0 ? unit : 0.0)));
    }
    int stride = 0;
    const Bytes b = pack(v, component, 3, stride);
    json acc = {{"bufferView", a.view(b, stride)}, {"componentType", component}, {"count", 4}, {"type", "VEC3"}};
    if (normalized) acc["normalized"] = true;
    json p = quad_primitive(a);
    p["attributes"]["POSITION"] = is_signed(component) ? a.bounded(a.accessor(acc), {-unit, -unit, 0}, {unit, unit, 0})
                                                       : a.bounded(a.accessor(acc), {0, 0, 0}, {unit, unit, 0});
    json n = {{"mesh", a.mesh(json::array({p}))}};
    if (is_signed(component)) n["scale"] = {0.5, 0.5, 1};
    else n["translation"] = {-0.5, -0.5, 0};
    a.node(n);
    a.uses("KHR_mesh_quantization", required);
    return a;
}

// The textured quad with every TEXCOORD_0 = `uv` stored as `component`.
Asset quantized_uv(int component, bool normalized, glm::vec2 uv, const std::string& expect) {
    Asset a = textured(base_colour(0), uv);
    texture(a, {{"uri", data_uri("image/png", image_bytes("png"))}}, {{"magFilter", 9728}, {"minFilter", 9728}});
    const double unit = normalized ? max_of(component) : 1.0;
    std::vector<double> v;
    for (int i = 0; i < 4; ++i) v.insert(v.end(), {std::round(uv.x * unit), std::round(uv.y * unit)});
    int stride = 0;
    const Bytes b = pack(v, component, 2, stride);
    json acc = {{"bufferView", a.view(b, stride)}, {"componentType", component}, {"count", 4}, {"type", "VEC2"}};
    if (normalized) acc["normalized"] = true;
    a.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = a.accessor(acc);
    a.uses("KHR_mesh_quantization", true);
    a.expect.albedo = expect;
    return a;
}

const char* name_of(int component) {
    switch (component) {
        case kByte: return "byte";
        case kUByte: return "ubyte";
        case kShort: return "short";
        case kUShort: return "ushort";
        case kUInt: return "uint";
        default: return "float";
    }
}

// The quad with COLOR_0 (1, 0.5, 0.25[, 1]) as `n` `component`s per vertex (float, or
// normalized unsigned byte / short: glTF 2.0, 3.7.2.1): the albedo is the white base colour
// times it, sRGB (255, 188, 137).
Asset vertex_colours(int component, int n) {
    Asset a = base();
    const double unit = component == kFloat ? 1.0 : max_of(component);
    std::vector<double> v;
    for (int i = 0; i < 4; ++i) {
        for (double c : {1.0, 0.5, 0.25}) v.push_back(component == kFloat ? c : std::round(c * unit));
        if (n == 4) v.push_back(unit);
    }
    int stride = 0;
    const Bytes b = pack(v, component, n, stride);
    json acc = {{"bufferView", a.view(b, stride)}, {"componentType", component}, {"count", 4}, {"type", n == 4 ? "VEC4" : "VEC3"}};
    if (component != kFloat) acc["normalized"] = true;
    a.doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = a.accessor(acc);
    a.expect.albedo = "255,188,137";
    return a;
}

void component_cases(const Add& add) {
    for (int c : {kFloat, kUByte, kUShort})
        for (int n : {3, 4})
            add(std::string("color0_") + name_of(c) + "_vec" + std::to_string(n),
                std::string("COLOR_0 as VEC") + std::to_string(n) + " " + name_of(c) + (c == kFloat ? "" : " normalized") +
                    " multiplies the base colour",
                vertex_colours(c, n), false);
    for (int c : {kByte, kUByte, kShort, kUShort})
        for (bool norm : {false, true})
            for (bool required : {true, false}) {
                const std::string name = std::string("position_") + name_of(c) + (norm ? "_normalized" : "") + (required ? "" : "_used");
                add(name, std::string("KHR_mesh_quantization: POSITION as ") + name_of(c) + (norm ? ", normalized" : "") +
                              (required ? " (required)" : " (used, not required)"),
                    quantized_positions(c, norm, required), false);
            }
    // Normals as normalized BYTE / SHORT (KHR_mesh_quantization), padded to 4 bytes.
    for (int c : {kByte, kShort}) {
        Asset a = base();
        std::vector<double> v;
        for (int i = 0; i < 4; ++i) v.insert(v.end(), {0, 0, max_of(c)});
        int stride = 0;
        const Bytes b = pack(v, c, 3, stride);
        a.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = a.accessor(
            {{"bufferView", a.view(b, stride)}, {"componentType", c}, {"count", 4}, {"type", "VEC3"}, {"normalized", true}});
        a.uses("KHR_mesh_quantization", true);
        add(std::string("normal_") + name_of(c) + "_normalized", std::string("KHR_mesh_quantization: NORMAL as normalized ") + name_of(c), a, false);
    }
    // Texture coordinates of every type; u = 0.75 picks the blue texel, 1.0 wraps to red.
    for (int c : {kUByte, kUShort, kByte, kShort}) {
        add(std::string("uv_") + name_of(c) + "_normalized", std::string("TEXCOORD_0 as normalized ") + name_of(c),
            quantized_uv(c, true, {0.75f, 0.5f}, kBlue), false);
        add(std::string("uv_") + name_of(c), std::string("KHR_mesh_quantization: TEXCOORD_0 as ") + name_of(c) +
                                                 " (integers: u = 1 repeats to the first texel)",
            quantized_uv(c, false, {1.0f, 0.0f}, kRed), false);
    }
}

void index_and_mode_cases(const Add& add) {
    const std::vector<double> idx = {0, 1, 2, 0, 2, 3};
    for (int c : {kUByte, kUInt}) {
        Asset a = base();
        Bytes b;
        for (double i : idx)
            for (int k = 0; k < size_of(c); ++k) b.push_back(k == 0 ? static_cast<std::uint8_t>(i) : 0);
        a.doc["meshes"][0]["primitives"][0]["indices"] = a.accessor(b, c, "SCALAR", 6);
        add(std::string("indices_") + name_of(c), std::string("indices as ") + name_of(c), a, false);
    }
    {  // no indices: 6 vertices, two triangles
        Asset a;
        camera_node(a);
        std::vector<float> p;
        for (int i : {0, 1, 2, 0, 2, 3}) p.insert(p.end(), {kQuad[3 * i], kQuad[3 * i + 1], kQuad[3 * i + 2]});
        a.node({{"mesh", a.mesh(json::array({{{"attributes", {{"POSITION", a.bounded(a.accessor(bytes_of(p), kFloat, "VEC3", 6))}}}}}))}});
        add("non_indexed", "a primitive without indices draws its vertices in order (flat normals computed)", a, false);
    }
    {  // 7 vertices: the 7th is not a whole triangle and is ignored
        Asset a;
        camera_node(a);
        std::vector<float> p;
        for (int i : {0, 1, 2, 0, 2, 3, 3}) p.insert(p.end(), {kQuad[3 * i], kQuad[3 * i + 1], kQuad[3 * i + 2]});
        a.node({{"mesh", a.mesh(json::array({{{"attributes", {{"POSITION", a.bounded(a.accessor(bytes_of(p), kFloat, "VEC3", 7))}}}}}))}});
        add("non_indexed_trailing_vertex", "TRIANGLES with a count that is not a multiple of 3: the rest is ignored", a, false);
    }
    // The quad as a strip (0 1 3 2) and a fan (0 1 2 3).
    for (const auto& [mode, order, name] : {std::tuple{5, std::vector<std::uint16_t>{0, 1, 3, 2}, "strip"},
                                            std::tuple{6, std::vector<std::uint16_t>{0, 1, 2, 3}, "fan"}}) {
        Asset a = base();
        a.doc["meshes"][0]["primitives"][0]["mode"] = mode;
        a.doc["meshes"][0]["primitives"][0]["indices"] = a.accessor(bytes_of(order), kUShort, "SCALAR", 4);
        add(std::string("mode_triangle_") + name, std::string("mode ") + std::to_string(mode) + ": TRIANGLE_" + name, a, false);
    }
    // Points and lines beside the quad: skipped with a warning, the quad drawn.
    for (const auto& [mode, name] : {std::pair{0, "points"}, std::pair{1, "lines"}, std::pair{2, "line_loop"}, std::pair{3, "line_strip"}}) {
        Asset a = base();
        json p = a.doc["meshes"][0]["primitives"][0];
        p["mode"] = mode;
        a.doc["meshes"][0]["primitives"].push_back(p);
        a.expect.warning = "not a triangle mode";
        add(std::string("mode_") + name, std::string("mode ") + std::to_string(mode) + " (" + name + ") beside triangles: skipped, the triangles drawn", a, false);
    }
    {  // a degenerate triangle among the two
        Asset a = base();
        a.doc["meshes"][0]["primitives"][0]["indices"] = a.accessor(bytes_of(std::vector<std::uint16_t>{0, 1, 2, 0, 0, 0, 0, 2, 3}), kUShort, "SCALAR", 9);
        add("degenerate_triangle", "a zero-area triangle (repeated index) is valid and draws nothing", a, false);
    }
}

void layout_cases(const Add& add) {
    {  // POSITION and NORMAL interleaved in one bufferView, stride 24
        Asset a;
        camera_node(a);
        std::vector<float> inter;
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 3; ++k) inter.push_back(kQuad[static_cast<std::size_t>(3 * i + k)]);
        std::vector<float> both;
        for (int i = 0; i < 4; ++i) {
            both.insert(both.end(), inter.begin() + 3 * i, inter.begin() + 3 * i + 3);
            both.insert(both.end(), {0, 0, 1});
        }
        const int v = a.view(bytes_of(both), 24);
        const int pos = a.bounded(a.accessor({{"bufferView", v}, {"componentType", kFloat}, {"count", 4}, {"type", "VEC3"}}));
        const int nrm = a.accessor({{"bufferView", v}, {"byteOffset", 12}, {"componentType", kFloat}, {"count", 4}, {"type", "VEC3"}});
        const int ind = a.accessor(bytes_of(kIndices), kUShort, "SCALAR", 6);
        a.node({{"mesh", a.mesh(json::array({{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"indices", ind}}}))}});
        add("interleaved_stride_24", "bufferView.byteStride: POSITION and NORMAL interleaved, accessor.byteOffset 12", a, false);
    }
    for (int stride : {16, 252}) {  // padded positions
        Asset a = base();
        Bytes b(static_cast<std::size_t>(stride) * 4, 0);
        for (int i = 0; i < 4; ++i) std::memcpy(&b[static_cast<std::size_t>(i * stride)], &kQuad[static_cast<std::size_t>(3 * i)], 12);
        a.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = a.bounded(a.accessor(b, kFloat, "VEC3", 4, false, stride));
        add("position_stride_" + std::to_string(stride), "bufferView.byteStride " + std::to_string(stride) + " on POSITION", a, false);
    }
    {  // accessor.byteOffset inside a larger view, and bufferView.byteOffset
        Asset a = base();
        Bytes b(32, 0xee);
        const Bytes q = bytes_of(kQuad);
        b.insert(b.end(), q.begin(), q.end());
        const int v = a.view(b);
        a.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] =
            a.bounded(a.accessor({{"bufferView", v}, {"byteOffset", 32}, {"componentType", kFloat}, {"count", 4}, {"type", "VEC3"}}));
        add("accessor_byte_offset", "accessor.byteOffset 32 into its bufferView", a, false);
    }
    {  // accessor without bufferView: zeros; NORMAL all zero (the shader's fallback faces the camera)
        Asset a = base();
        a.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = a.accessor({{"componentType", kFloat}, {"count", 4}, {"type", "VEC3"}});
        add("normal_without_buffer_view", "an accessor without bufferView is all zeros: zero normals", a, false);
    }
    {  // sparse-only POSITION: zeros plus four substituted values
        Asset a = base();
        const int iv = a.view(bytes_of(std::vector<std::uint16_t>{0, 1, 2, 3}));
        const int vv = a.view(bytes_of(kQuad));
        a.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = a.bounded(a.accessor(
            {{"componentType", kFloat}, {"count", 4}, {"type", "VEC3"},
             {"sparse", {{"count", 4}, {"indices", {{"bufferView", iv}, {"componentType", kUShort}}}, {"values", {{"bufferView", vv}}}}}}));
        add("sparse_without_buffer_view", "a sparse accessor without bufferView: zeros with every value substituted", a, false);
    }
    for (int c : {kUByte, kUShort, kUInt}) {  // sparse on top of data: one corner moved back in place
        Asset a = base();
        std::vector<float> wrong = kQuad;
        wrong[6] = wrong[7] = 3.0f;  // vertex 2 displaced, to be fixed by the sparse substitution
        Bytes idx;
        for (int k = 0; k < size_of(c); ++k) idx.push_back(k == 0 ? 2 : 0);
        const int iv = a.view(idx);
        const int vv = a.view(bytes_of(std::vector<float>{0.5f, 0.5f, 0.0f}));
        a.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = a.bounded(a.accessor(
            {{"bufferView", a.view(bytes_of(wrong))}, {"componentType", kFloat}, {"count", 4}, {"type", "VEC3"},
             {"sparse", {{"count", 1}, {"indices", {{"bufferView", iv}, {"componentType", c}}}, {"values", {{"bufferView", vv}}}}}}));
        add(std::string("sparse_indices_") + name_of(c), std::string("sparse substitution with ") + name_of(c) + " indices", a, false);
    }
    {  // sparse index accessor
        Asset a = base();
        const int iv = a.view(bytes_of(std::vector<std::uint16_t>{5}));
        const int vv = a.view(bytes_of(std::vector<std::uint16_t>{3}));
        a.doc["meshes"][0]["primitives"][0]["indices"] = a.accessor(
            {{"bufferView", a.view(bytes_of(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 0}))}, {"componentType", kUShort}, {"count", 6}, {"type", "SCALAR"},
             {"sparse", {{"count", 1}, {"indices", {{"bufferView", iv}, {"componentType", kUShort}}}, {"values", {{"bufferView", vv}}}}}});
        add("sparse_index_accessor", "indices with a sparse substitution", a, false);
    }
    {  // min and max on every accessor, not only POSITION's
        Asset a = base();
        a.bounded(1, {0, 0, 1}, {0, 0, 1});
        a.bounded(2, {0}, {3});
        add("min_max_everywhere", "min and max on the NORMAL and index accessors too", a, false);
    }
    {  // bufferView.target present
        Asset a = base();
        a.doc["bufferViews"][0]["target"] = 34962;
        a.doc["bufferViews"][2]["target"] = 34963;
        add("buffer_view_targets", "bufferView.target ARRAY_BUFFER and ELEMENT_ARRAY_BUFFER", a, false);
    }
    {  // generic and unknown attributes are ignored
        Asset a = base();
        a.doc["meshes"][0]["primitives"][0]["attributes"]["_CUSTOM"] = 1;
        a.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = a.accessor(bytes_of(std::vector<float>(8, 0.5f)), kFloat, "VEC2", 4);
        add("extra_attributes", "application-specific (_CUSTOM) and unused (TEXCOORD_1) attributes", a, false);
    }
}

}  // namespace

void geometry_cases(const Add& add) {
    component_cases(add);
    index_and_mode_cases(add);
    layout_cases(add);
}

}  // namespace tessera::corpus
