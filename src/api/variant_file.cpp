// Variant files (see compiler.hpp): JSON read with nlohmann::json.
#include "blc/compiler.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace blc {

std::optional<Variant> readVariantFile(const std::string& path,
                                       const DiagnosticConsumer& diagnostics) {
    auto fail = [&](const std::string& what) {
        diagnostics({Severity::Error, path, 0, 0, what});
        return std::nullopt;
    };
    std::ifstream in(path);
    if (!in) return fail("cannot read the variant file");
    std::ostringstream text;
    text << in.rdbuf();
    const nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
    if (json.is_discarded()) return fail("not JSON; a variant file is {\"blc_variant\": 1, ...}");
    if (!json.is_object() || !json.contains("blc_variant") || json["blc_variant"] != 1)
        return fail("not a variant file: it needs \"blc_variant\": 1");
    auto ruleSet = [&](const nlohmann::json& name, const std::string& where) {
        std::optional<RuleSet> rules;
        if (name.is_string()) rules = ruleSetFromName(name.get<std::string>());
        if (!rules)
            diagnostics({Severity::Error, path, 0, 0,
                         where + " \"rules\" must name " + std::string(kRuleSetNames)});
        return rules;
    };
    Variant variant;
    if (json.contains("rules")) {
        const std::optional<RuleSet> rules = ruleSet(json["rules"], "the shader's");
        if (!rules) return std::nullopt;
        variant.rules = *rules;
    }
    if (json.contains("at")) {
        if (!json["at"].is_array()) return fail("\"at\" must be a list of {file, line, rules}");
        for (std::size_t i = 0; i < json["at"].size(); ++i) {
            const nlohmann::json& entry = json["at"][i];
            const std::string where = "entry " + std::to_string(i + 1) + " of \"at\":";
            if (!entry.is_object() || !entry.contains("file") || !entry["file"].is_string() ||
                !entry.contains("line") || !entry["line"].is_number_unsigned() ||
                entry["line"] == 0 || !entry.contains("rules"))
                return fail(where +
                            " it needs \"file\" (a string), \"line\" (from 1) and \"rules\"");
            const std::optional<RuleSet> rules = ruleSet(entry["rules"], where);
            if (!rules) return std::nullopt;
            variant.at.push_back(
                {entry["file"].get<std::string>(), entry["line"].get<unsigned>(), *rules});
        }
    }
    return variant;
}

std::string variantFileText(const Variant& variant) {
    nlohmann::ordered_json json = {{"blc_variant", 1}, {"rules", ruleSetName(variant.rules)}};
    nlohmann::ordered_json at = nlohmann::ordered_json::array();
    for (const RuleAt& entry : variant.at)
        at.push_back(
            {{"file", entry.file}, {"line", entry.line}, {"rules", ruleSetName(entry.rules)}});
    json["at"] = at;
    return json.dump(2) + "\n";
}

}  // namespace blc
