// Compiling a GLSL procedural shader: front end, normalization to straight-line SSA.
#pragma once

#include "blc/diagnostic.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace blc {

// The outcome of a compile; the numbers are the CLI's exit codes.
enum class Status {
    Ok = 0,
    UsageOrIo = 1,    // unreadable input, bad arguments
    GlslError = 2,    // the GLSL does not compile
    Unsupported = 3,  // valid GLSL that blc cannot make straight-line
    Internal = 4,     // a bug in blc
    Device = 5,       // no usable Vulkan device, or the device failed
};

struct Define {
    std::string name;
    std::string value;  // empty: "#define NAME 1", as C compilers do for -DNAME
};

// What the compute kernel around the entry function computes for each input point. Every kernel
// reads binding 0 (per point: the mean of each parameter, then the variance of each smoothed
// one) and writes binding 1.
enum class Kernel {
    Point,               // the entry function once, at the input's mean
    SampleMean,          // the mean of samples drawn around the mean, per dispatch those from
                         // the push constants' first to first + count - 1, written at their
                         // slice; the standard normal offsets are in binding 2
    SampleMeanAndError,  // the same kernel, run per batch of samples: evaluate() gives the mean
                         // of the batches' means, then the standard error of each component
    Bandlimited,         // the band-limited variant: the mean of each result component, then its
                         // variance, for an input Gaussian around the mean with the given variance
    BandlimitedMean,     // the same variant writing the mean alone, as a renderer calls it (the
                         // exported function without outputVariance): what the bench times
};

// Whether the kernel draws samples (SampleMean, SampleMeanAndError): it loops over them and reads
// their offsets from binding 2.
constexpr bool isSampled(Kernel kernel) {
    return kernel == Kernel::SampleMean || kernel == Kernel::SampleMeanAndError;
}

// Whether the kernel is the band-limited variant (Bandlimited, BandlimitedMean).
constexpr bool isBandlimited(Kernel kernel) {
    return kernel == Kernel::Bandlimited || kernel == Kernel::BandlimitedMean;
}

// Which rules band-limiting applies (docs/rules.md): every set shares the exact plumbing of §1.
struct RuleSet {
    enum class Kind {
        Blc,         // the most accurate rule known for each instruction (the default)
        Dorn,        // Dorn et al. 2015: standard deviations propagated, means of library calls
        Yb18,        // Yang & Barnes 2018's adaptive Gaussian
        Li20,        // Li et al. 2020's clamped domain
        MonteCarlo,  // each instruction averaged over `samples` draws of its operands
        Quadrature,  // each instruction's code from the input integrated at `samples`
                     // Gauss-Hermite points along the direction its operands vary in
        Mean,        // each instruction at its operands' means, with no variance: the cheapest
                     // choice, for a line whose variance does not matter (blc tune)
    };
    // Li20 only: which of Li et al.'s rules a function of a value with a bounded range takes.
    enum class Clamped {
        Gaussian,  // Rule #1 with the truncated Gaussian of the value's moments: "li20"
        Box,       // Rule #1 with the renormalised box: "li20:box"
        Tent,      // Rule #1 with the renormalised tent: "li20:tent"
        Mode,      // Rule #2, mode and peak matching (exp and x * x), else #1: "li20:mode"
        Taylor,    // Rule #3, a Taylor expansion of the whole expression, else #1: "li20:taylor"
    };
    Kind kind = Kind::Blc;
    unsigned samples = 0;  // MonteCarlo and Quadrature only
    Clamped clamped = Clamped::Gaussian;
    // Blc only: each varying value carries its linear dependence on the smoothed inputs, so that
    // the rules see the covariance of their operands ("blc"); off, the operands are taken as
    // independent as in the published sets ("blc:independent").
    bool correlated = true;
    // Blc only: smooth functions to first order at the mean, f(m) + f'(m) (X - m), instead of
    // their exact or kernel rules ("blc:linear"; docs/rules.md).
    bool firstOrder = false;
    bool operator==(const RuleSet&) const = default;
    bool tracksCorrelation() const {
        return (kind == Kind::Blc && correlated) || kind == Kind::Quadrature;
    }
};

// "blc", "blc:independent", "blc:linear", "dorn", "yb18", "li20", "li20:box", "li20:tent",
// "li20:mode", "li20:taylor", "mc:N" (N from 1 to 1024), "gh:K" (K from 2 to 32) or "mean";
// nothing for any other name.
std::optional<RuleSet> ruleSetFromName(std::string_view name);
std::string ruleSetName(const RuleSet& rules);
// The names ruleSetFromName takes, as a message lists them.
constexpr std::string_view kRuleSetNames =
    "blc, blc:independent, blc:linear, dorn, yb18, li20, li20:box, li20:tent, li20:mode, "
    "li20:taylor, mc:N (N from 1 to 1024), gh:K (K from 2 to 32) or mean";

// A rule set for the varying instructions of one source line (--rule-at FILE:LINE=SET).
struct RuleAt {
    std::string file;  // matches a source file whose path ends with it, at a '/' or whole
    unsigned line = 0;
    RuleSet rules;

    // Whether this names line `atLine` of the source file at `path`.
    bool names(std::string_view path, unsigned atLine) const {
        const bool fileMatches =
            path == file || (path.size() > file.size() && path.ends_with(file) &&
                             path[path.size() - file.size() - 1] == '/');
        return fileMatches && atLine == line;
    }
};

struct CompileOptions {
    std::string entry = "shade";
    Kernel kernel = Kernel::Point;
    // Normalize the entry function to one basic block. Sampled kernels are never normalized:
    // their sample loop has a trip count known only when they run.
    bool normalize = true;
    // Decorate every float operation NoContraction, as GLSL's `precise` does: neither blc's
    // passes nor the driver may then fuse or reorder it, so results are bitwise those of the
    // source as written (at some cost in speed).
    bool exactArithmetic = false;
    // Band-limiting: a varying instruction without a rule is evaluated at its operands' means,
    // with a warning instead of an error; a float result keeps the variance of the Dorn rule's
    // fallback, the square of its varying operands' mean standard deviation.
    bool fallbackToMean = false;
    RuleSet rules;
    // Other rule sets for chosen lines; a line named where no instruction varies is a warning.
    std::vector<RuleAt> ruleAt;
    // Write the entry as a function to link into other modules, not as a compute kernel: an
    // exported SPIR-V function (capability Linkage) NAME_bl(T mean, T variance, other
    // parameters) returning the mean (Point: NAME(parameters) as normalized). Sampled kernels
    // cannot be exported.
    bool exportFunction = false;
    // With exportFunction for Bandlimited: a last parameter `out R variance` takes the
    // variance of the result.
    bool outputVariance = false;
    // With exportFunction: also the function as GLSL 450 source (CompileResult::glsl), to
    // include in a shader of any stage (docs/renderer.md).
    bool glsl = false;
    // The parameters of the entry that are Gaussian (the others are deterministic), by name;
    // empty: the first parameter.
    std::vector<std::string> smooth;
    std::vector<std::string> includeDirs;
    std::vector<Define> defines;
    // Unrolling loops may not make the entry function larger than this many instructions.
    std::size_t maxUnrolledInstructions = 200000;
    // The band-limited function, its runtime calls inlined, may not be larger than this many
    // instructions: checked while its code is written, before it is inlined, validated and
    // compiled by the driver (the README's limitations say what the largest costs).
    std::size_t maxBandlimitedInstructions = 150000;
    // When set, called after every normalization step with the step's name and the module as
    // SPIR-V assembly.
    std::function<void(std::string_view step, const std::string& assembly)> afterStep;
    // When set, called after every step of the compilation (glslang, each normalization and
    // band-limiting step, validation) with its name and wall-clock seconds (`--time-report`).
    std::function<void(std::string_view step, double seconds)> stepTime;
};

// The entry function's signature: components of the result and of each parameter (1 = float).
struct EntrySignature {
    std::string name;
    unsigned resultComponents = 0;
    std::vector<unsigned> parameterComponents;
    std::vector<std::string> parameterNames;
    std::vector<std::size_t> smoothed = {0};  // the smoothed parameters, in parameter order
};

// Components of the smoothed parameters, together.
unsigned smoothedComponents(const EntrySignature& entry);

struct ModuleStats {
    std::size_t functions = 0;
    std::size_t blocks = 0;                      // in the entry function after normalization
    std::size_t instructions = 0;                // in the entry function after normalization
    std::map<std::string, std::size_t> opcodes;  // per opcode name ("OpFMul", "GLSL.std.450 Sin")
};

// What band-limiting did with one varying instruction.
struct RuleChoice {
    std::string file;
    unsigned line = 0;        // 0: no line known
    std::string instruction;  // "OpFMul", "Sin"
    std::string glsl;         // how GLSL writes it: "'*'", "sin()"
    std::string type;         // its value's GLSL type: "float", "vec3", "bool"
    std::string range;        // the value's interval, "[0, 1]", "(-inf, inf)"; "" for a bool
    std::string domain;       // the argument's range within the instruction's domain, if it has
                              // one; "none: ..." when the two do not meet
    std::string rule;         // the rule's name; empty: none (an error or --fallback=mean)
    std::string set;          // the rule set it was taken from
    bool exact = false;
    unsigned cost = 0;  // rough instructions per component beyond the original
};

struct CompileResult {
    Status status = Status::Internal;
    std::vector<std::uint32_t> spirv;  // the module, validated; empty on failure
    EntrySignature entry;
    Kernel kernel = Kernel::Point;
    ModuleStats stats;
    std::vector<std::string> dependencies;  // every file read: the shader and its includes
    std::vector<RuleChoice> rules;          // Bandlimited: per varying instruction, in order
    std::string glsl;                       // with CompileOptions::glsl: the function's source
};

// A fragment shader around the GLSL function of `result` (CompileOptions::glsl, without
// outputVariance): each parameter an input at locations 0, 1, ..., each smoothed one's variance
// its pixel footprint 0.25 (dFdx(p)² + dFdy(p)²), the result written to location 0 as a vec4
// (docs/renderer.md).
std::string fragmentShader(const CompileResult& result);

// A variant file: the rules for a whole shader and for chosen source lines, in JSON:
//   {"blc_variant": 1, "rules": "blc",
//    "at": [{"file": "plane/lighting.glsl", "line": 23, "rules": "mc:16"}]}
// "rules" (optional, default blc) names a rule set as --rules does; each entry of "at" (optional)
// is one --rule-at. Source locations, not instruction ids, are the key: they survive a change
// elsewhere in the shader.
struct Variant {
    RuleSet rules;
    std::vector<RuleAt> at;
};

// Reads a variant file; nothing, after a diagnostic naming the file and what is wrong, if it
// cannot be read or is not one.
std::optional<Variant> readVariantFile(const std::string& path,
                                       const DiagnosticConsumer& diagnostics);
// The text of a variant file for `variant`, as readVariantFile reads it.
std::string variantFileText(const Variant& variant);

// Where a kernel's inputs lie within a point's floats: every parameter's mean, then the
// variances of the smoothed parameters.
struct InputLayout {
    std::vector<unsigned> means;      // per parameter, the offset of its mean
    std::vector<unsigned> variances;  // per smoothed parameter (EntrySignature::smoothed)
    unsigned stride = 0;              // floats per point
};
InputLayout inputLayout(const EntrySignature& entry);
// Floats per input point of a kernel: inputLayout(entry).stride.
unsigned inputStride(const EntrySignature& entry);
// Floats per result of a kernel: the result, followed by its standard error or variance where
// the kernel has one.
unsigned resultStride(const EntrySignature& entry, Kernel kernel);

// Compiles the GLSL file at `path` and normalizes the entry function to one basic block.
CompileResult compileFile(const std::string& path, const CompileOptions& options,
                          const DiagnosticConsumer& diagnostics);
// The same for source text held in memory; `name` is used in diagnostics and for includes.
CompileResult compileSource(std::string_view source, const std::string& name,
                            const CompileOptions& options, const DiagnosticConsumer& diagnostics);

// A shader through the front end and normalization for the band-limited kernel, once, so that
// its variants under other rules (what blc tune tries) are compiled without repeating them.
class NormalizedShader {
public:
    struct State;
    explicit NormalizedShader(std::unique_ptr<State> state);
    ~NormalizedShader();
    NormalizedShader(const NormalizedShader&) = delete;
    NormalizedShader& operator=(const NormalizedShader&) = delete;
    const EntrySignature& entry() const;

private:
    friend CompileResult compileNormalized(const NormalizedShader&, const CompileOptions&,
                                           const DiagnosticConsumer&);
    std::unique_ptr<State> state_;
};

// The file at `path` normalized as compileFile would for Kernel::Bandlimited, or for
// BandlimitedMean where options.kernel is that (any other kernel is taken as Bandlimited); nothing,
// with the status in *status, after a diagnostic.
std::unique_ptr<NormalizedShader> normalizeFile(const std::string& path,
                                                const CompileOptions& options,
                                                const DiagnosticConsumer& diagnostics,
                                                Status* status);
// The band-limited kernel of a normalized shader under the rule choices of `rules` (rules,
// ruleAt, fallbackToMean, and its stepTime and afterStep); every other option is the one it was
// normalized with. The same result as compileFile with those options.
CompileResult compileNormalized(const NormalizedShader& shader, const CompileOptions& rules,
                                const DiagnosticConsumer& diagnostics);

// SPIR-V assembly of a module.
std::string disassemble(const std::vector<std::uint32_t>& spirv);

std::string_view version();

}  // namespace blc
