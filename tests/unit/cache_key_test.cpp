// The result cache's key changes when anything that decides a result changes: the shader's text,
// an include, a define, the image size, sigma, the samples, the rule set, blc's version.
#include "blc/evaluate.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>

#include <unistd.h>

using namespace blc;

namespace {

// A shader that includes pattern.glsl from `dir`, compiled for `kernel`.
CompileResult compileWith(const std::filesystem::path& dir, const std::string& body, Kernel kernel,
                          const std::string& rules = "blc",
                          const std::vector<Define>& defines = {}) {
    CompileOptions options;
    options.kernel = kernel;
    options.rules = *ruleSetFromName(rules);
    options.defines = defines;
    const std::string path = (dir / "scene.glsl").string();
    std::ofstream(path) << "#include \"pattern.glsl\"\nvec3 shade(vec2 p) { " << body << " }\n";
    CompileResult r = compileFile(path, options, nullptr);
    REQUIRE(r.status == Status::Ok);
    return r;
}

}  // namespace

TEST_CASE("the cache key changes with every input of a result", "[cache]") {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("blc_cache_key_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto include = [&](const std::string& text) { std::ofstream(dir / "pattern.glsl") << text; };
    include("float pattern(vec2 p) { return fract(p.x * SCALE); }\n");
    const std::vector<Define> scale = {{"SCALE", "0.1"}};
    const std::string body = "return vec3(pattern(p));";
    const std::vector<float> inputs = pixelInputs(8, 4, 0.5F);
    EvalOptions options;
    options.samples = 64;

    const CompileResult base = compileWith(dir, body, Kernel::SampleMeanAndError, "blc", scale);
    const std::string key = cacheKey(base, inputs, options, "lavapipe");
    CHECK(cacheKey(base, inputs, options, "lavapipe") == key);  // the same inputs, the same key

    std::set<std::string> keys = {key};
    auto differs = [&](const std::string& other) {
        INFO(other);
        CHECK(keys.insert(other).second);
    };
    differs(cacheKey(compileWith(dir, "return vec3(pattern(p) * 0.5);", Kernel::SampleMeanAndError,
                                 "blc", scale),
                     inputs, options, "lavapipe"));
    differs(cacheKey(compileWith(dir, body, Kernel::SampleMeanAndError, "blc", {{"SCALE", "0.2"}}),
                     inputs, options, "lavapipe"));
    differs(cacheKey(base, pixelInputs(4, 8, 0.5F), options, "lavapipe"));
    differs(cacheKey(base, pixelInputs(8, 4, 0.25F), options, "lavapipe"));
    EvalOptions more = options;
    more.samples = 128;
    differs(cacheKey(base, inputs, more, "lavapipe"));
    differs(cacheKey(base, inputs, options, "lavapipe", "0.0.0-other"));
    differs(cacheKey(base, inputs, options, "another device"));
    differs(cacheKey(compileWith(dir, body, Kernel::Bandlimited, "blc", scale), inputs, options,
                     "lavapipe"));
    differs(cacheKey(compileWith(dir, body, Kernel::Bandlimited, "yb18", scale), inputs, options,
                     "lavapipe"));
    include("float pattern(vec2 p) { return fract(p.y * SCALE); }\n");
    differs(cacheKey(compileWith(dir, body, Kernel::SampleMeanAndError, "blc", scale), inputs,
                     options, "lavapipe"));
    std::filesystem::remove_all(dir);
}
