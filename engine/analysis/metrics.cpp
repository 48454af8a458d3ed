#include "analysis/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"

namespace tessera::analysis {
namespace {

void check_sizes(int aw, int ah, int bw, int bh, const Mask& mask) {
    if (aw != bw || ah != bh || mask.width() != aw || mask.height() != ah)
        throw InputError("compare: images of " + std::to_string(aw) + "x" + std::to_string(ah) + " and " +
                         std::to_string(bw) + "x" + std::to_string(bh) + " (mask " + std::to_string(mask.width()) +
                         "x" + std::to_string(mask.height()) + ") differ in size");
}

// Separable Gaussian blur with a clamped window, for SSIM's local means and moments.
ImageR32F gaussian(const ImageR32F& in) {
    constexpr int kRadius = 5;
    constexpr double kSigma = 1.5;
    double w[2 * kRadius + 1], sum = 0.0;
    for (int i = -kRadius; i <= kRadius; ++i) sum += w[i + kRadius] = std::exp(-0.5 * i * i / (kSigma * kSigma));
    for (double& v : w) v /= sum;
    const int width = in.width(), height = in.height();
    ImageR32F tmp(width, height), out(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double acc = 0.0;
            for (int i = -kRadius; i <= kRadius; ++i) acc += w[i + kRadius] * in.clamped(x + i, y);
            tmp.at(x, y) = static_cast<float>(acc);
        }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            double acc = 0.0;
            for (int i = -kRadius; i <= kRadius; ++i) acc += w[i + kRadius] * tmp.clamped(x, y + i);
            out.at(x, y) = static_cast<float>(acc);
        }
    return out;
}

ImageR32F product(const ImageR32F& a, const ImageR32F& b) {
    ImageR32F p(a.width(), a.height());
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) p.at(x, y) = a.at(x, y) * b.at(x, y);
    return p;
}

double masked_mean(const ImageR32F& img, const Mask& mask) {
    double sum = 0.0;
    std::size_t n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            if (mask.at(x, y)) sum += img.at(x, y), ++n;
    return n ? sum / static_cast<double>(n) : 1.0;
}

void finish(ErrorMetrics& m, double sq, double abs, double signed_sum, std::size_t over, std::size_t samples) {
    if (samples == 0) return;
    const double n = static_cast<double>(samples);
    m.rmse = std::sqrt(sq / n);
    m.mae = abs / n;
    m.bias = signed_sum / n;
    m.over_threshold = static_cast<double>(over) / n;
    m.psnr = sq > 0.0 ? 10.0 * std::log10(n / sq) : std::numeric_limits<double>::infinity();
}

}  // namespace

ImageR32F ssim_map(const ImageR32F& a, const ImageR32F& b) {
    constexpr double kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03;
    const ImageR32F mu_a = gaussian(a), mu_b = gaussian(b);
    const ImageR32F aa = gaussian(product(a, a)), bb = gaussian(product(b, b)), ab = gaussian(product(a, b));
    ImageR32F out(a.width(), a.height());
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const double ma = mu_a.at(x, y), mb = mu_b.at(x, y);
            const double va = aa.at(x, y) - ma * ma, vb = bb.at(x, y) - mb * mb, cov = ab.at(x, y) - ma * mb;
            out.at(x, y) = static_cast<float>(((2.0 * ma * mb + kC1) * (2.0 * cov + kC2)) /
                                              ((ma * ma + mb * mb + kC1) * (va + vb + kC2)));
        }
    return out;
}

ErrorMetrics compare(const ImageR32F& a, const ImageR32F& ref, const Mask& mask, double threshold) {
    check_sizes(a.width(), a.height(), ref.width(), ref.height(), mask);
    ErrorMetrics m;
    double sq = 0.0, abs = 0.0, sum = 0.0;
    std::size_t over = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            if (!mask.at(x, y)) continue;
            const double e = static_cast<double>(a.at(x, y)) - ref.at(x, y);
            sq += e * e, abs += std::fabs(e), sum += e;
            over += std::fabs(e) > threshold;
            ++m.pixels;
        }
    finish(m, sq, abs, sum, over, m.pixels);
    m.ssim = masked_mean(ssim_map(a, ref), mask);
    return m;
}

ErrorMetrics compare(const ImageRGB32F& a, const ImageRGB32F& ref, const Mask& mask, double threshold) {
    check_sizes(a.width(), a.height(), ref.width(), ref.height(), mask);
    ErrorMetrics m;
    double sq = 0.0, abs = 0.0, sum = 0.0;
    std::size_t over = 0;
    ImageR32F la(a.width(), a.height()), lr(a.width(), a.height());
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const glm::vec3 p = a.at(x, y), q = ref.at(x, y);
            la.at(x, y) = 0.2126f * p.x + 0.7152f * p.y + 0.0722f * p.z;
            lr.at(x, y) = 0.2126f * q.x + 0.7152f * q.y + 0.0722f * q.z;
            if (!mask.at(x, y)) continue;
            double worst = 0.0;
            for (int c = 0; c < 3; ++c) {
                const double e = static_cast<double>(p[c]) - q[c];
                sq += e * e, abs += std::fabs(e), sum += e;
                worst = std::max(worst, std::fabs(e));
            }
            over += worst > threshold;
            ++m.pixels;
        }
    finish(m, sq, abs, sum, 0, 3 * m.pixels);
    if (m.pixels) m.over_threshold = static_cast<double>(over) / static_cast<double>(m.pixels);
    m.ssim = masked_mean(ssim_map(la, lr), mask);
    return m;
}

Mask coverage_mask(const ImageRGBA32F& p) {
    Mask m(p.width(), p.height(), 0);
    for (int y = 0; y < p.height(); ++y)
        for (int x = 0; x < p.width(); ++x) m.at(x, y) = p.at(x, y).w != 0.0f;
    return m;
}

Mask depth_edge_mask(const ImageRGBA32F& p, float relative) {
    Mask m(p.width(), p.height(), 0);
    for (int y = 0; y < p.height(); ++y)
        for (int x = 0; x < p.width(); ++x) {
            const glm::vec4 c = p.at(x, y);
            if (c.w == 0.0f) continue;
            const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
            for (int i = 0; i < 4; ++i) {
                if (nx[i] < 0 || ny[i] < 0 || nx[i] >= p.width() || ny[i] >= p.height()) continue;
                const glm::vec4 n = p.at(nx[i], ny[i]);
                if (n.w == 0.0f || std::fabs(n.z - c.z) > relative * std::fabs(c.z)) {
                    m.at(x, y) = 1;
                    break;
                }
            }
        }
    return m;
}

}  // namespace tessera::analysis
