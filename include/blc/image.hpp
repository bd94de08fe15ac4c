// Images of evaluated shaders: reading and writing them (PNG, EXR, anything OpenImageIO knows)
// and the error metrics between two of them.
#pragma once

#include "blc/diagnostic.hpp"

#include <optional>
#include <string>
#include <vector>

namespace blc {

struct Image {
    unsigned width = 0;
    unsigned height = 0;
    unsigned channels = 0;
    std::vector<float> pixels;  // row 0 (the top) first, channels interleaved
};

// Writes `image` in the format its extension names: .png as 8 bits per channel (values clamped
// to [0, 1], no colour transform), .exr as 32-bit floats. The file appears whole or not at all.
bool writeImage(const std::string& path, const Image& image, const DiagnosticConsumer& diagnostics);
std::optional<Image> readImage(const std::string& path, const DiagnosticConsumer& diagnostics);

struct ImageDifference {
    double rms = 0.0;      // over pixels and channels, of values clamped to [0, 1]
    double rms8Bit = 0.0;  // the same after quantizing to 8 bits: q = int(256 clamp(v) - 1e-4)
    double psnr = 0.0;     // dB, of the clamped RMS error (infinite for identical images)
    double maxAbs = 0.0;   // the largest clamped difference
};

// Fails (with a diagnostic) when the images differ in size or channels.
std::optional<ImageDifference> compareImages(const Image& a, const Image& b,
                                             const DiagnosticConsumer& diagnostics);

// Per pixel, the RMS over channels of the clamped difference, mapped from [0, scale] onto a
// black-red-yellow-white ramp (RGB). The images must have one shape (see compareImages); an empty
// image comes back otherwise.
Image errorHeatmap(const Image& a, const Image& b, double scale);

// Per pixel, a's error against `truth` minus `reference`'s (each the RMS over channels of the
// clamped difference), white where they are equal, shading to red at +scale (a is worse) and to
// blue at -scale (a is better). All three images must have one shape; an empty image otherwise.
Image errorChangeHeatmap(const Image& a, const Image& reference, const Image& truth, double scale);

}  // namespace blc
