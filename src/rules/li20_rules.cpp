// The li20 set: Li et al. 2020's clamped domain (rules.md §5), so far its Rule #1 with the
// renormalised box kernel: a function of one argument whose range (from the range analysis) has
// a finite end takes the box confined to that range, of the argument's mean and variance, where
// a bound is within the plain box's reach. The blc table with these differences:
// - sin through the renormalised box on a bounded range (blc keeps the Gaussian closed form:
//   on sin(x^2) the box is the worse of the two, see the tests);
// - exp as in blc, which takes the box on a bounded range too.
// Not yet: the Gaussian and tent kernels, Rules #2 and #3.
#include "rules/rule_helpers.hpp"
#include "rules/rule_sets.hpp"

namespace blc::rules {
namespace {

constexpr char kClampedSin[] = "blc_clamped_sin_moments";
constexpr char kSin[] = "blc_sin_moments";

}  // namespace

const RuleTables& li20Rules() {
    static const RuleTables tables = [] {
        RuleTables t = blcRules();
        t.glsl[GLSLstd450Sin] = {"renormalised box on a bounded range", false, 30,
                                 clampedDomain<kClampedSin, kSin>};
        return t;
    }();
    return tables;
}

}  // namespace blc::rules
