// The scenes are right: at a set of positions, `original` on lavapipe agrees with an independent
// double-precision evaluation of the scene formulas (plane_scenes_reference.hpp); and over the
// whole image, the error of `original` against ground truth is the one the public
// implementation of Yang & Barnes 2018 reaches on the same scenes.
#include "glslang_module.hpp"
#include "lavapipe.hpp"
#include "plane_scenes_reference.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>

namespace {

using namespace blc;
using test::Parallax;
using test::Pattern;

struct Scene {
    std::string file;
    Pattern pattern;
    unsigned channels;
};

const std::vector<Scene> kScenes = {{"checkerboard", Pattern::Checkerboard, 1},
                                    {"circles", Pattern::Circles, 1},
                                    {"color_circles", Pattern::ColorCircles, 3},
                                    {"quadratic_sine", Pattern::QuadraticSine, 3},
                                    {"zigzag", Pattern::Zigzag, 3}};
const std::vector<std::pair<std::string, Parallax>> kParallax = {
    {"none", Parallax::None}, {"bumps", Parallax::Bumps}, {"ripples", Parallax::Ripples}};

// Float carries about 7 digits: texture coordinates up to ~500 are off by ~1e-4, the lighting
// by as much again after normalization, and Spec_50 multiplies an error of R.V by up to 50.
// Measured: at most 3e-4 (ripples, H = 3), 5e-5 with H = 1.
constexpr double kTolerance = 5e-4;
// Positions this close (in pixels) to an edge of the pattern may fall on either side of it in
// float: ten times the ~2e-4 px that a 1e-4 error of u or v means in the rows tested. They are
// not compared.
constexpr double kEdgeMargin = 2e-3;

// Positions off the pixel centres (which the camera puts exactly on some pattern edges), in the
// rows below the horizon's extreme minification, where float still resolves the patterns.
std::vector<float> positions() {
    std::vector<float> inputs;
    for (int y = 100; y < 320; y += 20)
        for (int x = 3; x < 480; x += 20)
            inputs.insert(inputs.end(), {static_cast<float>(x) + 0.37F,
                                         static_cast<float>(y) + 0.61F, 0.0F, 0.0F});
    return inputs;
}

}  // namespace

TEST_CASE("the scenes agree with a double-precision reference", "[lavapipe]") {
    const std::vector<float> inputs = positions();
    const std::size_t points = inputs.size() / 4;
    for (const double heightScale : {1.0, 3.0})
        for (const Scene& scene : kScenes)
            for (const auto& [mode, parallax] : kParallax) {
                if (parallax == Parallax::None && heightScale != 1.0) continue;
                const std::string file = "shaders/" + scene.file + "_" + mode + ".glsl";
                INFO(file << " with H = " << heightScale);
                CompileOptions options;
                options.defines = {{"HEIGHT_SCALE", std::to_string(heightScale)}};
                const CompileResult kernel = test::compileOrFail(test::sourcePath(file), options);
                REQUIRE(kernel.entry.resultComponents == scene.channels);
                const std::vector<float> values = test::evaluateOrFail(kernel, inputs);

                std::size_t compared = 0;
                for (std::size_t i = 0; i < points; ++i) {
                    const glm::dvec2 p(inputs[4 * i], inputs[4 * i + 1]);
                    auto reference = [&](glm::dvec2 q) {
                        return test::planeScene(scene.pattern, parallax, heightScale, q);
                    };
                    const glm::dvec3 expected = reference(p);
                    // A jump within the margin shows as a step over d that is not twice the
                    // step over d / 2; steep but continuous shading keeps the two in line.
                    bool nearEdge = false;
                    for (const glm::dvec2 d :
                         {glm::dvec2(kEdgeMargin, 0), glm::dvec2(-kEdgeMargin, 0),
                          glm::dvec2(0, kEdgeMargin), glm::dvec2(0, -kEdgeMargin)}) {
                        const glm::dvec3 whole = reference(p + d) - expected;
                        const glm::dvec3 half = reference(p + 0.5 * d) - expected;
                        nearEdge = nearEdge || glm::length(whole - 2.0 * half) > 0.5 * kTolerance;
                    }
                    if (nearEdge) continue;
                    ++compared;
                    for (unsigned c = 0; c < scene.channels; ++c) {
                        INFO("p = (" << p.x << ", " << p.y << "), channel " << c);
                        CHECK(values[i * scene.channels + c] ==
                              Approx(expected[c]).margin(kTolerance));
                    }
                }
                // Most positions must be compared, or the test would prove little.
                CHECK(compared >= points * 9 / 10);
            }
}

TEST_CASE("the scenes alias as much as the published ones", "[lavapipe]") {
    // The "unfiltered" column of shaders/README.md: RMS error of one sample per pixel against
    // 1000-sample ground truth, 8-bit protocol, H = 1, measured with Yang & Barnes' renderer.
    const std::map<std::string, double> published = {
        {"checkerboard_none", 0.163},     {"checkerboard_bumps", 0.161},
        {"checkerboard_ripples", 0.194},  {"circles_none", 0.147},
        {"circles_bumps", 0.149},         {"circles_ripples", 0.185},
        {"color_circles_none", 0.067},    {"color_circles_bumps", 0.068},
        {"color_circles_ripples", 0.095}, {"quadratic_sine_none", 0.128},
        {"quadratic_sine_bumps", 0.143},  {"quadratic_sine_ripples", 0.183},
        {"zigzag_none", 0.118},           {"zigzag_bumps", 0.119},
        {"zigzag_ripples", 0.138}};
    constexpr unsigned kWidth = 480;
    constexpr unsigned kHeight = 320;
    const std::vector<float> pixels = pixelInputs(kWidth, kHeight, 0.5F);
    for (const auto& [name, expected] : published) {
        INFO(name);
        const std::string path = test::sourcePath("shaders/" + name + ".glsl");
        CompileOptions options;
        const CompileResult original = test::compileOrFail(path, options);
        options.kernel = Kernel::SampleMeanAndError;
        const CompileResult truth = test::compileOrFail(path, options);
        const Image a =
            resultImage(test::evaluateOrFail(original, pixels), original, kWidth, kHeight);
        const Image b = resultImage(test::evaluateOrFail(truth, pixels, test::sampling(256, 1)),
                                    truth, kWidth, kHeight);
        const std::optional<ImageDifference> d = compareImages(a, b, {});
        REQUIRE(d.has_value());
        // The published figures are rounded to 3 decimals; 256 samples instead of 1000 add
        // noise of about 0.01 per pixel, which raises an RMS of 0.1 by 0.0005.
        CHECK(d->rms8Bit == Approx(expected).margin(0.003));
    }
}
