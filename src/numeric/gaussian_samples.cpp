#include "numeric/gaussian_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace blc::numeric {
namespace {

// The radical inverse of `index` in `base`: its digits mirrored about the radix point.
double radicalInverse(std::uint64_t index, unsigned base) {
    double inverse = 0.0;
    double scale = 1.0 / base;
    for (; index > 0; index /= base, scale /= base)
        inverse += static_cast<double>(index % base) * scale;
    return inverse;
}

// SplitMix64: a small generator that turns a seed into well-mixed 64-bit values.
std::uint64_t splitMix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

}  // namespace

double inverseNormalCdf(double u) {
    // Acklam's rational approximations (relative error 1.2e-9), then one Halley step on
    // Phi(x) - u, which brings the result to double precision.
    static constexpr std::array<double, 6> a = {-3.969683028665376e+01, 2.209460984245205e+02,
                                                -2.759285104469687e+02, 1.383577518672690e+02,
                                                -3.066479806614716e+01, 2.506628277459239e+00};
    static constexpr std::array<double, 5> b = {-5.447609879822406e+01, 1.615858368580409e+02,
                                                -1.556989798598866e+02, 6.680131188771972e+01,
                                                -1.328068155288572e+01};
    static constexpr std::array<double, 6> c = {-7.784894002430293e-03, -3.223964580411365e-01,
                                                -2.400758277161838e+00, -2.549732539343734e+00,
                                                4.374664141464968e+00,  2.938163982698783e+00};
    static constexpr std::array<double, 4> d = {7.784695709041462e-03, 3.224671290700398e-01,
                                                2.445134137142996e+00, 3.754408661907416e+00};
    constexpr double low = 0.02425;
    double x = 0.0;
    if (u < low || u > 1.0 - low) {
        const double q = std::sqrt(-2.0 * std::log(u < low ? u : 1.0 - u));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
        if (u > 1.0 - low) x = -x;
    } else {
        const double q = u - 0.5;
        const double r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
    }
    const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - u;
    const double step = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
    return x - step / (1.0 + 0.5 * x * step);
}

std::vector<float> gaussianOffsets(unsigned count, unsigned dimensions, std::uint64_t seed,
                                   unsigned batches) {
    static constexpr std::array<unsigned, 4> primes = {2, 3, 5, 7};
    std::uint64_t state = seed;
    std::array<double, 4> shift{};
    std::vector<float> offsets;
    offsets.reserve(std::size_t{count} * dimensions);
    std::uint64_t batch = UINT64_MAX;
    std::uint64_t start = 0;
    for (std::uint64_t i = 0; i < count; ++i) {
        if (const std::uint64_t b = i * batches / count; b != batch) {
            batch = b;
            start = i;
            for (double& s : shift) s = static_cast<double>(splitMix64(state) >> 11) * 0x1.0p-53;
        }
        for (unsigned d = 0; d < dimensions; ++d) {
            double u = radicalInverse(i - start + 1, primes[d]) + shift[d];
            u -= std::floor(u);
            u = std::clamp(u, 0x1.0p-53, 1.0 - 0x1.0p-53);  // keep both tails finite
            offsets.push_back(static_cast<float>(inverseNormalCdf(u)));
        }
    }
    return offsets;
}

}  // namespace blc::numeric
