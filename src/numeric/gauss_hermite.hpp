// Gauss-Hermite quadrature for the standard normal: the gh:K rule set's nodes along one
// direction of the input (rules/directional_quadrature_rules.cpp, docs/rules.md §4).
#pragma once

#include <vector>

namespace blc::numeric {

struct QuadratureNode {
    double point;
    double weight;
};

// The K-point rule for E[f(Z)], Z ~ N(0, 1): sum w_k f(t_k) is exact for every polynomial f of
// degree below 2K. The nodes ascend and the weights add up to 1. K from 1 to 64.
std::vector<QuadratureNode> gaussHermite(unsigned count);

}  // namespace blc::numeric
