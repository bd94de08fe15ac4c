// The nodes are the roots of the probabilists' Hermite polynomial He_K, found by Newton's method
// from the estimates of Numerical Recipes' gauher for the physicists' H_K (whose roots are theirs
// over sqrt 2), each from the roots before it; the polynomials orthonormal under N(0, 1) come from
// their three-term recurrence, and the weights are 1 / (K p_{K-1}(t)^2).
#include "numeric/gauss_hermite.hpp"

#include <cmath>
#include <stdexcept>

namespace blc::numeric {
namespace {

// p_{K-1}(t) and p_K(t) for the polynomials orthonormal under N(0, 1):
// p_{n+1} = (t p_n - sqrt(n) p_{n-1}) / sqrt(n + 1).
std::pair<double, double> orthonormal(unsigned count, double t) {
    double previous = 0.0;
    double current = 1.0;
    for (unsigned n = 0; n < count; ++n) {
        const double next = (t * current - std::sqrt(double(n)) * previous) / std::sqrt(n + 1.0);
        previous = current;
        current = next;
    }
    return {previous, current};
}

}  // namespace

std::vector<QuadratureNode> gaussHermite(unsigned count) {
    if (count < 1 || count > 64) throw std::invalid_argument("gaussHermite: 1 to 64 nodes");
    std::vector<QuadratureNode> nodes(count);
    const double n = count;
    std::vector<double> roots;  // of H_K, the positive ones, largest first: the next one's guess
    for (unsigned i = 0; i < count / 2; ++i) {
        double z = 0.0;
        if (i == 0)
            z = std::sqrt(2.0 * n + 1.0) - 1.85575 * std::pow(2.0 * n + 1.0, -1.0 / 6.0);
        else if (i == 1)
            z = roots[0] - 1.14 * std::pow(n, 0.426) / roots[0];
        else if (i == 2)
            z = 1.86 * roots[1] - 0.86 * roots[0];
        else if (i == 3)
            z = 1.91 * roots[2] - 0.91 * roots[1];
        else
            z = 2.0 * roots[i - 1] - roots[i - 2];
        double t =
            std::sqrt(2.0) * z;  // the root of He_K, by Newton's method: p_K' = sqrt(K) p_{K-1}
        for (int step = 0; step < 100; ++step) {
            const auto [below, at] = orthonormal(count, t);
            const double dt = at / (std::sqrt(n) * below);
            t -= dt;
            if (std::abs(dt) <= 1e-15 * std::max(1.0, std::abs(t))) break;
        }
        roots.push_back(t / std::sqrt(2.0));
        const double below = orthonormal(count, t).first;
        const double weight = 1.0 / (n * below * below);
        nodes[count - 1 - i] = {t, weight};
        nodes[i] = {-t, weight};
    }
    if (count % 2 == 1) {
        const double below = orthonormal(count, 0.0).first;
        nodes[count / 2] = {0.0, 1.0 / (n * below * below)};
    }
    return nodes;
}

}  // namespace blc::numeric
