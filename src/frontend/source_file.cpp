#include "frontend/source_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace blc::frontend {

std::optional<std::string> readSourceFile(const std::string& path, const DiagnosticConsumer& sink) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        sink({Severity::Error, "", 0, 0, "cannot read '" + path + "': " + std::strerror(errno)});
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        sink({Severity::Error, "", 0, 0, "cannot read '" + path + "'"});
        return std::nullopt;
    }
    return text.str();
}

bool checkIsText(const std::string& text, const std::string& name, const DiagnosticConsumer& sink) {
    unsigned line = 1;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte == '\n') ++line;
        if (byte < 0x20 && byte != '\n' && byte != '\r' && byte != '\t' && byte != '\f' &&
            byte != '\v') {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02x", byte);
            sink({Severity::Error, name, line, 0,
                  std::string("not GLSL text: control byte ") + hex + " (is this a binary file?)"});
            return false;
        }
    }
    return true;
}

}  // namespace blc::frontend
