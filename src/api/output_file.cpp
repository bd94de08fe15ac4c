#include "blc/output_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace blc {
namespace {

bool writeBytes(const std::string& path, const std::string& bytes) {
    if (path == "-") {
        std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        return static_cast<bool>(std::cout.flush());
    }
    std::error_code ec;
    // A link is written through: its target is replaced, the link kept.
    const std::string target = std::filesystem::is_symlink(path, ec)
                                   ? std::filesystem::weakly_canonical(path, ec).string()
                                   : path;
    if (std::filesystem::exists(target, ec) && !std::filesystem::is_regular_file(target, ec)) {
        std::ofstream out(target, std::ios::binary);
        return static_cast<bool>(
            out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())));
    }
    const std::string temporary = target + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())) || !out.flush()) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            return false;
        }
    }
    std::filesystem::rename(temporary, target, ec);
    if (ec) std::filesystem::remove(temporary, ec);
    return !ec;
}

}  // namespace

bool writeOutput(const std::string& path, const std::string& bytes,
                 const DiagnosticConsumer& diagnostics) {
    if (writeBytes(path, bytes)) return true;
    diagnostics({Severity::Error, "", 0, 0, "cannot write '" + path + "'"});
    return false;
}

}  // namespace blc
