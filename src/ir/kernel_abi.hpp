// The interface of blc's compute kernels: the storage blocks and bindings that the composer
// declares around the entry (src/frontend/composer.cpp) and that the transform, the export and
// normalization's checks find again in the compiled module, by these names.
#pragma once

#include <cstdint>
#include <string>

namespace blc::ir::abi {

// Per point, the entry's parameters (means, then the smoothed ones' variances), as floats.
inline constexpr const char* kInputsBlock = "BlcInputs";
inline constexpr const char* kInputsArray = "blc_inputs";
// Per point, the result (and, for the band-limited kernel, its variance), as floats.
inline constexpr const char* kResultsBlock = "BlcResults";
inline constexpr const char* kResultsArray = "blc_results";
// The band-limited kernel reads the K-th smoothed parameter through an alias of the inputs'
// binding named BlcSmoothedK, which marks its loads for the transform.
inline constexpr const char* kSmoothedBlock = "BlcSmoothed";
inline constexpr const char* kSmoothedArray = "blc_smoothed";
inline std::string smoothedBlock(std::size_t k) { return kSmoothedBlock + std::to_string(k); }
// Sampled kernels: the standard-normal offsets of every sample, and the push constants.
inline constexpr const char* kOffsetsBlock = "BlcOffsets";
inline constexpr const char* kOffsetsArray = "blc_offsets";
inline constexpr const char* kSamplingBlock = "BlcSampling";

inline constexpr std::uint32_t kInputsBinding = 0;
inline constexpr std::uint32_t kResultsBinding = 1;
inline constexpr std::uint32_t kOffsetsBinding = 2;

}  // namespace blc::ir::abi
