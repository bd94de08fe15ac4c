#include "blc/bench.hpp"

#include <cmath>

namespace blc::bench {

EqualTime equalTime(const std::vector<CurvePoint>& curve, double time, double error) {
    EqualTime best;
    double distance = INFINITY;
    for (std::size_t i = 0; i < curve.size(); ++i) {
        const double d = std::abs(std::log(curve[i].time / time));
        if (d < distance) {
            distance = d;
            best.point = i;
        }
    }
    best.errorRatio = error > 0.0 ? curve[best.point].error / error : INFINITY;
    return best;
}

EqualError equalError(const std::vector<CurvePoint>& curve, double error, double variantTime) {
    EqualError result;
    auto finish = [&](double spp, double time) {
        result.spp = spp;
        result.time = time;
        result.speedup = time / variantTime;
        return result;
    };
    if (curve.front().error <= error) {
        result.reached = true;
        result.belowCurve = true;
        return finish(curve.front().spp, curve.front().time);
    }
    for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
        const CurvePoint& a = curve[i];
        const CurvePoint& b = curve[i + 1];
        if (b.error > error) continue;  // the first segment that crosses the error
        const double t =
            (std::log(a.error) - std::log(error)) / (std::log(a.error) - std::log(b.error));
        const double logSpp = std::log(a.spp) + t * (std::log(b.spp) - std::log(a.spp));
        const double logTime = std::log(a.time) + t * (std::log(b.time) - std::log(a.time));
        result.reached = true;
        return finish(std::exp(logSpp), std::exp(logTime));
    }
    return finish(curve.back().spp, curve.back().time);
}

std::vector<std::size_t> paretoFront(const std::vector<std::pair<double, double>>& points) {
    std::vector<std::size_t> front;
    for (std::size_t i = 0; i < points.size(); ++i) {
        bool dominated = false;
        for (std::size_t j = 0; j < points.size() && !dominated; ++j) {
            const bool noWorse =
                points[j].first <= points[i].first && points[j].second <= points[i].second;
            const bool better =
                points[j].first < points[i].first || points[j].second < points[i].second;
            dominated = j != i && noWorse && better;
        }
        if (!dominated) front.push_back(i);
    }
    return front;
}

}  // namespace blc::bench
