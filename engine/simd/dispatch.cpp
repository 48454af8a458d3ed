// Which instruction set this CPU runs, and the dispatch of the rasterizer's visibility
// kernels and of the frame check's row test, each compiled for three instruction sets
// (kernels_<isa>.cpp) and chosen here, at run time. The shaders' lane instantiations are
// dispatched by with_lane_type (dispatch.hpp).
#include "pipeline/frame_check_rules.hpp"
#include "simd/coverage_wide.hpp"

namespace tessera::simd {

void resolve_list_sse2(const CoverageList& list);
void resolve_list_avx2(const CoverageList& list);
void resolve_list_avx512(const CoverageList& list);
void barycentrics_runs_sse2(const BarycentricRuns& runs);
void barycentrics_runs_avx2(const BarycentricRuns& runs);
void barycentrics_runs_avx512(const BarycentricRuns& runs);
bool any_bad_row_sse2(check::RuleId rule, int channels, const float* p, int n);
bool any_bad_row_avx2(check::RuleId rule, int channels, const float* p, int n);
bool any_bad_row_avx512(check::RuleId rule, int channels, const float* p, int n);

std::vector<Isa> available_isas() {
    std::vector<Isa> isas;
#if defined(__x86_64__)
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) isas.push_back(Isa::Avx512x16);
    if (__builtin_cpu_supports("avx2")) isas.push_back(Isa::Avx2x8);
#endif
    isas.push_back(Isa::Sse2x4);
    return isas;
}

std::string isa_name(Isa isa) {
    switch (isa) {
        case Isa::Avx512x16: return "avx512x16";
        case Isa::Avx2x8: return "avx2x8";
        case Isa::Sse2x4: break;
    }
    return "sse2x4";
}

void resolve_list(Isa isa, const CoverageList& list) {
    switch (isa) {
        case Isa::Avx512x16: return resolve_list_avx512(list);
        case Isa::Avx2x8: return resolve_list_avx2(list);
        case Isa::Sse2x4: break;
    }
    resolve_list_sse2(list);
}

void barycentrics_runs(Isa isa, const BarycentricRuns& runs) {
    switch (isa) {
        case Isa::Avx512x16: return barycentrics_runs_avx512(runs);
        case Isa::Avx2x8: return barycentrics_runs_avx2(runs);
        case Isa::Sse2x4: break;
    }
    barycentrics_runs_sse2(runs);
}

}  // namespace tessera::simd

namespace tessera::check {

bool any_bad_row(RuleId rule, int channels, const float* p, int n) {
    static const simd::Isa widest = simd::available_isas().front();
    return any_bad_row_on(widest, rule, channels, p, n);
}

bool any_bad_row_on(simd::Isa isa, RuleId rule, int channels, const float* p, int n) {
    switch (isa) {
        case simd::Isa::Avx512x16: return simd::any_bad_row_avx512(rule, channels, p, n);
        case simd::Isa::Avx2x8: return simd::any_bad_row_avx2(rule, channels, p, n);
        case simd::Isa::Sse2x4: break;
    }
    return simd::any_bad_row_sse2(rule, channels, p, n);
}

}  // namespace tessera::check
