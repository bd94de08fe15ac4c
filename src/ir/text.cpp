#include "ir/text.hpp"

#include <spirv-tools/libspirv.hpp>

namespace blc::ir {
namespace {

constexpr spv_target_env kEnv = SPV_ENV_VULKAN_1_1;

// SpirvTools is neither copyable nor movable: each caller makes one and connects it here.
void collectMessages(spvtools::SpirvTools& t, std::string* messages) {
    t.SetMessageConsumer(
        [messages](spv_message_level_t, const char*, const spv_position_t& pos, const char* text) {
            if (messages == nullptr) return;
            if (!messages->empty()) *messages += '\n';
            *messages += "word " + std::to_string(pos.index) + ": " + text;
        });
}

}  // namespace

std::string disassemble(const std::vector<std::uint32_t>& words) {
    std::string text;
    std::string messages;
    spvtools::SpirvTools tools(kEnv);
    collectMessages(tools, &messages);
    if (!tools.Disassemble(
            words, &text,
            SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT))
        return "; cannot disassemble: " + messages + "\n";
    return text;
}

std::optional<std::vector<std::uint32_t>> assemble(const std::string& text, std::string* error) {
    std::vector<std::uint32_t> words;
    std::string messages;
    spvtools::SpirvTools tools(kEnv);
    collectMessages(tools, &messages);
    if (!tools.Assemble(text, &words, SPV_TEXT_TO_BINARY_OPTION_PRESERVE_NUMERIC_IDS)) {
        if (error != nullptr) *error = messages;
        return std::nullopt;
    }
    return words;
}

std::string validate(const std::vector<std::uint32_t>& words, bool library) {
    std::string messages;
    spvtools::SpirvTools tools(library ? SPV_ENV_UNIVERSAL_1_3 : kEnv);
    collectMessages(tools, &messages);
    if (tools.Validate(words)) return "";
    return messages.empty() ? "invalid module" : messages;
}

}  // namespace blc::ir
