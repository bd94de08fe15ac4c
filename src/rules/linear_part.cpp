#include "rules/linear_part.hpp"

#include <stdexcept>
#include <string>

namespace blc::rules {

Id covariance(Emitter& e, const Moments& a, const Moments& b) {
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
        out[i] = e.add(e.mul(ca, coefficient(ga, i)), e.mul(cb, coefficient(gb, i)));
    bool any = false;
    for (const Id c : out) any = any || c != 0;
    return any ? out : Linear{};
}

Linear plus(Emitter& e, const Linear& a, const Linear& b) {
    Linear out(std::max(a.size(), b.size()), 0);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = e.add(coefficient(a, i), coefficient(b, i));
    return out;
}

Linear minus(Emitter& e, const Linear& a, const Linear& b) {
    Linear out(std::max(a.size(), b.size()), 0);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = e.sub(coefficient(a, i), coefficient(b, i));
    return out;
}

Linear scaled(Emitter& e, const Linear& g, Id factor) {
    if (factor == 0) return {};
    return eachCoefficient(g, [&](Id c) { return e.mul(c, factor); });
}

namespace {
// blc_<f>_moments -> blc_<f>_<kind>.
std::string sibling(const char* function, const char* kind) {
    std::string name = function;
    const std::string suffix = "_moments";
    if (!name.ends_with(suffix)) throw std::logic_error(name + " is no moments function");
    return name.replace(name.size() - suffix.size(), suffix.size(), std::string("_") + kind);
}
}  // namespace

Linear throughSlope(Emitter& e, const char* function, const std::vector<Id>& args, const Moments& x,
                    const Moments& result, Id type) {
    if (x.linear.empty()) return {};
    return throughSlopeValue(e, e.callEach(sibling(function, "slope"), type, args), x, result,
                             type);
}

Moments momentsWithSlope(Emitter& e, const char* function, Id type, const std::vector<Id>& args,
                         const Moments& x) {
    const std::string linear = sibling(function, "linear");
    if (x.linear.empty() || !e.hasFunction(linear)) {
        Moments r = e.callPerComponent(function, type, args);
        r.linear = throughSlope(e, function, args, x, r, type);
        return r;
    }
    const std::vector<Id> parts = e.callParts(linear, type, args, 3);
    Moments r{parts[0], parts[1]};
    r.linear = throughSlopeValue(e, parts[2], x, r, type);
    return r;
}

Linear throughSlopeValue(Emitter& e, Id beta, const Moments& x, const Moments& result, Id type) {
    if (x.linear.empty() || beta == 0 || result.var == 0) return {};
    const Id held = e.callEach("blc_linear_slope", type,
                               {beta, e.materialize(result.var, type), e.materialize(x.var, type)});
    // Each coefficient held within +-1.8e19 (its square within the largest float) first: a
    // coefficient that overflowed upstream (2 m g of x * x at m = 1e30) times a slope of 0 is 0,
    // not inf * 0.
    const Id most = e.constant(type, 1.8e19F);
    const Id least = e.constant(type, -1.8e19F);
    return eachCoefficient(x.linear, [&](Id g) {
        return e.mul(e.ext(GLSLstd450FClamp, type, {g, least, most}), held);
    });
}

}  // namespace blc::rules
