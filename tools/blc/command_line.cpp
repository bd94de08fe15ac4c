#include "command_line.hpp"

#include <algorithm>
#include <iostream>

namespace blc::cli {
namespace {

// Options that take a value, and flags; the table drives parsing and the hints.
const std::vector<std::string> kValueOptions = {"-o", "-I", "-D", "--entry", "--max-unrolled"};
const std::vector<std::string> kFlags = {"-S", "--print-after-all", "--stats", "--help",
                                         "-h", "--version"};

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

void unknownOption(const std::string& arg) {
    const std::string name = arg.substr(0, arg.find('='));
    std::string best;
    std::size_t bestDistance = 3;  // suggest only near misses
    for (const auto* list : {&kValueOptions, &kFlags})
        for (const std::string& candidate : *list) {
            const std::size_t d = editDistance(name, candidate);
            if (d < bestDistance) {
                bestDistance = d;
                best = candidate;
            }
        }
    usageError("unknown option '" + arg + "'" +
               (best.empty() ? "" : "; did you mean '" + best + "'?"));
}

}  // namespace

std::optional<Invocation> parse(const std::vector<std::string>& args) {
    Invocation inv;
    if (args.empty()) return inv;
    std::size_t i = 0;
    const std::string& first = args[0];
    if (first == "--help" || first == "-h" || first == "help") return inv;
    if (first == "--version") {
        inv.command = Invocation::Command::Version;
        return inv;
    }
    if (first != "compile") {
        if (!first.empty() && first[0] == '-')
            unknownOption(first);
        else
            usageError("unknown command '" + first + "'; the command is 'compile'");
        return std::nullopt;
    }
    inv.command = Invocation::Command::Compile;
    for (i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        // A value attached (-DX=1, -Idir, --entry=name) or in the next argument.
        auto value = [&](const std::string& option) -> std::optional<std::string> {
            if (a.size() > option.size()) {
                if (option.size() == 2) return a.substr(2);
                return a.substr(option.size() + 1);
            }
            if (i + 1 >= args.size()) {
                usageError("option '" + option + "' needs a value");
                return std::nullopt;
            }
            return args[++i];
        };
        auto matches = [&](const std::string& option) {
            if (a == option) return true;
            if (option.size() == 2) return a.rfind(option, 0) == 0;
            return a.rfind(option + "=", 0) == 0;
        };
        if (a == "-S") {
            inv.assembly = true;
        } else if (a == "--print-after-all") {
            inv.printAfterAll = true;
        } else if (a == "--stats") {
            inv.stats = true;
        } else if (a == "--help" || a == "-h") {
            inv.command = Invocation::Command::Help;
            return inv;
        } else if (matches("-o")) {
            auto v = value("-o");
            if (!v) return std::nullopt;
            inv.output = *v;
        } else if (matches("-I")) {
            auto v = value("-I");
            if (!v) return std::nullopt;
            inv.options.includeDirs.push_back(*v);
        } else if (matches("-D")) {
            auto v = value("-D");
            if (!v) return std::nullopt;
            const std::size_t eq = v->find('=');
            Define d{v->substr(0, eq), eq == std::string::npos ? "" : v->substr(eq + 1)};
            if (d.name.empty()) {
                usageError("option '-D' needs a macro name");
                return std::nullopt;
            }
            inv.options.defines.push_back(d);
        } else if (matches("--entry")) {
            auto v = value("--entry");
            if (!v) return std::nullopt;
            inv.options.entry = *v;
        } else if (matches("--max-unrolled")) {
            auto v = value("--max-unrolled");
            if (!v) return std::nullopt;
            if (v->empty() || v->find_first_not_of("0123456789") != std::string::npos) {
                usageError("option '--max-unrolled' needs a whole number, not '" + *v + "'");
                return std::nullopt;
            }
            inv.options.maxUnrolledInstructions = std::stoul(*v);
        } else if (a.size() > 1 && a[0] == '-') {
            unknownOption(a);
            return std::nullopt;
        } else if (inv.input.empty()) {
            inv.input = a;
        } else {
            usageError("more than one input file ('" + inv.input + "' and '" + a + "')");
            return std::nullopt;
        }
    }
    if (inv.input.empty()) {
        usageError("no input file; usage: blc compile SHADER.glsl [-o OUT.spv]");
        return std::nullopt;
    }
    return inv;
}

std::string helpText() {
    return R"(blc - band-limiting shader compiler

Usage:
  blc compile SHADER.glsl [options]   compile and normalize a procedural shader
  blc --version | --help

The shader is GLSL 450 defining an entry function, e.g. 'vec3 shade(vec2 p)'.

Options of compile:
  -o FILE             write the normalized SPIR-V module ('-' for stdout)
  -S                  write SPIR-V assembly instead of a binary
  -I DIR              add an include directory
  -DNAME[=VALUE]      define a macro (VALUE defaults to 1)
  --entry NAME        the entry function (default: shade)
  --max-unrolled N    limit on the instructions of the unrolled function (default: 200000)
  --print-after-all   print the module after every normalization step to stderr
  --stats             print statistics of the normalized function (default without -o)

Exit codes:
  0  success
  1  usage or I/O error
  2  GLSL error (including a missing or mistyped entry function)
  3  unsupported construct (blc names it, with its line and the fix)
  4  internal error (a bug in blc)
)";
}

}  // namespace blc::cli
