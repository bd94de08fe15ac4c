// The Gauss-Hermite nodes of the gh:K rule set (numeric/gauss_hermite.hpp) against the moments
// of the standard normal they must integrate exactly.
#include "numeric/gauss_hermite.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

TEST_CASE("K Gauss-Hermite nodes integrate every polynomial of degree below 2K", "[unit]") {
    // E[Z^n] is 0 for odd n and (n - 1)!! for even n. In double the sums carry rounding of
    // their largest term, w t^n at the outermost node, which for n near 2K is most of the sum:
    // 1e-12 relative.
    for (unsigned count = 1; count <= 32; ++count) {
        INFO(count << " nodes");
        const auto nodes = blc::numeric::gaussHermite(count);
        REQUIRE(nodes.size() == count);
        for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
            CHECK(nodes[i].point < nodes[i + 1].point);
        double moment = 1.0;  // (n - 1)!! for the even n below
        for (unsigned n = 0; n < 2 * count; ++n) {
            if (n >= 2 && n % 2 == 0) moment *= n - 1;
            double sum = 0.0;
            double scale = 0.0;
            for (const auto& node : nodes) {
                CHECK(node.weight > 0.0);
                sum += node.weight * std::pow(node.point, n);
                scale += node.weight * std::pow(std::abs(node.point), n);
            }
            INFO("E[Z^" << n << "] " << sum);
            CHECK(std::abs(sum - (n % 2 == 0 ? moment : 0.0)) <= 1e-12 * scale + 1e-15);
        }
    }
    CHECK_THROWS_AS(blc::numeric::gaussHermite(0), std::invalid_argument);
    CHECK_THROWS_AS(blc::numeric::gaussHermite(65), std::invalid_argument);
}
