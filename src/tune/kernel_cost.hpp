// The tune's cost model: how many instructions a compiled kernel executes per point, estimated
// from its SPIR-V without running it.
#pragma once

#include <cstdint>
#include <vector>

namespace blc::search {

// Instructions in the module's functions, each weighted by kLoopTrips to the power of the loops
// around it: the runtime's loops (series, root finding, quadrature panels) run from 5 to 30
// times, most often about 8, and their counts are not constants the code can read.
constexpr double kLoopTrips = 8.0;
double kernelCost(const std::vector<std::uint32_t>& spirv);

}  // namespace blc::search
