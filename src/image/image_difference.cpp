// Error metrics between images, following the protocol of Yang & Barnes 2018: values are
// clamped to [0, 1]; the published numbers also quantize to 8 bits first.
#include "blc/image.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace blc {
namespace {

double clamp01(float v) { return std::clamp(static_cast<double>(v), 0.0, 1.0); }

// int() truncates toward zero, so 0 stays 0.
double quantize(float v) { return std::trunc(256.0 * clamp01(v) - 1e-4) / 256.0; }

// Pixel p's RMS over channels of the clamped difference between a and b.
double pixelError(const Image& a, const Image& b, std::size_t p) {
    double squares = 0.0;
    for (unsigned c = 0; c < a.channels; ++c) {
        const std::size_t i = p * a.channels + c;
        const double e = clamp01(a.pixels[i]) - clamp01(b.pixels[i]);
        squares += e * e;
    }
    return std::sqrt(squares / a.channels);
}

bool sameShape(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels &&
           a.channels != 0;
}

}  // namespace

std::optional<ImageDifference> compareImages(const Image& a, const Image& b,
                                             const DiagnosticConsumer& diagnostics) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        diagnostics({Severity::Error, "", 0, 0,
                     "the images differ in shape: " + std::to_string(a.width) + "x" +
                         std::to_string(a.height) + "x" + std::to_string(a.channels) + " and " +
                         std::to_string(b.width) + "x" + std::to_string(b.height) + "x" +
                         std::to_string(b.channels)});
        return std::nullopt;
    }
    ImageDifference d;
    double squares = 0.0;
    double squares8 = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const double e = clamp01(a.pixels[i]) - clamp01(b.pixels[i]);
        const double e8 = quantize(a.pixels[i]) - quantize(b.pixels[i]);
        squares += e * e;
        squares8 += e8 * e8;
        d.maxAbs = std::max(d.maxAbs, std::abs(e));
    }
    const auto n = static_cast<double>(std::max<std::size_t>(a.pixels.size(), 1));
    d.rms = std::sqrt(squares / n);
    d.rms8Bit = std::sqrt(squares8 / n);
    d.psnr = d.rms > 0.0 ? -20.0 * std::log10(d.rms) : std::numeric_limits<double>::infinity();
    return d;
}

Image errorHeatmap(const Image& a, const Image& b, double scale) {
    if (!sameShape(a, b)) return {};
    Image map{a.width, a.height, 3, {}};
    map.pixels.reserve(std::size_t{a.width} * a.height * 3);
    for (std::size_t p = 0; p < std::size_t{a.width} * a.height; ++p) {
        // Black to red over the first third, red to yellow, then yellow to white.
        const double t = std::clamp(pixelError(a, b, p) / scale, 0.0, 1.0) * 3.0;
        const std::array<double, 3> rgb = {std::min(t, 1.0), std::clamp(t - 1.0, 0.0, 1.0),
                                           std::clamp(t - 2.0, 0.0, 1.0)};
        for (const double v : rgb) map.pixels.push_back(static_cast<float>(v));
    }
    return map;
}

Image errorChangeHeatmap(const Image& a, const Image& reference, const Image& truth, double scale) {
    if (!sameShape(a, truth) || !sameShape(reference, truth)) return {};
    Image map{a.width, a.height, 3, {}};
    map.pixels.reserve(std::size_t{a.width} * a.height * 3);
    for (std::size_t p = 0; p < std::size_t{a.width} * a.height; ++p) {
        const double change = pixelError(a, truth, p) - pixelError(reference, truth, p);
        const double t = std::clamp(std::abs(change) / scale, 0.0, 1.0);
        // White where the errors are equal, red where a's is larger, blue where it is smaller.
        const std::array<double, 3> rgb =
            change > 0.0 ? std::array{1.0, 1.0 - t, 1.0 - t} : std::array{1.0 - t, 1.0 - t, 1.0};
        for (const double v : rgb) map.pixels.push_back(static_cast<float>(v));
    }
    return map;
}

}  // namespace blc
