#include "offscreen_renderer.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <iostream>
#include <optional>
#include <string_view>

#include <vulkan/vulkan_raii.hpp>

#include "embedded_shaders.hpp"

namespace blc_example {

namespace {

constexpr vk::Format kColorFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr std::size_t kBytesPerPixel = 4 * sizeof(float);
constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoLavapipe =
    "no lavapipe (llvmpipe) Vulkan device found; install Mesa's Vulkan drivers "
    "(mesa-vulkan-drivers)";

// Collects what the validation layer reports; it must outlive the instance, which can report
// while it is destroyed.
struct ValidationLog {
    int errors = 0;
};

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user_data) {
    auto* log = static_cast<ValidationLog*>(user_data);
    const bool is_error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
    if (is_error) ++log->errors;
    std::cerr << "blc_example_renderer: " << (is_error ? "error" : "warning")
              << ": validation: " << (data->pMessage ? data->pMessage : "(no message)") << '\n';
    return VK_FALSE;  // let the call go on, as the specification asks of messengers
}

vk::DebugUtilsMessengerCreateInfoEXT messengerInfo(ValidationLog& log) {
    return vk::DebugUtilsMessengerCreateInfoEXT{
        {},
        vk::DebugUtilsMessageSeverityFlagBitsEXT::eWarning |
            vk::DebugUtilsMessageSeverityFlagBitsEXT::eError,
        vk::DebugUtilsMessageTypeFlagBitsEXT::eGeneral |
            vk::DebugUtilsMessageTypeFlagBitsEXT::eValidation,
        &onValidationMessage,
        &log};
}

bool hasLayer(const vk::raii::Context& context, std::string_view name) {
    const auto layers = context.enumerateInstanceLayerProperties();
    return std::any_of(layers.begin(), layers.end(), [&](const vk::LayerProperties& layer) {
        return std::string_view(layer.layerName) == name;
    });
}

bool hasDeviceExtension(const vk::raii::PhysicalDevice& device, std::string_view name) {
    const auto extensions = device.enumerateDeviceExtensionProperties();
    return std::any_of(extensions.begin(), extensions.end(), [&](const vk::ExtensionProperties& e) {
        return std::string_view(e.extensionName) == name;
    });
}

bool isLavapipe(const vk::raii::PhysicalDevice& device) {
    // Instances are Vulkan 1.1, so the 1.2 driver properties come through their extension.
    if (hasDeviceExtension(device, VK_KHR_DRIVER_PROPERTIES_EXTENSION_NAME)) {
        const auto chain = device.getProperties2<vk::PhysicalDeviceProperties2,
                                                 vk::PhysicalDeviceDriverProperties>();
        if (chain.get<vk::PhysicalDeviceDriverProperties>().driverID ==
            vk::DriverId::eMesaLlvmpipe) {
            return true;
        }
    }
    return std::string_view(device.getProperties().deviceName).find("llvmpipe") !=
           std::string_view::npos;
}

std::uint32_t graphicsQueueFamily(const vk::raii::PhysicalDevice& device) {
    const auto families = device.getQueueFamilyProperties();
    for (std::uint32_t i = 0; i < families.size(); ++i) {
        if (families[i].queueFlags & vk::QueueFlagBits::eGraphics) return i;
    }
    throw RenderError("the lavapipe device has no graphics queue");
}

std::uint32_t memoryType(const vk::raii::PhysicalDevice& device, std::uint32_t allowed_types,
                         vk::MemoryPropertyFlags wanted) {
    const auto properties = device.getMemoryProperties();
    for (std::uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
        if ((allowed_types & (1u << i)) &&
            (properties.memoryTypes[i].propertyFlags & wanted) == wanted) {
            return i;
        }
    }
    throw RenderError("no suitable Vulkan memory type (" + vk::to_string(wanted) + ")");
}

vk::raii::Instance createInstance(const vk::raii::Context& context, bool validation,
                                  ValidationLog& log) {
    const vk::ApplicationInfo app_info{"blc_example_renderer", 1, nullptr, 0, VK_API_VERSION_1_1};
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (validation) {
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    // Chained in so that instance creation and destruction are checked too.
    const auto debug_info = messengerInfo(log);
    const vk::InstanceCreateInfo create_info{
        {}, &app_info, layers, extensions, validation ? &debug_info : nullptr};
    try {
        return vk::raii::Instance(context, create_info);
    } catch (const vk::IncompatibleDriverError& e) {
        throw RenderError(std::string(kNoLavapipe) + " (" + e.what() + ")");
    }
}

vk::raii::PhysicalDevice pickLavapipe(const vk::raii::Instance& instance) {
    std::vector<vk::raii::PhysicalDevice> devices;
    try {
        devices = instance.enumeratePhysicalDevices();
    } catch (const vk::SystemError& e) {
        // The loader fails this way when the installed drivers find no hardware.
        throw RenderError(std::string(kNoLavapipe) + " (" + e.what() + ")");
    }
    for (auto& device : devices) {
        if (isLavapipe(device)) return std::move(device);
    }
    throw RenderError(kNoLavapipe);
}

vk::raii::ShaderModule createShaderModule(const vk::raii::Device& device,
                                          std::span<const std::uint32_t> words) {
    return vk::raii::ShaderModule(
        device, vk::ShaderModuleCreateInfo{{}, words.size() * sizeof(std::uint32_t), words.data()});
}

vk::raii::RenderPass createRenderPass(const vk::raii::Device& device) {
    const vk::AttachmentDescription color{{},
                                          kColorFormat,
                                          vk::SampleCountFlagBits::e1,
                                          vk::AttachmentLoadOp::eClear,
                                          vk::AttachmentStoreOp::eStore,
                                          vk::AttachmentLoadOp::eDontCare,
                                          vk::AttachmentStoreOp::eDontCare,
                                          vk::ImageLayout::eUndefined,
                                          vk::ImageLayout::eTransferSrcOptimal};
    const vk::AttachmentReference color_ref{0, vk::ImageLayout::eColorAttachmentOptimal};
    const vk::SubpassDescription subpass{
        {}, vk::PipelineBindPoint::eGraphics, {}, color_ref, {}, nullptr, {}};
    // The copy that follows the pass must see the colour writes.
    const std::array dependencies{
        vk::SubpassDependency{VK_SUBPASS_EXTERNAL,
                              0,
                              vk::PipelineStageFlagBits::eColorAttachmentOutput,
                              vk::PipelineStageFlagBits::eColorAttachmentOutput,
                              {},
                              vk::AccessFlagBits::eColorAttachmentWrite},
        vk::SubpassDependency{
            0, VK_SUBPASS_EXTERNAL, vk::PipelineStageFlagBits::eColorAttachmentOutput,
            vk::PipelineStageFlagBits::eTransfer, vk::AccessFlagBits::eColorAttachmentWrite,
            vk::AccessFlagBits::eTransferRead}};
    return vk::raii::RenderPass(device, vk::RenderPassCreateInfo{{}, color, subpass, dependencies});
}

vk::raii::Pipeline createPipeline(const vk::raii::Device& device,
                                  const vk::raii::PipelineLayout& layout,
                                  const vk::raii::RenderPass& render_pass,
                                  const vk::raii::ShaderModule& vertex,
                                  const vk::raii::ShaderModule& fragment, vk::Extent2D extent) {
    const std::array stages{
        vk::PipelineShaderStageCreateInfo{{}, vk::ShaderStageFlagBits::eVertex, *vertex, "main"},
        vk::PipelineShaderStageCreateInfo{
            {}, vk::ShaderStageFlagBits::eFragment, *fragment, "main"}};
    const vk::PipelineVertexInputStateCreateInfo vertex_input{};
    const vk::PipelineInputAssemblyStateCreateInfo input_assembly{
        {}, vk::PrimitiveTopology::eTriangleList, VK_FALSE};
    const vk::Viewport viewport{
        0.0f, 0.0f, static_cast<float>(extent.width), static_cast<float>(extent.height),
        0.0f, 1.0f};
    const vk::Rect2D scissor{{0, 0}, extent};
    const vk::PipelineViewportStateCreateInfo viewport_state{{}, viewport, scissor};
    const vk::PipelineRasterizationStateCreateInfo rasterization{{},
                                                                 VK_FALSE,
                                                                 VK_FALSE,
                                                                 vk::PolygonMode::eFill,
                                                                 vk::CullModeFlagBits::eNone,
                                                                 vk::FrontFace::eCounterClockwise,
                                                                 VK_FALSE,
                                                                 0.0f,
                                                                 0.0f,
                                                                 0.0f,
                                                                 1.0f};
    const vk::PipelineMultisampleStateCreateInfo multisample{{}, vk::SampleCountFlagBits::e1};
    const vk::PipelineColorBlendAttachmentState blend_attachment{
        VK_FALSE,
        vk::BlendFactor::eOne,
        vk::BlendFactor::eZero,
        vk::BlendOp::eAdd,
        vk::BlendFactor::eOne,
        vk::BlendFactor::eZero,
        vk::BlendOp::eAdd,
        vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
            vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA};
    const vk::PipelineColorBlendStateCreateInfo blend{
        {}, VK_FALSE, vk::LogicOp::eCopy, blend_attachment};
    const vk::GraphicsPipelineCreateInfo create_info{{},
                                                     stages,
                                                     &vertex_input,
                                                     &input_assembly,
                                                     nullptr,
                                                     &viewport_state,
                                                     &rasterization,
                                                     &multisample,
                                                     nullptr,
                                                     &blend,
                                                     nullptr,
                                                     *layout,
                                                     *render_pass,
                                                     0};
    return vk::raii::Pipeline(device, nullptr, create_info);
}

// Everything below the instance; all of it is destroyed on return, so that the validation
// layer has checked the teardown before the caller looks at the log.
RgbaImage renderOnLavapipe(const vk::raii::Instance& instance,
                           std::span<const std::uint32_t> fragment_spirv, vk::Extent2D extent) {
    const vk::raii::PhysicalDevice physical_device = pickLavapipe(instance);

    const auto limits = physical_device.getProperties().limits;
    if (extent.width > limits.maxImageDimension2D || extent.height > limits.maxImageDimension2D ||
        extent.width > limits.maxFramebufferWidth || extent.height > limits.maxFramebufferHeight) {
        throw RenderError(
            "image size " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
            " exceeds the device's limit of " +
            std::to_string(std::min(limits.maxImageDimension2D, limits.maxFramebufferWidth)));
    }
    const auto format_features = physical_device.getFormatProperties(kColorFormat);
    if (!(format_features.optimalTilingFeatures & vk::FormatFeatureFlagBits::eColorAttachment)) {
        throw RenderError("the device cannot render to R32G32B32A32_SFLOAT images");
    }

    const std::uint32_t queue_family = graphicsQueueFamily(physical_device);
    const float queue_priority = 1.0f;
    const vk::DeviceQueueCreateInfo queue_info{{}, queue_family, 1, &queue_priority};
    const vk::raii::Device device(physical_device, vk::DeviceCreateInfo{{}, queue_info});
    const vk::raii::Queue queue(device, queue_family, 0);

    // Colour attachment, rendered to and then copied out.
    const vk::raii::Image image(
        device, vk::ImageCreateInfo{
                    {},
                    vk::ImageType::e2D,
                    kColorFormat,
                    vk::Extent3D{extent.width, extent.height, 1},
                    1,
                    1,
                    vk::SampleCountFlagBits::e1,
                    vk::ImageTiling::eOptimal,
                    vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eTransferSrc,
                    vk::SharingMode::eExclusive,
                    {},
                    vk::ImageLayout::eUndefined});
    const auto image_requirements = image.getMemoryRequirements();
    const vk::raii::DeviceMemory image_memory(
        device,
        vk::MemoryAllocateInfo{image_requirements.size,
                               memoryType(physical_device, image_requirements.memoryTypeBits,
                                          vk::MemoryPropertyFlagBits::eDeviceLocal)});
    image.bindMemory(*image_memory, 0);
    const vk::raii::ImageView image_view(
        device, vk::ImageViewCreateInfo{{},
                                        *image,
                                        vk::ImageViewType::e2D,
                                        kColorFormat,
                                        {},
                                        {vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1}});

    // Host-visible buffer the image is copied into, tightly packed rows.
    const vk::DeviceSize readback_size =
        vk::DeviceSize{extent.width} * extent.height * kBytesPerPixel;
    const vk::raii::Buffer readback(
        device, vk::BufferCreateInfo{{}, readback_size, vk::BufferUsageFlagBits::eTransferDst});
    const auto readback_requirements = readback.getMemoryRequirements();
    const std::uint32_t readback_type =
        memoryType(physical_device, readback_requirements.memoryTypeBits,
                   vk::MemoryPropertyFlagBits::eHostVisible);
    const vk::raii::DeviceMemory readback_memory(
        device, vk::MemoryAllocateInfo{readback_requirements.size, readback_type});
    readback.bindMemory(*readback_memory, 0);

    const vk::raii::RenderPass render_pass = createRenderPass(device);
    const vk::raii::Framebuffer framebuffer(
        device,
        vk::FramebufferCreateInfo{{}, *render_pass, *image_view, extent.width, extent.height, 1});

    const vk::PushConstantRange push_range{vk::ShaderStageFlagBits::eVertex, 0, 2 * sizeof(float)};
    const vk::raii::PipelineLayout pipeline_layout(
        device, vk::PipelineLayoutCreateInfo{{}, {}, push_range});
    const vk::raii::ShaderModule vertex_module = createShaderModule(device, fullscreen_vert_spirv);
    const vk::raii::ShaderModule fragment_module = createShaderModule(device, fragment_spirv);
    const vk::raii::Pipeline pipeline = createPipeline(device, pipeline_layout, render_pass,
                                                       vertex_module, fragment_module, extent);

    const vk::raii::CommandPool command_pool(device, vk::CommandPoolCreateInfo{{}, queue_family});
    vk::raii::CommandBuffers command_buffers(
        device, vk::CommandBufferAllocateInfo{*command_pool, vk::CommandBufferLevel::ePrimary, 1});
    const vk::raii::CommandBuffer& commands = command_buffers.front();

    commands.begin(vk::CommandBufferBeginInfo{vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
    const vk::ClearValue clear{vk::ClearColorValue{std::array{0.0f, 0.0f, 0.0f, 0.0f}}};
    commands.beginRenderPass(
        vk::RenderPassBeginInfo{*render_pass, *framebuffer, vk::Rect2D{{0, 0}, extent}, clear},
        vk::SubpassContents::eInline);
    commands.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline);
    const std::array<float, 2> size{static_cast<float>(extent.width),
                                    static_cast<float>(extent.height)};
    commands.pushConstants<float>(*pipeline_layout, vk::ShaderStageFlagBits::eVertex, 0, size);
    commands.draw(3, 1, 0, 0);
    commands.endRenderPass();
    commands.copyImageToBuffer(*image, vk::ImageLayout::eTransferSrcOptimal, *readback,
                               vk::BufferImageCopy{0,
                                                   0,
                                                   0,
                                                   {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                                   {0, 0, 0},
                                                   vk::Extent3D{extent.width, extent.height, 1}});
    const vk::BufferMemoryBarrier to_host{vk::AccessFlagBits::eTransferWrite,
                                          vk::AccessFlagBits::eHostRead,
                                          VK_QUEUE_FAMILY_IGNORED,
                                          VK_QUEUE_FAMILY_IGNORED,
                                          *readback,
                                          0,
                                          VK_WHOLE_SIZE};
    commands.pipelineBarrier(vk::PipelineStageFlagBits::eTransfer, vk::PipelineStageFlagBits::eHost,
                             {}, {}, to_host, {});
    commands.end();

    const vk::raii::Fence fence(device, vk::FenceCreateInfo{});
    const vk::CommandBuffer submitted = *commands;
    queue.submit(vk::SubmitInfo{{}, {}, submitted}, *fence);
    if (device.waitForFences(*fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess) {
        throw RenderError("timed out waiting for the render to finish");
    }

    RgbaImage result{extent.width, extent.height,
                     std::vector<float>(static_cast<std::size_t>(readback_size / sizeof(float)))};
    const void* mapped = readback_memory.mapMemory(0, VK_WHOLE_SIZE);
    const auto memory_properties = physical_device.getMemoryProperties();
    if (!(memory_properties.memoryTypes[readback_type].propertyFlags &
          vk::MemoryPropertyFlagBits::eHostCoherent)) {
        device.invalidateMappedMemoryRanges(
            vk::MappedMemoryRange{*readback_memory, 0, VK_WHOLE_SIZE});
    }
    std::memcpy(result.pixels.data(), mapped, static_cast<std::size_t>(readback_size));
    readback_memory.unmapMemory();
    return result;
}

}  // namespace

RgbaImage renderFullscreen(std::span<const std::uint32_t> fragment_spirv,
                           const RenderOptions& options) {
    ValidationLog log;
    RgbaImage image;
    {
        std::optional<vk::raii::Context> loaded;
        try {
            loaded.emplace();
        } catch (const std::runtime_error& e) {  // libvulkan.so.1 is missing
            throw RenderError(std::string("cannot load the Vulkan loader: ") + e.what());
        }
        const vk::raii::Context& context = *loaded;
        bool validation = options.validation;
        if (validation && !hasLayer(context, kValidationLayer)) {
            std::cerr << "blc_example_renderer: warning: " << kValidationLayer
                      << " is not installed; rendering without validation\n";
            validation = false;
        }
        try {
            const vk::raii::Instance instance = createInstance(context, validation, log);
            std::optional<vk::raii::DebugUtilsMessengerEXT> messenger;
            if (validation) messenger.emplace(instance, messengerInfo(log));
            image = renderOnLavapipe(instance, fragment_spirv, {options.width, options.height});
        } catch (const vk::Error& e) {  // as a RenderError, so that callers need no Vulkan header
            throw RenderError(std::string("Vulkan: ") + e.what());
        }
    }
    if (log.errors > 0) {
        throw RenderError("the Vulkan validation layer reported " + std::to_string(log.errors) +
                          " error(s)");
    }
    return image;
}

}  // namespace blc_example
