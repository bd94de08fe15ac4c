#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace blc_example {

// A rendered picture: width * height RGBA pixels of 4 floats, rows top to bottom.
struct RgbaImage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<float> pixels;
};

// A failure on the Vulkan side: no suitable device, a driver error, or a validation error.
class RenderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct RenderOptions {
    std::uint32_t width = 480;
    std::uint32_t height = 320;
    // Enables VK_LAYER_KHRONOS_validation (when installed); any error it reports fails the render.
    bool validation = false;
};

// Draws one full-screen triangle with the embedded vertex shader and the given fragment shader
// (SPIR-V words, entry point "main", reading `layout(location = 0) in vec2 p`, the pixel
// position) into an R32G32B32A32_SFLOAT image on lavapipe, and reads the image back.
// Throws RenderError, for Vulkan calls that fail too.
RgbaImage renderFullscreen(std::span<const std::uint32_t> fragment_spirv,
                           const RenderOptions& options);

}  // namespace blc_example
