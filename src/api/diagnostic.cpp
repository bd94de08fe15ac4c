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

}  // namespace blc
