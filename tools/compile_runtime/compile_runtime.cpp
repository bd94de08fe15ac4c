// Compiles the runtime atomics (runtime/bandlimit_atomics.glsl) to SPIR-V when blc is built,
// readies them for inlining (prepare_runtime.hpp), and writes the words as a C++ source for the
// rules layer to link (rules/runtime_spirv.hpp): blc then neither carries the runtime's text nor
// compiles or optimizes it when it runs.
//   blc_compile_runtime RUNTIME.glsl OUT.cpp
#include "blc/diagnostic.hpp"
#include "frontend/glsl_compiler.hpp"
#include "prepare_runtime.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: blc_compile_runtime RUNTIME.glsl OUT.cpp\n";
        return 1;
    }
    std::ifstream in(argv[1]);
    if (!in) {
        std::cerr << argv[1] << ": cannot read the runtime\n";
        return 1;
    }
    std::ostringstream source;
    source << in.rdbuf();
    const std::string fileName = "runtime/bandlimit_atomics.glsl";
    const blc::CompileOptions options;
    blc::frontend::GlslInput input;
    input.text =
        "#version 450\n#extension GL_GOOGLE_cpp_style_line_directive : require\n#line 1 \"" +
        fileName + "\"\n" + source.str() + "\nlayout(local_size_x = 1) in;\nvoid main() {}\n";
    input.userFile = fileName;
    input.options = &options;
    blc::frontend::SourceIndex sources;
    input.sources = &sources;
    input.keepUncalled = true;  // every function, called by the rules, not by this main
    std::vector<std::uint32_t> words;
    bool failed = false;
    const blc::DiagnosticConsumer print = [&](const blc::Diagnostic& d) {
        std::cerr << d.file << ':' << d.line << ": " << d.message << '\n';
        failed = failed || d.severity == blc::Severity::Error;
    };
    if (blc::frontend::generateSpirv(input, &words, print) != blc::Status::Ok || failed) return 1;
    if (const std::string why = blc::runtime::prepareForInlining(&words); !why.empty()) {
        std::cerr << fileName << ": " << why << '\n';
        return 1;
    }

    std::ostringstream out;
    out << "// Generated from " << fileName << " by blc_compile_runtime: do not edit.\n"
        << "#include \"rules/runtime_spirv.hpp\"\n\nnamespace blc::rules {\nnamespace {\n"
        << "const std::uint32_t kWords[] = {";
    for (std::size_t i = 0; i < words.size(); ++i)
        out << (i % 8 == 0 ? "\n   " : "") << ' ' << words[i] << "u,";
    out << "\n};\n}  // namespace\n\nstd::span<const std::uint32_t> runtimeSpirv() { return "
           "kWords; }\n\n"
        << "}  // namespace blc::rules\n";
    const std::string path = argv[2];
    const std::string partial = path + ".partial";  // nothing half-written under the real name
    std::ofstream file(partial);
    file << out.str();
    file.close();
    if (!file || std::rename(partial.c_str(), path.c_str()) != 0) {
        std::cerr << path << ": cannot write\n";
        return 1;
    }
    return 0;
}
