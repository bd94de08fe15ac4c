// The li20 sets: Li et al. 2020's clamped domain (docs/rules.md §5). A function of one argument
// whose range (from the range analysis) has a finite end takes a density confined to that range, of
// the argument's mean and variance. "li20" is the blc table, which takes Rule #1 with the
// truncated Gaussian for exp, sin and pow of a bounded base; the others differ from it in:
// - "li20:box", "li20:tent": exp and sin by Rule #1 with the renormalised box or tent instead
//   (on the whole line, the Gaussian closed forms still); under "li20:box" pow of a base bounded
//   above too, at about half the cost of the truncated Gaussian's quadrature.
// - "li20:mode": exp and x * x by Rule #2, mode and peak matching, on any range.
// - "li20:taylor": Rule #3, the Taylor expansion of the whole expression an instruction ends
//   (src/rules/taylor_rule.cpp), where it is one of a single varying scalar; Rule #1 elsewhere.
#include "rules/rule_helpers.hpp"
#include "rules/rule_sets.hpp"
#include "rules/runtime_names.hpp"
#include "rules/taylor_rule.hpp"

namespace blc::rules {
namespace {

using Clamped = RuleSet::Clamped;

constexpr char kBoxExp[] = "blc_box_exp_moments";
constexpr char kBoxSin[] = "blc_box_sin_moments";
constexpr char kTentExp[] = "blc_tent_exp_moments";
constexpr char kTentSin[] = "blc_tent_sin_moments";
constexpr char kBoxPower[] = "blc_box_bounded_power_moments";
constexpr char kModeExp[] = "blc_mode_exp_moments";
constexpr char kModeSquare[] = "blc_mode_square_moments";

RuleTables withKernel(const char* name, Handler exp, Handler sin, unsigned cost) {
    RuleTables t = blcRules();
    t.glsl[GLSLstd450Exp] = {name, false, cost, exp};
    t.glsl[GLSLstd450Sin] = {name, false, cost, sin};
    return t;
}

// x * x by Rule #2; other products as blc.
std::optional<Moments> modeSquare(Emitter& e, const ir::Instruction& inst,
                                  const std::vector<Moments>& operands, RuleContext& context) {
    if (inst.operandWord(0) != inst.operandWord(1))
        return blcRules().core.at(spv::Op::OpFMul).emit(e, inst, operands, context);
    const Moments rule =
        e.callPerComponent(kModeSquare, inst.type, {operands[0].mean, operands[0].var});
    e.keep(inst);
    return exactAtZero(e, inst.result, rule, {operands[0].var});
}

RuleTables modeMatching() {
    RuleTables t = blcRules();
    t.glsl[GLSLstd450Exp] = {"mode and peak matching (Rule #2)", false, 10, unary<kModeExp>};
    t.core[spv::Op::OpFMul] = {"mode and peak matching of x * x (Rule #2), else the product", false,
                               20, modeSquare};
    return t;
}

}  // namespace

const RuleTables& li20Rules(Clamped rule) {
    static const RuleTables box = [] {
        RuleTables t = withKernel("renormalised box on a bounded range (Rule #1)",
                                  clampedDomain<kBoxExp, kExp>, clampedDomain<kBoxSin, kSin>, 30);
        t.glsl[GLSLstd450Pow] = {"renormalised box on a base bounded above (Rule #1)", false, 30,
                                 power<kBoxPower>};
        return t;
    }();
    static const RuleTables tent =
        withKernel("renormalised tent on a bounded range (Rule #1)", clampedDomain<kTentExp, kExp>,
                   clampedDomain<kTentSin, kSin>, 40);
    static const RuleTables mode = modeMatching();
    static const RuleTables taylor = withTaylorExpansion(blcRules());
    switch (rule) {
        case Clamped::Gaussian: return blcRules();  // blc takes Rule #1's truncated Gaussian
        case Clamped::Box: return box;
        case Clamped::Tent: return tent;
        case Clamped::Mode: return mode;
        case Clamped::Taylor: return taylor;
    }
    return blcRules();
}

}  // namespace blc::rules
