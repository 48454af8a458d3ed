// libFuzzer harness: load arbitrary bytes as glTF/GLB and render what loads at 24x16.
// Bad input must end in InputError (a clear message, exit status 2 in the CLI); anything
// else — a crash, a sanitizer report, another exception, a hang, runaway memory — is a bug.
// Build with the `fuzz` preset; run: build/fuzz/tests/tessera_fuzz -max_total_time=1800 CORPUS
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"
#include "pipeline/renderer.hpp"
#include "scene/gltf_loader.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // Warnings are expected for most inputs; keep the fuzzer's output readable.
    tessera::set_warnings_enabled(false);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const tessera::Scene scene = tessera::load_gltf_memory(data, size, "fuzz-input", "/nonexistent");
        tessera::RenderSettings s;
        s.width = 24;
        s.height = 16;
        s.threads = 0;
        s.ssao.samples = 4;
        tessera::render_frame(scene, s);
    } catch (const tessera::InputError&) {
        // the expected outcome for bad input
    } catch (const std::exception& e) {
        std::fprintf(stdout, "unexpected exception: %s\n", e.what());
        std::abort();
    }
    return 0;
}
