// MODE: bandlimited
#version 450
// A comparison of a varying value becomes the probability of the ordering, and the select on it
// the mixture of its two values.
float shade(float x) { return x < 0.5 ? 1.0 : 2.0; }
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK: OpFunctionCall %v2float %blc_comparison_moments
// CHECK-NOT: OpSelect %float
// CHECK: OpFunctionCall %v2float %blc_mixture
// CHECK-LABEL: ; ---- after inline-runtime ----
