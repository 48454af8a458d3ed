#include "io/compare.hpp"

#include <cstdio>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace tessera::io {

std::string CompareResult::summary() const {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%s: mean error %.6g, RMS error %.6g, PSNR %.2f dB, max error %.6g at (%d, %d) channel %d, "
                  "%lld of %lld pixels (%.3f %%) over the threshold",
                  match ? "MATCH" : "DIFFER", mean_error, rms_error, psnr, max_error, max_x, max_y, max_c,
                  failed_pixels, pixels, pixels ? 100.0 * static_cast<double>(failed_pixels) / static_cast<double>(pixels) : 0.0);
    return buf;
}

CompareResult compare_images(const std::string& a, const std::string& b, const CompareOptions& o) {
    OIIO::ImageBuf A(a), B(b);
    if (!A.read(0, 0, true, OIIO::TypeDesc::FLOAT)) throw InputError(a + ": cannot read image: " + A.geterror());
    if (!B.read(0, 0, true, OIIO::TypeDesc::FLOAT)) throw InputError(b + ": cannot read image: " + B.geterror());
    const auto& sa = A.spec();
    const auto& sb = B.spec();
    if (sa.width != sb.width || sa.height != sb.height)
        throw InputError(b + ": size " + std::to_string(sb.width) + "x" + std::to_string(sb.height) + " differs from " +
                         a + "'s " + std::to_string(sa.width) + "x" + std::to_string(sa.height));
    if (sa.nchannels != sb.nchannels)
        throw InputError(b + ": " + std::to_string(sb.nchannels) + " channels, " + a + " has " + std::to_string(sa.nchannels));
    const auto cr = OIIO::ImageBufAlgo::compare(A, B, o.fail_threshold, o.fail_threshold);
    CompareResult r;
    r.mean_error = cr.meanerror;
    r.rms_error = cr.rms_error;
    r.psnr = cr.PSNR;
    r.max_error = cr.maxerror;
    r.max_x = cr.maxx;
    r.max_y = cr.maxy;
    r.max_c = cr.maxc;
    r.pixels = static_cast<long long>(sa.width) * sa.height;
    r.failed_pixels = static_cast<long long>(cr.nfail);
    const double fail_pct = r.pixels ? 100.0 * static_cast<double>(r.failed_pixels) / static_cast<double>(r.pixels) : 0.0;
    r.match = !cr.error && fail_pct <= o.fail_percent && r.max_error <= o.hard_fail;
    if (o.diff_image) {
        OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(A, B);
        if (r.max_error > 0) diff = OIIO::ImageBufAlgo::mul(diff, static_cast<float>(1.0 / r.max_error));
        if (diff.nchannels() == 4) diff = OIIO::ImageBufAlgo::channels(diff, 3, {});
        diff = OIIO::ImageBufAlgo::pow(diff, 1.0f / 2.2f);  // small differences stay visible
        const std::string out = *o.diff_image;
        write_atomically(out, [&](const std::string& tmp) {
            if (!diff.write(tmp, OIIO::TypeDesc::UINT8, "png")) throw InputError(out + ": cannot write: " + diff.geterror());
        });
    }
    return r;
}

}  // namespace tessera::io
