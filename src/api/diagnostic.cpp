#include "blc/diagnostic.hpp"

namespace blc {

std::string format(const Diagnostic& d) {
    const char* severity = d.severity == Severity::Error     ? "error"
                           : d.severity == Severity::Warning ? "warning"
                                                             : "note";
    std::string where = d.file.empty() ? "blc" : d.file;
    if (!d.file.empty() && d.line > 0) {
        where += ":" + std::to_string(d.line);
        if (d.column > 0) where += ":" + std::to_string(d.column);
    }
    return where + ": " + severity + ": " + d.message;
}

std::string excerpt(const Diagnostic& d) {
    if (d.sourceLine.empty()) return "";
    std::string text = "    " + d.sourceLine + "\n";
    if (d.column == 0 || d.column > d.sourceLine.size()) return text;
    // Tabs before the column stay tabs, so that the caret stands under it however they expand.
    std::string indent = "    ";
    for (std::size_t i = 0; i + 1 < d.column; ++i) indent += d.sourceLine[i] == '\t' ? '\t' : ' ';
    return text + indent + "^\n";
}

}  // namespace blc
