// The blc command line, read by CLI11: one subcommand per command, each option declared once
// with its help. Options follow glslc (-DNAME=V, -IDIR, -o -); a usage error is one line with a
// "did you mean" hint, not a usage dump, and exit code 1.
#pragma once

#include "blc/compiler.hpp"
#include "blc/evaluate.hpp"
#include "blc/tune.hpp"

#include <optional>
#include <string>
#include <vector>

namespace blc::cli {

struct Invocation {
    enum class Command {
        Help,
        Version,
        Compile,
        Render,
        Eval,
        Compare,
        Bench,
        Tune
    } command = Command::Help;
    std::vector<std::string> inputs;  // the shader, or compare's two images
    std::string output;               // "" none, "-" stdout
    bool assembly = false;
    bool printAfterAll = false;
    bool stats = false;
    // compile: what -o writes
    enum class Emit {
        Library,   // the SPIR-V module exporting the function
        Kernel,    // the compute kernel that render and eval run
        Glsl,      // the exported function as GLSL source
        Fragment,  // a fragment shader around that function
    } emit = Emit::Library;
    bool report = false;        // compile: the rule chosen for each varying instruction
    bool timeReport = false;    // compile: the time each step took
    bool writeDepfile = false;  // compile -MD: a make rule naming every file the output needs
    std::string depfile;        // compile -MF: where (default: the output's path + ".d")
    bool rulesGiven = false;    // --rules was given (it then overrides a variant file's "rules")
    bool kernels = false;       // bench: the clamped-domain kernels' figure, not scenes
    std::string variant;        // a variant file, read when the command runs
    std::string from;           // tune --from: the variant the search starts from
    CompileOptions options;
    // render and eval
    Mode mode = Mode::Original;
    unsigned samples = 0;  // 0: the mode's default
    std::uint64_t seed = 1;
    float sigma = 0.5F;
    unsigned width = 480;
    unsigned height = 320;
    bool time = false;
    std::string errorImage;  // ground truth's standard errors
    std::string device;
    std::string cacheDir;
    // bench: the band-limited variants to measure; `samples` is ground truth's
    std::vector<std::string> methods = {"blc"};  // rule set names and variant files
    // tune: the goal and the choices (the image, the seed and the cache come from above)
    TuneOptions tune;
    // compare
    std::string heatmap;
    double heatmapScale = 0.25;
    std::string help;  // Help: what to print (the whole command line's or one command's)
};

// The invocation's compile options with its variant file's rule sets applied; --rules and
// --rule-at given on the command line take precedence. False after a diagnostic if the file is
// bad.
bool optionsWithVariant(const Invocation& inv, CompileOptions* options,
                        const DiagnosticConsumer& diagnostics);

// Parses argv; on a usage error prints one line to stderr and returns nothing.
std::optional<Invocation> parse(const std::vector<std::string>& args);

}  // namespace blc::cli
