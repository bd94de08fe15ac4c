// The blc command: parses arguments, calls the library, prints diagnostics and results.
#include "command_line.hpp"

#include "blc/compiler.hpp"

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

int exitCode(blc::Status s) { return static_cast<int>(s); }

// Writes through a temporary file and renames it, so a failure leaves no partial output.
bool writeOutput(const std::string& path, const std::string& bytes) {
    if (path == "-") {
        std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        return static_cast<bool>(std::cout.flush());
    }
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
        std::ofstream out(path, std::ios::binary);  // a device such as /dev/null: no rename
        return static_cast<bool>(
            out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())));
    }
    const std::string temporary = path + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())) || !out.flush()) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            return false;
        }
    }
    std::filesystem::rename(temporary, path, ec);
    if (ec) std::filesystem::remove(temporary, ec);
    return !ec;
}

void printStats(const blc::CompileResult& r) {
    std::cout << "entry: " << r.entry.name << " (" << r.entry.parameterComponents.size()
              << " parameter" << (r.entry.parameterComponents.size() == 1 ? "" : "s") << ", "
              << r.entry.resultComponents << " result component"
              << (r.entry.resultComponents == 1 ? "" : "s") << ")\n"
              << "normalized: " << r.stats.blocks << " block, " << r.stats.instructions
              << " instructions, " << r.stats.functions << " function"
              << (r.stats.functions == 1 ? "" : "s") << " in the module\n";
    for (const auto& [name, count] : r.stats.opcodes)
        std::cout << "  " << name << ' ' << count << '\n';
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    const auto inv = blc::cli::parse(args);
    if (!inv) return exitCode(blc::Status::UsageOrIo);
    using Command = blc::cli::Invocation::Command;
    if (inv->command == Command::Help) {
        std::cout << blc::cli::helpText();
        return 0;
    }
    if (inv->command == Command::Version) {
        std::cout << "blc " << blc::version() << '\n';
        return 0;
    }

    blc::CompileOptions options = inv->options;
    if (inv->printAfterAll)
        options.afterStep = [](std::string_view step, const std::string& assembly) {
            std::cerr << "; ---- after " << step << " ----\n" << assembly;
        };
    std::size_t errors = 0;
    const blc::DiagnosticConsumer print = [&](const blc::Diagnostic& d) {
        if (d.severity == blc::Severity::Error) ++errors;
        std::cerr << blc::format(d) << '\n';
    };
    blc::CompileResult result = blc::compileFile(inv->input, options, print);
    if (result.status == blc::Status::Ok && !inv->output.empty()) {
        std::string bytes;
        if (inv->assembly) {
            bytes = blc::disassemble(result.spirv);
        } else {
            bytes.assign(reinterpret_cast<const char*>(result.spirv.data()),
                         result.spirv.size() * sizeof(std::uint32_t));
        }
        if (!writeOutput(inv->output, bytes)) {
            print({blc::Severity::Error, "", 0, 0, "cannot write '" + inv->output + "'"});
            result.status = blc::Status::UsageOrIo;
        }
    }
    if (result.status == blc::Status::Ok && (inv->stats || inv->output.empty())) printStats(result);
    if (errors > 0) std::cerr << errors << (errors == 1 ? " error" : " errors") << " generated.\n";
    if (result.status != blc::Status::Ok && errors == 0)
        std::cerr << "blc: error: compilation failed without a diagnostic (internal error)\n";
    return exitCode(result.status);
}
