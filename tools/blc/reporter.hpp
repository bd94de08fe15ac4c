// Prints diagnostics as they come, counts the errors, and closes a command with the summary
// line and its exit code.
#pragma once

#include "blc/compiler.hpp"

#include <cstddef>

namespace blc::cli {

class Reporter {
public:
    DiagnosticConsumer consumer();
    // "N errors generated." when there were errors; the exit code of `status`.
    int finish(Status status) const;

private:
    std::size_t errors_ = 0;
};

}  // namespace blc::cli
