// Diagnostics: the library reports every problem through a consumer and never prints.
#pragma once

#include <functional>
#include <string>
#include <utility>

namespace blc {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
    Diagnostic() = default;
    Diagnostic(Severity severity, std::string file, unsigned line, unsigned column,
               std::string message)
        : severity(severity),
          file(std::move(file)),
          line(line),
          column(column),
          message(std::move(message)) {}

    Severity severity = Severity::Error;
    std::string file;  // empty: a problem of the tool, not of a source position
    unsigned line = 0;
    unsigned column = 0;  // 0: unknown
    std::string message;
    std::string sourceLine;  // the text of `line`, where the compiler has it (for excerpt())
    // The construct as the source writes it ("int(", "^"), or spellings separated by '|'
    // ("for|while|do"): where the stage that reports it knows no column, the column is where the
    // first of them that the line holds first stands on it.
    std::string token;
};

using DiagnosticConsumer = std::function<void(const Diagnostic&)>;

// "file:line:col: error: text", "file:line: warning: text" or "blc: error: text".
std::string format(const Diagnostic& diagnostic);

// The source line and, under its column, a caret, as C compilers show them ("" without a line):
// "    return a ^ b;\n             ^\n".
std::string excerpt(const Diagnostic& diagnostic);

}  // namespace blc
