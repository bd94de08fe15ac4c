// The runtime functions (runtime/bandlimit_atomics.glsl) that give the moments of one
// GLSL.std.450 function, f(m, v) per component, named once for every rule that calls them.
// runtime_names_test resolves each against the compiled runtime.
#pragma once

namespace blc::rules {

inline constexpr char kSin[] = "blc_sin_moments";
inline constexpr char kCos[] = "blc_cos_moments";
inline constexpr char kExp[] = "blc_exp_moments";
inline constexpr char kAbs[] = "blc_abs_moments";
inline constexpr char kSign[] = "blc_sign_moments";
inline constexpr char kFract[] = "blc_fract_moments";
inline constexpr char kFloor[] = "blc_floor_moments";
inline constexpr char kSqrt[] = "blc_sqrt_moments";
inline constexpr char kInverseSqrt[] = "blc_inversesqrt_moments";
inline constexpr char kLog[] = "blc_log_moments";
inline constexpr char kClamp[] = "blc_clamp_moments";
inline constexpr char kCeil[] = "blc_ceil_moments";
inline constexpr char kRound[] = "blc_round_moments";
inline constexpr char kRoundEven[] = "blc_roundeven_moments";
inline constexpr char kExp2[] = "blc_exp2_moments";
inline constexpr char kLog2[] = "blc_log2_moments";
inline constexpr char kAtan[] = "blc_atan_moments";
inline constexpr char kSmoothStep[] = "blc_smoothstep_moments";
// On a bounded range (Rule #1, the truncated Gaussian): f(m, v, lo, hi).
inline constexpr char kGaussianExp[] = "blc_gaussian_exp_moments";
inline constexpr char kGaussianSin[] = "blc_gaussian_sin_moments";
inline constexpr char kBoundedPower[] = "blc_bounded_power_moments";
inline constexpr char kBoundedFract[] = "blc_bounded_fract_moments";

}  // namespace blc::rules
