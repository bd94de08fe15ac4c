// Normalization preserves meaning: the normalized module and glslang's own module give the same
// results on lavapipe, for every shader of the corpus and every scene. Both are compiled with
// exact arithmetic (NoContraction everywhere), or lavapipe would fuse multiplies and adds
// differently in the two code shapes and the comparison would measure the driver, not blc.
#include "glslang_module.hpp"
#include "lavapipe.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>

namespace {

using namespace blc;

// Distance in units in the last place, counting across zero; equal NaNs are 0 apart.
std::uint64_t ulpDistance(float a, float b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : UINT64_MAX;
    auto ordered = [](float f) {
        const auto bits = static_cast<std::int64_t>(std::bit_cast<std::int32_t>(f));
        return bits < 0 ? std::int64_t{INT32_MIN} - bits : bits;
    };
    const std::int64_t d = ordered(a) - ordered(b);
    return static_cast<std::uint64_t>(d < 0 ? -d : d);
}

// Input points that exercise the shader: pixel positions for the scenes (which expect them),
// a spread of values around zero for the corpus snippets. Variances are zero.
std::vector<float> inputGrid(const EntrySignature& entry, bool pixels) {
    std::vector<float> inputs;
    constexpr unsigned kPoints = 512;
    for (unsigned i = 0; i < kPoints; ++i) {
        unsigned component = 0;
        for (const unsigned n : entry.parameterComponents)
            for (unsigned c = 0; c < n; ++c, ++component) {
                // A different irrational stride per component avoids a lattice of repeats.
                const double t = std::fmod((i + 0.5) * (0.6180339887 + 0.1 * component), 1.0);
                inputs.push_back(static_cast<float>(pixels ? t * (component == 0 ? 480 : 320)
                                                           : -6.0 + 12.0 * t));
            }
        for (unsigned c = 0; c < entry.parameterComponents.at(0); ++c) inputs.push_back(0.0F);
    }
    return inputs;
}

// lavapipe expands GLSL.std.450 FMix into arithmetic of its own, choosing the expansion by which
// operands are constants, and NoContraction does not reach inside it. Normalization makes
// constants visible (a promoted local), so modules with FMix may differ by the expansion's
// rounding: measured at most 2 ulp.
std::uint64_t allowedUlps(const CompileResult& normalized) {
    return normalized.stats.opcodes.count("GLSL.std.450 FMix") != 0 ? 2 : 0;
}

}  // namespace

TEST_CASE("normalized modules compute what glslang's modules compute", "[lavapipe]") {
    std::vector<std::string> files = test::corpusFiles();
    for (const std::string& style : test::styleFiles()) files.push_back(style);
    for (const std::string& file : files) {
        INFO(file);
        CompileOptions exact;
        exact.exactArithmetic = true;
        CompileOptions raw = exact;
        raw.normalize = false;
        const CompileResult normalized = test::compileOrFail(file, exact);
        const CompileResult original = test::compileOrFail(file, raw);
        const std::string dir = std::filesystem::path(file).parent_path().filename();
        const bool scene = dir == "shaders" || dir == "styles";
        const std::vector<float> inputs = inputGrid(normalized.entry, scene);
        const std::vector<float> a = test::evaluateOrFail(normalized, inputs);
        const std::vector<float> b = test::evaluateOrFail(original, inputs);
        REQUIRE(a.size() == b.size());
        std::uint64_t worst = 0;
        std::size_t differing = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            worst = std::max(worst, ulpDistance(a[i], b[i]));
            differing += a[i] != b[i] ? 1 : 0;
        }
        INFO(differing << " of " << a.size() << " values differ, by up to " << worst << " ulp");
        CHECK(worst <= allowedUlps(normalized));
    }
}
