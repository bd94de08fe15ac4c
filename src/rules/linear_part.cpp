#include "rules/linear_part.hpp"

#include <stdexcept>
#include <string>

namespace blc::rules {

namespace {
Id at(const Linear& g, std::size_t i) { return i < g.size() ? g[i] : 0; }
}  // namespace

Id covariance(Emitter& e, const Moments& a, const Moments& b, bool same) {
    if (same) return a.var;
    Id c = 0;
    for (std::size_t i = 0; i < std::min(a.linear.size(), b.linear.size()); ++i)
        c = e.add(c, e.mul(a.linear[i], b.linear[i]));
    return c;
}

Id squaredNorm(Emitter& e, const Linear& g) {
    Id n = 0;
    for (const Id c : g) n = e.add(n, e.square(c));
    return n;
}

Id residual(Emitter& e, const Moments& x) {
    const Id explained = squaredNorm(e, x.linear);
    if (explained == 0 || x.var == 0) return x.var;
    const Id type = e.typeOf(x.var);
    return e.ext(GLSLstd450FMax, type, {e.sub(x.var, explained), e.constant(type, 0.0F)});
}

Linear eachCoefficient(const Linear& g, const std::function<Id(Id)>& f) {
    Linear out;
    for (const Id c : g) out.push_back(c == 0 ? 0 : f(c));
    return out;
}

Linear combine(Emitter& e, Id ca, const Linear& ga, Id cb, const Linear& gb) {
    Linear out(std::max(ga.size(), gb.size()), 0);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = e.add(e.mul(ca, at(ga, i)), e.mul(cb, at(gb, i)));
    bool any = false;
    for (const Id c : out) any = any || c != 0;
    return any ? out : Linear{};
}

Linear plus(Emitter& e, const Linear& a, const Linear& b) {
    Linear out(std::max(a.size(), b.size()), 0);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = e.add(at(a, i), at(b, i));
    return out;
}

Linear minus(Emitter& e, const Linear& a, const Linear& b) {
    Linear out(std::max(a.size(), b.size()), 0);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = e.sub(at(a, i), at(b, i));
    return out;
}

Linear scaled(Emitter& e, const Linear& g, Id factor) {
    if (factor == 0) return {};
    return eachCoefficient(g, [&](Id c) { return e.mul(c, factor); });
}

Linear throughSlope(Emitter& e, const char* function, const std::vector<Id>& args, const Moments& x,
                    const Moments& result, Id type) {
    if (x.linear.empty()) return {};
    std::string slope = function;
    const std::string suffix = "_moments";
    if (!slope.ends_with(suffix)) throw std::logic_error(slope + " is no moments function");
    slope.replace(slope.size() - suffix.size(), suffix.size(), "_slope");
    return throughSlopeValue(e, e.callEach(slope, type, args), x, result, type);
}

Linear throughSlopeValue(Emitter& e, Id beta, const Moments& x, const Moments& result, Id type) {
    if (x.linear.empty() || beta == 0 || result.var == 0) return {};
    const Id held = e.callEach("blc_linear_slope", type,
                               {beta, e.materialize(result.var, type), e.materialize(x.var, type)});
    return scaled(e, x.linear, held);
}

}  // namespace blc::rules
