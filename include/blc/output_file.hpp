// Writing a command's output so that a failure leaves nothing half-written behind.
#pragma once

#include "blc/diagnostic.hpp"

#include <string>

namespace blc {

// Writes `bytes` to `path` through a temporary file renamed into place; "-" is stdout, and a
// device such as /dev/null is written directly. False after the diagnostic "cannot write 'PATH'".
bool writeOutput(const std::string& path, const std::string& bytes,
                 const DiagnosticConsumer& diagnostics);

}  // namespace blc
