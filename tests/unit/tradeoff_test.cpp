// The equal-time and equal-error comparisons and the Pareto front on synthetic curves whose
// answers are known in closed form: supersampling with error 0.2 / sqrt(spp) at time spp.
#include "blc/bench.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace blc::bench;

namespace {

std::vector<CurvePoint> powerLaw() {
    std::vector<CurvePoint> curve;
    for (const double spp : {1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0})
        curve.push_back({spp, spp, 0.2 / std::sqrt(spp)});
    return curve;
}

}  // namespace

TEST_CASE("equal error interpolates the samples supersampling needs", "[bench]") {
    const std::vector<CurvePoint> curve = powerLaw();
    // A power law is a line in (log spp, log error): interpolation is exact between the points.
    const EqualError ten = equalError(curve, 0.2 / std::sqrt(10.0), 2.0);
    CHECK(ten.reached);
    CHECK_FALSE(ten.belowCurve);
    CHECK(ten.spp == Approx(10.0));
    CHECK(ten.time == Approx(10.0));
    CHECK(ten.speedup == Approx(5.0));
    const EqualError sixteen = equalError(curve, 0.05, 4.0);
    CHECK(sixteen.spp == Approx(16.0));
    CHECK(sixteen.speedup == Approx(4.0));
    // Beyond the last point: not reached, bounded by it.
    const EqualError beyond = equalError(curve, 0.01, 2.0);
    CHECK_FALSE(beyond.reached);
    CHECK(beyond.spp == 64.0);
    // Worse than the original: one sample is enough.
    const EqualError worse = equalError(curve, 0.3, 2.0);
    CHECK(worse.reached);
    CHECK(worse.belowCurve);
    CHECK(worse.spp == 1.0);
    CHECK(worse.speedup == Approx(0.5));
}

TEST_CASE("equal time picks the supersampling whose time is closest", "[bench]") {
    const std::vector<CurvePoint> curve = powerLaw();
    // Between 4 and 8 the ratio's midpoint is sqrt(32) = 5.66 and the difference's is 6: at 5.8
    // the ratio picks 8 where |dt| would pick 4, and at 5.5 both pick 4.
    const EqualTime between = equalTime(curve, 5.8, 0.05);
    CHECK(curve[between.point].spp == 8.0);
    CHECK(between.errorRatio == Approx(0.2 / std::sqrt(8.0) / 0.05));
    CHECK(curve[equalTime(curve, 5.5, 0.05).point].spp == 4.0);
    // 0.6 is closest to 1 either way; 1.45 is closer to 2 in ratio (sqrt 2 = 1.41), to 1 in |dt|.
    CHECK(curve[equalTime(curve, 0.6, 0.05).point].spp == 1.0);
    CHECK(curve[equalTime(curve, 1.45, 0.05).point].spp == 2.0);
}

TEST_CASE("the Pareto front keeps what nothing beats in both time and error", "[bench]") {
    const std::vector<std::pair<double, double>> points = {{1.0, 0.2}, {2.0, 0.1},  {3.0, 0.15},
                                                           {2.0, 0.1}, {4.0, 0.05}, {5.0, 0.05}};
    CHECK(paretoFront(points) == std::vector<std::size_t>{0, 1, 3, 4});
}
