// Conformance cases about the document's structure: buffers (GLB, external, percent-encoded,
// without data), nodes and scenes, cameras, lights, unused objects, extensions and extras,
// and what glTF defines that a renderer of static frames draws as rest pose (skins, morph
// targets, animations).
#include "valid_asset.hpp"

namespace tessera::corpus {
namespace {

void buffer_cases(const Add& add) {
    add("glb", "the base scene as GLB: buffers[0] without uri is the BIN chunk", base(), true);
    {
        Asset a = base();
        a.doc["buffers"] = json::array({{{"uri", "quad.bin"}}});
        a.files["quad.bin"] = a.blob;
        add("buffer_external", "an external .bin buffer", a, false);
    }
    {
        Asset a = base();
        a.doc["buffers"] = json::array({{{"uri", "the%20quad.bin"}}});
        a.files["the quad.bin"] = a.blob;
        add("buffer_external_percent_encoded", "an external buffer with a percent-encoded URI", a, false);
    }
    {
        Asset a = base();
        a.doc["buffers"] = json::array({{{"uri", data_uri("application/gltf-buffer", a.blob)}}});
        add("buffer_data_uri_gltf_buffer", "a data URI of type application/gltf-buffer", a, false);
    }
    {  // an unused buffer without uri (an extension such as EXT_meshopt_compression's fallback)
        Asset a = base();
        a.doc["buffers"] = json::array({{{"uri", data_uri("application/octet-stream", a.blob)}}, {{"byteLength", 1024}}});
        a.expect.warning = "buffers[1]: it has no uri";
        add("buffer_without_uri_unused", "a .gltf buffer without uri that nothing reads", a, false);
    }
    {
        Asset a = base();
        a.doc["buffers"] = json::array({{{"uri", data_uri("application/octet-stream", a.blob)}}, {{"uri", "https://example.com/more.bin"}, {"byteLength", 16}}});
        a.expect.warning = "remote URIs are not fetched";
        add("buffer_remote_unused", "a remote buffer URI that nothing reads: not fetched", a, false);
    }
    {  // two buffers: geometry in the second
        Asset a = base();
        a.doc["buffers"] = json::array({{{"uri", data_uri("application/octet-stream", Bytes(8, 0))}, {"byteLength", 8}},
                                        {{"uri", data_uri("application/octet-stream", a.blob)}, {"byteLength", a.blob.size()}}});
        for (auto& v : a.doc["bufferViews"]) v["buffer"] = 1;
        a.blob.clear();
        add("two_buffers", "bufferViews in a second buffer", a, false);
    }
    {  // a BIN chunk padded to 4 bytes past buffers[0].byteLength (GLB chunks are 4-byte aligned)
        Asset a = base();
        a.view(Bytes{1, 2});
        add("glb_bin_padding", "a GLB whose BIN chunk is up to 3 bytes longer than byteLength", a, true);
    }
}

void node_cases(const Add& add) {
    auto with_node = [](json n) {
        Asset a = base();
        for (auto& [k, v] : n.items()) a.doc["nodes"][1][k] = v;
        return a;
    };
    {
        Asset a = with_node({{"translation", {0.1, -0.1, 0}}});
        a.expect.coverage = "some";
        add("node_translation", "node translation", a, false);
    }
    {
        Asset a = with_node({{"rotation", {0, 0, 0.7071067811865476, 0.7071067811865476}}});
        add("node_rotation", "node rotation (a quarter turn about Z: the same square)", a, false);
    }
    {
        Asset a = with_node({{"rotation", {0, 0, 0, 2}}});
        add("node_rotation_unnormalised", "a rotation quaternion of length 2 (normalised by the loader)", a, false);
    }
    {
        Asset a = with_node({{"scale", {0.5, 0.5, 1}}});
        a.expect.coverage = "some";
        add("node_scale", "node scale", a, false);
    }
    {
        Asset a = with_node({{"scale", {-1, 1, 1}}});
        add("node_negative_scale", "a mirroring scale: the front face is clockwise, the quad still faces the camera", a, false);
    }
    {
        Asset a = with_node({{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}});
        add("node_matrix_identity", "node matrix (identity)", a, false);
    }
    {
        Asset a = with_node({{"translation", {0, 0, 0}}, {"rotation", {0, 0, 0, 1}}, {"scale", {1, 1, 1}}});
        add("node_trs_identity", "explicit identity TRS", a, false);
    }
    {  // hierarchy: the mesh three levels down, the transforms cancelling
        Asset a = base();
        json mesh_node = a.doc["nodes"][1];
        a.doc["nodes"].erase(1);
        a.doc["scenes"][0]["nodes"] = {0};
        const int leaf = a.node({{"mesh", mesh_node["mesh"]}, {"scale", {0.5, 0.5, 0.5}}}, false);
        const int mid = a.node({{"children", {leaf}}, {"translation", {0, 0, 0}}, {"scale", {2, 2, 2}}}, false);
        a.node({{"children", {mid}}});
        add("node_hierarchy", "a three-level node hierarchy whose scales cancel", a, false);
    }
    {
        Asset a = base();
        a.node({{"mesh", 0}, {"translation", {10, 0, 0}}});
        add("mesh_instanced", "one mesh shared by two nodes (the second off screen)", a, false);
    }
    {
        Asset a = base();
        a.node({{"name", "empty"}});
        a.node(json::object());
        add("node_empty", "nodes with no mesh, camera or children", a, false);
    }
    {
        Asset a = base();
        a.doc.erase("scene");
        add("no_default_scene", "no 'scene': the first scene is drawn", a, false);
    }
    {
        Asset a = base();
        a.doc["scenes"].push_back(a.doc["scenes"][0]);
        a.doc["scenes"][0]["nodes"] = {0};
        a.doc["scene"] = 1;
        add("second_scene_default", "two scenes, 'scene': 1 is drawn", a, false);
    }
    {
        Asset a = base();
        a.doc.erase("scene");
        a.doc.erase("scenes");
        a.expect.coverage = "same";
        add("no_scenes", "no scenes: every root node is drawn", a, false);
    }
    {
        Asset a = base();
        a.doc["scenes"][0]["nodes"] = {0};
        a.expect.coverage = "none";
        add("scene_without_the_mesh", "a scene whose nodes hold no mesh: nothing drawn", a, false);
    }
    {
        Asset a = base();
        json p = a.doc["meshes"][0]["primitives"][0];
        p["attributes"].erase("POSITION");
        a.doc["meshes"][0]["primitives"].push_back(p);
        a.expect.warning = "has no POSITION";
        add("primitive_without_position", "a primitive without POSITION: skipped, the others drawn", a, false);
    }
}

void camera_and_light_cases(const Add& add) {
    {
        Asset a = base();
        a.doc["cameras"][0]["perspective"]["aspectRatio"] = 1.0;
        add("camera_aspect_ratio", "perspective.aspectRatio (the render's aspect is used)", a, false);
    }
    {
        Asset a = base();
        a.doc["cameras"][0]["perspective"].erase("zfar");
        add("camera_infinite", "a perspective camera without zfar: infinite projection", a, false);
    }
    {
        Asset a = base();
        a.doc["cameras"][0] = {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}};
        a.expect.coverage = "some";
        add("camera_orthographic", "an orthographic camera", a, false);
    }
    {
        Asset a = base();
        a.doc["nodes"][0]["scale"] = {3, 3, 3};
        add("camera_node_scaled", "a camera node with scale (ignored: the view stays rigid)", a, false);
    }
    {
        Asset a = base();
        a.push("cameras", {{"type", "perspective"}, {"perspective", {{"yfov", 0.3}, {"znear", 0.1}}}});
        a.node({{"camera", 1}, {"translation", {0, 0, 50}}});
        add("two_cameras", "two cameras: the first in traversal order is used", a, false);
    }
    {
        Asset a = base();
        a.doc.erase("cameras");
        a.doc["nodes"][0].erase("camera");
        a.expect.coverage = "some";
        add("no_camera", "no camera: the default camera frames the scene", a, false);
    }
    const json lights[] = {{{"type", "point"}, {"intensity", 20}},
                           {{"type", "point"}, {"intensity", 20}, {"range", 5}, {"color", {1, 0.5, 0.25}}},
                           {{"type", "spot"}, {"intensity", 40}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}},
                           {{"type", "directional"}, {"intensity", 3}}};
    const char* names[] = {"point", "point_range_colour", "spot", "directional"};
    for (int i = 0; i < 4; ++i) {
        Asset a = base();
        a.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({lights[i]});
        a.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0, 0, 1}}});
        a.uses("KHR_lights_punctual", i == 0);
        add(std::string("light_") + names[i], std::string("KHR_lights_punctual: ") + names[i] + " light", a, false);
    }
}

void unused_and_extra_cases(const Add& add) {
    {
        Asset a = base();
        a.accessor(bytes_of(std::vector<float>(16 * 2, 0.5f)), kFloat, "MAT4", 2);
        a.accessor(bytes_of(std::vector<std::uint8_t>(8 * 2, 1)), kUByte, "MAT2", 2);  // columns padded to 4 bytes
        a.accessor(bytes_of(std::vector<std::int16_t>(12 * 2, 1)), kShort, "MAT3", 2);
        a.accessor(bytes_of(std::vector<float>(4 * 3, 0.5f)), kFloat, "VEC4", 3);
        add("unused_accessors", "unused accessors of MAT4, MAT2 (bytes), MAT3 (shorts) and VEC4", a, false);
    }
    {
        Asset a = base();
        a.view(Bytes(64, 7));
        add("unused_buffer_view", "an unused bufferView", a, false);
    }
    {
        Asset a = base();
        a.push("materials", {{"name", "unused"}});
        a.push("samplers", {{"wrapS", 33071}});
        texture(a, {{"uri", data_uri("image/png", image_bytes("png"))}}, {{"wrapT", 33648}});
        a.push("cameras", {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0}, {"zfar", 1}}}});
        a.mesh(a.doc["meshes"][0]["primitives"]);
        add("unused_objects", "unused material, sampler, texture, image, camera and mesh", a, false);
    }
    {
        Asset a = base();
        a.doc["asset"]["generator"] = "tessera conformance corpus";
        a.doc["asset"]["copyright"] = "CC0";
        a.doc["asset"]["minVersion"] = "2.0";
        a.doc["asset"]["extras"] = {{"note", "extras are the application's"}};
        add("asset_fields", "asset.generator, copyright, minVersion, extras", a, false);
    }
    {
        Asset a = base();
        a.doc["nodes"][1]["extras"] = {{"id", 7}};
        a.doc["meshes"][0]["extras"] = json::array({1, 2});
        a.doc["meshes"][0]["primitives"][0]["extras"] = "text";
        a.doc["accessors"][0]["extras"] = nullptr;
        a.doc["extras"] = {{"top", true}};
        add("extras_everywhere", "extras of every JSON type on several objects", a, false);
    }
    {
        Asset a = base();
        a.doc["nodes"][1]["extensions"] = {{"VENDOR_unknown", {{"x", 1}}}};
        a.uses("VENDOR_unknown", false);
        a.expect.warning = "'VENDOR_unknown' is not supported";
        add("extension_unknown_optional", "an unknown extension, used but not required: ignored with a warning", a, false);
    }
    {
        Asset a = base();
        a.doc["names"] = "not a glTF property";
        add("unknown_top_level_property", "an unknown top-level property (ignored)", a, false);
    }
    {
        Asset a = base();
        for (const char* n : {"nodes", "meshes", "accessors", "bufferViews", "cameras"})
            for (auto& o : a.doc[n]) o["name"] = std::string("named ") + n;
        add("names", "every object named", a, false);
    }
    {  // morph targets and weights: the base mesh is drawn (no animation at a frame's time 0)
        Asset a = base();
        std::vector<float> d(12, 0.0f);
        a.doc["meshes"][0]["primitives"][0]["targets"] =
            json::array({{{"POSITION", a.bounded(a.accessor(bytes_of(d), kFloat, "VEC3", 4), {0, 0, 0}, {0, 0, 0})}}});
        a.doc["meshes"][0]["weights"] = {0.0};
        add("morph_target_zero_weight", "a morph target with weight 0", a, false);
    }
    {  // a skin: joints and weights present, drawn in rest pose
        Asset a = base();
        const int joint = a.node({{"name", "joint"}}, false);
        a.doc["scenes"][0]["nodes"].push_back(joint);
        std::vector<float> ibm = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        a.push("skins", {{"joints", {joint}}, {"inverseBindMatrices", a.accessor(bytes_of(ibm), kFloat, "MAT4", 1)}});
        a.doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = a.accessor(bytes_of(std::vector<std::uint8_t>(16, 0)), kUByte, "VEC4", 4);
        a.doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] =
            a.accessor(bytes_of(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}), kFloat, "VEC4", 4);
        a.doc["nodes"][1]["skin"] = 0;
        add("skin_rest_pose", "a skinned mesh with an identity joint (drawn in rest pose)", a, false);
    }
    {  // an animation that moves nothing at time 0
        Asset a = base();
        const int t = a.accessor(bytes_of(std::vector<float>{0, 1}), kFloat, "SCALAR", 2);
        a.doc["accessors"][static_cast<std::size_t>(t)]["min"] = {0};
        a.doc["accessors"][static_cast<std::size_t>(t)]["max"] = {1};
        const int v = a.accessor(bytes_of(std::vector<float>{0, 0, 0, 0, 0, 0}), kFloat, "VEC3", 2);
        a.push("animations", {{"samplers", {{{"input", t}, {"output", v}}}}, {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}}}}});
        add("animation", "an animation (static frames show the nodes' own transforms)", a, false);
    }
}

}  // namespace

void structure_cases(const Add& add) {
    buffer_cases(add);
    node_cases(add);
    camera_and_light_cases(add);
    unused_and_extra_cases(add);
}

}  // namespace tessera::corpus
