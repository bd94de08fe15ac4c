// Test helpers: glslang's own module for a shader file, before any normalization, and a module
// from SPIR-V assembly.
#pragma once

#include "ir/module.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace blc::test {

std::string sourcePath(const std::string& relative);
std::vector<std::string> corpusFiles();  // tests/corpus/normalize/*.glsl and shaders/*.glsl
// tests/corpus/styles/*.glsl: shaders in the styles people write, at pixel scale; normalized and
// zero-variance tested under blc (not under every set, for the suite's time), and benchmarked.
std::vector<std::string> styleFiles();
std::vector<std::uint32_t> glslangModule(const std::string& path);
// The module of SPIR-V assembly `text`; the test fails where it does not assemble or read.
ir::Module assembledModule(const std::string& text);

}  // namespace blc::test
