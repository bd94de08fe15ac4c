// MODE: bandlimited
#version 450
// The step of a fract integrates the step over its argument's Gaussian, the square of an affine
// function of fract integrates the square; each reads the fract only at its argument's mean (at
// zero variance). The fracts' own moments, which the transform emits for every varying
// instruction, are read by nothing and go before the calls are inlined, their function with them.
float shade(float x) {
    float d = fract(0.5 * x) * 2.0 - 1.0;
    return step(0.5, fract(x)) + d * d;
}
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK-COUNT-2: OpFunctionCall %v3float %blc_fract_linear
// CHECK: %blc_fract_linear = OpFunction %v3float
// CHECK-LABEL: ; ---- after remove-dead-code ----
// CHECK-NOT: blc_fract_linear
// CHECK: OpFunctionCall %v3float %blc_periodic_step_linear
// CHECK-NOT: blc_fract_linear
// CHECK: OpFunctionCall %v3float %blc_square_of_fract_linear
// CHECK-NOT: blc_fract_linear
// CHECK-LABEL: ; ---- after inline-runtime ----
