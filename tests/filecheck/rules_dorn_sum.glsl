// MODE: bandlimited
// ARGS: --rules dorn
#version 450
// Under dorn, standard deviations add: the variance of x + sin(x) is (sqrt(v) + sqrt(v))^2, with
// sin passing its argument's variance through.
float shade(float x) { return x + sin(x); }
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK: OpLoad %float
// CHECK: %[[V:[0-9]+]] = OpLoad %float
// CHECK: OpFunctionCall %v2float %blc_sin_moments
// CHECK: %[[S1:[0-9]+]] = OpExtInst %float %{{[0-9]+}} Sqrt %[[V]]
// CHECK: %[[S2:[0-9]+]] = OpExtInst %float %{{[0-9]+}} Sqrt %[[V]]
// CHECK: %[[S:[0-9]+]] = OpFAdd %float %{{[0-9]+}} %{{[0-9]+}}
// CHECK: OpFMul %float %[[S]] %[[S]]
// CHECK-LABEL: ; ---- after merge-return ----
