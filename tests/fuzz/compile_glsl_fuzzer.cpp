// Fuzz target: any text through the whole compile (front end, normalization, band-limiting,
// validation). Every outcome but a bug is allowed: an input that compiles, or is refused with a
// diagnostic. A crash, a sanitizer report or an internal error (Status::Internal) is a finding.
#include "blc/compiler.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

// The rule sets tried, one per input (chosen by its length), so that every set's rules are
// reached without making the input's bytes anything but GLSL.
constexpr std::string_view kRuleSets[] = {"blc",  "li20", "li20:box", "yb18",
                                          "dorn", "mean", "mc:4",     "blc:linear"};

// The set named by a first line "// rules: NAME" (a recorded finding says which set it needs),
// else one chosen by the input's length.
blc::RuleSet ruleSetOf(std::string_view source) {
    constexpr std::string_view kPrefix = "// rules: ";
    if (source.starts_with(kPrefix)) {
        const std::string_view rest = source.substr(kPrefix.size());
        if (const auto named = blc::ruleSetFromName(rest.substr(0, rest.find('\n')))) return *named;
    }
    return *blc::ruleSetFromName(kRuleSets[source.size() % std::size(kRuleSets)]);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view source(reinterpret_cast<const char*>(data), size);
    blc::CompileOptions options;
    options.kernel = blc::Kernel::Bandlimited;
    options.rules = ruleSetOf(source);
    // Small enough that one input takes a fraction of a second; the limit itself is checked.
    options.maxUnrolledInstructions = 20000;
    std::string firstError;
    const blc::CompileResult result =
        blc::compileSource(source, "fuzz.glsl", options, [&](const blc::Diagnostic& d) {
            if (d.severity == blc::Severity::Error && firstError.empty())
                firstError = blc::format(d);
        });
    if (result.status == blc::Status::Internal) {
        std::fprintf(stderr, "internal error: %s\n", firstError.c_str());
        std::abort();
    }
    return 0;
}
