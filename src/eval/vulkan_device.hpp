// A headless Vulkan device for compute: instance, the chosen physical device, one compute queue,
// and (when asked) the validation layer, whose messages are collected rather than printed. The
// handles are vulkan_raii.hpp's, destroyed in reverse order of creation.
#pragma once

#include <vulkan/vulkan_raii.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace blc::eval {

struct DeviceChoice {
    // A substring of the device name to pick; empty: lavapipe, selected by its driver ID.
    std::string name;
    bool validation = false;
};

class VulkanDevice {
public:
    // Returns nothing after writing one clear sentence to *error.
    static std::unique_ptr<VulkanDevice> open(const DeviceChoice& choice, std::string* error);
    ~VulkanDevice();
    VulkanDevice(const VulkanDevice&) = delete;
    VulkanDevice& operator=(const VulkanDevice&) = delete;

    const vk::raii::Device& device() const { return *device_; }
    const vk::raii::Queue& queue() const { return *queue_; }
    std::uint32_t queueFamily() const { return family_; }
    const std::string& name() const { return name_; }
    const vk::PhysicalDeviceLimits& limits() const { return limits_; }
    bool hasTimestamps() const { return timestampBits_ > 0; }
    // A memory type that is host visible and coherent among `typeBits`, or -1.
    int hostVisibleMemoryType(std::uint32_t typeBits) const;

    // The validation layer's warnings and errors since the last call.
    std::vector<std::string> takeValidationMessages();
    // Destroys the device and the instance; returns the messages left, leaks among them.
    std::vector<std::string> close();

private:
    VulkanDevice() = default;
    static VKAPI_ATTR VkBool32 VKAPI_CALL
    onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT type,
              const VkDebugUtilsMessengerCallbackDataEXT* data, void* self);

    // Declared in the order of creation, so that they are destroyed in reverse.
    vk::raii::Context context_;
    std::optional<vk::raii::Instance> instance_;
    std::optional<vk::raii::DebugUtilsMessengerEXT> messenger_;
    std::optional<vk::raii::Device> device_;
    std::optional<vk::raii::Queue> queue_;
    std::uint32_t family_ = 0;
    std::uint32_t timestampBits_ = 0;
    vk::PhysicalDeviceLimits limits_{};
    vk::PhysicalDeviceMemoryProperties memory_{};
    std::string name_;
    std::vector<std::string> messages_;
};

}  // namespace blc::eval
