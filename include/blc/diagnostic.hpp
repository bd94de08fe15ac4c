// Diagnostics: the library reports every problem through a consumer and never prints.
#pragma once

#include <functional>
#include <string>

namespace blc {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
    Severity severity = Severity::Error;
    std::string file;  // empty: a problem of the tool, not of a source position
    unsigned line = 0;
    unsigned column = 0;  // 0: unknown
    std::string message;
};

using DiagnosticConsumer = std::function<void(const Diagnostic&)>;

// "file:line:col: error: text", "file:line: warning: text" or "blc: error: text".
std::string format(const Diagnostic& diagnostic);

}  // namespace blc
