#include "frontend/composer.hpp"

#include "ir/kernel_abi.hpp"

#include <algorithm>
#include <charconv>
#include <regex>
#include <sstream>

namespace blc::frontend {
namespace {

namespace abi = ir::abi;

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
            const std::string digits = match[1].str();
            unsigned version = 0;
            const auto [end, error] =
                std::from_chars(digits.data(), digits.data() + digits.size(), version);
            // glslang knows 450 and 460 of the versions blc needs (compute, GL_GOOGLE_*).
            if (error != std::errc() || (version != 450 && version != 460)) {
                sink({Severity::Error, userName, lineNumber, 0,
                      "blc compiles GLSL 450 or 460; this file asks for version " + digits +
                          " (write '#version 450')"});
                return false;
            }
            out->glslVersion = version;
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
    out->text = text.str();
    return true;
}

std::string withWrapper(const ComposedSource& composed, const std::string& wrapper) {
    return composed.text + '\n' + lineDirective(kWrapperName) + wrapper;
}

std::string computeWrapper(const EntrySignature& entry, Kernel kernel, bool singlePoint) {
    const std::vector<unsigned>& params = entry.parameterComponents;
    const unsigned results = entry.resultComponents;
    const std::string resultType = glslType(results);
    const bool sampled = isSampled(kernel);
    // The point's index; for a single point 0, so that every buffer index is a constant.
    const std::string point = singlePoint ? "0u * " : "gl_GlobalInvocationID.x * ";
    std::ostringstream w;
    // A storage block of floats (src/ir/kernel_abi.hpp).
    auto block = [&](const char* access, std::uint32_t binding, const std::string& name,
                     const std::string& array) {
        w << "layout(std430, set = 0, binding = " << binding << ") " << access << " buffer " << name
          << " { float " << array << "[]; };\n";
    };
    w << "layout(local_size_x = 64) in;\n";
    block("readonly", abi::kInputsBinding, abi::kInputsBlock, abi::kInputsArray);
    block("writeonly", abi::kResultsBinding, abi::kResultsBlock, abi::kResultsArray);
    const std::vector<std::size_t>& smoothed = entry.smoothed;
    if (isBandlimited(kernel))
        for (std::size_t k = 0; k < smoothed.size(); ++k)
            block("readonly", abi::kInputsBinding, abi::smoothedBlock(k),
                  abi::kSmoothedArray + std::to_string(k));
    if (sampled) {
        block("readonly", abi::kOffsetsBinding, abi::kOffsetsBlock, abi::kOffsetsArray);
        w << "layout(push_constant) uniform " << abi::kSamplingBlock
          << " { uint blc_first; uint blc_count; uint blc_slice; };\n";
    }
    w << "void main() {\n"
      << "    uint blc_in = " << point << inputStride(entry) << "u;\n";
    // Reads `n` floats from `buffer` at `index + offset` as a float or vector.
    auto load = [&](const char* buffer, const std::string& index, unsigned offset, unsigned n) {
        std::string text = glslType(n) + '(';
        for (unsigned c = 0; c < n; ++c)
            text += (c ? ", " : "") + std::string(buffer) + '[' + index + " + " +
                    std::to_string(offset + c) + "u]";
        return text + ')';
    };
    const InputLayout layout = inputLayout(entry);
    auto smoothedIndex = [&](std::size_t p) {
        const auto k = std::find(smoothed.begin(), smoothed.end(), p);
        return k == smoothed.end() ? -1 : static_cast<int>(k - smoothed.begin());
    };
    for (std::size_t p = 0; p < params.size(); ++p) {
        const int k = smoothedIndex(p);
        const std::string buffer = k >= 0 && isBandlimited(kernel)
                                       ? abi::kSmoothedArray + std::to_string(k)
                                       : std::string(abi::kInputsArray);
        w << "    " << glslType(params[p]) << " blc_arg" << p << " = "
          << load(buffer.c_str(), "blc_in", layout.means[p], params[p]) << ";\n";
    }
    // The entry called with blc_x<p> for the smoothed parameters (`drawn`), blc_arg<p> otherwise.
    auto call = [&](bool drawn) {
        std::string text = entry.name + '(';
        for (std::size_t p = 0; p < params.size(); ++p)
            text += (p ? ", " : "") +
                    std::string(drawn && smoothedIndex(p) >= 0 ? "blc_x" : "blc_arg") +
                    std::to_string(p);
        return text + ')';
    };
    if (!sampled) {
        w << "    " << resultType << " blc_result = " << call(false) << ";\n";
    } else {
        // The mean of the samples blc_first to blc_first + blc_count - 1, summed with
        // compensation (a running mean in float drifts by 1e-5 over 100,000 samples).
        const std::string zero = resultType + "(0.0)";
        for (std::size_t k = 0; k < smoothed.size(); ++k) {
            const std::size_t p = smoothed[k];
            w << "    " << glslType(params[p]) << " blc_sigma" << p << " = sqrt("
              << load(abi::kInputsArray, "blc_in", layout.variances[k], params[p]) << ");\n";
        }
        w << "    precise " << resultType << " blc_sum = " << zero << ";\n"
          << "    precise " << resultType << " blc_carry = " << zero << ";\n";
        // Each sample's offsets: the smoothed parameters' components, one after the other.
        const std::string sampleAt = "blc_k * " + std::to_string(smoothedComponents(entry)) + "u";
        w << "    for (uint blc_k = blc_first; blc_k < blc_first + blc_count; ++blc_k) {\n";
        unsigned dimension = 0;
        for (const std::size_t p : smoothed) {
            w << "        " << glslType(params[p]) << " blc_x" << p << " = blc_arg" << p
              << " + blc_sigma" << p << " * "
              << load(abi::kOffsetsArray, sampleAt, dimension, params[p]) << ";\n";
            dimension += params[p];
        }
        w << "        precise " << resultType << " blc_addend = " << call(true) << " - blc_carry;\n"
          << "        precise " << resultType << " blc_total = blc_sum + blc_addend;\n"
          << "        blc_carry = (blc_total - blc_sum) - blc_addend;\n"
          << "        blc_sum = blc_total;\n"
          << "    }\n"
          << "    " << resultType << " blc_result = blc_sum / float(blc_count);\n";
    }
    // A sampled kernel writes the pass's slice of the results: per point, its mean.
    w << "    uint blc_out = " << (sampled ? "blc_slice + " : "") << point
      << (sampled ? results : resultStride(entry, kernel)) << "u;\n";
    for (unsigned c = 0; c < results; ++c)
        w << "    " << abi::kResultsArray << "[blc_out + " << c << "u] = blc_result"
          << (results == 1 ? "" : "[" + std::to_string(c) + "]") << ";\n";
    w << "}\n";
    return w.str();
}

}  // namespace blc::frontend
