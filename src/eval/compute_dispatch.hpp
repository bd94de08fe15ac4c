// One compute kernel run on a device: upload the storage buffers, run once to warm up (the
// driver may compile lazily), then time further runs with timestamp queries. A run is one
// dispatch per pass, each with its push constants. A prepared dispatch keeps all of it, so that
// several kernels can be run in turn (timed side by side).
#pragma once

#include "eval/vulkan_device.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace blc::eval {

inline constexpr std::uint32_t kWorkgroupSize = 64;  // local_size_x of every blc kernel

struct DispatchRequest {
    std::span<const std::uint32_t> spirv;
    std::span<const float> inputs;   // binding 0
    std::size_t resultFloats = 0;    // binding 1
    std::span<const float> offsets;  // binding 2, when not empty
    // Each pass's push constants (all of one size); no passes: one dispatch without them.
    std::vector<std::vector<std::uint32_t>> passes;
    std::uint32_t workgroups = 0;
    unsigned timedRuns = 0;  // dispatches timed after the warm-up one
};

struct DispatchResult {
    std::vector<float> results;
    std::vector<double> seconds;  // each timed run
};

// Whether the workgroups and buffers of `request` are within the device's limits; if not, says
// which limit in *error.
bool fitsDevice(const VulkanDevice& device, const DispatchRequest& request, std::string* error);

// A kernel ready to run on its device: buffers filled, pipeline created, dispatches recorded.
class PreparedDispatch {
public:
    // Nothing after writing one sentence to *error. The request's spans are read here only; the
    // device must outlive the result. The caller keeps the request within the device's limits
    // (see fitsDevice).
    static std::unique_ptr<PreparedDispatch> prepare(VulkanDevice& device,
                                                     const DispatchRequest& request, bool timed,
                                                     std::string* error);
    ~PreparedDispatch();
    PreparedDispatch(const PreparedDispatch&) = delete;
    PreparedDispatch& operator=(const PreparedDispatch&) = delete;

    // Runs every pass once and waits; prepared with `timed`, *seconds is the time between the
    // timestamps around the passes. False after writing one sentence to *error.
    bool run(double* seconds, std::string* error);
    // The result buffer as the last run left it.
    std::span<const float> results() const;

private:
    struct State;
    explicit PreparedDispatch(std::unique_ptr<State> state);
    std::unique_ptr<State> state_;
};

// Prepares, runs once to warm up, then request.timedRuns times, timed. Returns false after
// writing one sentence to *error. The caller keeps the request within the device's limits.
bool dispatch(VulkanDevice& device, const DispatchRequest& request, DispatchResult* out,
              std::string* error);

}  // namespace blc::eval
