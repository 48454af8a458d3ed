// Which vectorised SSAO this CPU runs: compiled for three instruction sets, chosen at run time.
#include "simd/ssao_wide.hpp"

namespace tessera::simd {

void ssao_wide_rows_sse2(const SsaoWideFrame& f, int row_begin, int row_end);
void ssao_wide_rows_avx2(const SsaoWideFrame& f, int row_begin, int row_end);
void ssao_wide_rows_avx512(const SsaoWideFrame& f, int row_begin, int row_end);

std::vector<Isa> available_isas() {
    std::vector<Isa> isas;
#if defined(__x86_64__)
    if (__builtin_cpu_supports("avx512f")) isas.push_back(Isa::Avx512x16);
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

void ssao_wide_rows(Isa isa, const SsaoWideFrame& f, int row_begin, int row_end) {
    switch (isa) {
        case Isa::Avx512x16: return ssao_wide_rows_avx512(f, row_begin, row_end);
        case Isa::Avx2x8: return ssao_wide_rows_avx2(f, row_begin, row_end);
        case Isa::Sse2x4: break;
    }
    ssao_wide_rows_sse2(f, row_begin, row_end);
}

}  // namespace tessera::simd
