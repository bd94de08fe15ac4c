// The band-limited variant on lavapipe: zero variance gives the original shader back; the exact
// rules agree with double-precision quadrature; approximate ones stay within their documented
// tolerance; extreme inputs give no NaN, no infinity and no negative variance.
#include "glslang_module.hpp"
#include "ir/glsl_std_450_names.hpp"
#include "lavapipe.hpp"
#include "quadrature.hpp"
#include "rules/rule_sets.hpp"

#include <catch2/catch.hpp>
#include <spirv-tools/libspirv.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <set>
#include <string_view>

namespace {

using namespace blc;
using namespace blc::test;

struct RuleCase {
    const char* glsl;  // the body of float shade(float x)
    std::function<double(double)> f;
    Breaks breaks;
    double maxVariance;  // beyond it the moments overflow float, or quadrature is out of reach
};

const std::vector<RuleCase>& exactCases() {
    static const std::vector<RuleCase> cases = {
        {"return sin(x);", [](double x) { return std::sin(x); }, none, 1e4},
        {"return cos(x);", [](double x) { return std::cos(x); }, none, 1e4},
        {"return exp(x);", [](double x) { return std::exp(x); }, none, 4.0},
        {"return abs(x);", [](double x) { return std::abs(x); }, at({0.0}), 1e4},
        {"return sign(x);", [](double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }, at({0.0}),
         1e4},
        {"return fract(x);", [](double x) { return x - std::floor(x); }, integers, 1e2},
        {"return floor(x);", [](double x) { return std::floor(x); }, integers, 1e2},
        {"return step(0.25, x);", [](double x) { return x < 0.25 ? 0.0 : 1.0; }, at({0.25}), 1e4},
        {"return x < 0.7 ? 2.0 : -1.0;", [](double x) { return x < 0.7 ? 2.0 : -1.0; }, at({0.7}),
         1e4},
        {"return clamp(x, -0.5, 1.5);", [](double x) { return std::clamp(x, -0.5, 1.5); },
         at({-0.5, 1.5}), 1e4},
        {"return smoothstep(-1.0, 2.0, x);",
         [](double x) {
             const double t = std::clamp((x + 1.0) / 3.0, 0.0, 1.0);
             return t * t * (3.0 - 2.0 * t);
         },
         at({-1.0, 2.0}), 1e4},
        {"return max(x, 0.3);", [](double x) { return std::max(x, 0.3); }, at({0.3}), 1e4},
        {"return min(x, 0.3);", [](double x) { return std::min(x, 0.3); }, at({0.3}), 1e4},
        {"return x * x;", [](double x) { return x * x; }, none, 1e4},
        {"return 3.0 * x - 1.0;", [](double x) { return 3.0 * x - 1.0; }, none, 1e4},
        {"return ceil(x);", [](double x) { return std::ceil(x); }, integers, 1e2},
        {"return round(x);", [](double x) { return std::round(x); },
         [](double lo, double hi) {
             std::vector<double> halves = integers(lo + 0.5, hi + 0.5);
             for (double& h : halves) h -= 0.5;
             return halves;
         },
         1e2},
        {"return exp2(x);", [](double x) { return std::exp2(x); }, none, 4.0},
        {"return degrees(x);", [](double x) { return x * 180.0 / std::numbers::pi; }, none, 1e4},
        {"return x == 0.3 ? 1.0 : 0.0;", [](double) { return 0.0; }, none, 1e4},
    };
    return cases;
}

const std::vector<double> kMeans = {-2.7, -0.5, 0.0, 0.3, 1.0, 3.7};
const std::vector<double> kVariances = {1e-12, 1e-6, 1e-2, 1.0, 1e2, 1e4};

// The grid of kMeans x kVariances up to `maxVariance`, each as a float would hold it.
std::vector<std::pair<double, double>> grid(double maxVariance) {
    std::vector<std::pair<double, double>> points;
    for (const double m : kMeans)
        for (const double v : kVariances)
            if (v <= maxVariance) points.emplace_back(static_cast<float>(m), static_cast<float>(v));
    return points;
}

// The result's own size: 1 + the root of its second moment. A rule is a sum of at most four
// float terms of that size, each within 2 ulp (8 ulp = 9.5e-7), and its probabilities carry the
// erf approximation's 1.5e-7: the mean within 1.1e-6 of the size, the variance, a second moment
// less a square, within twice that of the size squared.
void checkExact(const std::pair<float, float>& got, const std::pair<double, double>& expected) {
    const auto [mean, variance] = expected;
    INFO("mean " << got.first << " vs " << mean << ", variance " << got.second << " vs "
                 << variance);
    const double scale = 1.0 + std::sqrt(variance + mean * mean);
    CHECK(std::abs(got.first - mean) <= 1.1e-6 * scale);
    CHECK(std::abs(got.second - variance) <= 2.2e-6 * scale * scale);
}

void checkExactRules(const char* rules, const std::vector<std::string>& replaced) {
    for (const RuleCase& c : exactCases()) {
        const std::string glsl = c.glsl;
        if (std::any_of(replaced.begin(), replaced.end(),
                        [&](const std::string& r) { return glsl.find(r) != std::string::npos; }))
            continue;
        INFO(rules << ": " << glsl);
        const std::vector<std::pair<double, double>> points = grid(c.maxVariance);
        const std::vector<std::pair<float, float>> values = moments(glsl, rules, points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            INFO("m = " << m << ", v = " << v);
            checkExact(values[i], quadrature(c.f, m, std::sqrt(v), c.breaks));
        }
    }
}

}  // namespace

TEST_CASE("the exact rules agree with quadrature", "[lavapipe]") { checkExactRules("blc", {}); }

TEST_CASE("smoothstep and clamp keep their small variances far past an end", "[lavapipe]") {
    // With the mean 2.5 to 5 standard deviations past an end, the variance is 1e-9 to 1e-4 of
    // the result's size, below checkExact's bound. It comes from truncated moments of the
    // Gaussian over the interval, by a recursion that amplifies its inputs' errors by about
    // |z|^6 (z the interval's near end in standard deviations): the tail's mass is taken to a
    // relative 1.2e-7 and the recursion about that end (docs/rules.md, "clamp and smoothstep"),
    // and lavapipe's exp, within 4e-7 (measured), leaves up to 3% of the variance at z = 3.2,
    // hence 5%. Before, the variance was 4.5 times the true one at m = 1.5, v = 0.1.
    const auto step = [](double x) {
        const double t = std::clamp(x / 0.5, 0.0, 1.0);
        return t * t * (3.0 - 2.0 * t);
    };
    const std::vector<std::pair<double, double>> points = {
        {1.5, 0.1}, {-1.0, 0.1}, {0.9, 0.02}, {-0.3, 0.01}, {1.2, 0.05}};
    const auto smooth = moments("return smoothstep(0.0, 0.5, x);", "blc", points);
    const auto clamped = moments("return clamp(x, 0.0, 0.5);", "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        const double s = std::sqrt(v);
        const auto exactSmooth = quadrature(step, m, s, at({0.0, 0.5}));
        const auto exactClamp =
            quadrature([](double x) { return std::clamp(x, 0.0, 0.5); }, m, s, at({0.0, 0.5}));
        INFO("m = " << m << ", v = " << v << ": smoothstep " << smooth[i].second << " vs "
                    << exactSmooth.second << ", clamp " << clamped[i].second << " vs "
                    << exactClamp.second);
        CHECK(std::abs(smooth[i].first - exactSmooth.first) <= 1.1e-6);
        CHECK(std::abs(smooth[i].second - exactSmooth.second) <= 0.05 * exactSmooth.second);
        CHECK(std::abs(clamped[i].first - exactClamp.first) <= 1.1e-6);
        CHECK(std::abs(clamped[i].second - exactClamp.second) <= 0.05 * exactClamp.second);
    }
}

// yb18 shares blc's closed forms except where it has rules of its own (fract, floor, clamp,
// smoothstep, select) or none (ceil, round).
TEST_CASE("yb18's exact rules agree with quadrature", "[lavapipe]") {
    checkExactRules("yb18", {"fract", "floor", "ceil", "round", "clamp", "smoothstep", "?"});
}

TEST_CASE("yb18's tent rules agree with tent quadrature", "[lavapipe]") {
    // fract, floor and mod are exact for Yang & Barnes' tent density of the Gaussian's variance.
    const std::vector<RuleCase> cases = {
        {"return fract(x);", [](double x) { return x - std::floor(x); }, integers, 1e4},
        {"return floor(x);", [](double x) { return std::floor(x); }, integers, 1e4},
        {"return mod(x, 0.5);", [](double x) { return x - 0.5 * std::floor(x / 0.5); },
         [](double lo, double hi) {
             std::vector<double> halves = integers(2.0 * lo, 2.0 * hi);
             for (double& h : halves) h *= 0.5;
             return halves;
         },
         1e2},
    };
    for (const RuleCase& c : cases) {
        INFO(c.glsl);
        const std::vector<std::pair<double, double>> points = grid(c.maxVariance);
        const std::vector<std::pair<float, float>> values = moments(c.glsl, "yb18", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            INFO("m = " << m << ", v = " << v);
            checkExact(values[i], tentQuadrature(c.f, m, v, c.breaks));
        }
    }
}

namespace {

// Kernels beyond this size take lavapipe minutes to compile (4 minutes for 13_loop_16_octaves_fbm
// under blc): the corpus's two largest programs, 200,000 to 650,000 words, against at most
// 100,000 for any other.
constexpr std::size_t kLargeKernelWords = 150000;

using RuleUse = std::pair<std::string, std::string>;  // an instruction and the rule it takes

CompileOptions exactVariant(const char* rules) {
    CompileOptions options = bandlimited(rules);
    options.fallbackToMean = std::string(rules) != "blc";  // what a set lacks: at the mean
    options.exactArithmetic = true;
    return options;
}

// The variant of `file` given zero variance against the original at 256 points, bitwise.
// With exact arithmetic on both sides: otherwise lavapipe fuses a multiply into an add only where
// the product has one use, and the variant's variance code uses the means a second time.
void checkZeroVarianceOf(const std::string& file, const CompileResult& variant) {
    INFO(file);
    CompileOptions exact;
    exact.exactArithmetic = true;
    const CompileResult original = test::compileOrFail(file, exact);
    std::vector<float> inputs;
    const unsigned n = original.entry.parameterComponents[0];
    for (unsigned i = 0; i < 256; ++i) {
        for (unsigned p = 0; p < original.entry.parameterComponents.size(); ++p)
            for (unsigned c = 0; c < original.entry.parameterComponents[p]; ++c)
                inputs.push_back(static_cast<float>(
                    std::fmod((i + 0.5) * (0.6180339887 + 0.1 * (c + p)), 1.0) * 320.0));
        for (unsigned c = 0; c < n; ++c) inputs.push_back(0.0F);
    }
    const std::vector<float> a = test::evaluateOrFail(original, inputs);
    const std::vector<float> b = test::evaluateOrFail(variant, inputs);
    const unsigned m = original.entry.resultComponents;
    std::size_t differing = 0;
    for (std::size_t point = 0; point < 256; ++point)
        for (unsigned c = 0; c < m; ++c) {
            const float x = a[point * m + c];
            const float mean = b[point * 2 * m + c];
            const float var = b[point * 2 * m + m + c];
            differing += test::sameResult(x, mean) ? 0 : 1;
            CHECK(var == 0.0F);
        }
    CHECK(differing == 0);
}

// Every corpus program under `rules` but the large ones, which have tests of their own under
// blc; under every set, each rule that a large program's variant takes must be taken by a
// program checked here, so that skipping them loses no rule.
void checkZeroVariance(const char* rules) {
    INFO(rules);
    std::set<RuleUse> checked;
    std::set<RuleUse> skipped;
    for (const std::string& file : test::corpusFiles()) {
        const CompileResult variant = test::compileOrFail(file, exactVariant(rules));
        const bool large = variant.spirv.size() > kLargeKernelWords;
        for (const RuleChoice& r : variant.rules)
            (large ? skipped : checked).insert({r.instruction, r.rule});
        if (!large) checkZeroVarianceOf(file, variant);
    }
    for (const RuleUse& use : skipped) {
        INFO(use.first << " by '" << use.second << "' in a large program only");
        CHECK(checked.count(use) == 1);
    }
}

// A large program under blc, alone (ctest runs the two side by side; tests/CMakeLists.txt runs
// them without LLVM's optimizer).
void checkLargeProgram(const std::string& name) {
    const std::vector<std::string> files = test::corpusFiles();
    const auto file = std::find_if(files.begin(), files.end(),
                                   [&](const std::string& f) { return f.ends_with("/" + name); });
    REQUIRE(file != files.end());
    const CompileResult variant = test::compileOrFail(*file, exactVariant("blc"));
    CHECK(variant.spirv.size() > kLargeKernelWords);
    checkZeroVarianceOf(*file, variant);
}

}  // namespace

TEST_CASE("zero variance gives the original shader", "[lavapipe][unoptimized]") {
    checkZeroVariance("blc");
}
TEST_CASE("zero variance gives the original shader: 13_loop_16_octaves_fbm", "[lavapipe][large]") {
    checkLargeProgram("13_loop_16_octaves_fbm.glsl");
}
TEST_CASE("zero variance gives the original shader: 14_loop_64_iterations", "[lavapipe][large]") {
    checkLargeProgram("14_loop_64_iterations.glsl");
}
// The styles corpus under blc, its large variants left out (two are over the limit: the
// domain-warped fbm and the repeated boxes); without LLVM's optimizer, as the large programs
// (tests/CMakeLists.txt).
TEST_CASE("zero variance gives the original shader: the styles corpus", "[lavapipe][large]") {
    for (const std::string& file : test::styleFiles()) {
        const CompileResult variant = test::compileOrFail(file, exactVariant("blc"));
        if (variant.spirv.size() <= kLargeKernelWords) checkZeroVarianceOf(file, variant);
    }
}
TEST_CASE("zero variance gives the original shader under yb18", "[lavapipe][unoptimized]") {
    checkZeroVariance("yb18");
}
TEST_CASE("zero variance gives the original shader under dorn", "[lavapipe][unoptimized]") {
    checkZeroVariance("dorn");
}
// One test per li20 kernel, so that ctest runs them side by side.
TEST_CASE("zero variance gives the original shader under li20", "[lavapipe][unoptimized]") {
    checkZeroVariance("li20");
}
TEST_CASE("zero variance gives the original shader under li20:box", "[lavapipe][unoptimized]") {
    checkZeroVariance("li20:box");
}
TEST_CASE("zero variance gives the original shader under li20:tent", "[lavapipe][unoptimized]") {
    checkZeroVariance("li20:tent");
}
TEST_CASE("zero variance gives the original shader under li20:mode", "[lavapipe][unoptimized]") {
    checkZeroVariance("li20:mode");
}
TEST_CASE("zero variance gives the original shader under li20:taylor", "[lavapipe][unoptimized]") {
    checkZeroVariance("li20:taylor");
}
TEST_CASE("zero variance gives the original shader under mc:2", "[lavapipe][unoptimized]") {
    checkZeroVariance("mc:2");
}
TEST_CASE("zero variance gives the original shader under gh:2", "[lavapipe][unoptimized]") {
    checkZeroVariance("gh:2");
}
// blc:linear keeps each instruction for its mean and scales the variance by a slope held finite,
// so v = 0 gives 0 by construction; its rules are checked at v = 0 by the extremes sweep and the
// first-order test (the corpus sweep under it takes minutes).
TEST_CASE("zero variance gives the original shader under mean", "[lavapipe][unoptimized]") {
    checkZeroVariance("mean");
}

// Kernel::BandlimitedMean is Kernel::Bandlimited without the variance store: the same means,
// bitwise (exact arithmetic on both, so that removing the variance code cannot change how the
// driver fuses the mean's), a result of the mean alone, and less code once nothing reads the
// result's variance. Every small corpus program, at means and variances spread over decades.
TEST_CASE("the band-limited kernel of the mean alone gives the same means", "[lavapipe]") {
    CompileOptions options = exactVariant("blc");
    CompileOptions meanOnly = options;
    meanOnly.kernel = Kernel::BandlimitedMean;
    std::size_t checked = 0;
    for (const std::string& file : test::corpusFiles()) {
        const CompileResult both = test::compileOrFail(file, options);
        if (both.spirv.size() > kLargeKernelWords / 10) continue;
        INFO(file);
        const CompileResult mean = test::compileOrFail(file, meanOnly);
        CHECK(mean.kernel == Kernel::BandlimitedMean);
        CHECK(mean.spirv.size() < both.spirv.size());
        const EntrySignature& entry = both.entry;
        const unsigned m = entry.resultComponents;
        REQUIRE(resultStride(entry, Kernel::BandlimitedMean) == m);
        unsigned all = 0;
        for (const unsigned n : entry.parameterComponents) all += n;
        const unsigned smoothed = smoothedComponents(entry);
        const std::vector<float> inputs = test::spreadInputs(smoothed, all - smoothed);
        const std::vector<float> a = test::evaluateOrFail(both, inputs);
        const std::vector<float> b = test::evaluateOrFail(mean, inputs);
        REQUIRE(a.size() == 2 * b.size());
        std::size_t differing = 0;
        for (std::size_t point = 0; point < b.size() / m; ++point)
            for (unsigned c = 0; c < m; ++c)
                differing += test::sameResult(a[point * 2 * m + c], b[point * m + c]) ? 0 : 1;
        CHECK(differing == 0);
        ++checked;
    }
    CHECK(checked >= 10);
}

TEST_CASE("the band-limited kernel of the mean alone refuses to write a variance", "[lavapipe]") {
    CompileOptions options = bandlimited("blc");
    options.kernel = Kernel::BandlimitedMean;
    options.exportFunction = true;
    options.outputVariance = true;
    std::vector<Diagnostic> messages;
    const CompileResult refused =
        compileSource("float shade(float x) { return sin(x); }", "t.glsl", options,
                      [&](const Diagnostic& d) { messages.push_back(d); });
    CHECK(refused.status == Status::UsageOrIo);
    CHECK(refused.spirv.empty());
    REQUIRE(messages.size() == 1);
    CHECK(messages[0].message.find("no variance") != std::string::npos);
}

namespace {

// Float's unit roundoff, 2^-23 relative to the value, and the absolute 2^-21 that Vulkan allows
// log near 1.
constexpr double kUlp = 0x1.0p-23;
constexpr double kLogAbsolute = 0x1.0p-21;

// Points at sigma / m = 1e-3 (the rules' narrow-box Taylor branch) and 0.05, 1/6 (their
// antiderivatives), where the box of half-width sqrt(3 v) stays clear of the pole at 0.
std::vector<std::pair<double, double>> positivePoints() {
    std::vector<std::pair<double, double>> points;
    for (const double m : {0.5, 1.0, 3.0, 20.0})
        for (const double relative : {1e-3, 0.05, 1.0 / 6.0})
            points.emplace_back(static_cast<float>(m),
                                static_cast<float>((relative * m) * (relative * m)));
    return points;
}

}  // namespace

TEST_CASE("the box-kernel rules agree with box quadrature", "[lavapipe]") {
    // sqrt, inversesqrt, log, pow, 1/x and log2 are x^q or log x under Yang & Barnes' box of
    // the input's variance (docs/rules.md): exact under that box, so the reference integrates
    // over it. The bounds are the float error of the rule's formulas:
    // - antiderivatives F at m +- r, r = sqrt(3 v): (F(m + r) - F(m - r)) / 2r with |F| at most
    //   2 (m + r)(M + a), M the largest |f| on the box, a = 1.5 for log (log^2 x - 2 log x + 2
    //   <= (|log x| + 1.5)^2), each F within e = (3 + 2 |p log2(m + r)|) ulp for pow to the
    //   power p (Vulkan's bound for pow) plus log's 2^-21: the mean within 4 e (1 + m / r)(M + a),
    //   the second moment within 4 e (1 + m / r)(M + a)^2, the variance within that plus 2 |mean|
    //   times the mean's;
    // - the Taylor branch (r < 0.05 m, so u = v / m^2 < 8.3e-4) drops the box's fourth-moment
    //   terms, relatively below 10 u^2 for the mean and 10 u for the variance for these q (the
    //   largest, q = -1, has 5.4 u), plus e for each.
    // The first-order rule (mean f(m), variance f'(m)^2 v) misses the mean by f''(m) v / 2,
    // far beyond these bounds at sigma / m = 1/6.
    struct BoxCase {
        const char* glsl;
        std::function<double(double)> f;
        double power;     // the largest power the rule raises m + r to; 0 for log
        double absolute;  // a above
        double scale;     // the result is x^q or log x times it
    };
    const std::vector<BoxCase> cases = {
        {"return sqrt(x);", [](double x) { return std::sqrt(x); }, 2.0, 0.0, 1.0},
        {"return inversesqrt(x);", [](double x) { return 1.0 / std::sqrt(x); }, 0.5, 0.0, 1.0},
        {"return log(x);", [](double x) { return std::log(x); }, 0.0, 1.5, 1.0},
        {"return pow(x, 2.5);", [](double x) { return std::pow(x, 2.5); }, 6.0, 0.0, 1.0},
        {"return 1.0 / x;", [](double x) { return 1.0 / x; }, 1.0, 0.0, 1.0},
        {"return -2.0 / x;", [](double x) { return -2.0 / x; }, 1.0, 0.0, 2.0},
        {"return log2(x);", [](double x) { return std::log2(x); }, 0.0, 1.5,
         1.0 / std::numbers::ln2},
    };
    const std::vector<std::pair<double, double>> points = positivePoints();
    for (const BoxCase& c : cases) {
        INFO(c.glsl);
        const std::vector<std::pair<float, float>> values = moments(c.glsl, "blc", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            const auto [mean, variance] = boxQuadrature(c.f, m, v, none);
            const double r = std::sqrt(3.0 * v);
            const double u = v / (m * m);
            const double e =
                kUlp * (3.0 + 2.0 * std::abs(c.power * std::log2(m + r))) + kLogAbsolute;
            const double largest =
                std::max({std::abs(c.f(m - r)), std::abs(c.f(m)), std::abs(c.f(m + r))}) / c.scale;
            const double size = c.scale * (largest + c.absolute);
            double meanBound = 0.0;
            double varianceBound = 0.0;
            if (r < 0.05 * m) {
                meanBound = (e + 10.0 * u * u) * size;
                varianceBound = (4.0 * e + 10.0 * u) * variance;
            } else {
                meanBound = 4.0 * e * (1.0 + m / r) * size;
                varianceBound =
                    4.0 * e * (1.0 + m / r) * size * size + 2.0 * std::abs(mean) * meanBound;
            }
            INFO("m = " << m << ", v = " << v << ": mean " << values[i].first << " vs " << mean
                        << " +- " << meanBound << ", variance " << values[i].second << " vs "
                        << variance << " +- " << varianceBound);
            CHECK(std::abs(values[i].first - mean) <= meanBound);
            CHECK(std::abs(values[i].second - variance) <= varianceBound);
        }
    }
}

TEST_CASE("a product of bounded values keeps moments that a distribution on its range has",
          "[lavapipe]") {
    // z = clamp(x, -4, 4) is exact; z * z has range [0, 16], so Var <= E (16 - E) (Bhatia and
    // Davis) for every distribution of z. The Gaussian square rule's 4 m^2 v + 2 v^2 of z's
    // exact moments is 490 at v = 1e4, over a hundred times the truth (4.2): the bound cuts it
    // to 5.3. Where z is near-Gaussian (small v) the rule stays exact.
    const auto f = [](double x) { return std::pow(std::clamp(x, -4.0, 4.0), 2); };
    const std::vector<std::pair<double, double>> points = {
        {0.3, 1e-2}, {-1.0, 1e-2}, {0.0, 1e2}, {1.0, 1e2}, {3.7, 1e2}, {0.0, 1e4}, {3.7, 1e4}};
    const std::vector<std::pair<float, float>> values =
        moments("float z = clamp(x, -4.0, 4.0); return z * z;", "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        const auto [mean, variance] = quadrature(f, m, std::sqrt(v), at({-4.0, 4.0}));
        INFO("m = " << m << ", v = " << v << ": " << values[i].first << ", " << values[i].second
                    << " vs " << mean << ", " << variance);
        if (v < 1.0) {
            checkExact(values[i], {mean, variance});
            continue;
        }
        // The mean m_z^2 + v_z is exact; the bound is of the rule's own mean, with the range's
        // outward rounding (16.0001) and float rounding of a product of terms near 16.
        CHECK(std::abs(values[i].first - mean) <= 1.1e-6 * 17.0 * 17.0);
        CHECK(values[i].second <= values[i].first * (16.0002 - values[i].first) + 1e-4);
        CHECK(values[i].second <= 2.5 * variance);
    }
}

TEST_CASE("a product of values in [0, 1] keeps a mean that a joint law can have", "[lavapipe]") {
    // step(0.5, x) step(x, 0.7) is the indicator of [0.5, 0.7]: E[AB] >= E A + E B - 1, which is
    // its probability here, as the two events cover the line. The product of the steps' linear
    // parts is only the first term of the bivariate normal's series: 0.354 for 0.383 at
    // x ~ N(0.6, 0.04). Within 1e-5, the erf approximation's error, wherever the linear parts'
    // estimate falls below the bound (so up to sigma near the interval's width; at sigma = 1 it
    // is 0.134, within the bounds, for 0.080); where the interval is far from the mean the
    // probability is 0.
    const std::vector<std::pair<double, double>> points = {
        {0.6, 0.04}, {0.52, 0.01}, {0.6, 1e-4}, {3.0, 0.04}, {0.45, 0.02}};
    const auto values = moments("return step(0.5, x) * step(x, 0.7);", "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        const double p = normalCdf((0.7 - m) / std::sqrt(v)) - normalCdf((0.5 - m) / std::sqrt(v));
        INFO("m = " << m << ", v = " << v << ": " << values[i].first << " vs " << p);
        CHECK(std::abs(values[i].first - p) <= 1e-5);
    }
}

TEST_CASE("abs(u) against a constant is the normal mass inside or beyond", "[lavapipe]") {
    // P(|x - 0.6| < 0.1) = Phi((0.7 - m) / s) - Phi((0.5 - m) / s) exactly for x ~ N(m, s^2),
    // within 1e-5 (the erf approximation); its complement for the other side. The comparison of
    // |u|'s own moments took the folded normal for a normal: 0.31 for 0.38 at m = 0.6, s = 0.2.
    const std::vector<std::pair<double, double>> points = {
        {0.6, 0.04}, {0.75, 0.01}, {0.3, 1.0}, {0.6, 1e-6}, {2.0, 0.04}};
    const auto inside = moments("return abs(x - 0.6) < 0.1 ? 1.0 : 0.0;", "blc", points);
    const auto beyond = moments("return 0.1 <= abs(x - 0.6) ? 1.0 : 0.0;", "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        const double p = normalCdf((0.7 - m) / std::sqrt(v)) - normalCdf((0.5 - m) / std::sqrt(v));
        INFO("m = " << m << ", v = " << v << ": " << inside[i].first << ", " << beyond[i].first
                    << " vs " << p);
        CHECK(std::abs(inside[i].first - p) <= 1e-5);
        CHECK(std::abs(beyond[i].first - (1.0 - p)) <= 1e-5);
    }
}

TEST_CASE("max and min against a constant are the and and the or of their sides", "[lavapipe]") {
    // max(a, b) < c is a < c and b < c, min(a, b) > c both above, min(a, b) < c either below: of
    // independent x and y, products of the sides' normal probabilities (a side abs(u) the mass
    // of a band), within 1e-5. Clark's maximum of the two, compared as a normal, gave 0.218 for
    // the box's 0.299 at the first point.
    const std::vector<Point2> points = {{0.6, 0.5, 0.04, 0.04},
                                        {0.7, 0.45, 0.01, 0.09},
                                        {0.6, 0.5, 1e-6, 1e-6},
                                        {2.0, -1.0, 0.25, 0.25}};
    const auto box =
        moments2("return max(abs(p.x - 0.6), abs(p.y - 0.5)) < 0.15 ? 1.0 : 0.0;", "blc", points);
    const auto above = moments2("return min(p.x, p.y) > 0.55 ? 1.0 : 0.0;", "blc", points);
    const auto below = moments2("return 0.55 > min(p.x, p.y) ? 1.0 : 0.0;", "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Point2& p = points[i];
        const double sx = std::sqrt(p.vx);
        const double sy = std::sqrt(p.vy);
        auto band = [](double m, double s, double centre) {
            return normalCdf((centre + 0.15 - m) / s) - normalCdf((centre - 0.15 - m) / s);
        };
        const double inBox = band(p.mx, sx, 0.6) * band(p.my, sy, 0.5);
        const double bothAbove = normalCdf((p.mx - 0.55) / sx) * normalCdf((p.my - 0.55) / sy);
        INFO("(" << p.mx << ", " << p.my << "): " << box[i].first << ", " << above[i].first << ", "
                 << below[i].first << " vs " << inBox << ", " << bothAbove);
        CHECK(std::abs(box[i].first - inBox) <= 1e-5);
        CHECK(std::abs(above[i].first - bothAbove) <= 1e-5);
        CHECK(std::abs(below[i].first - (1.0 - bothAbove)) <= 1e-5);
    }
}

TEST_CASE("short circuits are the probabilities of both and of either", "[lavapipe]") {
    // glslang writes a && b and a || b with a right operand that is more than a name as
    // select(a, b, a) and select(!a, b, a): their last arm is a where a has failed (held). Of
    // independent x and y, P(a && b) = Pa Pb and P(a || b) = Pa + Pb - Pa Pb, with Pa and Pb the
    // normal probabilities of two affine tests (exact rules: within 1e-5, the erf
    // approximation's error). Taking the last arm at its unconditioned probability gave
    // Pa Pb + (1 - Pa) Pa for the 'and': 0.75 for 0.25 at the first point.
    const std::vector<Point2> points = {{3.0, 2.0, 0.04, 0.09},
                                        {3.1, 1.8, 0.04, 0.09},
                                        {2.7, 2.5, 0.25, 0.01},
                                        {-1.0, 2.0, 1e-6, 0.09}};
    const auto both = moments2("return (p.x > 3.0 && p.y * 0.5 > 1.0) ? 1.0 : 0.0;", "blc", points);
    const auto either =
        moments2("return (p.x > 3.0 || p.y * 0.5 > 1.0) ? 1.0 : 0.0;", "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Point2& p = points[i];
        const double pa = normalCdf((p.mx - 3.0) / std::sqrt(p.vx));
        const double pb = normalCdf((p.my - 2.0) / std::sqrt(p.vy));
        INFO("(" << p.mx << ", " << p.my << "): " << both[i].first << ", " << either[i].first
                 << " vs " << pa * pb << ", " << pa + pb - pa * pb);
        CHECK(std::abs(both[i].first - pa * pb) <= 1e-5);
        CHECK(std::abs(either[i].first - (pa + pb - pa * pb)) <= 1e-5);
    }
    // Of one input, the covariance of their linear parts joins the two tests as for an
    // OpLogicalAnd, held to the bounds of any joint law: inside (0.5, 0.7) and outside it, the
    // bounds max(0, pa + pb - 1) and 0 are the exact probabilities (the events cover the line, or
    // are disjoint). Independent, the first came out Pa Pb: 0.478 for 0.383 at x ~ N(0.6, 0.04).
    const std::vector<Point2> one = {{0.6, 0.0, 0.04, 0.0}, {0.52, 0.0, 0.01, 0.0}};
    const auto inside = moments2("return (p.x > 0.5 && p.x < 0.7) ? 1.0 : 0.0;", "blc", one);
    const auto outside = moments2("return (p.x < 0.5 || p.x > 0.7) ? 1.0 : 0.0;", "blc", one);
    for (std::size_t i = 0; i < one.size(); ++i) {
        const double s = std::sqrt(one[i].vx);
        const double p = normalCdf((0.7 - one[i].mx) / s) - normalCdf((0.5 - one[i].mx) / s);
        INFO(one[i].mx << ": " << inside[i].first << ", " << outside[i].first << " vs " << p);
        CHECK(std::abs(inside[i].first - p) <= 1e-5);
        CHECK(std::abs(outside[i].first - (1.0 - p)) <= 1e-5);
    }
}

TEST_CASE("atan's second-order Taylor rule is within its remainder bounds", "[lavapipe]") {
    // With d = X - m: atan X = T3(d) + R4, |R4| <= M4 d^4 / 24, M4 = sup |atan''''| = 4.6686, so
    // |E atan X - (atan m + atan''(m) v / 2)| <= M4 3 v^2 / 24. And atan X = atan m + atan'(m) d
    // + R2 with |R2| <= M2 d^2 / 2, M2 = sup |atan''| = 3 sqrt(3) / 8: Var atan X - atan'(m)^2 v
    // = 2 atan'(m) Cov(d, R2) + Var R2, within M2 atan'(m) E|d|^3 + M2^2 3 v^2 / 4, with
    // E|d|^3 = 2 sqrt(2 / pi) sigma^3. Vulkan allows atan 4096 ulp. The reference is Gaussian
    // quadrature; a first-order mean atan(m) misses it by atan''(m) v / 2, beyond the bound.
    constexpr double m4 = 4.669;
    const double m2 = 3.0 * std::sqrt(3.0) / 8.0;
    std::vector<std::pair<double, double>> points = positivePoints();
    for (const double m : {-2.0, 0.0}) points.emplace_back(m, 0.01);
    const std::vector<std::pair<float, float>> values = moments("return atan(x);", "blc", points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [m, v] = points[i];
        const double s = std::sqrt(v);
        const auto [mean, variance] = quadrature([](double x) { return std::atan(x); }, m, s, none);
        const double slope = 1.0 / (1.0 + m * m);
        const double meanBound = m4 * v * v / 8.0 + 4096.0 * kUlp * std::abs(std::atan(m));
        const double varianceBound =
            m2 * slope * 2.0 * std::sqrt(2.0 / std::numbers::pi) * s * s * s +
            0.75 * m2 * m2 * v * v + 8.0 * kUlp * variance;
        INFO("m = " << m << ", v = " << v << ": mean " << values[i].first << " vs " << mean
                    << " +- " << meanBound << ", variance " << values[i].second << " vs "
                    << variance << " +- " << varianceBound);
        CHECK(std::abs(values[i].first - mean) <= meanBound);
        CHECK(std::abs(values[i].second - variance) <= varianceBound);
    }
}

namespace {

// The instructions that `set` has a rule for, named as RuleChoice names them ("OpFMul", "Sin").
std::vector<std::string> ruleInstructions(const RuleSet& set) {
    std::vector<std::string> names;
    for (const auto& [op, rule] : rules::blcRules().core) {
        ir::Instruction inst;
        inst.opcode = op;
        if (rules::findRule(set, inst) != nullptr)
            names.push_back(std::string("Op") + spvOpcodeString(static_cast<unsigned>(op)));
    }
    for (const auto& [number, rule] : rules::blcRules().glsl) {
        ir::Instruction inst;
        inst.opcode = spv::Op::OpExtInst;
        inst.operands = {ir::id(1), ir::literal(number)};
        if (rules::findRule(set, inst) != nullptr) names.emplace_back(ir::glslStd450Name(number));
    }
    return names;
}

void checkExtremes(const char* rules) {
    // Each rule at means on and near its domain's boundaries, up to the largest float and
    // infinite, and variances from 0 to the largest float and infinite, wherever the original is
    // finite: the moments are finite (held to the largest float where the true ones are beyond
    // it), the variance >= 0, and under blc, where the function's values lie in a known
    // interval, the mean does too (up to 1e-6: exp(min(x, 0)) came out as 1.2e6 where the mean
    // held it at 0). The published sets compose as published, and leave the interval: yb18's
    // log-normal of exp(-x^2) exceeds 1 at large variances, and so do li20's kernels where their
    // near side is held to 1e-6 of the spread beyond a nearer bound.
    struct Sweep {
        const char* glsl;
        double lowest;       // the smallest mean inside the domain
        double maxVariance;  // where the rule's moments are defined (exp: within the floats)
        double highest = 3.4e38;
        double least = -std::numeric_limits<double>::infinity();  // the function's values
        double most = std::numeric_limits<double>::infinity();
    };
    const std::vector<Sweep> sweeps = {
        {"return sin(x);", -3.4e38, 3.4e38},
        {"return cos(x);", -3.4e38, 3.4e38},
        {"return exp(x);", -3.4e38, 40.0, 40.0},
        {"return abs(x);", -3.4e38, 3.4e38},
        {"return sign(x);", -3.4e38, 3.4e38},
        {"return fract(x);", -3.4e38, 3.4e38},
        {"return floor(x);", -3.4e38, 3.4e38},
        {"return step(0.25, x);", -3.4e38, 3.4e38},
        {"return clamp(x, -1.0, 1.0);", -3.4e38, 3.4e38},
        {"return smoothstep(-1.0, 1.0, x);", -3.4e38, 3.4e38},
        {"return max(x, 0.0);", -3.4e38, 3.4e38},
        {"return x * x;", -3.4e38, 3.4e38, 3.4e38},
        {"return x < 0.5 ? 1.0 : 0.0;", -3.4e38, 3.4e38},
        {"return sqrt(x);", 0.0, 3.4e38},
        {"return inversesqrt(x);", 1e-30, 3.4e38},
        {"return log(x);", 1e-30, 3.4e38},
        {"return pow(x, 3.0);", 0.0, 1e10, 1e10},
        {"return 1.0 / x;", 1e-30, 3.4e38},
        {"return atan(x, 1.0);", -3.4e38, 3.4e38},
        {"return atan(x);", -3.4e38, 3.4e38},
        {"return ceil(x);", -3.4e38, 3.4e38},
        {"return round(x);", -3.4e38, 3.4e38},
        {"return exp2(x);", -3.4e38, 40.0, 40.0},
        {"return log2(x);", 1e-30, 3.4e38},
        // The clamped domain: exp, sin and fract of a value bounded on one side or both, or on a
        // single point.
        {"return exp(-(x * x));", -3.4e38, 3.4e38, 3.4e38, 0.0, 1.0},
        {"return exp(min(x, 0.0));", -3.4e38, 3.4e38, 3.4e38, 0.0, 1.0},
        {"return sin(min(x, 0.5));", -3.4e38, 3.4e38, 3.4e38, -1.0, 1.0},
        {"return pow(clamp(x, 0.0, 1.0), 20.0);", -3.4e38, 3.4e38, 3.4e38, 0.0, 1.0},
        {"return sin(x * x);", -3.4e38, 3.4e38, 3.4e38},
        {"return exp(clamp(x, 0.5, 0.5));", -3.4e38, 3.4e38},
        {"return exp(fract(x) * 30.0);", -3.4e38, 3.4e38},
        {"return pow(0.5 + 0.5 * sin(x), 20.0);", -3.4e38, 3.4e38},
        {"return pow(clamp(x, 0.0, 1.0), 50.0);", -3.4e38, 3.4e38},
        {"return fract(1.7 * fract(x) + 0.13);", -3.4e38, 3.4e38},
        {"return fract(1.5 * sin(x) + 0.9);", -3.4e38, 3.4e38},
        {"return x / (1.0 + x * x);", -3.4e38, 3.4e38, 3.4e38},
        // Divisors bounded below by a positive bound (a Gamma, exponential or truncated law),
        // and a quotient whose operands share a residual.
        {"return 1.0 / (x * x + 0.1) + (x * x + 0.3) / (x * x + 0.1);", -3.4e38, 3.4e38, 3.4e38,
         0.0, 13.0},
        {"return (sin(x) + 2.0) / (sin(x) + 3.0);", -3.4e38, 3.4e38, 3.4e38, 0.25, 1.5},
        // Absolute values of affine functions of fract and mod, a vector's among them (means
        // within 1e6: at 1e30 the original's mod of a vector by 2 is the compiler's rounding,
        // 1 on lavapipe where the scalar's is 0).
        {"vec2 r = abs(mod(vec2(x, 2.0 * x), 2.0) - 1.0); return r.x + r.y"
         " + abs(fract(x) - 0.3);",
         -1e6, 3.4e38, 1e6, 0.0, 2.7},
        {"return mod(floor(x), 2.0);", -3.4e38, 3.4e38},
        {"return float(int(floor(x)) % 3);", -1e6, 3.4e38, 1e6},
        // The rest of the table, so that every rule of every set is swept (checked below).
        {"return x - floor(x) + mod(x, 3.0);", -3.4e38, 3.4e38},
        {"return dot(vec2(x, 1.0), vec2(2.0, x));", -3.4e38, 3.4e38},
        {"return (vec2(x, 1.0) * x).y + (mat2(1.0, 2.0, 3.0, 4.0) * vec2(x, 1.0)).y"
         " + (vec2(x, 1.0) * mat2(1.0, 2.0, 3.0, 4.0)).y;",
         -3.4e38, 3.4e38},
        {"return (x > 0.5 ? 1.0 : 0.0) + (x <= 0.5 ? 2.0 : 0.0) + (x >= 0.25 ? 4.0 : 0.0)"
         " + (x == 0.5 ? 8.0 : 0.0) + (x != 0.5 ? 16.0 : 0.0);",
         -3.4e38, 3.4e38, 3.4e38, 0.0, 31.0},
        {"return (!(x < 0.5) ? 1.0 : 0.0) + ((x < 0.5) && (x > -0.5) ? 2.0 : 0.0)"
         " + ((x < 0.5) || (x > 1.5) ? 4.0 : 0.0) + ((x < 0.5) == (x > -0.5) ? 8.0 : 0.0)"
         " + ((x < 0.5) != (x > -0.5) ? 16.0 : 0.0);",
         -3.4e38, 3.4e38, 3.4e38, 0.0, 31.0},
        {"return float(int(floor(x)) * 3 - 2 + (-int(floor(x))));", -1e6, 3.4e38, 1e6},
        {"int i = int(floor(x)); return float(i < 2) + float(i <= 2) + float(i > 2)"
         " + float(i >= 2) + float(i == 2) + float(i != 2);",
         -1e6, 3.4e38, 1e6, 0.0, 6.0},
        {"uint u = uint(floor(abs(x))); return float(u % 3u) + float(u < 2u) + float(u <= 2u)"
         " + float(u > 2u) + float(u >= 2u);",
         -1e6, 3.4e38, 1e6, 0.0, 6.0},
        {"return fma(x, x, 1.0);", -3.4e38, 3.4e38},
        {"return roundEven(x) + degrees(x) + radians(x);", -3.4e38, 3.4e38},
        {"return max(x, 0.5 * x) + min(x, 2.0 * x);", -3.4e38, 3.4e38},
        {"return mix(x, 2.0, 0.25) + mix(1.0, 2.0, fract(x));", -3.4e38, 3.4e38},
        {"return length(vec2(x, 1.0)) + distance(x, 0.5);", -3.4e38, 3.4e38},
        {"return distance(vec2(x, 0.5), vec2(1.0, x));", -3.4e38, 3.4e38},
        // x^3's moments leave the floats beyond v = 1e8 (mc:8's samples' cubes before that)
        {"return sqrt(max(x - 0.5, 0.0)) + pow(max(x, 0.2), 3.0);", -3.4e38, 1e8},
        // cross's z is x * x - 0.5, whose mean at v = 3.4e38 is the largest float: a larger
        // multiple of it leaves the floats, as its true mean does.
        {"return dot(cross(vec3(x, 1.0, 0.5), vec3(0.5, x, 2.0)), vec3(1.0, 2.0, 0.25));", -3.4e38,
         3.4e38},
        {"return dot(reflect(vec3(x, 1.0, 0.5), vec3(0.6, 0.0, 0.8) * sin(x)), vec3(1.0));",
         -3.4e38, 3.4e38},
        {"return dot(refract(vec3(x, 1.0, 0.5), vec3(0.6, 0.0, 0.8) * sin(x), 1.3), vec3(1.0));",
         -3.4e38, 3.4e38},
        {"return dot(faceforward(vec3(x, 1.0, 0.5), vec3(0.5, x, -1.0), vec3(0.2, 0.3, x)),"
         " vec3(1.0, 2.0, 0.25));",
         -3.4e38, 3.4e38},
        {"return normalize(vec2(x, 1.0)).x;", -3.4e38, 3.4e38, 3.4e38, -1.0, 1.0},
        {"return step(x, 0.5);", -3.4e38, 3.4e38, 3.4e38, 0.0, 1.0},
        // Short circuits (selects with an arm known), a product of values in [0, 1], comparisons
        // through abs, max and min, and a value of a cell and its fraction (over the pieces).
        {"return (x < 0.5 && sin(x) > 0.0 ? 1.0 : 0.0) + (x > 1.5 || sin(x) < 0.0 ? 2.0 : 0.0);",
         -3.4e38, 3.4e38, 3.4e38, 0.0, 3.0},
        {"return step(0.5, x) * step(x, 0.7) + (abs(x - 0.5) < 0.25 ? 2.0 : 0.0);", -3.4e38, 3.4e38,
         3.4e38, 0.0, 3.0},
        {"return (max(abs(x - 0.5), 0.3 * x) < 0.25 ? 1.0 : 0.0)"
         " + (min(x, 2.0 * x) > 0.1 ? 2.0 : 0.0);",
         -3.4e38, 3.4e38, 3.4e38, 0.0, 3.0},
        {"float k = floor(x); float f = fract(x); return mix(fract(sin(k * 12.9898) * 43758.5),"
         " fract(sin((k + 1.0) * 12.9898) * 43758.5), f * f * (3.0 - 2.0 * f));",
         -3.4e38, 3.4e38, 3.4e38, 0.0, 1.0},
    };
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> means = {-kInf, -3.4e38,    -1e30, -1e4,   -1.0, -1e-6,
                                       0.0,   1e-30,      1e-6,  0.5,    1.0,  1.0 - 1e-6,
                                       1e4,   1.0 + 1e-6, 1e30,  3.4e38, kInf, kNaN};
    const std::vector<double> variances = {0.0, 1e-30, 1e-12, 1e-8,   1.0,  1e4,
                                           1e8, 1e12,  1e30,  3.4e38, kInf, kNaN};
    // The whole line's sweeps (and the variances up to the largest float) take the infinities
    // and NaN too: the transform takes a NaN or infinite variance for the largest float, and
    // where it is not 0, the mean within the floats (docs/rules.md §8).
    auto within = [](double x, double lo, double hi) {
        if (std::isnan(x)) return lo <= -3.4e38 && hi >= 3.4e38;
        return (x >= lo || (lo <= -3.4e38 && x < lo)) && (x <= hi || (hi >= 3.4e38 && x > hi));
    };
    std::set<std::string> swept;  // the instructions whose rule a sweep took
    for (const Sweep& sweep : sweeps) {
        INFO(rules << ": " << sweep.glsl);
        CompileOptions options = bandlimited(rules);
        options.fallbackToMean = true;  // log and atan2 under yb18
        const CompileResult kernel = test::compileSourceOrFail(
            std::string("float shade(float x) { ") + sweep.glsl + " }", options);
        for (const RuleChoice& choice : kernel.rules)
            if (!choice.rule.empty()) swept.insert(choice.instruction);
        std::vector<float> inputs;
        for (const double m : means)
            for (const double v : variances)
                if (within(m, sweep.lowest, sweep.highest) &&
                    within(v, std::isnan(v) ? -kInf : 0.0, sweep.maxVariance))
                    inputs.insert(inputs.end(), {static_cast<float>(m), static_cast<float>(v)});
        const std::vector<float> values = test::evaluateOrFail(kernel, inputs);
        // At v = 0 the original's value, up to the rounding of a fused multiply-add (1e-6).
        const CompileResult plain = test::compileSourceOrFail(
            std::string("float shade(float x) { ") + sweep.glsl + " }", CompileOptions{});
        const std::vector<float> original = test::evaluateOrFail(plain, inputs);
        for (std::size_t i = 0; i < inputs.size() / 2; ++i) {
            if (!std::isfinite(original[i])) continue;  // x * x at 3.4e38: inf, as the original
            // At an infinite input and no variance, a NaN on the way (sin(inf)) makes the
            // original's value the compiler's choice (lavapipe's pow(NaN, 20.0) in one kernel is
            // 0).
            if (std::isinf(inputs[2 * i]) && inputs[2 * i + 1] == 0.0F) continue;
            INFO("m = " << inputs[2 * i] << ", v = " << inputs[2 * i + 1] << ": " << values[2 * i]
                        << ", " << values[2 * i + 1] << "; original " << original[i]);
            CHECK(std::isfinite(values[2 * i]));
            CHECK(std::isfinite(values[2 * i + 1]));
            CHECK(values[2 * i + 1] >= 0.0F);
            if (std::string_view(rules) == "blc") {
                CHECK(values[2 * i] >= sweep.least - 1e-6);
                CHECK(values[2 * i] <= sweep.most + 1e-6);
            }
            if (inputs[2 * i + 1] == 0.0F)
                CHECK(std::abs(values[2 * i] - original[i]) <= 1e-6F * std::abs(original[i]));
        }
    }
    // Every instruction the set has a rule for was swept, but those that normalization never
    // leaves in a shader of one float: it folds shuffles, inserts and copies of scalars, glslang
    // writes != as FUnordNotEqual and the others ordered, and NMin, NMax and NClamp come only
    // from blc's own rules.
    const std::set<std::string> unreachable = {"OpCompositeInsert",
                                               "OpVectorShuffle",
                                               "OpCopyObject",
                                               "OpFOrdNotEqual",
                                               "OpFUnordEqual",
                                               "OpFUnordLessThan",
                                               "OpFUnordGreaterThan",
                                               "OpFUnordLessThanEqual",
                                               "OpFUnordGreaterThanEqual",
                                               "NMin",
                                               "NMax",
                                               "NClamp"};
    const RuleSet set = *ruleSetFromName(rules);
    for (const std::string& name : ruleInstructions(set)) {
        INFO(rules << ": " << name);
        CHECK(swept.count(name) + unreachable.count(name) == 1);
    }
}

}  // namespace

TEST_CASE("extreme inputs give no NaN, no infinity, no negative variance", "[lavapipe]") {
    checkExtremes("blc");
}
TEST_CASE("extreme inputs under yb18, dorn, li20, mc:8 and gh:4", "[lavapipe]") {
    for (const char* rules : {"yb18", "dorn", "li20", "mc:8", "gh:4"}) checkExtremes(rules);
}
TEST_CASE("extreme inputs under blc:linear and mean", "[lavapipe]") {
    for (const char* rules : {"blc:linear", "mean"}) checkExtremes(rules);
}
TEST_CASE("extreme inputs under Li et al.'s box, tent, Rule #2 and Rule #3", "[lavapipe]") {
    for (const char* rules : {"li20:box", "li20:tent", "li20:mode", "li20:taylor"})
        checkExtremes(rules);
}

TEST_CASE("yb18's composed rules stay within their documented tolerance", "[lavapipe]") {
    // select as c a + (1 - c) b has the mixture's mean but the product rule's variance; clamp and
    // smoothstep compose Clark's maximum with Gaussian intermediates, which holds while the
    // input's spread is not much wider than the clamped interval (for v = 1e4 its mean leaves
    // [lo, hi] far behind). Measured against Gaussian quadrature for v up to 1: the means within
    // 0.1 of the output's range, the spreads (standard deviations) within 0.25 of it.
    struct Composed {
        const char* glsl;
        std::function<double(double)> f;
        Breaks breaks;
        double range;
    };
    const std::vector<Composed> cases = {
        {"return x < 0.7 ? 2.0 : -1.0;", [](double x) { return x < 0.7 ? 2.0 : -1.0; }, at({0.7}),
         3.0},
        {"return clamp(x, -0.5, 1.5);", [](double x) { return std::clamp(x, -0.5, 1.5); },
         at({-0.5, 1.5}), 2.0},
        {"return smoothstep(-1.0, 2.0, x);",
         [](double x) {
             const double t = std::clamp((x + 1.0) / 3.0, 0.0, 1.0);
             return t * t * (3.0 - 2.0 * t);
         },
         at({-1.0, 2.0}), 1.0},
    };
    for (const Composed& c : cases) {
        INFO(c.glsl);
        const std::vector<std::pair<double, double>> points = grid(1.0);
        const std::vector<std::pair<float, float>> values = moments(c.glsl, "yb18", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            const auto [mean, variance] = quadrature(c.f, m, std::sqrt(v), c.breaks);
            INFO("m = " << m << ", v = " << v << ": mean " << values[i].first << " vs " << mean
                        << ", variance " << values[i].second << " vs " << variance);
            CHECK(std::abs(values[i].first - mean) <= 0.1 * c.range);
            CHECK(std::abs(std::sqrt(values[i].second) - std::sqrt(variance)) <= 0.25 * c.range);
        }
    }
}

TEST_CASE("dorn propagates standard deviations as documented", "[lavapipe]") {
    // Means of arithmetic at the means, of library functions by the closed forms (quadrature, and
    // for fract the tent of Yang & Barnes); standard deviations add, multiply, or pass through.
    struct Expected {
        const char* glsl;
        std::function<std::pair<double, double>(double, double)> moments;
    };
    auto gaussian = [](std::function<double(double)> f, Breaks breaks) {
        return [f, breaks](double m, double v) {
            return std::pair{quadrature(f, m, std::sqrt(v), breaks).first, v};
        };
    };
    const std::vector<Expected> cases = {
        {"return 3.0 * x - 1.0;",
         [](double m, double v) {
             return std::pair{3 * m - 1, 9 * v};
         }},
        {"return x * x;",
         [](double m, double v) {
             return std::pair{m * m, v * v};
         }},
        {"return x + sin(x);",
         [](double m, double v) {
             return std::pair{m + std::sin(m) * std::exp(-v / 2), 4 * v};
         }},
        {"return sin(x);", gaussian([](double x) { return std::sin(x); }, none)},
        {"return abs(x);", gaussian([](double x) { return std::abs(x); }, at({0.0}))},
        {"return fract(x);",
         [](double m, double v) {
             return std::pair{
                 tentQuadrature([](double x) { return x - std::floor(x); }, m, v, integers).first,
                 v};
         }},
        {"return x < 0.7 ? 2.0 : -1.0;",
         [](double m, double v) {
             const double p = 0.5 * std::erfc((m - 0.7) / std::sqrt(2 * v));
             return std::pair{2 * p - (1 - p), 0.0};
         }},
    };
    const std::vector<std::pair<double, double>> points = grid(1e2);
    for (const Expected& c : cases) {
        INFO(c.glsl);
        const std::vector<std::pair<float, float>> values = moments(c.glsl, "dorn", points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            INFO("m = " << m << ", v = " << v);
            checkExact(values[i], c.moments(m, v));
        }
    }
}

TEST_CASE("mc:N agrees with quadrature within its sampling error", "[lavapipe]") {
    // N Latin-hypercube points err less than N independent ones; the bounds are four standard
    // errors of independent sampling: for the mean 4 sd / sqrt N, for the variance
    // 4 sd((f - E f)^2) / sqrt N plus the mean's error squared.
    const unsigned n = 64;
    const std::string rules = "mc:" + std::to_string(n);
    const std::vector<RuleCase> cases = {
        {"return sin(x);", [](double x) { return std::sin(x); }, none, 1e4},
        {"return step(0.25, x);", [](double x) { return x < 0.25 ? 0.0 : 1.0; }, at({0.25}), 1e4},
        {"return clamp(x, -0.5, 1.5);", [](double x) { return std::clamp(x, -0.5, 1.5); },
         at({-0.5, 1.5}), 1e4},
        {"return x * x;", [](double x) { return x * x; }, none, 1e4},
        {"return exp(x);", [](double x) { return std::exp(x); }, none, 1.0},
    };
    for (const RuleCase& c : cases) {
        INFO(c.glsl);
        const std::vector<std::pair<double, double>> points = grid(c.maxVariance);
        const std::vector<std::pair<float, float>> values = moments(c.glsl, rules.c_str(), points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto [m, v] = points[i];
            const auto [mean, variance] = quadrature(c.f, m, std::sqrt(v), c.breaks);
            INFO("m = " << m << ", v = " << v << ": mean " << values[i].first << " vs " << mean
                        << ", variance " << values[i].second << " vs " << variance);
            const auto deviation = [&, mean = mean](double x) {
                return (c.f(x) - mean) * (c.f(x) - mean);
            };
            const double spreadOfSquares =
                std::sqrt(quadrature(deviation, m, std::sqrt(v), c.breaks).second);
            const double meanError = 4.0 * std::sqrt(variance / n);
            const double scale = 1.0 + std::sqrt(variance + mean * mean);
            CHECK(std::abs(values[i].first - mean) <= meanError + 2e-5 * scale);
            CHECK(std::abs(values[i].second - variance) <= 4.0 * spreadOfSquares / std::sqrt(n) +
                                                               meanError * meanError +
                                                               4e-5 * scale * scale);
        }
    }
}

TEST_CASE("smooth: every smoothed parameter varies, and only those", "[lavapipe]") {
    // 2 sin(p.x) + cos(t): with p and t smoothed both terms are Gaussian closed forms; with t
    // alone, p is deterministic. The band-limited variant is exact, and ground truth, which
    // draws exactly the smoothed parameters, agrees within 5 of its standard errors.
    const std::string source = "float shade(vec2 p, float t) { return 2.0 * sin(p.x) + cos(t); }";
    const double px = 0.7;
    const double t = -1.3;
    const double vx = 0.3;
    const double vt = 0.6;
    for (const bool both : {true, false}) {
        INFO((both ? "--smooth p,t" : "--smooth t"));
        CompileOptions options = bandlimited();
        options.smooth = both ? std::vector<std::string>{"p", "t"} : std::vector<std::string>{"t"};
        std::vector<float> inputs = {static_cast<float>(px), 5.0F, static_cast<float>(t)};
        if (both) inputs.insert(inputs.end(), {static_cast<float>(vx), 0.0F});
        inputs.push_back(static_cast<float>(vt));
        const double sinMean = both ? std::sin(px) * std::exp(-vx / 2) : std::sin(px);
        const double sinSecond =
            both ? 0.5 - 0.5 * std::cos(2 * px) * std::exp(-2 * vx) : std::sin(px) * std::sin(px);
        const double cosMean = std::cos(t) * std::exp(-vt / 2);
        const double cosSecond = 0.5 + 0.5 * std::cos(2 * t) * std::exp(-2 * vt);
        const double mean = 2 * sinMean + cosMean;
        const double variance = 4 * (sinSecond - sinMean * sinMean) + cosSecond - cosMean * cosMean;

        const std::vector<float> variant =
            test::evaluateOrFail(test::compileSourceOrFail(source, options), inputs);
        checkExact({variant[0], variant[1]}, {mean, variance});

        options.kernel = Kernel::SampleMeanAndError;
        const std::vector<float> truth = test::evaluateOrFail(
            test::compileSourceOrFail(source, options), inputs, test::sampling(4000, 1));
        INFO("ground truth " << truth[0] << " +- " << truth[1] << " vs " << mean);
        CHECK(std::abs(truth[0] - mean) <= 5.0 * truth[1] + 1e-6);
        CHECK(truth[1] > 0.0F);
    }
}
