// MODE: bandlimited
// ARGS: --rules yb18
#version 450
// Under yb18, fract goes through the tent kernel (blc_yb18_fract_moments), not blc's exact
// Gaussian form.
float shade(float x) { return fract(x); }
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK: OpFunctionCall %v2float %blc_yb18_fract_moments
// CHECK-NOT: %blc_fract_moments
// CHECK-LABEL: ; ---- after inline-runtime ----
