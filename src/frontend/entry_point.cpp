#include "frontend/entry_point.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <vector>

namespace blc::frontend {
namespace {

struct Call {
    std::string callee;  // mangled name, e.g. "helper(vf2;"
    glslang::TSourceLoc loc;
};

struct FunctionNode {
    glslang::TIntermAggregate* node = nullptr;
    std::vector<Call> calls;
};

// Collects every function definition and the calls in its body.
class FunctionCollector : public glslang::TIntermTraverser {
public:
    std::map<std::string, FunctionNode> functions;

    bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
        if (node->getOp() == glslang::EOpFunction) {
            current_ = node->getName().c_str();
            functions[current_].node = node;
        } else if (node->getOp() == glslang::EOpFunctionCall && !current_.empty()) {
            functions[current_].calls.push_back({node->getName().c_str(), node->getLoc()});
        }
        return true;
    }

private:
    std::string current_;
};

// The type as GLSL spells it ("vec3", "int", "out float"), without glslang's precision words.
std::string glslSpelling(const glslang::TType& type) {
    std::string name;
    const glslang::TQualifier& q = type.getQualifier();
    if (q.storage == glslang::EvqOut) name = "out ";
    if (q.storage == glslang::EvqInOut) name = "inout ";
    if (type.isStruct()) return name + "struct " + type.getTypeName().c_str();
    const std::string basic = type.getBasicTypeString().c_str();
    if (type.isMatrix()) {
        name += (basic == "double" ? "dmat" : "mat") + std::to_string(type.getMatrixCols()) + "x" +
                std::to_string(type.getMatrixRows());
    } else if (type.isVector()) {
        const std::string prefix = basic == "float"    ? ""
                                   : basic == "double" ? "d"
                                   : basic == "int"    ? "i"
                                   : basic == "uint"   ? "u"
                                   : basic == "bool"   ? "b"
                                                       : basic + " ";
        name += prefix + "vec" + std::to_string(type.getVectorSize());
    } else {
        name += basic;
    }
    return type.isArray() ? name + "[]" : name;
}

std::string plainName(const std::string& mangled) { return mangled.substr(0, mangled.find('(')); }

Diagnostic at(const glslang::TSourceLoc& loc, std::string message) {
    return {Severity::Error, loc.getFilenameStr(), static_cast<unsigned>(loc.line),
            static_cast<unsigned>(loc.column), std::move(message)};
}

// 1 for float, N for vecN, 0 for anything else.
unsigned floatComponents(const glslang::TType& type) {
    if (type.getBasicType() != glslang::EbtFloat || type.isArray() || type.isMatrix() ||
        type.isStruct())
        return 0;
    if (type.isScalar()) return 1;
    return type.isVector() ? static_cast<unsigned>(type.getVectorSize()) : 0;
}

// Depth-first search for a cycle of calls; reports the call that closes it.
bool findRecursion(const std::map<std::string, FunctionNode>& functions, const std::string& name,
                   std::vector<std::string>& stack, std::set<std::string>& done,
                   const DiagnosticConsumer& sink) {
    auto it = functions.find(name);
    if (it == functions.end() || done.count(name)) return false;
    stack.push_back(name);
    for (const Call& call : it->second.calls) {
        auto onStack = std::find(stack.begin(), stack.end(), call.callee);
        if (onStack != stack.end()) {
            std::string chain;
            for (auto s = onStack; s != stack.end(); ++s) chain += "'" + plainName(*s) + "' calls ";
            sink(at(call.loc, "recursion is not supported: " + chain + "'" +
                                  plainName(call.callee) +
                                  "' again; blc needs straight-line code, so rewrite the "
                                  "recursion as a loop with a constant trip count"));
            return true;
        }
        if (findRecursion(functions, call.callee, stack, done, sink)) return true;
    }
    stack.pop_back();
    done.insert(name);
    return false;
}

}  // namespace

Status analyzeEntry(glslang::TIntermediate& ast, const std::string& entryName,
                    const std::string& userFile, const std::vector<std::string>& smooth,
                    EntrySignature* entry, const DiagnosticConsumer& sink) {
    FunctionCollector collector;
    if (ast.getTreeRoot() != nullptr) ast.getTreeRoot()->traverse(&collector);

    std::vector<const FunctionNode*> candidates;
    std::string mangledEntry;
    for (const auto& [mangled, fn] : collector.functions)
        if (plainName(mangled) == entryName && fn.node != nullptr) {
            candidates.push_back(&fn);
            mangledEntry = mangled;
        }
    if (candidates.empty()) {
        sink({Severity::Error, userFile, 0, 0,
              "no entry function '" + entryName + "' is defined; define e.g. 'vec3 " + entryName +
                  "(vec2 p)' or name the entry with --entry NAME"});
        return Status::GlslError;
    }
    if (candidates.size() > 1) {
        sink(at(candidates[1]->node->getLoc(),
                "entry function '" + entryName +
                    "' is overloaded; blc needs exactly one definition of it"));
        return Status::GlslError;
    }

    glslang::TIntermAggregate* fn = candidates[0]->node;
    const unsigned resultComponents = floatComponents(fn->getType());
    if (resultComponents == 0) {
        sink(at(fn->getLoc(), "entry function '" + entryName + "' returns '" +
                                  glslSpelling(fn->getType()) +
                                  "'; it must return float, vec2, vec3 or vec4"));
        return Status::GlslError;
    }
    entry->name = entryName;
    entry->resultComponents = resultComponents;
    entry->parameterComponents.clear();
    glslang::TIntermAggregate* params =
        fn->getSequence().empty() ? nullptr : fn->getSequence()[0]->getAsAggregate();
    if (params != nullptr)
        for (TIntermNode* p : params->getSequence()) {
            glslang::TIntermSymbol* symbol = p->getAsSymbolNode();
            if (symbol == nullptr) continue;
            const glslang::TType& type = symbol->getType();
            const auto storage = type.getQualifier().storage;
            const unsigned components = floatComponents(type);
            if (components == 0 ||
                (storage != glslang::EvqIn && storage != glslang::EvqConstReadOnly &&
                 storage != glslang::EvqTemporary)) {
                sink(at(symbol->getLoc(), "parameter '" + std::string(symbol->getName().c_str()) +
                                              "' of '" + entryName + "' is '" + glslSpelling(type) +
                                              "'; entry parameters must be float or vecN inputs"));
                return Status::GlslError;
            }
            entry->parameterComponents.push_back(components);
            entry->parameterNames.emplace_back(symbol->getName().c_str());
        }
    if (entry->parameterComponents.empty()) {
        sink(at(fn->getLoc(), "entry function '" + entryName +
                                  "' has no parameter; its first parameter is the input blc "
                                  "smooths, e.g. 'vec2 p'"));
        return Status::GlslError;
    }

    entry->smoothed = {0};
    if (!smooth.empty()) {
        entry->smoothed.clear();
        for (std::size_t p = 0; p < entry->parameterNames.size(); ++p)
            if (std::find(smooth.begin(), smooth.end(), entry->parameterNames[p]) != smooth.end())
                entry->smoothed.push_back(p);
        for (const std::string& name : smooth)
            if (std::find(entry->parameterNames.begin(), entry->parameterNames.end(), name) ==
                entry->parameterNames.end()) {
                std::string names;
                for (const std::string& n : entry->parameterNames)
                    names += (names.empty() ? "" : ", ") + n;
                sink(at(fn->getLoc(), "--smooth names '" + name + "', which is no parameter of '" +
                                          entryName + "' (its parameters: " + names + ")"));
                return Status::UsageOrIo;
            }
    }

    std::vector<std::string> stack;
    std::set<std::string> done;
    if (findRecursion(collector.functions, mangledEntry, stack, done, sink))
        return Status::Unsupported;
    return Status::Ok;
}

}  // namespace blc::frontend
