#pragma once
// Window coordinates in 16.8 fixed point, as D3D11 and most GPUs snap them: 8 sub-pixel bits,
// and an integer range that the guard band keeps small enough for 64-bit edge functions to be
// exact (|X|, |Y| < 2^23 sub-pixel units, so products stay below 2^47).
#include <cstdint>

namespace tessera::raster {

constexpr int kSubpixelBits = 8;
constexpr std::int64_t kSubpixelScale = std::int64_t{1} << kSubpixelBits;  // 256
constexpr std::int64_t kHalfPixel = kSubpixelScale / 2;                     // pixel centres
// Half extent of the guard band in pixels, measured from the viewport's centre. Vertices
// are clipped to it, so with the largest allowed viewport (kMaxViewport) window coordinates
// stay inside +-2^15 pixels, the 16-bit integer part of the 16.8 format.
constexpr double kGuardBandHalfExtent = 16384.0;
constexpr int kMaxViewport = 16384;
// Setup refuses a vertex past this many pixels from the window's origin (none comes from the
// clipper): 2^15 pixels is 2^23 sub-pixel units, so snapped coordinates fit 32 bits.
constexpr double kMaxWindowCoordinate = 32768.0;

}  // namespace tessera::raster
