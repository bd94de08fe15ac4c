// blc tune on a program whose best assignment is known (tests/tune/known_best.glsl): line 5's
// stripes alias unless band-limited, line 6's factor is 1 wherever its argument lies, so its
// variance cannot matter and the cheapest choice, the mean, is best for it.
#include "lavapipe.hpp"

#include "blc/tune.hpp"

#include <catch2/catch.hpp>

namespace {

using namespace blc;

const std::string kShader = std::string(BLC_SOURCE_DIR) + "/tests/tune/known_best.glsl";

TuneOptions small() {
    TuneOptions o;
    o.width = 64;
    o.height = 16;
    o.truthSamples = 256;
    o.seconds = 120.0;  // the search ends long before: 3 lines, about 25 variants
    return o;
}

// The rule set the variant gives `line` of the shader.
std::string setAt(const Variant& variant, unsigned line) {
    for (const RuleAt& at : variant.at)
        if (at.line == line) return ruleSetName(at.rules);
    return ruleSetName(variant.rules);
}

TuneResult tuned(const TuneOptions& options) {
    std::vector<std::string> errors;
    const TuneResult result = tune(kShader, CompileOptions{}, options, test::lavapipe(),
                                   [&](const Diagnostic& d) { errors.push_back(d.message); });
    INFO((errors.empty() ? "" : errors.front()));
    REQUIRE(result.status == Status::Ok);
    REQUIRE(result.lines == 3);
    REQUIRE(result.chosen < result.front.size());
    return result;
}

}  // namespace

TEST_CASE("tune: the line that cannot matter ends at its mean, the stripes stay band-limited") {
    TuneOptions options = small();
    options.budget = 100.0;  // accuracy decides
    const TuneResult result = tuned(options);
    const TunedVariant& chosen = result.front[result.chosen];
    CHECK(setAt(chosen.variant, 6) == "mean");
    CHECK(setAt(chosen.variant, 5) != "mean");
    // Unfiltered, the 2.5-pixel stripes are wrong by about a third on every pixel (0.33 here);
    // every set's rules for step and fract are exact or close on them: a tenth of that is loose.
    CHECK(chosen.error < result.originalError / 10.0);
    // The front runs from the cheapest to the most accurate.
    for (std::size_t i = 1; i < result.front.size(); ++i) {
        CHECK(result.front[i].modelTime > result.front[i - 1].modelTime);
        CHECK(result.front[i].error < result.front[i - 1].error);
    }
}

TEST_CASE("tune: with a target error, the cheapest variant within it") {
    TuneOptions options = small();
    options.targetError = 0.1;
    const TuneResult result = tuned(options);
    const TunedVariant& chosen = result.front[result.chosen];
    CHECK(chosen.error <= 0.1);
    CHECK(setAt(chosen.variant, 6) == "mean");
    CHECK(setAt(chosen.variant, 5) != "mean");

    // The goal and the instruction-count model leave nothing to timing: the same variant again.
    const TuneResult again = tuned(options);
    CHECK(variantFileText(again.front[again.chosen].variant) == variantFileText(chosen.variant));
}

TEST_CASE("tune --from: the start is measured first and can be the chosen variant") {
    TuneOptions options = small();
    options.targetError = 0.1;
    // With no time, only the fixed sets blc and mean are measured besides the start (no search):
    // the start, stripes under yb18 and the factor at its mean, is the cheapest within 0.1.
    options.seconds = 0.0;
    options.start = Variant{*ruleSetFromName("blc"),
                            {{"known_best.glsl", 5, *ruleSetFromName("yb18")},
                             {"known_best.glsl", 6, *ruleSetFromName("mean")}}};
    const TuneResult result = tuned(options);
    const TunedVariant& chosen = result.front[result.chosen];
    CHECK(result.tried == 3);
    CHECK(setAt(chosen.variant, 5) == "yb18");
    CHECK(setAt(chosen.variant, 6) == "mean");
    CHECK(chosen.error <= 0.1);
}

TEST_CASE("tune --from: a start whose rules are not a choice is refused at its line") {
    TuneOptions options = small();
    options.choices = {*ruleSetFromName("blc"), *ruleSetFromName("mean")};
    options.start =
        Variant{*ruleSetFromName("blc"), {{"known_best.glsl", 5, *ruleSetFromName("yb18")}}};
    std::vector<Diagnostic> messages;
    const TuneResult result = tune(kShader, CompileOptions{}, options, test::lavapipe(),
                                   [&](const Diagnostic& d) { messages.push_back(d); });
    CHECK(result.status == Status::UsageOrIo);
    REQUIRE(messages.size() == 1);
    CHECK(messages[0].line == 5);
    CHECK(messages[0].message.find("yb18") != std::string::npos);
}

TEST_CASE("tune: lines under one quadrature go to fewer nodes together") {
    TuneOptions options = small();
    options.targetError = 1.0;  // every variant meets it: the cheapest wins
    options.choices = {*ruleSetFromName("gh:8"), *ruleSetFromName("gh:2")};
    options.start = Variant{*ruleSetFromName("gh:8"), {}};
    const TuneResult result = tuned(options);
    const TunedVariant& chosen = result.front[result.chosen];
    for (const unsigned line : {5U, 6U, 7U}) CHECK(setAt(chosen.variant, line) == "gh:2");
}
