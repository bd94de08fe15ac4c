#include "eval/vulkan_device.hpp"

#include <sys/utsname.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace blc::eval {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// Points the loader at lavapipe's manifest alone, unless the user chose drivers themselves, so
// that no other driver is loaded (or can be picked) by accident. Returns whether it did; the
// caller clears the variable again once the instance exists.
bool preferLavapipeDriver() {
    if (std::getenv("VK_DRIVER_FILES") != nullptr || std::getenv("VK_ICD_FILENAMES") != nullptr)
        return false;
    utsname machine{};
    ::uname(&machine);
    const std::string ownArchitecture = std::string("lvp_icd.") + machine.machine + ".json";
    for (const char* dir : {"/usr/share/vulkan/icd.d", "/etc/vulkan/icd.d"}) {
        const std::filesystem::path manifest = std::filesystem::path(dir) / ownArchitecture;
        std::error_code ec;
        if (std::filesystem::is_regular_file(manifest, ec)) {
            ::setenv("VK_DRIVER_FILES", manifest.c_str(), 0);
            return true;
        }
    }
    return false;
}

bool hasLayer(const vk::raii::Context& context, const char* name) {
    for (const vk::LayerProperties& l : context.enumerateInstanceLayerProperties())
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool isLavapipe(const vk::raii::PhysicalDevice& device) {
    const vk::PhysicalDeviceProperties props = device.getProperties();
    if (props.apiVersion >= VK_API_VERSION_1_2) {
        const auto chain = device.getProperties2<vk::PhysicalDeviceProperties2,
                                                 vk::PhysicalDeviceDriverProperties>();
        return chain.get<vk::PhysicalDeviceDriverProperties>().driverID ==
               vk::DriverId::eMesaLlvmpipe;
    }
    return props.deviceType == vk::PhysicalDeviceType::eCpu &&
           std::strncmp(props.deviceName, "llvmpipe", 8) == 0;
}

}  // namespace

std::unique_ptr<VulkanDevice> VulkanDevice::open(const DeviceChoice& choice, std::string* error) {
    std::unique_ptr<VulkanDevice> self(new VulkanDevice());
    if (choice.validation && !hasLayer(self->context_, kValidationLayer)) {
        *error = std::string("validation was asked for, but ") + kValidationLayer +
                 " is not installed (Debian package vulkan-validationlayers)";
        return nullptr;
    }
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (choice.validation) {
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    // The messenger is also chained to the instance, for messages of its creation and end.
    const vk::DebugUtilsMessengerCreateInfoEXT messengerInfo(
        {},
        vk::DebugUtilsMessageSeverityFlagBitsEXT::eWarning |
            vk::DebugUtilsMessageSeverityFlagBitsEXT::eError,
        vk::DebugUtilsMessageTypeFlagBitsEXT::eGeneral |
            vk::DebugUtilsMessageTypeFlagBitsEXT::eValidation,
        &VulkanDevice::onMessage, self.get());
    const vk::ApplicationInfo app("blc", 0, nullptr, 0, VK_API_VERSION_1_2);
    vk::InstanceCreateInfo instanceInfo({}, &app, layers, extensions);
    if (choice.validation) instanceInfo.pNext = &messengerInfo;
    const bool pointed = choice.name.empty() && preferLavapipeDriver();
    try {
        self->instance_.emplace(self->context_, instanceInfo);
    } catch (const vk::SystemError& e) {
        if (pointed) ::unsetenv("VK_DRIVER_FILES");
        const auto result = static_cast<vk::Result>(e.code().value());
        *error = "cannot create a Vulkan instance (VkResult " + std::to_string(e.code().value()) +
                 ", " + vk::to_string(result) +
                 "): is a Vulkan driver installed? (Debian package mesa-vulkan-drivers provides "
                 "lavapipe)";
        return nullptr;
    }
    if (pointed) ::unsetenv("VK_DRIVER_FILES");
    try {
        if (choice.validation) self->messenger_.emplace(*self->instance_, messengerInfo);
    } catch (const vk::SystemError&) {
        *error = "cannot install the validation message callback";
        return nullptr;
    }

    std::optional<vk::raii::PhysicalDevice> physical;
    for (vk::raii::PhysicalDevice& d : vk::raii::PhysicalDevices(*self->instance_)) {
        const vk::PhysicalDeviceProperties props = d.getProperties();
        const bool wanted = choice.name.empty()
                                ? isLavapipe(d)
                                : std::strstr(props.deviceName, choice.name.c_str()) != nullptr;
        if (wanted) {
            self->name_ = props.deviceName.data();
            self->limits_ = props.limits;
            physical.emplace(std::move(d));
            break;
        }
    }
    if (!physical) {
        *error = choice.name.empty() ? "no lavapipe Vulkan device found (Debian package "
                                       "mesa-vulkan-drivers provides it)"
                                     : "no Vulkan device named '" + choice.name + "' found";
        return nullptr;
    }
    self->memory_ = physical->getMemoryProperties();

    const std::vector<vk::QueueFamilyProperties> families = physical->getQueueFamilyProperties();
    const auto compute = std::ranges::find_if(families, [](const vk::QueueFamilyProperties& f) {
        return (f.queueFlags & vk::QueueFlagBits::eCompute) == vk::QueueFlagBits::eCompute;
    });
    if (compute == families.end()) {
        *error = "the Vulkan device '" + self->name_ + "' has no compute queue";
        return nullptr;
    }
    self->family_ = static_cast<std::uint32_t>(compute - families.begin());
    self->timestampBits_ = compute->timestampValidBits;
    const float priority = 1.0F;
    const vk::DeviceQueueCreateInfo queueInfo({}, self->family_, 1, &priority);
    try {
        self->device_.emplace(*physical, vk::DeviceCreateInfo({}, queueInfo));
    } catch (const vk::SystemError&) {
        *error = "cannot create the Vulkan device '" + self->name_ + "'";
        return nullptr;
    }
    self->queue_.emplace(*self->device_, self->family_, 0);
    return self;
}

VulkanDevice::~VulkanDevice() { close(); }

std::vector<std::string> VulkanDevice::close() {
    queue_.reset();
    device_.reset();
    messenger_.reset();
    instance_.reset();
    return takeValidationMessages();
}

int VulkanDevice::hostVisibleMemoryType(std::uint32_t typeBits) const {
    const vk::MemoryPropertyFlags wanted =
        vk::MemoryPropertyFlagBits::eHostVisible | vk::MemoryPropertyFlagBits::eHostCoherent;
    for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
        if ((typeBits & (1U << i)) != 0 &&
            (memory_.memoryTypes[i].propertyFlags & wanted) == wanted)
            return static_cast<int>(i);
    return -1;
}

std::vector<std::string> VulkanDevice::takeValidationMessages() {
    std::vector<std::string> taken;
    taken.swap(messages_);
    return taken;
}

VKAPI_ATTR VkBool32 VKAPI_CALL
VulkanDevice::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                        const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
    static_cast<VulkanDevice*>(self)->messages_.emplace_back(data->pMessage);
    return VK_FALSE;
}

}  // namespace blc::eval
