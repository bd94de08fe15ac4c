#include "command_line.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <type_traits>

namespace blc::cli {
namespace {

using Command = Invocation::Command;

// 4096 x 1024: the points of one dispatch on lavapipe (65535 workgroups of 64), in round numbers.
constexpr std::size_t kMaxPixels = std::size_t{1} << 22;

const std::map<std::string, Command> kCommands = {
    {"compile", Command::Compile}, {"render", Command::Render}, {"eval", Command::Eval},
    {"compare", Command::Compare}, {"bench", Command::Bench},   {"tune", Command::Tune}};

// Every option, whether it takes a value, and the commands it applies to.
struct OptionSpec {
    std::string name;
    bool takesValue;
    std::vector<Command> commands;
};
const std::vector<Command> kShaderCommands = {Command::Compile, Command::Render, Command::Eval,
                                              Command::Bench, Command::Tune};
const std::vector<Command> kEvalCommands = {Command::Render, Command::Eval};
const std::vector<Command> kImageCommands = {Command::Render, Command::Bench, Command::Tune};
const std::vector<OptionSpec> kOptions = {
    {"-o", true, {Command::Compile, Command::Render, Command::Bench, Command::Tune}},
    {"-I", true, kShaderCommands},
    {"-D", true, kShaderCommands},
    {"--entry", true, kShaderCommands},
    {"--max-unrolled", true, kShaderCommands},
    {"--exact", false, kShaderCommands},
    {"--fallback", true, kShaderCommands},
    {"--methods", true, {Command::Bench}},
    {"--kernels", false, {Command::Bench}},
    {"--gt-spp", true, {Command::Bench, Command::Tune}},
    {"--budget", true, {Command::Tune}},
    {"--target-error", true, {Command::Tune}},
    {"--seconds", true, {Command::Tune}},
    {"--choices", true, {Command::Tune}},
    {"--rules", true, {Command::Compile, Command::Render, Command::Eval}},
    {"--smooth", true, {Command::Compile, Command::Render, Command::Eval, Command::Tune}},
    {"--rule-at", true, {Command::Compile, Command::Render, Command::Eval}},
    {"--variant", true, {Command::Compile, Command::Render, Command::Eval}},
    {"-S", false, {Command::Compile}},
    {"--print-after-all", false, {Command::Compile}},
    {"--stats", false, {Command::Compile}},
    {"--kernel", false, {Command::Compile}},
    {"--report", false, {Command::Compile}},
    {"--output-variance", false, {Command::Compile}},
    {"--mode", true, {Command::Compile, Command::Render, Command::Eval}},
    {"--spp", true, kEvalCommands},
    {"--seed", true, {Command::Render, Command::Eval, Command::Tune}},
    {"--sigma", true, kImageCommands},
    {"--size", true, kImageCommands},
    {"--time", false, {Command::Render}},
    {"--error-image", true, {Command::Render}},
    {"--device", true, {Command::Render, Command::Eval, Command::Bench, Command::Tune}},
    {"--cache", true, {Command::Render, Command::Eval, Command::Bench, Command::Tune}},
    {"--heatmap", true, {Command::Compare}},
    {"--heatmap-max", true, {Command::Compare}},
};

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] =
                std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

void usageError(const std::string& message) {
    std::cerr << "blc: error: " << message << " (see 'blc --help')\n";
}

// The nearest known name within two edits, for a "did you mean" hint.
std::string nearest(const std::string& name, const std::vector<std::string>& known) {
    std::string best;
    std::size_t bestDistance = 3;
    for (const std::string& candidate : known) {
        const std::size_t d = editDistance(name, candidate);
        if (d < bestDistance) {
            bestDistance = d;
            best = candidate;
        }
    }
    return best;
}

void unknownOption(const std::string& arg) {
    std::vector<std::string> names = {"--help", "-h", "--version"};
    for (const OptionSpec& o : kOptions) names.push_back(o.name);
    const std::string best = nearest(arg.substr(0, arg.find('=')), names);
    usageError("unknown option '" + arg + "'" +
               (best.empty() ? "" : "; did you mean '" + best + "'?"));
}

template <typename T>
bool parseNumber(const std::string& option, const std::string& text, T min, T max, T* out) {
    T value{};
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    bool finite = true;
    if constexpr (std::is_floating_point_v<T>) finite = std::isfinite(value);
    if (text.empty() || ec != std::errc() || ptr != end || !finite || value < min || value > max) {
        auto show = [](T bound) {
            std::ostringstream out;
            out << bound;
            return out.str();
        };
        usageError("option '" + option + "' needs a number from " + show(min) + " to " + show(max) +
                   ", not '" + text + "'");
        return false;
    }
    *out = value;
    return true;
}

// "a,b,,c" -> {"a", "b", "", "c"}.
std::vector<std::string> splitAtCommas(const std::string& text) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        parts.push_back(text.substr(start, comma - start));
        start = comma + 1;
    }
    return parts;
}

// Applies one option and its value to `inv`; false after a usage error.
bool apply(const std::string& name, const std::string& v, Invocation& inv) {
    if (name == "-S")
        inv.assembly = true;
    else if (name == "--print-after-all")
        inv.printAfterAll = true;
    else if (name == "--stats")
        inv.stats = true;
    else if (name == "--kernel")
        inv.kernel = true;
    else if (name == "--report")
        inv.report = true;
    else if (name == "--output-variance")
        inv.options.outputVariance = true;
    else if (name == "--exact")
        inv.options.exactArithmetic = true;
    else if (name == "--kernels")
        inv.kernels = true;
    else if (name == "--fallback") {
        if (v != "mean") {
            usageError("option '--fallback' takes 'mean', not '" + v + "'");
            return false;
        }
        inv.options.fallbackToMean = true;
    } else if (name == "--smooth") {
        inv.options.smooth = splitAtCommas(v);
        if (std::find(inv.options.smooth.begin(), inv.options.smooth.end(), "") !=
            inv.options.smooth.end()) {
            usageError("option '--smooth' takes parameter names separated by commas, not '" + v +
                       "'");
            return false;
        }
    } else if (name == "--methods") {
        inv.methods = splitAtCommas(v);
        for (const std::string& method : inv.methods)
            if (!ruleSetFromName(method) && !method.ends_with(".json") && !method.ends_with('/')) {
                usageError(
                    "option '--methods' takes rule sets (blc, dorn, yb18, li20, mc:N), variant "
                    "files (.json) and directories of them per scene (DIR/) separated by commas, "
                    "not '" +
                    v + "'");
                return false;
            }
    } else if (name == "--gt-spp") {
        return parseNumber<unsigned>(name, v, 16, 1U << 20, &inv.samples);
    } else if (name == "--budget") {
        std::string ratio = v;
        if (ratio.ends_with('x')) ratio.pop_back();
        return parseNumber<double>(name, ratio, 1.0, 1e6, &inv.tune.budget);
    } else if (name == "--target-error") {
        return parseNumber<double>(name, v, 1e-6, 1.0, &inv.tune.targetError);
    } else if (name == "--seconds") {
        return parseNumber<double>(name, v, 0.0, 1e6, &inv.tune.seconds);
    } else if (name == "--choices") {
        inv.tune.choices.clear();
        for (const std::string& part : splitAtCommas(v)) {
            const std::optional<RuleSet> rules = ruleSetFromName(part);
            if (!rules) {
                usageError(
                    "option '--choices' takes rule sets separated by commas (blc, "
                    "blc:independent, li20:box, blc:linear, yb18, mean, ...), not '" +
                    v + "'");
                return false;
            }
            inv.tune.choices.push_back(*rules);
        }
    } else if (name == "--variant") {
        inv.variant = v;
    } else if (name == "--rule-at") {
        static const std::regex form(R"((.+):(\d{1,9})=(.+))");
        std::smatch m;
        const std::optional<RuleSet> rules =
            std::regex_match(v, m, form) ? ruleSetFromName(m[3].str()) : std::nullopt;
        if (!rules || std::stoul(m[2]) == 0) {
            usageError(
                "option '--rule-at' takes FILE:LINE=SET with SET one of blc, dorn, yb18, "
                "li20, mc:N, not '" +
                v + "'");
            return false;
        }
        inv.options.ruleAt.push_back({m[1].str(), static_cast<unsigned>(std::stoul(m[2])), *rules});
    } else if (name == "--rules") {
        const std::optional<RuleSet> rules = ruleSetFromName(v);
        if (!rules) {
            usageError(
                "option '--rules' takes blc, dorn, yb18, li20, li20:box, li20:tent, li20:mode, "
                "li20:taylor, mc:N (N from 1 to 1024) or mean, not '" +
                v + "'");
            return false;
        }
        inv.options.rules = *rules;
        inv.rulesGiven = true;
    } else if (name == "--time")
        inv.time = true;
    else if (name == "-o") {
        if (v.empty()) {
            usageError("option '-o' needs a path ('-' for standard output)");
            return false;
        }
        inv.output = v;
    } else if (name == "-I")
        inv.options.includeDirs.push_back(v);
    else if (name == "--entry")
        inv.options.entry = v;
    else if (name == "--device")
        inv.device = v;
    else if (name == "--heatmap")
        inv.heatmap = v;
    else if (name == "--error-image")
        inv.errorImage = v;
    else if (name == "--cache")
        inv.cacheDir = v;
    else if (name == "-D") {
        const std::size_t eq = v.find('=');
        Define d{v.substr(0, eq), eq == std::string::npos ? "" : v.substr(eq + 1)};
        if (d.name.empty()) {
            usageError("option '-D' needs a macro name");
            return false;
        }
        inv.options.defines.push_back(d);
    } else if (name == "--max-unrolled") {
        return parseNumber<std::size_t>(name, v, 1, SIZE_MAX, &inv.options.maxUnrolledInstructions);
    } else if (name == "--mode") {
        const auto mode = modeFromName(v);
        if (!mode) {
            usageError("unknown mode '" + v +
                       "'; the modes are original, supersample, groundtruth and bandlimited");
            return false;
        }
        inv.mode = *mode;
    } else if (name == "--spp") {
        return parseNumber<unsigned>(name, v, 1, 1U << 20, &inv.samples);
    } else if (name == "--seed") {
        return parseNumber<std::uint64_t>(name, v, 0, UINT64_MAX, &inv.seed);
    } else if (name == "--sigma") {
        return parseNumber<float>(name, v, 0.0F, 1e6F, &inv.sigma);
    } else if (name == "--heatmap-max") {
        return parseNumber<double>(name, v, 1e-9, 1.0, &inv.heatmapScale);
    } else if (name == "--size") {
        static const std::regex size(R"((\d{1,5})x(\d{1,5}))");
        std::smatch m;
        if (!std::regex_match(v, m, size) || std::stoul(m[1]) == 0 || std::stoul(m[2]) == 0) {
            usageError("option '--size' needs WIDTHxHEIGHT, such as 480x320, not '" + v + "'");
            return false;
        }
        inv.width = static_cast<unsigned>(std::stoul(m[1]));
        inv.height = static_cast<unsigned>(std::stoul(m[2]));
        if (std::size_t{inv.width} * inv.height > kMaxPixels) {
            usageError("option '--size' allows at most " + std::to_string(kMaxPixels) +
                       " pixels, not " + v);
            return false;
        }
    } else {
        std::cerr << "blc: error: option '" << name
                  << "' is known but not handled (internal error)\n";
        return false;
    }
    return true;
}

}  // namespace

std::optional<Invocation> parse(const std::vector<std::string>& args) {
    Invocation inv;
    if (args.empty()) return inv;
    const std::string& first = args[0];
    if (first == "--help" || first == "-h" || first == "help") return inv;
    if (first == "--version") {
        inv.command = Command::Version;
        return inv;
    }
    const auto command = kCommands.find(first);
    if (command == kCommands.end()) {
        if (!first.empty() && first[0] == '-') {
            unknownOption(first);
        } else {
            std::vector<std::string> names;
            for (const auto& [name, c] : kCommands) names.push_back(name);
            const std::string best = nearest(first, names);
            usageError("unknown command '" + first + "'" +
                       (best.empty() ? "; the commands are compile, render, eval, compare and bench"
                                     : "; did you mean '" + best + "'?"));
        }
        return std::nullopt;
    }
    inv.command = command->second;
    if (inv.command == Command::Compile) inv.mode = Mode::Bandlimited;  // what blc is for
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            inv.command = Command::Help;
            return inv;
        }
        if (a.size() < 2 || a[0] != '-') {
            inv.inputs.push_back(a);
            continue;
        }
        // A value attached (-DX=1, -Idir, --entry=name) or in the next argument.
        const auto spec = std::find_if(kOptions.begin(), kOptions.end(), [&](const OptionSpec& o) {
            if (a == o.name) return true;
            if (!o.takesValue) return false;
            return o.name.size() == 2 ? a.rfind(o.name, 0) == 0 : a.rfind(o.name + "=", 0) == 0;
        });
        if (spec == kOptions.end()) {
            unknownOption(a);
            return std::nullopt;
        }
        if (std::find(spec->commands.begin(), spec->commands.end(), inv.command) ==
            spec->commands.end()) {
            usageError("option '" + spec->name + "' does not apply to '" + first + "'");
            return std::nullopt;
        }
        std::string value;
        if (spec->takesValue) {
            if (a.size() > spec->name.size()) {
                value = a.substr(spec->name.size() == 2 ? 2 : spec->name.size() + 1);
            } else if (i + 1 < args.size()) {
                value = args[++i];
            } else {
                usageError("option '" + spec->name + "' needs a value");
                return std::nullopt;
            }
        }
        if (!apply(spec->name, value, inv)) return std::nullopt;
    }
    const std::size_t wanted = inv.command == Command::Compare ? 2 : 1;
    const bool many = inv.command == Command::Bench && (!inv.inputs.empty() || inv.kernels);
    if (inv.kernels && !inv.inputs.empty()) {
        usageError("bench --kernels takes no shaders");
        return std::nullopt;
    }
    if (inv.inputs.size() != wanted && !many) {
        const std::string usage = inv.command == Command::Compare
                                      ? "blc compare A B [--heatmap OUT.png]"
                                      : "blc " + first + " SHADER.glsl [options]";
        usageError(std::string(inv.inputs.size() < wanted ? "missing" : "too many") +
                   " input files; usage: " + usage);
        return std::nullopt;
    }
    // The output must not replace a shader it was made from, whatever path leads to it.
    if (!inv.output.empty() && inv.output != "-" && inv.command != Command::Bench) {
        std::error_code ec;
        for (const std::string& input : inv.inputs)
            if (std::filesystem::equivalent(input, inv.output, ec)) {
                usageError("option '-o' names the input '" + input + "': it would be overwritten");
                return std::nullopt;
            }
    }
    if (inv.command == Command::Bench && inv.output.empty()) {
        usageError("bench needs a directory for its report: -o DIR");
        return std::nullopt;
    }
    if (inv.command == Command::Tune && (inv.output.empty() || inv.output == "-")) {
        usageError("tune needs a file for the chosen variant: -o VARIANT.json");
        return std::nullopt;
    }
    if (inv.command == Command::Render && inv.output.empty()) {
        usageError("render needs an output image: -o OUT.png or -o OUT.exr");
        return std::nullopt;
    }
    if (!inv.errorImage.empty() && inv.mode != Mode::GroundTruth) {
        usageError("option '--error-image' needs --mode groundtruth");
        return std::nullopt;
    }
    if (inv.report && inv.mode != Mode::Bandlimited) {
        usageError("option '--report' needs --mode bandlimited");
        return std::nullopt;
    }
    if (inv.options.outputVariance && (inv.mode != Mode::Bandlimited || inv.kernel)) {
        usageError("option '--output-variance' needs --mode bandlimited, and no --kernel");
        return std::nullopt;
    }
    if ((inv.rulesGiven || !inv.options.ruleAt.empty() || !inv.variant.empty()) &&
        inv.mode != Mode::Bandlimited) {
        usageError("options '--rules', '--rule-at' and '--variant' need --mode bandlimited");
        return std::nullopt;
    }
    if (inv.samples != 0 && inv.command != Command::Bench && inv.command != Command::Tune &&
        inv.mode != Mode::Supersample && inv.mode != Mode::GroundTruth) {
        usageError("option '--spp' needs --mode supersample or --mode groundtruth");
        return std::nullopt;
    }
    return inv;
}

bool optionsWithVariant(const Invocation& inv, CompileOptions* options,
                        const DiagnosticConsumer& diagnostics) {
    *options = inv.options;
    if (inv.variant.empty()) return true;
    const std::optional<Variant> variant = readVariantFile(inv.variant, diagnostics);
    if (!variant) return false;
    if (!inv.rulesGiven) options->rules = variant->rules;
    // The command line's lines first: the first entry that matches a line decides.
    options->ruleAt.insert(options->ruleAt.end(), variant->at.begin(), variant->at.end());
    return true;
}

std::string helpText() {
    return R"(blc - band-limiting shader compiler

Usage:
  blc compile SHADER.glsl [options]         compile a procedural shader to its band-limited variant
  blc render SHADER.glsl --mode M -o OUT    evaluate it over an image (.png 8-bit, .exr float)
  blc eval SHADER.glsl --mode M < POINTS    evaluate it at input points read from stdin
  blc compare A B [--heatmap OUT.png]       error metrics between two images
  blc bench SHADER.glsl... -o DIR           measure every method against ground truth: a report
  blc tune SHADER.glsl -o VARIANT.json      search a rule set per line: the cheapest variant that
                                            keeps the accuracy, within a time budget
  blc --version | --help

The shader is GLSL 450 defining an entry function, e.g. 'vec3 shade(vec2 p)'.

Options of compile, render and eval:
  -I DIR              add an include directory
  -DNAME[=VALUE]      define a macro (VALUE defaults to 1)
  --entry NAME        the entry function (default: shade)
  --max-unrolled N    limit on the instructions of the unrolled function (default: 200000)
  --exact             forbid fusing and reordering float operations (NoContraction on each,
                      as GLSL's 'precise'): bitwise the arithmetic of the source, maybe slower
  --fallback=mean     evaluate a varying instruction without a band-limiting rule at the mean
                      (a warning, not an error)
  --smooth NAME[,NAME]  the entry's parameters that are Gaussian (default: the first one); the
                      others are deterministic
  --rule-at FILE:LINE=SET  the rule set for the varying instructions of one source line
                      (repeatable; FILE matches the end of a path at a '/')
  --variant FILE      the rule sets of a variant file (JSON, see the README); --rules and
                      --rule-at override it
  --rules SET         the band-limiting rules: blc (the default, the most accurate known,
                      with the correlations of the operands), blc:independent (the same with
                      independent operands), blc:linear (smooth functions to first order
                      at the mean), dorn (Dorn et al. 2015), yb18 (Yang & Barnes 2018), li20 (Li et al.
                      2020's clamped domain: Rule #1, the truncated Gaussian), li20:box and
                      li20:tent (Rule #1's renormalised box and tent), li20:mode (Rule #2,
                      mode matching), li20:taylor (Rule #3, the Taylor expansion of the
                      expression), mc:N (each instruction averaged over N samples of its
                      operands, N from 1 to 1024), or mean (each instruction at its operands'
                      means, no variance: the original's values)

Options of compile:
  --mode M            bandlimited (the default) or original (the normalized shader), or a
                      sampled kernel (supersample, groundtruth)
  -o FILE             write the SPIR-V module ('-' for stdout): a library exporting the
                      band-limited entry as NAME_bl(mean, variance, other parameters; each
                      smoothed parameter followed by its variance) that
                      returns the mean (original: NAME(parameters)), to link with spirv-link
  --output-variance   NAME_bl takes a last parameter 'out R variance' for the variance
  --kernel            write the compute kernel that render and eval run instead (binding 0:
                      per point the parameters' means, then the smoothed ones' variances;
                      binding 1: per point the result's mean, then its variance)
  -S                  write SPIR-V assembly instead of a binary
  --print-after-all   print the module after every normalization step to stderr
  --stats             print statistics of the module's main function (default without -o)
  --report            print, per varying instruction, its line, its value's interval (and its
                      argument's within the instruction's domain), the rule chosen and its cost

Options of render and eval:
  --mode M            original: the shader once at the input's mean
                      supersample: the mean of N samples drawn from N(mean, variance)
                      groundtruth: the same with many samples, and its standard error
                      bandlimited: the band-limited variant (mean and variance propagated)
  --spp N             samples per point (supersample: 16, groundtruth: 1000)
  --seed N            seed of the sample sequence (default: 1)
  --device NAME       a Vulkan device whose name contains NAME (default: lavapipe)
  --cache DIR         keep sampled results in DIR, keyed by a hash of the compiled kernel,
                      the inputs, the samples, the seed and the device; reuse them when equal
  -o OUT              (render) the image to write
  --size WxH          (render) image size in pixels (default: 480x320)
  --sigma S           (render) the pixel filter's standard deviation in pixels (default: 0.5)
  --time              (render) print the median time of 7 warm dispatches
  --error-image OUT   (render, groundtruth) write each pixel's standard error

Image inputs are p = (x + 0.5, y + 0.5) in pixels, row 0 at the top. eval reads one point per
line: the means of the parameters' components, then the variances of the smoothed parameters'
components, and prints the result's components (then their standard errors for groundtruth, their
variances for bandlimited).

Options of bench (and -I, -D, --entry, --exact, --fallback of compile):
  -o DIR              the report: index.html, results.md, results.csv, the images
  --methods LIST      the band-limited rule sets and variant files (.json) to measure,
                      comma-separated (default: blc); DIR/ takes DIR/SCENE.json for each
                      scene (blc tune's variants, named by the directory);
                      the original and supersampling at 2 to 64 samples are always measured
  --gt-spp N          ground truth's samples per pixel (default: 1000)
  --kernels           instead of scenes, Li et al.'s clamped-domain kernels on the functions
                      of their supplement's figure 1, v = sigma^2 (default 0.25): DIR/kernels.svg,
                      kernels.md and kernels.csv
  --size WxH, --sigma S, --device NAME   as for render
  --cache DIR         where ground truth is cached (default: DIR/cache)

Options of tune (and -I, -D, --entry, --smooth, --exact, --fallback of compile; docs/tune.md):
  -o VARIANT.json     the chosen variant; VARIANT.front.json beside it, the front it was
                      chosen from (each member's time, modelled time, error and variant)
  --budget Rx         the lowest error within R times the original's frame time (default: 3x)
  --target-error E    instead, the cheapest variant whose rms_8bit error is at most E
  --seconds S         stop trying variants after S seconds (default: 60)
  --choices LIST      the rule sets a line may take, comma-separated, the first also the
                      default (default: blc,blc:independent,li20:box,blc:linear,yb18,mean)
  --size WxH, --sigma S, --device NAME, --seed N   as for render
  --gt-spp N, --cache DIR   ground truth's samples (default: 1000) and cache (default: none)

Options of compare:
  --heatmap OUT.png   write the per-pixel error as a heat map
  --heatmap-max E     the error shown as white (default: 0.25)

Exit codes:
  0  success
  1  usage or I/O error (including malformed input points and unreadable images)
  2  GLSL error (including a missing or mistyped entry function)
  3  unsupported construct (blc names it, with its line and the fix)
  4  internal error (a bug in blc)
  5  no usable Vulkan device, or the device failed
)";
}

}  // namespace blc::cli
