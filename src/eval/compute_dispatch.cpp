#include "eval/compute_dispatch.hpp"

#include <algorithm>
#include <cstring>

namespace blc::eval {
namespace {

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
    VkDeviceSize size = 0;
};

// Every object of one dispatch, destroyed together whatever path leaves the function.
struct Objects {
    VkDevice device;
    std::vector<Buffer> buffers;
    VkShaderModule shader = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
    VkCommandPool commandPool = VK_NULL_HANDLE;
    VkQueryPool queryPool = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;

    explicit Objects(VkDevice d) : device(d) {}
    Objects(const Objects&) = delete;
    Objects& operator=(const Objects&) = delete;
    ~Objects() {
        vkDestroyFence(device, fence, nullptr);
        vkDestroyQueryPool(device, queryPool, nullptr);
        vkDestroyCommandPool(device, commandPool, nullptr);
        vkDestroyDescriptorPool(device, descriptorPool, nullptr);
        vkDestroyPipeline(device, pipeline, nullptr);
        vkDestroyPipelineLayout(device, pipelineLayout, nullptr);
        vkDestroyDescriptorSetLayout(device, setLayout, nullptr);
        vkDestroyShaderModule(device, shader, nullptr);
        for (Buffer& b : buffers) {
            vkDestroyBuffer(device, b.buffer, nullptr);
            vkFreeMemory(device, b.memory, nullptr);
        }
    }
};

bool createBuffer(VulkanDevice& device, Objects& objects, std::size_t floats, Buffer* out) {
    // A zero-sized buffer is invalid; an unused binding still gets one float.
    out->size = std::max<VkDeviceSize>(floats, 1) * sizeof(float);
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = out->size;
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    if (vkCreateBuffer(objects.device, &info, nullptr, &out->buffer) != VK_SUCCESS) return false;
    objects.buffers.push_back(*out);
    VkMemoryRequirements needs;
    vkGetBufferMemoryRequirements(objects.device, out->buffer, &needs);
    const int type = device.hostVisibleMemoryType(needs.memoryTypeBits);
    if (type < 0) return false;
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = needs.size;
    alloc.memoryTypeIndex = static_cast<std::uint32_t>(type);
    if (vkAllocateMemory(objects.device, &alloc, nullptr, &out->memory) != VK_SUCCESS) return false;
    objects.buffers.back().memory = out->memory;
    return vkBindBufferMemory(objects.device, out->buffer, out->memory, 0) == VK_SUCCESS &&
           vkMapMemory(objects.device, out->memory, 0, VK_WHOLE_SIZE, 0, &out->mapped) ==
               VK_SUCCESS;
}

bool createPipeline(Objects& o, std::span<const std::uint32_t> spirv, std::uint32_t bindings,
                    std::uint32_t pushConstantBytes) {
    VkShaderModuleCreateInfo shaderInfo{};
    shaderInfo.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    shaderInfo.codeSize = spirv.size() * sizeof(std::uint32_t);
    shaderInfo.pCode = spirv.data();
    if (vkCreateShaderModule(o.device, &shaderInfo, nullptr, &o.shader) != VK_SUCCESS) return false;

    std::vector<VkDescriptorSetLayoutBinding> layoutBindings(bindings);
    for (std::uint32_t b = 0; b < bindings; ++b) {
        layoutBindings[b].binding = b;
        layoutBindings[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        layoutBindings[b].descriptorCount = 1;
        layoutBindings[b].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo setInfo{};
    setInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    setInfo.bindingCount = bindings;
    setInfo.pBindings = layoutBindings.data();
    if (vkCreateDescriptorSetLayout(o.device, &setInfo, nullptr, &o.setLayout) != VK_SUCCESS)
        return false;

    VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes};
    VkPipelineLayoutCreateInfo layoutInfo{};
    layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &o.setLayout;
    layoutInfo.pushConstantRangeCount = pushConstantBytes > 0 ? 1 : 0;
    layoutInfo.pPushConstantRanges = &range;
    if (vkCreatePipelineLayout(o.device, &layoutInfo, nullptr, &o.pipelineLayout) != VK_SUCCESS)
        return false;

    VkComputePipelineCreateInfo pipelineInfo{};
    pipelineInfo.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
    pipelineInfo.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipelineInfo.stage.module = o.shader;
    pipelineInfo.stage.pName = "main";
    pipelineInfo.layout = o.pipelineLayout;
    return vkCreateComputePipelines(o.device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr,
                                    &o.pipeline) == VK_SUCCESS;
}

bool bindBuffers(Objects& o, VkDescriptorSet* set) {
    const auto count = static_cast<std::uint32_t>(o.buffers.size());
    VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, count};
    VkDescriptorPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &poolSize;
    if (vkCreateDescriptorPool(o.device, &poolInfo, nullptr, &o.descriptorPool) != VK_SUCCESS)
        return false;
    VkDescriptorSetAllocateInfo setAlloc{};
    setAlloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    setAlloc.descriptorPool = o.descriptorPool;
    setAlloc.descriptorSetCount = 1;
    setAlloc.pSetLayouts = &o.setLayout;
    if (vkAllocateDescriptorSets(o.device, &setAlloc, set) != VK_SUCCESS) return false;
    std::vector<VkDescriptorBufferInfo> infos(count);
    std::vector<VkWriteDescriptorSet> writes(count);
    for (std::uint32_t b = 0; b < count; ++b) {
        infos[b] = {o.buffers[b].buffer, 0, VK_WHOLE_SIZE};
        writes[b].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[b].dstSet = *set;
        writes[b].dstBinding = b;
        writes[b].descriptorCount = 1;
        writes[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[b].pBufferInfo = &infos[b];
    }
    vkUpdateDescriptorSets(o.device, count, writes.data(), 0, nullptr);
    return true;
}

}  // namespace

bool fitsDevice(const VulkanDevice& device, const DispatchRequest& request, std::string* error) {
    const VkPhysicalDeviceLimits& limits = device.limits();
    if (request.workgroups > limits.maxComputeWorkGroupCount[0]) {
        *error =
            "too many points for one dispatch: at most " +
            std::to_string(std::uint64_t{limits.maxComputeWorkGroupCount[0]} * kWorkgroupSize) +
            " on '" + device.name() + "'";
        return false;
    }
    const std::size_t largest =
        std::max({request.inputs.size(), request.resultFloats, request.offsets.size()}) *
        sizeof(float);
    if (largest > limits.maxStorageBufferRange) {
        *error = "the inputs, results or samples take " + std::to_string(largest) +
                 " bytes, more than the " + std::to_string(limits.maxStorageBufferRange) +
                 " one storage buffer may hold on '" + device.name() + "'";
        return false;
    }
    return true;
}

bool dispatch(VulkanDevice& device, const DispatchRequest& request, DispatchResult* out,
              std::string* error) {
    Objects o(device.device());
    auto fail = [&](const std::string& what) {
        *error = what + " failed on the Vulkan device '" + device.name() + "'";
        return false;
    };
    const bool sampled = !request.offsets.empty();
    Buffer inputs;
    Buffer results;
    Buffer offsets;
    if (!createBuffer(device, o, request.inputs.size(), &inputs) ||
        !createBuffer(device, o, request.resultFloats, &results) ||
        (sampled && !createBuffer(device, o, request.offsets.size(), &offsets)))
        return fail("allocating host-visible storage buffers");
    std::memcpy(inputs.mapped, request.inputs.data(), request.inputs.size_bytes());
    if (sampled) std::memcpy(offsets.mapped, request.offsets.data(), request.offsets.size_bytes());

    const auto pushBytes =
        static_cast<std::uint32_t>(request.pushConstants.size() * sizeof(std::uint32_t));
    if (!createPipeline(o, request.spirv, sampled ? 3 : 2, pushBytes))
        return fail("creating the compute pipeline");
    VkDescriptorSet set = VK_NULL_HANDLE;
    if (!bindBuffers(o, &set)) return fail("binding the storage buffers");

    const bool timed = request.timedRuns > 0;
    if (timed && !device.hasTimestamps()) {
        *error = "the Vulkan device '" + device.name() + "' has no timestamps to time with";
        return false;
    }
    if (timed) {
        VkQueryPoolCreateInfo queryInfo{};
        queryInfo.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
        queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
        queryInfo.queryCount = 2;
        if (vkCreateQueryPool(o.device, &queryInfo, nullptr, &o.queryPool) != VK_SUCCESS)
            return fail("creating a timestamp query pool");
    }

    VkCommandPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    poolInfo.queueFamilyIndex = device.queueFamily();
    if (vkCreateCommandPool(o.device, &poolInfo, nullptr, &o.commandPool) != VK_SUCCESS)
        return fail("creating a command pool");
    VkCommandBuffer commands = VK_NULL_HANDLE;
    VkCommandBufferAllocateInfo commandAlloc{};
    commandAlloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    commandAlloc.commandPool = o.commandPool;
    commandAlloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    commandAlloc.commandBufferCount = 1;
    if (vkAllocateCommandBuffers(o.device, &commandAlloc, &commands) != VK_SUCCESS)
        return fail("allocating a command buffer");

    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    vkBeginCommandBuffer(commands, &begin);
    if (timed) {
        vkCmdResetQueryPool(commands, o.queryPool, 0, 2);
        vkCmdWriteTimestamp(commands, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, o.queryPool, 0);
    }
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_COMPUTE, o.pipeline);
    vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_COMPUTE, o.pipelineLayout, 0, 1, &set,
                            0, nullptr);
    if (pushBytes > 0)
        vkCmdPushConstants(commands, o.pipelineLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes,
                           request.pushConstants.data());
    vkCmdDispatch(commands, request.workgroups, 1, 1);
    if (timed) vkCmdWriteTimestamp(commands, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, o.queryPool, 1);
    VkMemoryBarrier toHost{};
    toHost.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
    toHost.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                         0, 1, &toHost, 0, nullptr, 0, nullptr);
    if (vkEndCommandBuffer(commands) != VK_SUCCESS) return fail("recording the dispatch");

    VkFenceCreateInfo fenceInfo{};
    fenceInfo.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    if (vkCreateFence(o.device, &fenceInfo, nullptr, &o.fence) != VK_SUCCESS)
        return fail("creating a fence");
    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &commands;
    out->seconds.clear();
    // The first run warms the driver up and is not timed.
    for (unsigned run = 0; run <= request.timedRuns; ++run) {
        if (vkQueueSubmit(device.queue(), 1, &submit, o.fence) != VK_SUCCESS ||
            vkWaitForFences(o.device, 1, &o.fence, VK_TRUE, UINT64_MAX) != VK_SUCCESS ||
            vkResetFences(o.device, 1, &o.fence) != VK_SUCCESS)
            return fail("running the dispatch");
        if (timed && run > 0) {
            std::uint64_t stamps[2] = {0, 0};
            if (vkGetQueryPoolResults(
                    o.device, o.queryPool, 0, 2, sizeof(stamps), stamps, sizeof(std::uint64_t),
                    VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) != VK_SUCCESS)
                return fail("reading the timestamps");
            out->seconds.push_back(static_cast<double>(stamps[1] - stamps[0]) *
                                   device.limits().timestampPeriod * 1e-9);
        }
    }
    const auto* values = static_cast<const float*>(results.mapped);
    out->results.assign(values, values + request.resultFloats);
    return true;
}

}  // namespace blc::eval
