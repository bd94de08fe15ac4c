// Test helpers: glslang's own module for a shader file, before any normalization.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace blc::test {

std::string sourcePath(const std::string& relative);
std::vector<std::string> corpusFiles();  // tests/corpus/normalize/*.glsl and shaders/*.glsl
std::vector<std::uint32_t> glslangModule(const std::string& path);

}  // namespace blc::test
