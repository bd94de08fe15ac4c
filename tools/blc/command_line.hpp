// The blc command line: a hand-written parser, because the options follow glslc (-DNAME=V,
// -IDIR, -o -) and an unknown option must be one line with a hint, not a usage dump.
#pragma once

#include "blc/compiler.hpp"

#include <optional>
#include <string>
#include <vector>

namespace blc::cli {

struct Invocation {
    enum class Command { Help, Version, Compile } command = Command::Help;
    std::string input;
    std::string output;  // "" none, "-" stdout
    bool assembly = false;
    bool printAfterAll = false;
    bool stats = false;
    CompileOptions options;
};

// Parses argv; on a usage error prints one line to stderr and returns nothing.
std::optional<Invocation> parse(const std::vector<std::string>& args);

std::string helpText();

}  // namespace blc::cli
