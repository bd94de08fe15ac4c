#include "command_line.hpp"

#include <CLI/CLI.hpp>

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

void usageError(const std::string& message) {
    std::cerr << "blc: error: " << message << " (see 'blc --help')\n";
}

// A usage error found while an option's value is read: CLI11 passes it on to parse().
[[noreturn]] void refuse(const std::string& message) { throw CLI::ValidationError(message); }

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

template <typename T>
T number(const std::string& option, const std::string& text, T min, T max) {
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
        refuse("option '" + option + "' needs a number from " + show(min) + " to " + show(max) +
               ", not '" + text + "'");
    }
    return value;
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

RuleSet ruleSet(const std::string& option, const std::string& name) {
    const std::optional<RuleSet> rules = ruleSetFromName(name);
    if (!rules)
        refuse("option '" + option + "' takes " + std::string(kRuleSetNames) + ", not '" + name +
               "'");
    return *rules;
}

// One option whose value `read` takes apart; given twice, the last counts.
CLI::Option* option(CLI::App* app, const std::string& name, const std::string& valueName,
                    const std::function<void(const std::string&)>& read,
                    const std::string& description) {
    return app->add_option_function<std::string>(name, read, description)
        ->type_name(valueName)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

template <typename T>
CLI::Option* numberOption(CLI::App* app, const std::string& name, const std::string& valueName,
                          T* out, T min, T max, const std::string& description) {
    return option(
        app, name, valueName, [=](const std::string& v) { *out = number<T>(name, v, min, max); },
        description);
}

// The options of every command that compiles a shader.
void sourceOptions(CLI::App* app, Invocation& inv) {
    app->add_option_function<std::vector<std::string>>(
           "-I", [&inv](const auto& dirs) { inv.options.includeDirs = dirs; },
           "add an include directory")
        ->type_name("DIR");
    app->add_option_function<std::vector<std::string>>(
           "-D",
           [&inv](const std::vector<std::string>& defines) {
               for (const std::string& v : defines) {
                   const std::size_t eq = v.find('=');
                   Define d{v.substr(0, eq), eq == std::string::npos ? "" : v.substr(eq + 1)};
                   if (d.name.empty()) refuse("option '-D' needs a macro name");
                   inv.options.defines.push_back(d);
               }
           },
           "define a macro: -DNAME[=VALUE] (VALUE defaults to 1)")
        ->type_name("NAME[=VALUE]");
    option(
        app, "--entry", "NAME", [&inv](const std::string& v) { inv.options.entry = v; },
        "the entry function (default: shade)");
    numberOption<std::size_t>(app, "--max-unrolled", "N", &inv.options.maxUnrolledInstructions, 1,
                              SIZE_MAX,
                              "limit on the instructions of the inlined and unrolled function,\n"
                              "checked before inlining and unrolling (default: 200000)");
    numberOption<std::size_t>(app, "--max-bandlimited", "N",
                              &inv.options.maxBandlimitedInstructions, 1, SIZE_MAX,
                              "limit on the instructions of the band-limited function, checked\n"
                              "while it is written (default: 150000)");
    app->add_flag("--exact", inv.options.exactArithmetic,
                  "forbid fusing and reordering float operations (NoContraction on each,\n"
                  "as GLSL's 'precise'): bitwise the arithmetic of the source, maybe slower");
    option(
        app, "--fallback", "mean",
        [&inv](const std::string& v) {
            if (v != "mean") refuse("option '--fallback' takes 'mean', not '" + v + "'");
            inv.options.fallbackToMean = true;
        },
        "--fallback=mean: evaluate a varying instruction without a band-limiting rule\n"
        "at the mean (a warning, not an error)");
}

void smoothOption(CLI::App* app, Invocation& inv) {
    option(
        app, "--smooth", "NAME[,NAME]",
        [&inv](const std::string& v) {
            inv.options.smooth = splitAtCommas(v);
            if (std::find(inv.options.smooth.begin(), inv.options.smooth.end(), "") !=
                inv.options.smooth.end())
                refuse("option '--smooth' takes parameter names separated by commas, not '" + v +
                       "'");
        },
        "the entry's parameters that are Gaussian (default: the first one); the\n"
        "others are deterministic");
}

// The options that choose the band-limiting rules: the set, per line, a variant file.
void ruleOptions(CLI::App* app, Invocation& inv) {
    app->add_option_function<std::vector<std::string>>(
           "--rule-at",
           [&inv](const std::vector<std::string>& values) {
               static const std::regex form(R"((.+):(\d{1,9})=(.+))");
               for (const std::string& v : values) {
                   std::smatch m;
                   if (!std::regex_match(v, m, form) || std::stoul(m[2]) == 0)
                       refuse("option '--rule-at' takes FILE:LINE=SET, not '" + v + "'");
                   inv.options.ruleAt.push_back({m[1].str(),
                                                 static_cast<unsigned>(std::stoul(m[2])),
                                                 ruleSet("--rule-at", m[3].str())});
               }
           },
           "the rule set for the varying instructions of one source line\n"
           "(repeatable; FILE matches the end of a path at a '/')")
        ->type_name("FILE:LINE=SET");
    option(
        app, "--variant", "FILE", [&inv](const std::string& v) { inv.variant = v; },
        "the rule sets of a variant file (JSON, see the README); --rules and\n"
        "--rule-at override it");
    option(
        app, "--rules", "SET",
        [&inv](const std::string& v) {
            inv.options.rules = ruleSet("--rules", v);
            inv.rulesGiven = true;
        },
        "the band-limiting rules: blc (the default, the most accurate known,\n"
        "with the correlations of the operands), blc:independent (the same with\n"
        "independent operands), blc:linear (smooth functions to first order\n"
        "at the mean), dorn (Dorn et al. 2015), yb18 (Yang & Barnes 2018), li20\n"
        "(Li et al. 2020's clamped domain: Rule #1, the truncated Gaussian), li20:box\n"
        "and li20:tent (Rule #1's renormalised box and tent), li20:mode (Rule #2,\n"
        "mode matching), li20:taylor (Rule #3, the Taylor expansion of the\n"
        "expression), mc:N (each instruction averaged over N samples of its\n"
        "operands, N from 1 to 1024), gh:K (the code up to each instruction\n"
        "integrated at K Gauss-Hermite points along the direction in which its\n"
        "operands vary, K from 2 to 32), or mean (each instruction at its operands'\n"
        "means, no variance: the original's values)");
}

void modeOption(CLI::App* app, Invocation& inv, const std::string& description) {
    option(
        app, "--mode", "M",
        [&inv](const std::string& v) {
            const auto mode = modeFromName(v);
            if (!mode)
                refuse("unknown mode '" + v +
                       "'; the modes are original, supersample, groundtruth and bandlimited");
            inv.mode = *mode;
        },
        description);
}

void outputOption(CLI::App* app, Invocation& inv, const std::string& valueName,
                  const std::string& description) {
    option(
        app, "-o", valueName,
        [&inv](const std::string& v) {
            if (v.empty()) refuse("option '-o' needs a path ('-' for standard output)");
            inv.output = v;
        },
        description);
}

void sizeOption(CLI::App* app, Invocation& inv) {
    option(
        app, "--size", "WxH",
        [&inv](const std::string& v) {
            static const std::regex size(R"((\d{1,5})x(\d{1,5}))");
            std::smatch m;
            if (!std::regex_match(v, m, size) || std::stoul(m[1]) == 0 || std::stoul(m[2]) == 0)
                refuse("option '--size' needs WIDTHxHEIGHT, such as 480x320, not '" + v + "'");
            inv.width = static_cast<unsigned>(std::stoul(m[1]));
            inv.height = static_cast<unsigned>(std::stoul(m[2]));
            if (std::size_t{inv.width} * inv.height > kMaxPixels)
                refuse("option '--size' allows at most " + std::to_string(kMaxPixels) +
                       " pixels, not " + v);
        },
        "image size in pixels (default: 480x320)");
    numberOption<float>(app, "--sigma", "S", &inv.sigma, 0.0F, 1e6F,
                        "the pixel filter's standard deviation in pixels (default: 0.5)");
}

void deviceOptions(CLI::App* app, Invocation& inv, const std::string& cacheDescription) {
    option(
        app, "--device", "NAME", [&inv](const std::string& v) { inv.device = v; },
        "a Vulkan device whose name contains NAME (default: lavapipe)");
    option(
        app, "--cache", "DIR", [&inv](const std::string& v) { inv.cacheDir = v; },
        cacheDescription);
}

void seedOption(CLI::App* app, Invocation& inv) {
    numberOption<std::uint64_t>(app, "--seed", "N", &inv.seed, 0, UINT64_MAX,
                                "seed of the sample sequence (default: 1)");
}

void shaderInputs(CLI::App* app, Invocation& inv, const std::string& name) {
    app->add_option("shaders", inv.inputs, "the shaders (GLSL 450)")->type_name(name);
}

// compile, render and eval: one shader, its smoothed parameters and its rule sets.
void variantOptions(CLI::App* app, Invocation& inv) {
    shaderInputs(app, inv, "SHADER.glsl");
    sourceOptions(app, inv);
    smoothOption(app, inv);
    ruleOptions(app, inv);
}

void defineCompile(CLI::App* app, Invocation& inv) {
    variantOptions(app, inv);
    modeOption(app, inv,
               "bandlimited (the default) or original (the normalized shader), or a\n"
               "sampled kernel (supersample, groundtruth)");
    outputOption(app, inv, "FILE",
                 "write what --emit names ('-' for stdout); by default a SPIR-V library\n"
                 "exporting the band-limited entry as NAME_bl(mean, variance, other\n"
                 "parameters; each smoothed parameter followed by its variance) that\n"
                 "returns the mean (original: NAME(parameters)), to link with spirv-link");
    option(
        app, "--emit", "KIND",
        [&inv](const std::string& v) {
            using Emit = Invocation::Emit;
            static const std::map<std::string, Emit> kinds = {{"library", Emit::Library},
                                                              {"kernel", Emit::Kernel},
                                                              {"glsl", Emit::Glsl},
                                                              {"fragment", Emit::Fragment}};
            const auto kind = kinds.find(v);
            if (kind == kinds.end())
                refuse("unknown output '" + v +
                       "'; --emit takes library, kernel, glsl or fragment");
            inv.emit = kind->second;
        },
        "what -o writes: library (the default, above), kernel (the compute kernel\n"
        "that render and eval run; binding 0: per point the parameters' means, then\n"
        "the smoothed ones' variances; binding 1: per point the result's mean, then\n"
        "its variance), glsl (NAME_bl as GLSL 450 source to #include in any stage)\n"
        "or fragment (a fragment shader computing NAME_bl of its inputs, each\n"
        "smoothed one's variance its pixel footprint; docs/renderer.md)");
    app->add_flag_callback(
        "--kernel", [&inv] { inv.emit = Invocation::Emit::Kernel; }, "the same as --emit kernel");
    app->add_flag("--output-variance", inv.options.outputVariance,
                  "NAME_bl takes a last parameter 'out R variance' for the variance");
    app->add_flag("-S", inv.assembly, "write SPIR-V assembly instead of a binary");
    app->add_flag("--print-after-all", inv.printAfterAll,
                  "print the module after every normalization step to stderr");
    app->add_flag("--stats", inv.stats,
                  "print statistics of the module's main function (default without -o)");
    app->add_flag("--MD", inv.writeDepfile,
                  "-MD: also write a make rule 'OUT: SHADER INCLUDES...' to OUT.d (or -MF's\n"
                  "file), for a build to recompile when an include changes");
    option(
        app, "--MF", "FILE", [&inv](const std::string& v) { inv.depfile = v; },
        "-MF FILE: the file -MD writes (-MF alone implies -MD)");
    app->add_flag("--time-report", inv.timeReport,
                  "print to stderr the wall-clock time of each compilation step, and of\n"
                  "loading blc before it");
    app->add_flag("--report", inv.report,
                  "print, per source line, the total cost of its varying instructions, then\n"
                  "each kind with its value's interval (and its argument's within the\n"
                  "instruction's domain), the rule chosen and its cost");
}

// render and eval.
void defineEvaluate(CLI::App* app, Invocation& inv) {
    variantOptions(app, inv);
    modeOption(app, inv,
               "original: the shader once at the input's mean\n"
               "supersample: the mean of N samples drawn from N(mean, variance)\n"
               "groundtruth: the same with many samples, and its standard error\n"
               "bandlimited: the band-limited variant (mean and variance propagated)");
    numberOption<unsigned>(app, "--spp", "N", &inv.samples, 1, 1U << 20,
                           "samples per point (supersample: 16, groundtruth: 1000)");
    seedOption(app, inv);
    deviceOptions(app, inv,
                  "keep sampled results in DIR, keyed by a hash of the compiled kernel,\n"
                  "the inputs, the samples, the seed and the device; reuse them when equal");
}

void defineRender(CLI::App* app, Invocation& inv) {
    defineEvaluate(app, inv);
    outputOption(app, inv, "OUT", "the image to write (.png 8-bit, .exr float)");
    sizeOption(app, inv);
    app->add_flag("--time", inv.time, "print the median time of 7 warm dispatches");
    option(
        app, "--error-image", "OUT", [&inv](const std::string& v) { inv.errorImage = v; },
        "(groundtruth) write each pixel's standard error");
}

void defineBench(CLI::App* app, Invocation& inv) {
    shaderInputs(app, inv, "SHADER.glsl...");
    sourceOptions(app, inv);
    outputOption(app, inv, "DIR", "the report: index.html, results.md, results.csv, the images");
    option(
        app, "--methods", "LIST",
        [&inv](const std::string& v) {
            inv.methods = splitAtCommas(v);
            for (const std::string& method : inv.methods)
                if (!ruleSetFromName(method) && !method.ends_with(".json") &&
                    !method.ends_with(".glsl") && !method.ends_with('/'))
                    refuse("option '--methods' takes rule sets (" + std::string(kRuleSetNames) +
                           "), variant files (.json), hand-written shaders (.glsl) and "
                           "directories of them per scene (DIR/) separated by commas, not '" +
                           v + "'");
        },
        "the band-limited rule sets and variant files (.json) to measure,\n"
        "comma-separated (default: blc); OTHER.glsl, a hand-written shader\n"
        "(your own filter), is measured as it is, as the original is, and\n"
        "named OTHER; DIR/ takes DIR/SCENE.json or DIR/SCENE.glsl for each\n"
        "scene (blc tune's variants, named by the directory);\n"
        "the original and supersampling at 2 to 64 samples are always measured");
    numberOption<unsigned>(app, "--gt-spp", "N", &inv.samples, 16, 1U << 20,
                           "ground truth's samples per pixel (default: 1000)");
    app->add_flag("--kernels", inv.kernels,
                  "instead of scenes, Li et al.'s clamped-domain kernels on the functions\n"
                  "of their supplement's figure 1, v = sigma^2 (default 0.25): DIR/kernels.svg,\n"
                  "kernels.md and kernels.csv");
    sizeOption(app, inv);
    deviceOptions(app, inv, "where ground truth is cached (default: DIR/cache)");
}

void defineTune(CLI::App* app, Invocation& inv) {
    shaderInputs(app, inv, "SHADER.glsl");
    sourceOptions(app, inv);
    smoothOption(app, inv);
    outputOption(app, inv, "VARIANT.json",
                 "the chosen variant; VARIANT.front.json beside it, the front it was\n"
                 "chosen from (each member's time, modelled time, error and variant)");
    option(
        app, "--budget", "Rx",
        [&inv](std::string v) {
            if (v.ends_with('x')) v.pop_back();
            inv.tune.budget = number<double>("--budget", v, 1.0, 1e6);
        },
        "the lowest error within R times the original's frame time (default: 3x)");
    numberOption<double>(app, "--target-error", "E", &inv.tune.targetError, 1e-6, 1.0,
                         "instead, the cheapest variant whose rms_8bit error is at most E");
    numberOption<double>(app, "--seconds", "S", &inv.tune.seconds, 0.0, 1e6,
                         "stop trying variants after S seconds (default: 60)");
    option(
        app, "--choices", "LIST",
        [&inv](const std::string& v) {
            inv.tune.choices.clear();
            for (const std::string& part : splitAtCommas(v))
                inv.tune.choices.push_back(ruleSet("--choices", part));
        },
        "the rule sets a line may take, comma-separated, the first also the\n"
        "default (default: blc,blc:independent,li20:box,blc:linear,yb18,mean)");
    option(
        app, "--from", "VARIANT.json", [&inv](const std::string& v) { inv.from = v; },
        "start the search from this variant (one tuned before): measured first,\n"
        "the local search from it before the search from scratch; its rules must\n"
        "be among the choices");
    numberOption<unsigned>(app, "--gt-spp", "N", &inv.samples, 16, 1U << 20,
                           "ground truth's samples per pixel (default: 1000)");
    sizeOption(app, inv);
    seedOption(app, inv);
    deviceOptions(app, inv, "where ground truth is cached (default: none)");
}

void defineCompare(CLI::App* app, Invocation& inv) {
    app->add_option("images", inv.inputs, "the two images to compare")->type_name("A B");
    option(
        app, "--heatmap", "OUT.png", [&inv](const std::string& v) { inv.heatmap = v; },
        "write the per-pixel error as a heat map");
    numberOption<double>(app, "--heatmap-max", "E", &inv.heatmapScale, 1e-9, 1.0,
                         "the error shown as white (default: 0.25)");
}

// CLI11's help with the command's full name in its usage line.
class Formatter : public CLI::Formatter {
public:
    std::string make_usage(const CLI::App* app, std::string name) const override {
        const std::string usage = CLI::Formatter::make_usage(app, std::move(name));
        return app->get_parent() == nullptr
                   ? usage
                   : std::regex_replace(usage, std::regex("^Usage: "), "Usage: blc ");
    }
};

const char* const kFooter = R"(
The shader is GLSL 450 defining an entry function, e.g. 'vec3 shade(vec2 p)'. Image inputs are
p = (x + 0.5, y + 0.5) in pixels, row 0 at the top. eval reads one point per line: the means of
the parameters' components, then the variances of the smoothed parameters' components, and prints
the result's components (then their standard errors for groundtruth, their variances for
bandlimited). tune is described in docs/tune.md.

Exit codes:
  0  success
  1  usage or I/O error (including malformed input points and unreadable images)
  2  GLSL error (including a missing or mistyped entry function)
  3  unsupported construct (blc names it, with its line and the fix)
  4  internal error (a bug in blc)
  5  no usable Vulkan device, or the device failed)";

struct Subcommand {
    const char* name;
    Command command;
    const char* description;
    void (*define)(CLI::App*, Invocation&);
};
const Subcommand kSubcommands[] = {
    {"compile", Command::Compile, "compile a procedural shader to its band-limited variant",
     defineCompile},
    {"render", Command::Render, "evaluate it over an image: blc render SHADER.glsl --mode M -o OUT",
     defineRender},
    {"eval", Command::Eval,
     "evaluate it at input points read from stdin: blc eval SHADER.glsl --mode M < POINTS",
     defineEvaluate},
    {"compare", Command::Compare, "error metrics between two images: blc compare A B",
     defineCompare},
    {"bench", Command::Bench,
     "measure every method against ground truth, a report: blc bench SHADER.glsl... -o DIR",
     defineBench},
    {"tune", Command::Tune,
     "search a rule set per line: the cheapest variant that keeps the accuracy,\n"
     "within a time budget: blc tune SHADER.glsl -o VARIANT.json",
     defineTune},
};

// The whole command line, its options bound to `inv`.
std::unique_ptr<CLI::App> application(Invocation& inv) {
    auto app = std::make_unique<CLI::App>("blc - band-limiting shader compiler", "blc");
    app->formatter(std::make_shared<Formatter>());
    app->get_formatter()->column_width(26);
    app->footer(kFooter);
    app->add_flag_callback(
        "--version", [] {}, "print the version (alone)");
    for (const Subcommand& s : kSubcommands) {
        CLI::App* sub = app->add_subcommand(s.name, s.description);
        s.define(sub, inv);
    }
    return app;
}

std::vector<std::string> optionNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* o : app.get_options()) {
        for (const std::string& s : o->get_snames()) names.push_back("-" + s);
        for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
    }
    return names;
}

// An argument the command does not take: a known option of another command, or a typo.
void unknownOption(const CLI::App& app, const CLI::App& command, const std::string& arg) {
    const std::string name = arg.substr(0, arg.find('='));
    for (const CLI::App* other : app.get_subcommands({}))
        if (&command != &app && other != &command &&
            std::ranges::count(optionNames(*other), name) != 0) {
            usageError("option '" + name + "' does not apply to '" + command.get_name() + "'");
            return;
        }
    const std::string best = nearest(name, optionNames(command));
    usageError("unknown option '" + arg + "'" +
               (best.empty() ? "" : "; did you mean '" + best + "'?"));
}

// The checks across options, once all are read; false after a usage error.
bool consistent(const Invocation& inv, const std::string& commandName) {
    const std::size_t wanted = inv.command == Command::Compare ? 2 : 1;
    const bool many = inv.command == Command::Bench && (!inv.inputs.empty() || inv.kernels);
    auto fail = [](const std::string& message) {
        usageError(message);
        return false;
    };
    if (inv.kernels && !inv.inputs.empty()) return fail("bench --kernels takes no shaders");
    if (inv.inputs.size() != wanted && !many) {
        const std::string usage = inv.command == Command::Compare
                                      ? "blc compare A B [--heatmap OUT.png]"
                                      : "blc " + commandName + " SHADER.glsl [options]";
        return fail(std::string(inv.inputs.size() < wanted ? "missing" : "too many") +
                    " input files; usage: " + usage);
    }
    // The output must not replace a shader it was made from, whatever path leads to it.
    if (!inv.output.empty() && inv.output != "-" && inv.command != Command::Bench) {
        std::error_code ec;
        for (const std::string& input : inv.inputs)
            if (std::filesystem::equivalent(input, inv.output, ec))
                return fail("option '-o' names the input '" + input + "': it would be overwritten");
    }
    if (inv.command == Command::Bench && inv.output.empty())
        return fail("bench needs a directory for its report: -o DIR");
    if (inv.command == Command::Tune && (inv.output.empty() || inv.output == "-"))
        return fail("tune needs a file for the chosen variant: -o VARIANT.json");
    if (inv.command == Command::Render && inv.output.empty())
        return fail("render needs an output image: -o OUT.png or -o OUT.exr");
    if (!inv.errorImage.empty() && inv.mode != Mode::GroundTruth)
        return fail("option '--error-image' needs --mode groundtruth");
    if ((inv.writeDepfile || !inv.depfile.empty()) && (inv.output.empty() || inv.output == "-"))
        return fail("options '-MD' and '-MF' need an output file: -o FILE");
    if (inv.report && inv.mode != Mode::Bandlimited)
        return fail("option '--report' needs --mode bandlimited");
    using Emit = Invocation::Emit;
    if (inv.options.outputVariance &&
        (inv.mode != Mode::Bandlimited || (inv.emit != Emit::Library && inv.emit != Emit::Glsl)))
        return fail(
            "option '--output-variance' needs --mode bandlimited, and --emit library or "
            "glsl");
    const bool source = inv.emit == Emit::Glsl || inv.emit == Emit::Fragment;
    if (source && inv.mode != Mode::Bandlimited && inv.mode != Mode::Original)
        return fail(
            "options '--emit glsl' and '--emit fragment' need --mode bandlimited or "
            "original: a sampled kernel is a compute shader only");
    if (source && inv.assembly)
        return fail(
            "option '-S' writes SPIR-V assembly; '--emit glsl' and '--emit fragment' "
            "write GLSL");
    if ((inv.rulesGiven || !inv.options.ruleAt.empty() || !inv.variant.empty()) &&
        inv.mode != Mode::Bandlimited)
        return fail("options '--rules', '--rule-at' and '--variant' need --mode bandlimited");
    if (inv.samples != 0 && inv.command != Command::Bench && inv.command != Command::Tune &&
        inv.mode != Mode::Supersample && inv.mode != Mode::GroundTruth)
        return fail("option '--spp' needs --mode supersample or --mode groundtruth");
    return true;
}

}  // namespace

std::optional<Invocation> parse(const std::vector<std::string>& args) {
    Invocation inv;
    if (args.empty() || args[0] == "help") {
        inv.help = application(inv)->help("", CLI::AppFormatMode::All);
        return inv;
    }
    if (args[0] == "--version") {
        inv.command = Command::Version;
        return inv;
    }
    const auto* sub =
        std::ranges::find_if(kSubcommands, [&](const Subcommand& s) { return args[0] == s.name; });
    if (sub == std::end(kSubcommands) && args[0] != "--help" && args[0] != "-h") {
        if (!args[0].empty() && args[0][0] == '-') {
            const std::unique_ptr<CLI::App> app = application(inv);
            unknownOption(*app, *app, args[0]);
        } else {
            std::vector<std::string> names;
            std::string list;
            for (const Subcommand& s : kSubcommands) {
                names.emplace_back(s.name);
                list += (list.empty() ? "" : ", ") + names.back();
            }
            const std::string best = nearest(args[0], names);
            usageError(
                "unknown command '" + args[0] + "'" +
                (best.empty() ? "; the commands are " + list : "; did you mean '" + best + "'?"));
        }
        return std::nullopt;
    }
    if (sub != std::end(kSubcommands)) {
        inv.command = sub->command;
        if (inv.command == Command::Compile) inv.mode = Mode::Bandlimited;  // what blc is for
    }
    const std::unique_ptr<CLI::App> app = application(inv);
    // CLI11 takes them reversed; glslc's -MD and -MF, which CLI11 cannot name (a single dash
    // takes one letter), as --MD and --MF.
    std::vector<std::string> reversed;
    for (auto a = args.rbegin(); a != args.rend(); ++a) {
        if (*a == "-MD" || *a == "-MF")
            reversed.push_back("-" + *a);
        else if (a->starts_with("-MF"))  // -MFFILE
            reversed.push_back("--MF=" + a->substr(3));
        else
            reversed.push_back(*a);
    }
    try {
        app->parse(reversed);
    } catch (const CLI::CallForHelp&) {
        const CLI::App* command =
            sub == std::end(kSubcommands) ? nullptr : app->get_subcommand(sub->name);
        inv = Invocation{};
        inv.help = command == nullptr ? app->help("", CLI::AppFormatMode::All) : command->help();
        return inv;
    } catch (const CLI::ExtrasError&) {
        const CLI::App* command =
            sub == std::end(kSubcommands) ? app.get() : app->get_subcommand(sub->name);
        unknownOption(*app, *command, command->remaining().front());
        return std::nullopt;
    } catch (const CLI::ArgumentMismatch& e) {
        // CLI11 says "-o: 1 required FILE missing" where an option's value is missing.
        const std::string what = e.what();
        usageError(what.find(" required ") != std::string::npos
                       ? "option '" + what.substr(0, what.find(':')) + "' needs a value"
                       : what);
        return std::nullopt;
    } catch (const CLI::ParseError& e) {
        usageError(e.what());
        return std::nullopt;
    }
    if (!consistent(inv, sub->name)) return std::nullopt;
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

}  // namespace blc::cli
