// Every runtime function a rule names exists in the compiled runtime, under one name: the linker
// finds functions by their GLSL name, so an overload would make one of them unreachable, and a
// misspelt name would only fail when a shader happened to use the rule.
#include "ir/module.hpp"
#include "rules/runtime_library.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

using namespace blc;

namespace {

// The runtime's functions by their GLSL name, with how many definitions carry it.
std::map<std::string, int> runtimeFunctions() {
    std::string diagnostics;
    const ir::Module* library =
        rules::runtimeLibrary([&](const Diagnostic& d) { diagnostics += d.message + "\n"; });
    INFO(diagnostics);
    REQUIRE(library != nullptr);
    std::set<ir::Id> functions;
    for (const ir::Function& f : library->functions) functions.insert(f.def.result);
    std::map<std::string, int> names;
    for (const ir::Instruction& name : library->section(ir::Section::DebugName))
        if (name.opcode == spv::Op::OpName && functions.count(name.operandWord(0)) != 0) {
            const std::string mangled = ir::decodeString(name.operands, 1);
            ++names[mangled.substr(0, mangled.find('('))];
        }
    return names;
}

}  // namespace

TEST_CASE("every runtime function a rule names exists once", "[rules]") {
    const std::map<std::string, int> runtime = runtimeFunctions();
    for (const auto& [name, count] : runtime) {
        INFO(name);
        CHECK(count == 1);
    }
    // The names the rules and the transform spell out whole, as string literals.
    const std::regex literal("\"(blc_[a-z0-9_]+)\"");
    std::size_t checked = 0;
    for (const char* folder : {"src/rules", "src/codegen"})
        for (const auto& entry :
             std::filesystem::directory_iterator(std::filesystem::path(BLC_SOURCE_DIR) / folder)) {
            std::ifstream file(entry.path());
            std::stringstream text;
            text << file.rdbuf();
            const std::string source = text.str();
            for (auto m = std::sregex_iterator(source.begin(), source.end(), literal);
                 m != std::sregex_iterator(); ++m) {
                const std::string name = (*m)[1];
                if (name == "blc_") continue;
                INFO(entry.path().filename().string() << ": " << name);
                CHECK(runtime.count(name) == 1);
                ++checked;
            }
        }
    CHECK(checked > 40);  // the scan found the rules' names
}
