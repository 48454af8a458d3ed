// The vectorised SSAO compiled for avx512, 16 lanes (the compile flags are set in engine/CMakeLists.txt).
#include "simd/ssao_wide_isa.hpp"

namespace tessera::simd {

void ssao_wide_rows_avx512(const SsaoWideFrame& f, int row_begin, int row_end) { ssao_rows<16>(f, row_begin, row_end); }

}  // namespace tessera::simd
