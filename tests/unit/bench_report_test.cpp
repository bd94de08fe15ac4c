// The report's pieces that do not need a device: the method colours, the log axis's ticks and the
// map of where one image's error exceeds another's.
#include "blc/bench.hpp"
#include "blc/image.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace blc::bench;

TEST_CASE("a method's colour depends on its name alone", "[bench]") {
    // The rule sets the benchmark measures: each its own colour, none supersampling's.
    const std::string supersampling = methodColour("ss16");
    CHECK(methodColour("ss2") == supersampling);
    CHECK(methodColour("original") == supersampling);
    std::set<std::string> colours;
    for (const char* name : {"blc", "blc:independent", "yb18", "li20", "li20:box", "dorn", "mc:16",
                             "specular_taylor", "tuned", "tuned_ss16", "li20:tent", "specular_gh"})
        colours.insert(methodColour(name));
    CHECK(colours.size() == 12);
    CHECK(colours.count(supersampling) == 0);
    // Any other name: the same colour each time, and never a rule set's or supersampling's.
    for (const char* name : {"my_filter", "checkerboard_filtered", "ssx", "ss", "blc2"}) {
        CHECK(methodColour(name) == methodColour(std::string(name)));
        CHECK(colours.count(methodColour(name)) == 0);
        CHECK(methodColour(name) != supersampling);
    }
}

TEST_CASE("log ticks are round numbers within the range", "[bench]") {
    CHECK(logTicks(0.012, 0.3) == std::vector<double>{0.02, 0.05, 0.1, 0.2});
    CHECK(logTicks(0.01, 1.0) == std::vector<double>{0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0});
    // Too narrow for 1, 2 and 5 to give three: every multiple of the decade.
    CHECK(logTicks(0.031, 0.065) == std::vector<double>{0.04, 0.05, 0.06});
    CHECK(logTicks(0.0, 1.0).empty());
    CHECK(logTicks(0.5, 0.1).empty());
}

TEST_CASE("the change map shows where an image's error exceeds the reference's", "[bench]") {
    // Three grey pixels: the truth, a reference off by 0.1 everywhere, and an image off by 0.2,
    // 0.1 and 0.0; at scale 0.1, red, white and blue.
    const blc::Image truth{3, 1, 1, {0.5F, 0.5F, 0.5F}};
    const blc::Image reference{3, 1, 1, {0.6F, 0.4F, 0.6F}};
    const blc::Image image{3, 1, 1, {0.7F, 0.6F, 0.5F}};
    const blc::Image map = blc::errorChangeHeatmap(image, reference, truth, 0.1);
    REQUIRE(map.channels == 3);
    REQUIRE(map.pixels.size() == 9);
    const std::vector<float> expected = {1, 0, 0, 1, 1, 1, 0, 0, 1};
    for (std::size_t i = 0; i < expected.size(); ++i)
        CHECK(map.pixels[i] == Approx(expected[i]).margin(1e-5));
    // Half the scale: half way to red.
    const blc::Image half = blc::errorChangeHeatmap(image, reference, truth, 0.2);
    CHECK(half.pixels[1] == Approx(0.5).margin(1e-5));
    CHECK(blc::errorChangeHeatmap(image, blc::Image{1, 1, 1, {0.5F}}, truth, 0.1).pixels.empty());
}
