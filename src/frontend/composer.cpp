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

std::string computeWrapper(const EntrySignature& entry, Kernel kernel) {
    const std::vector<unsigned>& params = entry.parameterComponents;
    const unsigned results = entry.resultComponents;
    const std::string resultType = glslType(results);
    const bool sampled = kernel != Kernel::Point;
    std::ostringstream w;
    w << "layout(local_size_x = 64) in;\n"
      << "layout(std430, set = 0, binding = 0) readonly buffer BlcInputs { float blc_inputs[]; };\n"
      << "layout(std430, set = 0, binding = 1) writeonly buffer BlcResults { float blc_results[]; "
         "};\n";
    if (sampled)
        w << "layout(std430, set = 0, binding = 2) readonly buffer BlcOffsets { float "
             "blc_offsets[]; };\n"
          << "layout(push_constant) uniform BlcSampling { uint blc_samples; };\n";
    w << "void main() {\n"
      << "    uint blc_in = gl_GlobalInvocationID.x * " << inputStride(entry) << "u;\n";
    // Reads `n` floats from `buffer` at `index + offset` as a float or vector.
    auto load = [&](const char* buffer, const std::string& index, unsigned offset, unsigned n) {
        std::string text = glslType(n) + '(';
        for (unsigned c = 0; c < n; ++c)
            text += (c ? ", " : "") + std::string(buffer) + '[' + index + " + " +
                    std::to_string(offset + c) + "u]";
        return text + ')';
    };
    unsigned offset = 0;
    for (std::size_t p = 0; p < params.size(); ++p) {
        w << "    " << glslType(params[p]) << " blc_arg" << p << " = "
          << load("blc_inputs", "blc_in", offset, params[p]) << ";\n";
        offset += params[p];
    }
    auto call = [&](const std::string& first) {
        std::string text = entry.name + '(';
        for (std::size_t p = 0; p < params.size(); ++p)
            text += (p ? ", " : "") + (p == 0 ? first : "blc_arg" + std::to_string(p));
        return text + ')';
    };
    if (!sampled) {
        w << "    " << resultType << " blc_result = " << call("blc_arg0") << ";\n";
    } else {
        // The mean by Welford's update, which also gives the sum of squared deviations.
        const unsigned n = params.empty() ? 0 : params[0];
        w << "    " << resultType << " blc_result = " << resultType << "(0.0);\n"
          << "    " << resultType << " blc_squares = " << resultType << "(0.0);\n";
        if (n > 0)
            w << "    " << glslType(n) << " blc_sigma = sqrt("
              << load("blc_inputs", "blc_in", offset, n) << ");\n";
        w << "    for (uint blc_k = 0u; blc_k < blc_samples; ++blc_k) {\n";
        if (n > 0)
            w << "        " << glslType(n) << " blc_x = blc_arg0 + blc_sigma * "
              << load("blc_offsets", "blc_k * " + std::to_string(n) + "u", 0, n) << ";\n";
        w << "        " << resultType << " blc_value = " << call("blc_x") << ";\n"
          << "        " << resultType << " blc_delta = blc_value - blc_result;\n"
          << "        blc_result += blc_delta / float(blc_k + 1u);\n"
          << "        blc_squares += blc_delta * (blc_value - blc_result);\n"
          << "    }\n";
        if (kernel == Kernel::SampleMeanAndError)
            w << "    float blc_n = float(blc_samples);\n"
              << "    " << resultType
              << " blc_error = sqrt(blc_squares / (blc_n * max(blc_n - 1.0, 1.0)));\n";
    }
    w << "    uint blc_out = gl_GlobalInvocationID.x * " << resultStride(entry, kernel) << "u;\n";
    auto store = [&](const char* value, unsigned first) {
        for (unsigned c = 0; c < results; ++c)
            w << "    blc_results[blc_out + " << first + c << "u] = " << value
              << (results == 1 ? "" : "[" + std::to_string(c) + "]") << ";\n";
    };
    store("blc_result", 0);
    if (kernel == Kernel::SampleMeanAndError) store("blc_error", results);
    w << "}\n";
    return w.str();
}

}  // namespace blc::frontend
