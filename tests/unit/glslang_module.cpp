#include "glslang_module.hpp"

#include "frontend/front_end.hpp"
#include "frontend/source_file.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace blc::test {

std::string sourcePath(const std::string& relative) {
    return std::string(BLC_SOURCE_DIR) + "/" + relative;
}

std::vector<std::string> corpusFiles() {
    std::vector<std::string> files;
    for (const char* dir : {"tests/corpus/normalize", "shaders"})
        for (const auto& entry : std::filesystem::directory_iterator(sourcePath(dir)))
            if (entry.path().extension() == ".glsl") files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::uint32_t> glslangModule(const std::string& path) {
    std::string failure;
    const DiagnosticConsumer sink = [&](const Diagnostic& d) { failure += format(d) + "\n"; };
    const auto text = frontend::readSourceFile(path, sink);
    frontend::FrontEndOutput out;
    frontend::SourceIndex sources;
    if (!text || frontend::compileGlsl(*text, path, {}, &sources, &out, sink) != Status::Ok)
        throw std::runtime_error(failure);
    return out.spirv;
}

}  // namespace blc::test
