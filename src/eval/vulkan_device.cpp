#include "eval/vulkan_device.hpp"

#include <sys/utsname.h>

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

bool hasLayer(const char* name) {
    std::uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    for (const VkLayerProperties& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

bool isLavapipe(VkPhysicalDevice device) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(device, &props);
    if (props.apiVersion >= VK_API_VERSION_1_2) {
        VkPhysicalDeviceDriverProperties driver{};
        driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
        VkPhysicalDeviceProperties2 props2{};
        props2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
        props2.pNext = &driver;
        vkGetPhysicalDeviceProperties2(device, &props2);
        return driver.driverID == VK_DRIVER_ID_MESA_LLVMPIPE;
    }
    return props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU &&
           std::strncmp(props.deviceName, "llvmpipe", 8) == 0;
}

}  // namespace

std::unique_ptr<VulkanDevice> VulkanDevice::open(const DeviceChoice& choice, std::string* error) {
    const bool pointed = choice.name.empty() && preferLavapipeDriver();
    std::unique_ptr<VulkanDevice> self(new VulkanDevice());

    VkApplicationInfo app{};
    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.pApplicationName = "blc";
    app.apiVersion = VK_API_VERSION_1_2;
    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (choice.validation) {
        if (!hasLayer(kValidationLayer)) {
            *error = std::string("validation was asked for, but ") + kValidationLayer +
                     " is not installed (Debian package vulkan-validationlayers)";
            return nullptr;
        }
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    // The messenger is also chained to the instance, for messages of its creation and end.
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{};
    messengerInfo.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    messengerInfo.pfnUserCallback = &VulkanDevice::onMessage;
    messengerInfo.pUserData = self.get();
    VkInstanceCreateInfo instanceInfo{};
    instanceInfo.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    instanceInfo.pNext = choice.validation ? &messengerInfo : nullptr;
    instanceInfo.pApplicationInfo = &app;
    instanceInfo.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
    instanceInfo.ppEnabledLayerNames = layers.data();
    instanceInfo.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    instanceInfo.ppEnabledExtensionNames = extensions.data();
    const VkResult created = vkCreateInstance(&instanceInfo, nullptr, &self->instance_);
    if (pointed) ::unsetenv("VK_DRIVER_FILES");
    if (created != VK_SUCCESS) {
        *error = "cannot create a Vulkan instance (VkResult " + std::to_string(created) +
                 "): is a Vulkan driver installed? (Debian package mesa-vulkan-drivers provides "
                 "lavapipe)";
        return nullptr;
    }
    if (choice.validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(self->instance_, "vkCreateDebugUtilsMessengerEXT"));
        if (create == nullptr ||
            create(self->instance_, &messengerInfo, nullptr, &self->messenger_) != VK_SUCCESS) {
            *error = "cannot install the validation message callback";
            return nullptr;
        }
    }

    std::uint32_t count = 0;
    vkEnumeratePhysicalDevices(self->instance_, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(self->instance_, &count, devices.data());
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties props;
        vkGetPhysicalDeviceProperties(d, &props);
        const bool wanted = choice.name.empty()
                                ? isLavapipe(d)
                                : std::strstr(props.deviceName, choice.name.c_str()) != nullptr;
        if (wanted) {
            self->physical_ = d;
            self->name_ = props.deviceName;
            self->limits_ = props.limits;
            break;
        }
    }
    if (self->physical_ == VK_NULL_HANDLE) {
        *error = choice.name.empty() ? "no lavapipe Vulkan device found (Debian package "
                                       "mesa-vulkan-drivers provides it)"
                                     : "no Vulkan device named '" + choice.name + "' found";
        return nullptr;
    }
    vkGetPhysicalDeviceMemoryProperties(self->physical_, &self->memory_);

    std::uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(self->physical_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(self->physical_, &familyCount, families.data());
    bool found = false;
    for (std::uint32_t f = 0; f < familyCount && !found; ++f)
        if ((families[f].queueFlags & VK_QUEUE_COMPUTE_BIT) != 0) {
            self->family_ = f;
            self->timestampBits_ = families[f].timestampValidBits;
            found = true;
        }
    if (!found) {
        *error = "the Vulkan device '" + self->name_ + "' has no compute queue";
        return nullptr;
    }
    const float priority = 1.0F;
    VkDeviceQueueCreateInfo queueInfo{};
    queueInfo.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queueInfo.queueFamilyIndex = self->family_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo deviceInfo{};
    deviceInfo.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    if (vkCreateDevice(self->physical_, &deviceInfo, nullptr, &self->device_) != VK_SUCCESS) {
        *error = "cannot create the Vulkan device '" + self->name_ + "'";
        return nullptr;
    }
    vkGetDeviceQueue(self->device_, self->family_, 0, &self->queue_);
    return self;
}

VulkanDevice::~VulkanDevice() { close(); }

std::vector<std::string> VulkanDevice::close() {
    if (device_ != VK_NULL_HANDLE) vkDestroyDevice(device_, nullptr);
    if (messenger_ != VK_NULL_HANDLE) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy != nullptr) destroy(instance_, messenger_, nullptr);
    }
    if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
    device_ = VK_NULL_HANDLE;
    messenger_ = VK_NULL_HANDLE;
    instance_ = VK_NULL_HANDLE;
    return takeValidationMessages();
}

int VulkanDevice::hostVisibleMemoryType(std::uint32_t typeBits) const {
    const VkMemoryPropertyFlags wanted =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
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
