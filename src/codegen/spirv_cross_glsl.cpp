#include "codegen/spirv_cross_glsl.hpp"

#include <spirv_glsl.hpp>

namespace blc::codegen {

std::optional<std::string> spirvToGlsl(std::vector<std::uint32_t> spirv, std::string* error) {
    try {
        spirv_cross::CompilerGLSL compiler(std::move(spirv));
        spirv_cross::CompilerGLSL::Options options;
        options.version = 450;
        options.es = false;
        options.vulkan_semantics = false;  // no resources: the text suits GL and Vulkan alike
        compiler.set_common_options(options);
        return compiler.compile();
    } catch (const spirv_cross::CompilerError& e) {
        *error = e.what();
        return std::nullopt;
    }
}

}  // namespace blc::codegen
