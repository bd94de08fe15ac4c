// The mean/variance transform of the band-limited kernel's normalized main: every varying
// instruction becomes the code of its rule in the chosen set (src/rules/); deterministic ones stay
// as they are. The smoothed inputs are what main loads through the BlcSmoothedK blocks (the
// kernel's aliases of binding 0); each such load gains the load of its variance, further on in
// the point's inputs. Each result store gains the store of its variance, resultComponents further.
#include "codegen/bandlimit.hpp"

#include "analysis/dependence.hpp"
#include "analysis/integer_cells.hpp"
#include "analysis/periodic_angles.hpp"
#include "analysis/ranges.hpp"
#include "analysis/shared_residuals.hpp"
#include "codegen/dead_code.hpp"
#include "codegen/inline_calls.hpp"
#include "codegen/kernel_layout.hpp"
#include "codegen/sink_selects.hpp"
#include "frontend/normalize/step.hpp"
#include "ir/binary.hpp"
#include "ir/builder.hpp"
#include "ir/glsl_std_450_names.hpp"
#include "ir/kernel_abi.hpp"
#include "ir/text.hpp"
#include "rules/cell_enumeration.hpp"
#include "rules/emitter.hpp"
#include "rules/glsl_functions.hpp"
#include "rules/integer_rules.hpp"
#include "rules/rule_helpers.hpp"
#include "rules/rule_table.hpp"
#include "rules/runtime_library.hpp"

#include <spirv-tools/libspirv.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

namespace blc::codegen {

using rules::Emitter;
using rules::Moments;
using rules::runtimeLibrary;
using rules::RuntimeLinker;
namespace {

using ir::Id;
using spv::Op;

// At most this many residuals get a normal of their own: each adds a coefficient to every
// value downstream of it. An 8-step sphere tracer shares two per step (docs/correlation.md).
constexpr unsigned kOwnNormals = 16;
// The copies made for the selects of one condition: enough for a shape's edge and colour after
// a choice of cell, not for the rest of a long loop after each of its exits.
constexpr std::size_t kSunkPerCondition = 64;

std::string instructionName(const ir::Instruction& inst) {
    if (inst.opcode == Op::OpExtInst) {
        const char* name = ir::glslStd450Name(inst.operandWord(1));
        return name != nullptr ? name : "an extended instruction";
    }
    return std::string("Op") + spvOpcodeString(static_cast<std::uint32_t>(inst.opcode));
}

// How GLSL writes an instruction, for messages: "'^'", "sinh()"; its SPIR-V name where GLSL has
// no one spelling for it.
std::string glslSpelling(const ir::Instruction& inst) {
    if (inst.opcode == Op::OpExtInst) {
        static const std::map<std::string, std::string> renamed = {
            {"SmoothStep", "smoothstep"}, {"InverseSqrt", "inversesqrt"},
            {"MatrixInverse", "inverse"}, {"FaceForward", "faceforward"},
            {"FindILsb", "findLSB"},      {"FindSMsb", "findMSB"},
            {"FindUMsb", "findMSB"},      {"ModfStruct", "modf"},
            {"FrexpStruct", "frexp"},     {"Atan2", "atan"}};
        std::string name = instructionName(inst);
        if (const auto r = renamed.find(name); r != renamed.end()) return r->second + "()";
        // FAbs, SMin, UClamp, NMax: the type prefix GLSL leaves out.
        if (name.size() > 2 && std::string_view("FSUN").find(name[0]) != std::string::npos &&
            std::isupper(static_cast<unsigned char>(name[1])))
            name.erase(0, 1);
        name[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(name[0])));
        return name + "()";
    }
    static const std::map<Op, const char*> spelled = {
        {Op::OpFAdd, "'+'"},
        {Op::OpFSub, "'-'"},
        {Op::OpFNegate, "'-' (negation)"},
        {Op::OpFMul, "'*'"},
        {Op::OpVectorTimesScalar, "'*' (vector by scalar)"},
        {Op::OpMatrixTimesVector, "'*' (matrix by vector)"},
        {Op::OpVectorTimesMatrix, "'*' (vector by matrix)"},
        {Op::OpFDiv, "'/'"},
        {Op::OpFMod, "mod()"},
        {Op::OpDot, "dot()"},
        {Op::OpCompositeConstruct, "a constructor"},
        {Op::OpCompositeExtract, "a component (.x)"},
        {Op::OpCompositeInsert, "a component assigned"},
        {Op::OpVectorShuffle, "a swizzle"},
        {Op::OpCopyObject, "a copy"},
        {Op::OpSelect, "'?:' or an if/else"},
        {Op::OpFOrdLessThan, "'<'"},
        {Op::OpFUnordLessThan, "'<'"},
        {Op::OpFOrdLessThanEqual, "'<='"},
        {Op::OpFUnordLessThanEqual, "'<='"},
        {Op::OpFOrdGreaterThan, "'>'"},
        {Op::OpFUnordGreaterThan, "'>'"},
        {Op::OpFOrdGreaterThanEqual, "'>='"},
        {Op::OpFUnordGreaterThanEqual, "'>='"},
        {Op::OpFOrdEqual, "'=='"},
        {Op::OpFUnordEqual, "'=='"},
        {Op::OpFOrdNotEqual, "'!='"},
        {Op::OpFUnordNotEqual, "'!='"},
        {Op::OpIEqual, "'==' on integers"},
        {Op::OpINotEqual, "'!=' on integers"},
        {Op::OpSLessThan, "'<' on integers"},
        {Op::OpSLessThanEqual, "'<=' on integers"},
        {Op::OpSGreaterThan, "'>' on integers"},
        {Op::OpSGreaterThanEqual, "'>=' on integers"},
        {Op::OpLogicalAnd, "'&&'"},
        {Op::OpLogicalOr, "'||'"},
        {Op::OpLogicalNot, "'!'"},
        {Op::OpLogicalEqual, "'==' on bools"},
        {Op::OpLogicalNotEqual, "'!=' on bools"},
        {Op::OpIAdd, "'+' on integers"},
        {Op::OpISub, "'-' on integers"},
        {Op::OpIMul, "'*' on integers"},
        {Op::OpSNegate, "'-' on an integer"},
        {Op::OpSDiv, "'/' on integers"},
        {Op::OpUDiv, "'/' on integers"},
        {Op::OpSRem, "'%' on integers"},
        {Op::OpSMod, "'%' on integers"},
        {Op::OpUMod, "'%' on integers"},
        {Op::OpFRem, "a truncated remainder"},
        {Op::OpShiftLeftLogical, "'<<'"},
        {Op::OpShiftRightLogical, "'>>'"},
        {Op::OpShiftRightArithmetic, "'>>'"},
        {Op::OpBitwiseAnd, "'&'"},
        {Op::OpBitwiseOr, "'|'"},
        {Op::OpBitwiseXor, "'^'"},
        {Op::OpNot, "'~'"},
        {Op::OpBitFieldInsert, "bitfieldInsert()"},
        {Op::OpBitFieldSExtract, "bitfieldExtract()"},
        {Op::OpBitFieldUExtract, "bitfieldExtract()"},
        {Op::OpBitReverse, "bitfieldReverse()"},
        {Op::OpBitCount, "bitCount()"},
        {Op::OpConvertFToS, "int()"},
        {Op::OpConvertFToU, "uint()"},
        {Op::OpConvertSToF, "float() of an integer"},
        {Op::OpConvertUToF, "float() of an integer"},
        {Op::OpBitcast, "a bit cast (floatBitsToInt(), intBitsToFloat(), ...)"},
        {Op::OpTranspose, "transpose()"},
        {Op::OpMatrixTimesScalar, "a matrix times a scalar"},
        {Op::OpMatrixTimesMatrix, "a matrix times a matrix"},
        {Op::OpOuterProduct, "outerProduct()"},
        {Op::OpIsNan, "isnan()"},
        {Op::OpIsInf, "isinf()"},
        {Op::OpAny, "any()"},
        {Op::OpAll, "all()"},
        {Op::OpVectorExtractDynamic, "a vector indexed by a computed index"},
        {Op::OpVectorInsertDynamic, "a vector indexed by a computed index"},
    };
    const auto s = spelled.find(inst.opcode);
    return s != spelled.end() ? s->second : instructionName(inst);
}

// How GLSL writes a type: "float", "vec3", "ivec2", "bool", "mat2".
std::string glslTypeName(const ir::Builder& types, Id type) {
    const ir::Instruction* t = types.findGlobal(type);
    if (t == nullptr) return "?";
    switch (t->opcode) {
        case Op::OpTypeBool: return "bool";
        case Op::OpTypeFloat: return t->operandWord(0) == 64 ? "double" : "float";
        case Op::OpTypeInt: return t->operandWord(1) == 1 ? "int" : "uint";
        case Op::OpTypeVector: {
            const std::string element = glslTypeName(types, t->operandWord(0));
            const std::string n = std::to_string(t->operandWord(1));
            if (element == "float") return "vec" + n;
            return (element == "double" ? "d" : element.substr(0, 1)) + "vec" + n;
        }
        case Op::OpTypeMatrix: {
            const ir::Instruction* column = types.findGlobal(t->operandWord(0));
            const std::string rows =
                column != nullptr ? std::to_string(column->operandWord(1)) : "?";
            const std::string columns = std::to_string(t->operandWord(1));
            return "mat" + (rows == columns ? columns : columns + "x" + rows);
        }
        case Op::OpTypeArray: return glslTypeName(types, t->operandWord(0)) + "[]";
        case Op::OpTypeStruct: return "a struct";
        default: return "?";
    }
}

// What a spelling's column is found by on its line: "^" for "'^'", "int(" for "int()"; "" for
// a description ("a matrix times a scalar").
std::string glslToken(const std::string& spelling) {
    if (spelling.size() > 2 && spelling[0] == '\'')
        return spelling.substr(1, spelling.find('\'', 1) - 1);
    const std::size_t call = spelling.find("()");
    if (call != std::string::npos && spelling.find(' ') > call) return spelling.substr(0, call + 1);
    return "";
}

const rules::Rule kNoOperandVaries{"none: no operand varies", true, 0, nullptr};
const rules::Rule kByCellLaw{"none: its integer cell's law where it is read", false, 0, nullptr};

class Transform : public rules::Values {
public:
    Transform(ir::Module& module, const EntrySignature& entry, const CompileOptions& options,
              const DiagnosticConsumer& sink, std::vector<RuleChoice>* choices)
        : module_(module),
          entry_(entry),
          fallbackToMean_(options.fallbackToMean),
          exact_(options.exactArithmetic),
          storesVariance_(options.kernel == Kernel::Bandlimited),
          rules_(options.rules),
          ruleAt_(options.ruleAt),
          maxInstructions_(options.maxBandlimitedInstructions),
          sink_(sink),
          choices_(choices) {}

    // The instructions, runtime calls inlined, of each source line's code: (file, line) -> size.
    using SizeOfLines = std::map<std::pair<Id, std::uint32_t>, std::size_t>;

    Status run() {
        ir::Function* main = frontend::entryFunction(module_);
        results_ = blockVariable(module_, ir::abi::kResultsBlock);
        if (main == nullptr || main->blocks.size() != 1 || results_ == 0) {
            sink_({Severity::Error, "", 0, 0, "the band-limited kernel has an unexpected shape"});
            return Status::Internal;
        }
        const ir::Module* library = runtimeLibrary(sink_);
        if (library == nullptr) return Status::Internal;
        RuntimeLinker linker(module_, *library);
        Emitter e(module_, linker);
        // The K-th smoothed parameter is read through BlcSmoothedK; its variance lies `delta`
        // floats after its mean in the point's inputs.
        const InputLayout layout = inputLayout(entry_);
        std::set<Id> smoothed;
        for (std::size_t k = 0; k < entry_.smoothed.size(); ++k)
            if (const Id v = blockVariable(module_, ir::abi::smoothedBlock(k))) {
                smoothed.insert(v);
                varianceDelta_[v] = layout.variances[k] - layout.means[entry_.smoothed[k]];
            }
        std::unordered_set<Id> varying = analysis::varyingValues(*main, smoothed);
        ir::Block& block = main->blocks[0];
        // Under blc a select on a varying condition is carried as its two arms through the code
        // that reads it alone (codegen/sink_selects.hpp). Not a select that is a value of a cell,
        // or of a cell and its fraction: those are evaluated at points where the condition is
        // decided already. Not under blc:linear, the cheap set. Not under --exact, whose
        // arithmetic is the source's: a driver rounds mix(a, b, t) of constant a and b otherwise
        // than of a select.
        // The cells before sinking, found at the first select that could be sunk.
        std::optional<analysis::IntegerCells> unsunk;
        auto sinkable = [&](const ir::Instruction& select) {
            if (exact_ || varying.count(select.operandWord(0)) == 0 || e.isBoolType(select.type) ||
                e.isIntType(select.type) || setFor(select).kind != RuleSet::Kind::Blc ||
                setFor(select).firstOrder)
                return false;
            if (!unsunk)
                unsunk = analysis::integerCells(
                    module_, *main, varying,
                    analysis::integerValues(module_, *main, rules::glslFacts), rules::glslFacts);
            const auto piece = unsunk->pieceOf.find(select.result);
            return unsunk->cellOf.count(select.result) == 0 &&
                   (piece == unsunk->pieceOf.end() || !piece->second.onCell);
        };
        sinkSelects(module_, block, varying, sinkable, kSunkPerCondition, block.body.size());
        varying = analysis::varyingValues(*main, smoothed);
        for (const ir::Instruction& inst : block.body) {
            definitions_[inst.result] = &inst;
            for (const ir::Word& w : inst.operands)
                if (w.isId) readers_[w.value].push_back(&inst);
        }
        // Under blc an angle read only periodically is carried unwrapped, beyond atan2's range.
        for (const Id angle : analysis::periodicAngles(module_, *main, rules::glslFacts))
            if (varying.count(angle) != 0 &&
                setFor(*definitions_.at(angle)).kind == RuleSet::Kind::Blc)
                periodicAngles_.insert(angle);
        // Under blc a residual that reaches two operands of one instruction gets a normal of its
        // own, numbered after the inputs' (numberInputComponents).
        for (const auto& [value, normal] :
             analysis::sharedResiduals(module_, *main, varying, kOwnNormals, rules::glslFacts))
            if (setFor(*definitions_.at(value)).tracksCorrelation()) ownNormal_[value] = normal;
        ranges_ = analysis::valueRanges(module_, *main, rules::glslFacts, periodicAngles_);
        integral_ = analysis::integerValues(module_, *main, rules::glslFacts);
        cells_ = analysis::integerCells(module_, *main, varying, integral_, rules::glslFacts);

        numberInputComponents(e, block, smoothed);
        SizeOfLines sizeOfLine;
        for (const ir::Instruction& inst : block.body) {
            const std::size_t before = e.inlinedSize();
            emit(e, inst, varying);
            sizeOfLine[{inst.loc.file, inst.loc.line}] += e.inlinedSize() - before;
            if (e.inlinedSize() > maxInstructions_) return refuseSize(sizeOfLine);
        }
        for (std::size_t i = 0; i < ruleAt_.size(); ++i)
            if (ruleAtUsed_.count(i) == 0)
                sink_({Severity::Warning, ruleAt_[i].file, ruleAt_[i].line, 0,
                       "--rule-at names a line where no instruction varies; it has no effect"});
        if (!unsupported_.empty() && !fallbackToMean_) return Status::Unsupported;
        std::vector<ir::Instruction> body = std::move(e.variables());
        for (ir::Instruction& i : e.body()) body.push_back(std::move(i));
        block.body = std::move(body);
        return Status::Ok;
    }

    // The code of one instruction of the normalized main.
    void emit(Emitter& e, const ir::Instruction& inst, const std::unordered_set<Id>& varying) {
        e.setLocation(inst.loc);
        if (inst.opcode == Op::OpAccessChain) chains_[inst.result] = &inst;
        if (inst.opcode == Op::OpStore) {
            store(e, inst);
        } else if (varying.count(inst.result) == 0) {
            e.keep(inst);
        } else if (inst.opcode == Op::OpAccessChain) {
            ir::Instruction atMeans = inst;  // a varying index as the integer at its mean
            for (ir::Word& w : atMeans.operands)
                if (w.isId) w.value = moments(w.value).mean;
            asOriginalOperands(e, inst, &atMeans);
            e.keep(atMeans);
            const auto delta = varianceDelta_.find(inst.operandWord(0));
            if (delta != varianceDelta_.end())
                variancePointers_[inst.result] = offsetChain(e, inst, delta->second);
            else  // an element of a local array at a varying index
                report(inst, "indexing an array with a varying index", rules_);
        } else if (inst.opcode == Op::OpLoad) {
            const auto pointer = variancePointers_.find(inst.operandWord(0));
            if (pointer == variancePointers_.end()) {
                e.keep(inst);
                moments_[inst.result] = {inst.result, 0, {}};  // a varying index: at the mean
                return;
            }
            const Id var = heldInput(e, inst, e.op(Op::OpLoad, inst.type, {pointer->second}));
            // An input component is mean + sqrt(var) z_i for its own standard normal z_i.
            std::vector<Id> linear(inputComponents_, 0);
            linear.at(inputComponent_.at(inst.result)) = e.ext(GLSLstd450Sqrt, inst.type, {var});
            moments_[inst.result] = {inst.result, var, linear};
        } else {
            apply(e, inst);
            if (cells_.frontier.count(inst.result) != 0) fromCells(e, inst, false);
            if (cells_.pieceFrontier.count(inst.result) != 0) fromCells(e, inst, true);
            const auto own = ownNormal_.find(inst.result);
            if (own != ownNormal_.end()) withOwnNormal(e, inst, inputComponents_ + own->second);
        }
    }

    // A value whose residual reaches two operands of a later instruction: the residual as a
    // standard normal of its own (coefficient i of the linear part), so that the covariances
    // downstream count it (analysis/shared_residuals.hpp).
    void withOwnNormal(Emitter& e, const ir::Instruction& inst, std::size_t i) {
        Moments& m = moments_.at(inst.result);
        if (!m.varying()) return;
        const Id r = rules::residual(e, m);
        m.linear.resize(std::max(m.linear.size(), i + 1), 0);
        m.linear[i] = e.ext(GLSLstd450Sqrt, inst.type, {r});
    }

    // A value of one integer cell (a hash of the cell), or of a cell and the fraction of x
    // (value noise: `pieces`), read by code that depends on more: its law from the cell's or from
    // x's pieces under blc, where its rule gave one.
    void fromCells(Emitter& e, const ir::Instruction& inst, bool pieces) {
        const auto m = moments_.find(inst.result);
        const Id of =
            pieces ? cells_.pieceOf.at(inst.result).source : cells_.cellOf.at(inst.result);
        const bool alone = (pieces ? lawAloneSources_ : lawAloneCells_).count(of) != 0;
        if (m == moments_.end() || (!m->second.varying() && !alone) ||
            setFor(inst).kind != RuleSet::Kind::Blc)
            return;
        m->second = pieces ? cellLaws_.pieceMoments(e, *this, inst.result, of, m->second, alone)
                           : cellLaws_.moments(e, *this, inst.result, of, m->second, alone);
        if (choices_ != nullptr && !choices_->empty())
            choices_->back().rule += pieces ? ", then integrated over the pieces of its cells"
                                            : ", then the law of its integer cell";
    }

    // The band-limited code grew past the limit: refused at the line whose code is largest.
    Status refuseSize(const SizeOfLines& sizeOfLine) {
        const auto largest =
            std::max_element(sizeOfLine.begin(), sizeOfLine.end(),
                             [](const auto& a, const auto& b) { return a.second < b.second; });
        Diagnostic d{Severity::Error, "", 0, 0, ""};
        std::string line = "FILE:LINE";
        if (largest->first.first != 0) {
            d.file = module_.stringOf(largest->first.first);
            d.line = largest->first.second;
            line = d.file + ":" + std::to_string(d.line);
        }
        d.message = "the band-limited function would have more than " +
                    std::to_string(maxInstructions_) + " instructions; this line's code is " +
                    std::to_string(largest->second) +
                    " of them, the most of any line; use fewer iterations or statements, a "
                    "cheaper rule set (--rules li20:box, or --rule-at " +
                    line + "=li20:box or =mean), or raise the limit with --max-bandlimited N";
        sink_(d);
        return Status::Unsupported;
    }

    const ir::Instruction* definition(Id value) const override {
        const auto d = definitions_.find(value);
        return d == definitions_.end() ? nullptr : d->second;
    }
    Moments moments(Id value) const override {
        const auto m = moments_.find(value);
        return m != moments_.end() ? m->second : Moments{value, 0};
    }
    bool readPeriodically(Id angle) const override { return periodicAngles_.count(angle) != 0; }
    unsigned inputComponents() const override { return inputComponents_; }
    bool leavesItsSet(Id value) const override {
        const auto def = definitions_.find(value);
        const auto readers = readers_.find(value);
        if (def == definitions_.end() || readers == readers_.end()) return true;
        const RuleSet set = setFor(*def->second);
        return std::any_of(readers->second.begin(), readers->second.end(),
                           [&](const ir::Instruction* r) {
                               return r->opcode == Op::OpStore || !(setFor(*r) == set);
                           });
    }
    analysis::Interval range(Id value) const override {
        const auto r = ranges_.find(value);
        return r == ranges_.end() ? analysis::Interval{} : analysis::hull(r->second);
    }

    // The rule set for an instruction: --rule-at's for its line, else the shader's.
    RuleSet setFor(const ir::Instruction& inst) const override {
        if (!inst.loc.valid()) return rules_;
        const std::string& file = module_.stringOf(inst.loc.file);
        for (std::size_t i = 0; i < ruleAt_.size(); ++i) {
            if (ruleAt_[i].names(file, inst.loc.line)) {
                ruleAtUsed_.insert(i);
                return ruleAt_[i].rules;
            }
        }
        return rules_;
    }

private:
    // Numbers the smoothed input components that main loads, 0 to k - 1: each load reads one
    // float at the point's base index plus a constant, and that constant tells the components
    // of one parameter apart. They are the k standard normals of the linear parts.
    void numberInputComponents(Emitter& e, const ir::Block& block, const std::set<Id>& smoothed) {
        std::map<std::pair<Id, std::uint32_t>, std::vector<Id>> loads;
        std::map<Id, const ir::Instruction*> chains;
        for (const ir::Instruction& inst : block.body) {
            if (inst.opcode == Op::OpAccessChain && smoothed.count(inst.operandWord(0)) != 0)
                chains[inst.result] = &inst;
            if (inst.opcode != Op::OpLoad) continue;
            const auto chain = chains.find(inst.operandWord(0));
            if (chain == chains.end()) continue;
            const Id index = chain->second->operands.back().value;
            loads[{chain->second->operandWord(0), constantAddend(e, index)}].push_back(inst.result);
        }
        inputComponents_ = static_cast<unsigned>(loads.size());
        unsigned next = 0;
        for (const auto& [component, results] : loads) {
            for (const Id r : results) inputComponent_[r] = next;
            ++next;
        }
    }

    // The sum of the integer constants in `index`: itself, or added to its base through OpIAdd
    // (a kernel's point * stride + k, an exported function's plain k).
    std::uint32_t constantAddend(Emitter& e, Id index) const {
        const ir::Instruction* c = e.builder().findGlobal(index);
        if (c != nullptr && c->opcode == Op::OpConstant) return c->operandWord(0);
        const ir::Instruction* def = definition(index);
        if (def == nullptr || def->opcode != Op::OpIAdd) return 0;
        return constantAddend(e, def->operandWord(0)) + constantAddend(e, def->operandWord(1));
    }

    // A copy of an access chain with its last index moved on by `offset` elements.
    Id offsetChain(Emitter& e, const ir::Instruction& chain, unsigned offset) {
        const Id index = chain.operands.back().value;
        const Id indexType = e.typeOf(index);
        const ir::Instruction* type = e.builder().findGlobal(indexType);
        const bool isSigned = type != nullptr && type->operandWord(1) == 1;
        const Id amount = isSigned ? e.builder().constantInt(static_cast<std::int32_t>(offset))
                                   : e.builder().constantUInt(offset);
        std::vector<ir::Word> operands = chain.operands;
        operands.back().value = e.op(Op::OpIAdd, indexType, {index, amount});
        return e.op(Op::OpAccessChain, chain.type, operands);
    }

    // A result store, and (Kernel::Bandlimited) the store of its variance beside it.
    void store(Emitter& e, const ir::Instruction& inst) {
        const Moments value = moments(inst.operandWord(1));
        ir::Instruction mean = inst;
        mean.operands[1].value = value.mean;
        e.keep(mean);
        if (!storesVariance_) return;
        const auto chain = chains_.find(inst.operandWord(0));
        if (chain == chains_.end() || chain->second->operandWord(0) != results_) return;
        const Id pointer = offsetChain(e, *chain->second, entry_.resultComponents);
        e.op(Op::OpStore, 0, {pointer, e.materialize(value.var, e.typeOf(value.mean))});
    }

    void apply(Emitter& e, const ir::Instruction& inst) {
        const RuleSet set = setFor(inst);
        const rules::Rule* rule = rules::findRule(set, inst);
        ir::Instruction remapped = inst;
        std::vector<Moments> operands;
        const std::size_t first = inst.opcode == Op::OpExtInst ? 2 : 0;
        const bool correlated = set.tracksCorrelation();
        for (std::size_t i = 0; i < remapped.operands.size(); ++i) {
            ir::Word& w = remapped.operands[i];
            if (!w.isId || i < first) continue;
            Moments m = moments(w.value);
            if (!correlated) m.linear.clear();
            operands.push_back(m);
            w.value = m.mean;
        }
        // Where no operand varies any more (each is at the mean, under the "mean" set or a
        // load at a varying index), the instruction is exact as it is.
        const bool atMeans = std::none_of(operands.begin(), operands.end(),
                                          [](const Moments& m) { return m.varying(); });
        if (atMeans || set.kind == RuleSet::Kind::Mean) asOriginalOperands(e, inst, &remapped);
        if (atMeans) {
            e.keep(remapped);
            moments_[inst.result] = {inst.result, 0};
            record(e, inst, &kNoOperandVaries, set);
            return;
        }
        // Integers derived from varying values are held in floats, as probabilities are.
        ir::Instruction onFloats = remapped;
        if (set.kind != RuleSet::Kind::Mean) rules::toFloatTwin(e, onFloats, operands);
        rules::RuleContext context{set.samples, {}, {}, {}, this, correlated};
        for (std::size_t i = first; i < inst.operands.size(); ++i)
            if (inst.operands[i].isId) {
                context.ranges.push_back(range(inst.operands[i].value));
                context.integral.push_back(integral_.count(inst.operands[i].value) != 0);
            }
        std::optional<Moments> result;
        if (rule != nullptr) result = rule->emit(e, onFloats, operands, context);
        if (result && !correlated) result->linear.clear();
        // What the operands' assumed joint distribution or an approximate rule gives (a Taylor
        // form at a large variance), held to the result's range; blc:linear keeps the delta
        // method's moments, as documented, where its first order is the rule.
        if (result && result->varying() && set.kind == RuleSet::Kind::Blc &&
            (rule->combinesOperands || (!rule->exact && !set.firstOrder)))
            if (const auto bounded = boundedRange(inst.result))
                *result = rules::withinRange(e, *result, *bounded);
        // Every set's variances within the floats (docs/rules.md §1): a sum of two near the
        // largest float overflows, and an infinite variance makes the rules after it NaN. One
        // passed through (a negation, a component) is held already.
        if (result && std::none_of(operands.begin(), operands.end(),
                                   [&](const Moments& m) { return m.var == result->var; }))
            result->var = rules::heldToFloats(e, result->var);
        // A value of one integer cell needs no rule of its own (a bit operation of a cell hash):
        // where it is read, its cell's law gives it alone (fromCells).
        const auto piece = cells_.pieceOf.find(inst.result);
        const bool onPieces =
            piece != cells_.pieceOf.end() && piece->second.onCell && piece->second.onFraction;
        const bool byCell = !result && set.kind == RuleSet::Kind::Blc &&
                            (cells_.cellOf.count(inst.result) != 0 || onPieces);
        record(e, inst, result ? rule : byCell ? &kByCellLaw : nullptr, set);
        if (!result) {
            if (byCell && onPieces)
                lawAloneSources_.insert(piece->second.source);
            else if (byCell)
                lawAloneCells_.insert(cells_.cellOf.at(inst.result));
            else
                report(inst, rule == nullptr ? "" : context.why, set);
            asOriginalOperands(e, inst, &remapped);
            e.keep(remapped);
            const bool spread = !byCell && fallbackToMean_ && !e.isIntType(inst.type);
            result = Moments{inst.result,
                             spread ? rules::meanDeviationVariance(e, inst.type, operands) : 0};
        }
        moments_[inst.result] = *result;
    }

    // The result's range where every component is bounded on both sides.
    std::optional<analysis::Range> boundedRange(Id value) const {
        const auto r = ranges_.find(value);
        if (r == ranges_.end()) return std::nullopt;
        for (const analysis::Interval& i : r->second)
            if (!std::isfinite(i.lo) || !std::isfinite(i.hi)) return std::nullopt;
        return r->second;
    }

    // A smoothed input's mean and variance as the rules take them: the variance held within the
    // floats (an infinite or NaN one as the largest), and where it is not 0 the mean too (an
    // infinite mean is one no larger than the largest float, whose closed forms stay finite).
    // At variance 0 the mean is the input itself, so that the original's value stays exact.
    // Keeps the load of the mean (`inst`) and returns the variance.
    Id heldInput(Emitter& e, const ir::Instruction& inst, Id loadedVariance) {
        const Id type = inst.type;
        const Id largest = e.constant(type, std::numeric_limits<float>::max());
        ir::Instruction load = inst;
        load.result = e.builder().freshId();
        e.keep(load);
        const Id var = e.ext(GLSLstd450NMin, type, {loadedVariance, largest});
        const Id spread =
            e.op(Op::OpFOrdGreaterThan, e.asBool(type), {var, e.constant(type, 0.0F)});
        const Id held =
            e.ext(GLSLstd450FClamp, type,
                  {load.result, e.constant(type, -std::numeric_limits<float>::max()), largest});
        ir::Instruction mean = e.builder().make(
            Op::OpSelect, type, {ir::id(spread), ir::id(held), ir::id(load.result)});
        mean.result = inst.result;
        e.keep(mean);
        return var;
    }

    // An instruction kept at its operands' means takes them with their original types: a varying
    // bool's mean is its probability, which becomes the more likely value, p > 1/2, and a varying
    // integer's the nearest integer (at zero variance, the original value either way).
    void asOriginalOperands(Emitter& e, const ir::Instruction& inst, ir::Instruction* remapped) {
        for (std::size_t i = 0; i < inst.operands.size(); ++i) {
            if (!inst.operands[i].isId) continue;
            const ir::Instruction* original = definition(inst.operands[i].value);
            const Id mean = remapped->operands[i].value;
            if (original == nullptr || original->type == 0 || e.typeOf(mean) == original->type)
                continue;
            const Id type = original->type;
            if (e.isIntType(type)) {
                remapped->operands[i].value = rules::nearestInteger(e, mean, type);
                continue;
            }
            remapped->operands[i].value =
                e.op(Op::OpFOrdGreaterThan, type, {mean, e.constant(e.typeOf(mean), 0.5F)});
        }
    }

    void record(Emitter& e, const ir::Instruction& inst, const rules::Rule* rule,
                const RuleSet& set) {
        if (choices_ == nullptr) return;
        RuleChoice c;
        if (inst.loc.valid()) {
            c.file = module_.stringOf(inst.loc.file);
            c.line = inst.loc.line;
        }
        c.instruction = instructionName(inst);
        c.glsl = glslSpelling(inst);
        auto [name, fresh] = typeNames_.try_emplace(inst.type);
        if (fresh) name->second = glslTypeName(ir::Builder(module_), inst.type);
        c.type = name->second;
        const auto result = ranges_.find(inst.result);
        if (!e.isBoolType(inst.type))  // a condition's value is its probability
            c.range =
                analysis::describe(result == ranges_.end() ? analysis::Range{} : result->second);
        const rules::GlslFunction* function =
            inst.opcode == spv::Op::OpExtInst ? rules::glslFunction(inst) : nullptr;
        if (function != nullptr && function->facts.domain) {
            const analysis::Interval domain = *function->facts.domain;
            const auto argument = ranges_.find(inst.operandWord(2));
            analysis::Range within =
                argument == ranges_.end() ? analysis::Range{domain} : argument->second;
            for (analysis::Interval& i : within) i = analysis::intersect(i, domain);
            const bool empty = std::any_of(within.begin(), within.end(),
                                           [](const analysis::Interval& i) { return i.empty(); });
            c.domain = empty ? "none: the argument is never in " + analysis::describe({domain})
                             : analysis::describe(within);
        }
        c.set = ruleSetName(set);
        if (rule != nullptr) {
            c.rule = rule->name;
            c.exact = rule->exact;
            c.cost = rule->cost;
        }
        choices_->push_back(std::move(c));
    }

    // Each unsupported instruction once per source line, with what the user can do.
    void report(const ir::Instruction& inst, const std::string& why, const RuleSet& rules) {
        const char* mark = rules::deterministicOnly(inst);
        const std::string marked =
            mark != nullptr ? std::string(" (") + mark + ": deterministic only)" : "";
        const std::string what =
            !why.empty() ? why : glslSpelling(inst) + " of a varying value" + marked;
        if (!unsupported_.insert({inst.loc.file, inst.loc.line, what}).second) return;
        // A rule set other than blc may lack a rule that blc has.
        const bool blcHasOne =
            rules.kind != RuleSet::Kind::Blc && rules::findRule(RuleSet{}, inst) != nullptr;
        const std::string set =
            rules.kind == RuleSet::Kind::Blc ? "" : " in the " + ruleSetName(rules) + " rules";
        const std::string remedy =
            fallbackToMean_ ? "; evaluated at the mean (--fallback=mean)"
            : blcHasOne     ? "; use --rules blc, or evaluate it at the mean with --fallback=mean"
                            : "; compute it from deterministic values only, or evaluate it at "
                              "the mean with --fallback=mean";
        Diagnostic d{fallbackToMean_ ? Severity::Warning : Severity::Error, "", 0, 0,
                     "no band-limiting rule" + set + " for " + what + remedy};
        if (inst.loc.valid()) {
            d.file = module_.stringOf(inst.loc.file);
            d.line = inst.loc.line;
            d.token = glslToken(glslSpelling(inst));
        }
        sink_(d);
    }

    ir::Module& module_;
    const EntrySignature& entry_;
    const bool fallbackToMean_;
    const bool exact_;           // --exact
    const bool storesVariance_;  // the result's variance beside its mean
    const RuleSet rules_;
    const std::vector<RuleAt>& ruleAt_;
    const std::size_t maxInstructions_;
    mutable std::set<std::size_t> ruleAtUsed_;  // indices into ruleAt_ that matched an instruction
    const DiagnosticConsumer& sink_;
    std::vector<RuleChoice>* choices_;
    std::unordered_map<Id, analysis::Range> ranges_;
    std::unordered_set<Id> integral_;
    analysis::IntegerCells cells_;
    std::unordered_set<Id> periodicAngles_;
    rules::CellEnumeration cellLaws_{cells_};
    std::set<Id> lawAloneCells_;    // cells with a value that has no rule: their law alone
    std::set<Id> lawAloneSources_;  // the same for the pieces of a cell and its fraction
    Id results_ = 0;
    std::map<Id, unsigned> varianceDelta_;  // BlcSmoothedK -> floats from mean to variance
    std::map<Id, Moments> moments_;
    std::map<Id, const ir::Instruction*> chains_;
    std::unordered_map<Id, const ir::Instruction*> definitions_;           // of the original entry
    std::unordered_map<Id, std::vector<const ir::Instruction*>> readers_;  // of its values
    std::map<Id, Id> variancePointers_;
    unsigned inputComponents_ = 0;                // k, the smoothed components main reads
    std::unordered_map<Id, unsigned> ownNormal_;  // a value -> its residual's normal after the k
    std::unordered_map<Id, unsigned> inputComponent_;  // a smoothed load -> its normal, 0 to k - 1
    std::set<std::tuple<Id, unsigned, std::string>> unsupported_;
    std::map<Id, std::string> typeNames_;  // for the report, by type id
};

class BandlimitStep : public frontend::Step {
public:
    BandlimitStep(const EntrySignature& entry, std::vector<RuleChoice>* choices)
        : entry_(entry), choices_(choices) {}
    std::string name() const override { return "bandlimit"; }
    Status run(ir::Module& module, frontend::NormalizeContext& context) override {
        try {
            return Transform(module, entry_, context.options, context.sink, choices_).run();
        } catch (const std::logic_error& bug) {  // the emitter's consistency checks
            context.sink({Severity::Error, "", 0, 0, std::string("band-limiting: ") + bug.what()});
            return Status::Internal;
        }
    }

private:
    const EntrySignature& entry_;
    std::vector<RuleChoice>* choices_;
};

// The values nothing reads removed (dead_code.hpp), before their calls are inlined.
class RemoveDeadCodeStep : public frontend::Step {
public:
    std::string name() const override { return "remove-dead-code"; }
    Status run(ir::Module& module, frontend::NormalizeContext&) override {
        codegen::removeDeadCode(module, frontend::entryFunction(module)->id());
        return Status::Ok;
    }
};

// The runtime's calls replaced by their bodies (inline_calls.hpp).
class InlineRuntimeStep : public frontend::Step {
public:
    std::string name() const override { return "inline-runtime"; }
    Status run(ir::Module& module, frontend::NormalizeContext& context) override {
        try {
            codegen::inlineCalls(module, frontend::entryFunction(module)->id());
            return Status::Ok;
        } catch (const std::logic_error& bug) {
            context.sink({Severity::Error, "", 0, 0, bug.what()});
            return Status::Internal;
        }
    }
};

}  // namespace

Status bandlimit(ir::Module& module, const CompileOptions& options, const EntrySignature& entry,
                 const DiagnosticConsumer& sink, std::vector<RuleChoice>* choices) {
    std::vector<std::unique_ptr<frontend::Step>> steps;
    steps.push_back(std::make_unique<BandlimitStep>(entry, choices));
    steps.push_back(std::make_unique<RemoveDeadCodeStep>());
    steps.push_back(std::make_unique<InlineRuntimeStep>());
    frontend::NormalizeContext context{options, sink, {}};
    return frontend::runSteps(steps, module, context);
}

}  // namespace blc::codegen
