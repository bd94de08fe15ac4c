// The exported function written as GLSL (CompileOptions::glsl), compiled again by glslang inside
// a shader written around it, computes on lavapipe what the band-limited kernel computes: the
// text is SPIRV-Cross's of the same module, so only the way back through glslang differs.
#include "lavapipe.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace {

using namespace blc;

std::string floats(unsigned n) { return n == 1 ? "float" : "vec" + std::to_string(n); }

// Two entries around the GLSL function NAME_bl(..., out variance): `mean_of` returns its mean
// and `variance_of` its variance. Their parameters are in the band-limited kernel's layout
// (every parameter's mean, then each smoothed one's variance), so that as point kernels they
// read the band-limited kernel's inputs.
std::string hostSource(const CompileResult& library) {
    const EntrySignature& entry = library.entry;
    std::vector<std::string> declared;
    std::vector<std::string> arguments;
    for (std::size_t p = 0; p < entry.parameterNames.size(); ++p) {
        declared.push_back(floats(entry.parameterComponents[p]) + " " + entry.parameterNames[p]);
        arguments.push_back(entry.parameterNames[p]);
        if (std::ranges::find(entry.smoothed, p) != entry.smoothed.end())
            arguments.push_back(entry.parameterNames[p] + "_variance");
    }
    for (const std::size_t p : entry.smoothed)
        declared.push_back(floats(entry.parameterComponents[p]) + " " + entry.parameterNames[p] +
                           "_variance");
    const std::string result = floats(entry.resultComponents);
    std::ostringstream s;
    s << "#version 450\n" << library.glsl;
    for (const char* which : {"mean", "variance"}) {
        s << result << ' ' << which << "_of(";
        for (std::size_t k = 0; k < declared.size(); ++k) s << (k == 0 ? "" : ", ") << declared[k];
        s << ") {\n    " << result << " variance;\n    " << result << " mean = " << entry.name
          << "_bl(";
        for (const std::string& a : arguments) s << a << ", ";
        s << "variance);\n    return " << which << ";\n}\n";
    }
    return s.str();
}

struct Compared {
    std::vector<float> expected;  // the band-limited kernel's: per point the means, the variances
    std::vector<float> mean;      // the GLSL function's mean per point
    std::vector<float> variance;  // and its variance
    // Per value of `expected`, how far the kernel moves where every input float moves by a
    // relative 1e-6 (either way): how well its value is determined by its inputs.
    std::vector<float> spread;
};

// `compile` compiles the shader under the options it is given.
template <typename Compile>
Compared compare(Compile compile, const std::vector<float>& inputs) {
    CompileOptions options;
    options.kernel = Kernel::Bandlimited;
    options.exactArithmetic = true;  // no fusing, on either way
    const CompileResult kernel = compile(options);
    options.exportFunction = true;
    options.outputVariance = true;
    options.glsl = true;
    const CompileResult library = compile(options);
    REQUIRE(!library.glsl.empty());

    Compared c;
    c.expected = test::evaluateOrFail(kernel, inputs);
    c.spread.assign(c.expected.size(), 0.0F);
    for (const float by : {1.0F + 1e-6F, 1.0F - 1e-6F}) {
        std::vector<float> moved = inputs;
        for (float& x : moved) x *= by;
        const std::vector<float> there = test::evaluateOrFail(kernel, moved);
        for (std::size_t i = 0; i < there.size(); ++i)
            c.spread[i] = std::max(c.spread[i], std::abs(there[i] - c.expected[i]));
    }

    const std::string host = hostSource(library);
    CompileOptions point;
    point.kernel = Kernel::Point;
    point.normalize = false;  // glslang's module of the host, as it is
    point.exactArithmetic = true;
    for (const char* which : {"mean_of", "variance_of"}) {
        point.entry = which;
        const CompileResult hosted = test::compileSourceOrFail(host, point);
        // A point kernel's inputs have room for the variance of its first parameter, which it
        // does not read: the band-limited kernel's point, then that room.
        const unsigned stride = inputStride(kernel.entry);
        const unsigned room = inputStride(hosted.entry) - stride;
        REQUIRE(room == hosted.entry.parameterComponents.front());
        std::vector<float> hostInputs;
        for (std::size_t at = 0; at < inputs.size(); at += stride) {
            hostInputs.insert(hostInputs.end(), inputs.begin() + at, inputs.begin() + at + stride);
            hostInputs.insert(hostInputs.end(), room, 0.0F);
        }
        (which[0] == 'm' ? c.mean : c.variance) = test::evaluateOrFail(hosted, hostInputs);
    }
    return c;
}

// The GLSL function's values are the kernel's to rounding. They are not bitwise: glslang folds
// the constant subexpressions of the text (the runtime's, such as log(12 / 0.3989)) in double,
// where the kernel computes them in float on the device, so the two differ by an ulp or a few
// there. Rounding errors reach a mean at the scale of the result's second moment E[R^2] = v + m^2
// and a variance at E[R^2] itself, through second - mean^2, and the rules' differences near a
// bound multiply them by up to a hundred: the two are held to 1e-4 of those scales (the largest
// differences seen here are 2.6e-5). Where the kernel itself moves further than that under a
// change of 1e-6 in its inputs (an approximate rule near a choice between its forms, such as
// exp(-x * x) at a variance of 100), the difference is held to twice that move.
void checkSame(const Compared& c, unsigned components) {
    REQUIRE(c.expected.size() == 2 * c.mean.size());
    REQUIRE(c.mean.size() == c.variance.size());
    float largestVariance = 0.0F;
    for (std::size_t point = 0; point < c.mean.size() / components; ++point)
        for (unsigned k = 0; k < components; ++k) {
            const std::size_t at = point * components + k;
            const std::size_t mean = 2 * point * components + k;
            const std::size_t variance = mean + components;
            const double m = c.expected[mean];
            const double v = c.expected[variance];
            const double second = v + m * m;
            INFO("point " << point << ", component " << k << ": kernel " << m << ", " << v
                          << " (moving by " << c.spread[mean] << ", " << c.spread[variance]
                          << "), GLSL " << c.mean[at] << ", " << c.variance[at]);
            CHECK(std::abs(c.mean[at] - m) <= 1e-4 * std::sqrt(second) + 2.0 * c.spread[mean]);
            CHECK(std::abs(c.variance[at] - v) <= 1e-4 * second + 2.0 * c.spread[variance]);
            largestVariance = std::max(largestVariance, c.variance[at]);
        }
    CHECK(largestVariance > 0.0F);  // the variances are there to compare
}

}  // namespace

TEST_CASE("the GLSL function computes the band-limited kernel", "[lavapipe]") {
    struct Case {
        const char* shader;
        unsigned in;
        unsigned other;
        unsigned out;
    };
    const Case cases[] = {
        // the truncated Gaussian's fit (a loop left by a flag), its box where none fits
        {"float shade(float y) { return pow(clamp(0.5 + 0.5 * cos(y), 0.0, 1.0), 20.0); }", 1, 0,
         1},
        {"float shade(float y) { return exp(-y * y); }", 1, 0, 1},
        {"float shade(float y) { return exp(min(y, 0.0)); }", 1, 0, 1},
        {"float shade(float y) { return step(0.5, fract(y)) + smoothstep(0.0, 1.0, y); }", 1, 0, 1},
        {"float shade(float y) { return atan(y) * log(1.0 + y * y); }", 1, 0, 1},
        {"float shade(float x, float t) { return sin(t * x) + fract(x); }", 1, 1, 1},
        {"vec3 shade(vec2 p) { return vec3(sin(p.x) * 2.0, fract(p.y), p.x * p.y); }", 2, 0, 3},
        // a branch, a loop and pow's bounded base: the runtime's control flow in the text
        {"vec2 shade(vec2 p) {\n"
         "    float s = 0.0;\n"
         "    for (int i = 1; i <= 3; ++i) s += sin(p.x * float(i)) / float(i);\n"
         "    float c = pow(clamp(0.5 + 0.5 * cos(p.y), 0.0, 1.0), 20.0);\n"
         "    return p.y > 0.0 ? vec2(s, c) : vec2(c, exp(-p.x * p.x));\n"
         "}",
         2, 0, 2},
    };
    for (const Case& c : cases) {
        INFO(c.shader);
        const auto compile = [&](const CompileOptions& options) {
            return test::compileSourceOrFail(c.shader, options);
        };
        checkSame(compare(compile, test::spreadInputs(c.in, c.other)), c.out);
    }
}

TEST_CASE("the GLSL function of a scene computes its band-limited kernel", "[lavapipe]") {
    const std::string scene = std::string(BLC_SOURCE_DIR) + "/shaders/color_circles_bumps.glsl";
    const auto compile = [&](const CompileOptions& options) {
        return test::compileOrFail(scene, options);
    };
    // A row of pixels across the image, and one near the horizon, at sigma = 0.5 px.
    const std::vector<float> image = pixelInputs(480, 320, 0.5F);
    std::vector<float> inputs;
    for (const unsigned row : {40U, 300U})
        for (unsigned x = 0; x < 480; x += 8)
            inputs.insert(inputs.end(), image.begin() + 4 * (row * 480 + x),
                          image.begin() + 4 * (row * 480 + x + 1));
    checkSame(compare(compile, inputs), 3);
}
