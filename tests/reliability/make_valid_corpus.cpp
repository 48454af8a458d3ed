// Writes the valid-glTF conformance corpus: one small asset per optional field or rule of the
// glTF 2.0 specification (and the extensions Tessera supports), each a variation of one base
// scene (valid_asset.hpp), and MANIFEST.tsv: "file<TAB>rule<TAB>coverage<TAB>albedo<TAB>
// emissive<TAB>warning". Every asset is valid glTF: each must load and render
// (run_valid_corpus.cpp), where the malformed corpus (make_corpus.cpp) must be refused.
//   tessera_make_valid_corpus OUT_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "glb.hpp"
#include "valid_asset.hpp"

namespace fs = std::filesystem;
using namespace tessera::corpus;

namespace {

struct Writer {
    fs::path dir;
    std::ofstream manifest;
    int count = 0;

    void write(const std::string& name, const std::string& rule, Asset a, bool glb) {
        json d = a.doc;
        if (!a.blob.empty()) {
            if (!d.contains("buffers")) d["buffers"] = json::array({json::object()});
            d["buffers"][0]["byteLength"] = a.blob.size();
            if (!glb && !d["buffers"][0].contains("uri")) d["buffers"][0]["uri"] = data_uri("application/octet-stream", a.blob);
        }
        const std::string file = name + (glb ? ".glb" : ".gltf");
        std::ofstream out(dir / file, std::ios::binary);
        if (glb) {
            out << glb_container(d.dump(), a.blob);
        } else {
            out << d.dump(1);
        }
        for (const auto& [f, bytes] : a.files) std::ofstream(dir / f, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        const Expect& e = a.expect;
        auto col = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
        manifest << file << '\t' << rule << '\t' << e.coverage << '\t' << col(e.albedo) << '\t' << col(e.emissive) << '\t'
                 << col(e.warning) << '\n';
        ++count;
    }
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: tessera_make_valid_corpus OUT_DIR\n");
        return 2;
    }
    Writer w;
    w.dir = argv[1];
    fs::remove_all(w.dir);
    fs::create_directories(w.dir);
    w.manifest.open(w.dir / "MANIFEST.tsv");
    w.write("base", "the base scene: a quad, a camera, float attributes, UNSIGNED_SHORT indices", base(), false);
    const Add add = [&](const std::string& name, const std::string& rule, Asset a, bool glb) { w.write(name, rule, std::move(a), glb); };
    geometry_cases(add);
    material_cases(add);
    structure_cases(add);
    std::printf("wrote %d valid assets to %s\n", w.count, w.dir.c_str());
    return w.count >= 100 ? 0 : 1;
}
