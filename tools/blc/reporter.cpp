#include "reporter.hpp"

#include <iostream>

namespace blc::cli {

DiagnosticConsumer Reporter::consumer() {
    return [this](const Diagnostic& d) {
        if (d.severity == Severity::Error) ++errors_;
        std::cerr << format(d) << '\n' << excerpt(d);
    };
}

int Reporter::finish(Status status) const {
    if (errors_ > 0)
        std::cerr << errors_ << (errors_ == 1 ? " error" : " errors") << " generated.\n";
    if (status != Status::Ok && errors_ == 0)
        std::cerr << "blc: error: the command failed without a diagnostic (internal error)\n";
    return static_cast<int>(status);
}

}  // namespace blc::cli
