// The rule sets' names (include/blc/compiler.hpp), beside the sets they name.
#include "blc/compiler.hpp"

namespace blc {

std::optional<RuleSet> ruleSetFromName(std::string_view name) {
    using Kind = RuleSet::Kind;
    if (name == "blc") return RuleSet{Kind::Blc, 0};
    if (name == "blc:independent") return RuleSet{Kind::Blc, 0, RuleSet::Clamped::Gaussian, false};
    if (name == "blc:linear") return RuleSet{Kind::Blc, 0, RuleSet::Clamped::Gaussian, true, true};
    if (name == "dorn") return RuleSet{Kind::Dorn, 0};
    if (name == "yb18") return RuleSet{Kind::Yb18, 0};
    if (name == "mean") return RuleSet{Kind::Mean, 0};
    using Clamped = RuleSet::Clamped;
    if (name == "li20") return RuleSet{Kind::Li20, 0, Clamped::Gaussian};
    if (name == "li20:box") return RuleSet{Kind::Li20, 0, Clamped::Box};
    if (name == "li20:tent") return RuleSet{Kind::Li20, 0, Clamped::Tent};
    if (name == "li20:mode") return RuleSet{Kind::Li20, 0, Clamped::Mode};
    if (name == "li20:taylor") return RuleSet{Kind::Li20, 0, Clamped::Taylor};
    const bool sampled = name.starts_with("mc:");
    if ((!sampled && !name.starts_with("gh:")) || name.size() == 3 || name.size() > 7)
        return std::nullopt;
    unsigned samples = 0;
    for (const char c : name.substr(3)) {
        if (c < '0' || c > '9') return std::nullopt;
        samples = samples * 10 + static_cast<unsigned>(c - '0');
    }
    if (sampled) {
        if (samples < 1 || samples > 1024) return std::nullopt;
        return RuleSet{Kind::MonteCarlo, samples};
    }
    if (samples < 2 || samples > 32) return std::nullopt;
    return RuleSet{Kind::Quadrature, samples};
}

std::string ruleSetName(const RuleSet& rules) {
    switch (rules.kind) {
        case RuleSet::Kind::Blc:
            if (rules.firstOrder) return "blc:linear";
            return rules.correlated ? "blc" : "blc:independent";
        case RuleSet::Kind::Dorn: return "dorn";
        case RuleSet::Kind::Yb18: return "yb18";
        case RuleSet::Kind::Li20:
            switch (rules.clamped) {
                case RuleSet::Clamped::Gaussian: return "li20";
                case RuleSet::Clamped::Box: return "li20:box";
                case RuleSet::Clamped::Tent: return "li20:tent";
                case RuleSet::Clamped::Mode: return "li20:mode";
                case RuleSet::Clamped::Taylor: return "li20:taylor";
            }
            return "li20";
        case RuleSet::Kind::MonteCarlo: return "mc:" + std::to_string(rules.samples);
        case RuleSet::Kind::Quadrature: return "gh:" + std::to_string(rules.samples);
        case RuleSet::Kind::Mean: return "mean";
    }
    return "blc";
}

}  // namespace blc
