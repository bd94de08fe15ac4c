#include "glslang_module.hpp"

#include "frontend/composer.hpp"
#include "frontend/glsl_compiler.hpp"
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
    bool ioError = false;
    const auto text = frontend::readSourceFile(path, sink, &ioError);
    CompileOptions options;
    frontend::ComposedSource composed;
    EntrySignature entry;
    std::vector<std::string> deps;
    std::vector<std::uint32_t> words;
    if (!text || !frontend::composeSource(*text, path, {}, "", &composed, sink))
        throw std::runtime_error(failure);
    frontend::GlslInput input{composed.text, path, &options};
    if (frontend::findEntry(input, &entry, &deps, sink) != Status::Ok)
        throw std::runtime_error(failure);
    frontend::composeSource(*text, path, {}, frontend::computeWrapper(entry), &composed, sink);
    input.text = composed.text;
    if (frontend::generateSpirv(input, &words, sink) != Status::Ok)
        throw std::runtime_error(failure);
    return words;
}

}  // namespace blc::test
