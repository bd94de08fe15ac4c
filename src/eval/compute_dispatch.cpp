#include "eval/compute_dispatch.hpp"

#include <algorithm>
#include <cstring>
#include <optional>
#include <stdexcept>

namespace blc::eval {
namespace {

// A host-visible storage buffer, mapped.
struct Buffer {
    vk::raii::Buffer buffer;
    vk::raii::DeviceMemory memory;
    void* mapped;
};

Buffer makeBuffer(const VulkanDevice& device, std::size_t floats) {
    const vk::raii::Device& d = device.device();
    // A zero-sized buffer is invalid; an unused binding still gets one float.
    const vk::DeviceSize size = std::max<vk::DeviceSize>(floats, 1) * sizeof(float);
    vk::raii::Buffer buffer(
        d, vk::BufferCreateInfo({}, size, vk::BufferUsageFlagBits::eStorageBuffer));
    const vk::MemoryRequirements needs = buffer.getMemoryRequirements();
    const int type = device.hostVisibleMemoryType(needs.memoryTypeBits);
    if (type < 0) throw std::runtime_error("no host-visible memory");
    vk::raii::DeviceMemory memory(
        d, vk::MemoryAllocateInfo(needs.size, static_cast<std::uint32_t>(type)));
    buffer.bindMemory(*memory, 0);
    void* mapped = memory.mapMemory(0, VK_WHOLE_SIZE);
    return {std::move(buffer), std::move(memory), mapped};
}

// The compute pipeline of one kernel with `bindings` storage buffers.
struct Pipeline {
    vk::raii::ShaderModule shader;
    vk::raii::DescriptorSetLayout setLayout;
    vk::raii::PipelineLayout layout;
    vk::raii::Pipeline pipeline;
};

Pipeline makePipeline(const vk::raii::Device& d, std::span<const std::uint32_t> spirv,
                      std::uint32_t bindings, std::uint32_t pushConstantBytes) {
    vk::raii::ShaderModule shader(
        d, vk::ShaderModuleCreateInfo({}, spirv.size() * sizeof(std::uint32_t), spirv.data()));
    std::vector<vk::DescriptorSetLayoutBinding> layoutBindings;
    for (std::uint32_t b = 0; b < bindings; ++b)
        layoutBindings.emplace_back(b, vk::DescriptorType::eStorageBuffer, 1,
                                    vk::ShaderStageFlagBits::eCompute);
    vk::raii::DescriptorSetLayout setLayout(d,
                                            vk::DescriptorSetLayoutCreateInfo({}, layoutBindings));
    const vk::PushConstantRange range(vk::ShaderStageFlagBits::eCompute, 0, pushConstantBytes);
    const vk::DescriptorSetLayout setLayouts[] = {*setLayout};
    vk::PipelineLayoutCreateInfo layoutInfo({}, setLayouts);
    if (pushConstantBytes > 0) layoutInfo.setPushConstantRanges(range);
    vk::raii::PipelineLayout layout(d, layoutInfo);
    const vk::ComputePipelineCreateInfo pipelineInfo(
        {},
        vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eCompute, *shader, "main"),
        *layout);
    vk::raii::Pipeline pipeline(d, nullptr, pipelineInfo);
    return {std::move(shader), std::move(setLayout), std::move(layout), std::move(pipeline)};
}

// The steps of a dispatch, in order, each named for the message if it fails.
template <typename Step>
bool attempt(const char* what, const VulkanDevice& device, std::string* error, Step&& step) {
    try {
        step();
        return true;
    } catch (const std::exception&) {
        *error = std::string(what) + " failed on the Vulkan device '" + device.name() + "'";
        return false;
    }
}

}  // namespace

bool fitsDevice(const VulkanDevice& device, const DispatchRequest& request, std::string* error) {
    const vk::PhysicalDeviceLimits& limits = device.limits();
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

struct PreparedDispatch::State {
    VulkanDevice* device = nullptr;
    std::size_t resultFloats = 0;
    std::vector<Buffer> buffers;
    std::optional<Pipeline> pipeline;
    std::optional<vk::raii::DescriptorPool> descriptorPool;
    std::optional<vk::raii::DescriptorSets> sets;
    std::optional<vk::raii::QueryPool> queries;  // prepared to be timed
    std::optional<vk::raii::CommandPool> commandPool;
    std::optional<vk::raii::CommandBuffers> commandBuffers;
    std::optional<vk::raii::Fence> fence;
};

PreparedDispatch::PreparedDispatch(std::unique_ptr<State> state) : state_(std::move(state)) {}
PreparedDispatch::~PreparedDispatch() = default;

std::unique_ptr<PreparedDispatch> PreparedDispatch::prepare(VulkanDevice& device,
                                                            const DispatchRequest& request,
                                                            bool timed, std::string* error) {
    const vk::raii::Device& d = device.device();
    const bool sampled = !request.offsets.empty();
    auto s = std::make_unique<State>();
    s->device = &device;
    s->resultFloats = request.resultFloats;
    std::vector<Buffer>& buffers = s->buffers;
    if (!attempt("allocating host-visible storage buffers", device, error, [&] {
            buffers.push_back(makeBuffer(device, request.inputs.size()));
            buffers.push_back(makeBuffer(device, request.resultFloats));
            if (sampled) buffers.push_back(makeBuffer(device, request.offsets.size()));
        }))
        return nullptr;
    std::memcpy(buffers[0].mapped, request.inputs.data(), request.inputs.size_bytes());
    if (sampled)
        std::memcpy(buffers[2].mapped, request.offsets.data(), request.offsets.size_bytes());

    const auto pushBytes = static_cast<std::uint32_t>(
        request.passes.empty() ? 0 : request.passes[0].size() * sizeof(std::uint32_t));
    if (!attempt("creating the compute pipeline", device, error, [&] {
            s->pipeline.emplace(makePipeline(d, request.spirv, sampled ? 3 : 2, pushBytes));
        }))
        return nullptr;
    const Pipeline& pipeline = *s->pipeline;

    if (!attempt("binding the storage buffers", device, error, [&] {
            const auto count = static_cast<std::uint32_t>(buffers.size());
            const vk::DescriptorPoolSize poolSize(vk::DescriptorType::eStorageBuffer, count);
            s->descriptorPool.emplace(
                d, vk::DescriptorPoolCreateInfo(
                       vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 1, poolSize));
            const vk::DescriptorSetLayout layouts[] = {*pipeline.setLayout};
            s->sets.emplace(d, vk::DescriptorSetAllocateInfo(**s->descriptorPool, layouts));
            std::vector<vk::DescriptorBufferInfo> infos;
            for (const Buffer& b : buffers) infos.emplace_back(*b.buffer, 0, VK_WHOLE_SIZE);
            std::vector<vk::WriteDescriptorSet> writes;
            for (std::uint32_t b = 0; b < count; ++b)
                writes.emplace_back(*(*s->sets)[0], b, 0, 1, vk::DescriptorType::eStorageBuffer,
                                    nullptr, &infos[b]);
            d.updateDescriptorSets(writes, nullptr);
        }))
        return nullptr;

    if (timed && !device.hasTimestamps()) {
        *error = "the Vulkan device '" + device.name() + "' has no timestamps to time with";
        return nullptr;
    }
    if (timed && !attempt("creating a timestamp query pool", device, error, [&] {
            s->queries.emplace(d, vk::QueryPoolCreateInfo({}, vk::QueryType::eTimestamp, 2));
        }))
        return nullptr;

    if (!attempt("recording the dispatch", device, error, [&] {
            s->commandPool.emplace(d, vk::CommandPoolCreateInfo({}, device.queueFamily()));
            s->commandBuffers.emplace(
                d, vk::CommandBufferAllocateInfo(**s->commandPool, vk::CommandBufferLevel::ePrimary,
                                                 1));
            s->fence.emplace(d, vk::FenceCreateInfo());
            const vk::raii::CommandBuffer& commands = (*s->commandBuffers)[0];
            commands.begin(vk::CommandBufferBeginInfo());
            if (timed) {
                commands.resetQueryPool(**s->queries, 0, 2);
                commands.writeTimestamp(vk::PipelineStageFlagBits::eTopOfPipe, **s->queries, 0);
            }
            commands.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline.pipeline);
            commands.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *pipeline.layout, 0,
                                        *(*s->sets)[0], nullptr);
            for (const std::vector<std::uint32_t>& constants : request.passes) {
                commands.pushConstants<std::uint32_t>(
                    *pipeline.layout, vk::ShaderStageFlagBits::eCompute, 0, constants);
                commands.dispatch(request.workgroups, 1, 1);
            }
            if (request.passes.empty()) commands.dispatch(request.workgroups, 1, 1);
            if (timed)
                commands.writeTimestamp(vk::PipelineStageFlagBits::eBottomOfPipe, **s->queries, 1);
            const vk::MemoryBarrier toHost(vk::AccessFlagBits::eShaderWrite,
                                           vk::AccessFlagBits::eHostRead);
            commands.pipelineBarrier(vk::PipelineStageFlagBits::eComputeShader,
                                     vk::PipelineStageFlagBits::eHost, {}, toHost, nullptr,
                                     nullptr);
            commands.end();
        }))
        return nullptr;
    return std::unique_ptr<PreparedDispatch>(new PreparedDispatch(std::move(s)));
}

bool PreparedDispatch::run(double* seconds, std::string* error) {
    State& s = *state_;
    return attempt("running the dispatch", *s.device, error, [&] {
        const vk::raii::Device& d = s.device->device();
        const vk::CommandBuffer commands[] = {*(*s.commandBuffers)[0]};
        const vk::SubmitInfo submit({}, {}, commands);
        s.device->queue().submit(submit, **s.fence);
        if (d.waitForFences(**s.fence, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
            throw std::runtime_error("wait");
        d.resetFences(**s.fence);
        if (!s.queries) return;
        const auto [result, stamps] = s.queries->getResults<std::uint64_t>(
            0, 2, 2 * sizeof(std::uint64_t), sizeof(std::uint64_t),
            vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
        if (result != vk::Result::eSuccess) throw std::runtime_error("timestamps");
        *seconds =
            static_cast<double>(stamps[1] - stamps[0]) * s.device->limits().timestampPeriod * 1e-9;
    });
}

std::span<const float> PreparedDispatch::results() const {
    return {static_cast<const float*>(state_->buffers[1].mapped), state_->resultFloats};
}

bool dispatch(VulkanDevice& device, const DispatchRequest& request, DispatchResult* out,
              std::string* error) {
    const std::unique_ptr<PreparedDispatch> prepared =
        PreparedDispatch::prepare(device, request, request.timedRuns > 0, error);
    if (!prepared) return false;
    out->seconds.clear();
    // The first run warms the driver up and is not timed.
    for (unsigned run = 0; run <= request.timedRuns; ++run) {
        double seconds = 0.0;
        if (!prepared->run(&seconds, error)) return false;
        if (run > 0) out->seconds.push_back(seconds);
    }
    const std::span<const float> results = prepared->results();
    out->results.assign(results.begin(), results.end());
    return true;
}

}  // namespace blc::eval
