// Reading a SPIR-V binary into a Module (through the public spvBinaryParse) and writing it back.
#pragma once

#include "ir/module.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace blc::ir {

struct ReadResult {
    std::optional<Module> module;
    std::string error;  // set when module is empty
};

ReadResult readModule(const std::vector<std::uint32_t>& words);

std::vector<std::uint32_t> writeModule(const Module& module);

}  // namespace blc::ir
