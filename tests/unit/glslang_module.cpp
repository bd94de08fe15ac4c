#include "glslang_module.hpp"

#include "frontend/front_end.hpp"
#include "frontend/source_file.hpp"
#include "ir/binary.hpp"
#include "ir/text.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>

namespace blc::test {

std::string sourcePath(const std::string& relative) {
    return std::string(BLC_SOURCE_DIR) + "/" + relative;
}

namespace {

std::vector<std::string> shadersIn(std::initializer_list<const char*> dirs) {
    std::vector<std::string> files;
    for (const char* dir : dirs)
        for (const auto& entry : std::filesystem::directory_iterator(sourcePath(dir)))
            if (entry.path().extension() == ".glsl") files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

std::vector<std::string> corpusFiles() { return shadersIn({"tests/corpus/normalize", "shaders"}); }

std::vector<std::string> styleFiles() { return shadersIn({"tests/corpus/styles"}); }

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

ir::Module assembledModule(const std::string& text) {
    std::string error;
    const auto words = ir::assemble(text, &error);
    INFO(error);
    REQUIRE(words.has_value());
    ir::ReadResult read = ir::readModule(*words);
    REQUIRE(read.module.has_value());
    return std::move(*read.module);
}

}  // namespace blc::test
