// Sample offsets for the Monte Carlo modes: standard normal points from a low-discrepancy
// sequence, so that ground truth converges faster than with independent samples and is the same
// on every run for the same seed.
#pragma once

#include <cstdint>
#include <vector>

namespace blc::numeric {

// `count` points of N(0, I) in `dimensions` (1 to 4) dimensions, point after point, in
// `batches` consecutive batches (sample i is in batch i * batches / count). Each batch is the
// start of the Halton sequence shifted modulo 1 by its own random vector drawn from `seed` (a
// Cranley-Patterson rotation), mapped through the inverse normal distribution function in each
// dimension: independent randomizations, whose means' spread gives an honest standard error.
std::vector<float> gaussianOffsets(unsigned count, unsigned dimensions, std::uint64_t seed,
                                   unsigned batches);

// The inverse of the standard normal distribution function, to double precision, for u in (0, 1).
double inverseNormalCdf(double u);

}  // namespace blc::numeric
