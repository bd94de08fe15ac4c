#include "frontend/composer.hpp"

#include "frontend/runtime_source.hpp"

#include <regex>
#include <sstream>

namespace blc::frontend {
namespace {

std::string lineDirective(const std::string& file) {
    std::string escaped;
    for (const char c : file) {
        if (c == '"' || c == '\\') escaped += '\\';
        escaped += c;
    }
    return "#line 1 \"" + escaped + "\"\n";
}

std::string glslType(unsigned components) {
    return components == 1 ? "float" : "vec" + std::to_string(components);
}

}  // namespace

bool composeSource(const std::string& userText, const std::string& userName,
                   const std::vector<Define>& defines, ComposedSource* out,
                   const DiagnosticConsumer& sink) {
    static const std::regex versionLine(R"(^[ \t]*#[ \t]*version[ \t]+(\d+)[^\n]*)");
    std::string body = userText;
    std::smatch match;
    std::size_t lineStart = 0;
    unsigned lineNumber = 1;
    out->glslVersion = 450;
    while (lineStart < body.size()) {
        std::size_t lineEnd = body.find('\n', lineStart);
        if (lineEnd == std::string::npos) lineEnd = body.size();
        const std::string line = body.substr(lineStart, lineEnd - lineStart);
        if (std::regex_search(line, match, versionLine)) {
            out->glslVersion = static_cast<unsigned>(std::stoul(match[1].str()));
            if (out->glslVersion < 450) {
                sink({Severity::Error, userName, lineNumber, 0,
                      "blc compiles GLSL 450 or later; this file asks for version " +
                          match[1].str() + " (write '#version 450')"});
                return false;
            }
            body.replace(lineStart, line.size(), std::string(line.size(), ' '));
            break;
        }
        lineStart = lineEnd + 1;
        ++lineNumber;
    }

    std::ostringstream text;
    text << "#version " << out->glslVersion << "\n"
         << "#extension GL_GOOGLE_cpp_style_line_directive : require\n"
         << "#extension GL_GOOGLE_include_directive : require\n";
    for (const Define& d : defines)
        text << "#define " << d.name << ' ' << (d.value.empty() ? "1" : d.value) << '\n';
    text << lineDirective(userName) << body;
    if (!body.empty() && body.back() != '\n') text << '\n';
    text << lineDirective(std::string(kRuntimeFileName)) << runtimeSource();
    out->text = text.str();
    return true;
}

std::string withWrapper(const ComposedSource& composed, const std::string& wrapper) {
    return composed.text + '\n' + lineDirective(kWrapperName) + wrapper;
}

std::string computeWrapper(const EntrySignature& entry) {
    unsigned inputStride = 0;
    for (unsigned c : entry.parameterComponents) inputStride += c;
    std::ostringstream w;
    w << "layout(local_size_x = 64) in;\n"
      << "layout(std430, set = 0, binding = 0) readonly buffer BlcInputs { float blc_inputs[]; };\n"
      << "layout(std430, set = 0, binding = 1) writeonly buffer BlcResults { float blc_results[]; "
         "};\n"
      << "void main() {\n"
      << "    uint blc_in = gl_GlobalInvocationID.x * " << inputStride << "u;\n";
    unsigned offset = 0;
    for (std::size_t p = 0; p < entry.parameterComponents.size(); ++p) {
        const unsigned n = entry.parameterComponents[p];
        w << "    " << glslType(n) << " blc_arg" << p << " = " << glslType(n) << '(';
        for (unsigned c = 0; c < n; ++c)
            w << (c ? ", " : "") << "blc_inputs[blc_in + " << offset + c << "u]";
        w << ");\n";
        offset += n;
    }
    w << "    " << glslType(entry.resultComponents) << " blc_result = " << entry.name << '(';
    for (std::size_t p = 0; p < entry.parameterComponents.size(); ++p)
        w << (p ? ", " : "") << "blc_arg" << p;
    w << ");\n"
      << "    uint blc_out = gl_GlobalInvocationID.x * " << entry.resultComponents << "u;\n";
    for (unsigned c = 0; c < entry.resultComponents; ++c)
        w << "    blc_results[blc_out + " << c << "u] = blc_result"
          << (entry.resultComponents == 1 ? "" : "[" + std::to_string(c) + "]") << ";\n";
    w << "}\n";
    return w.str();
}

}  // namespace blc::frontend
