// MODE: bandlimited
// ARGS: --rules dorn
#version 450
// Under dorn, standard deviations add: the variance of x + sin(2x) is (sqrt(v) + sqrt(4v))^2,
// with 2x's deviation |2| sqrt(v) and sin passing its argument's through. The two deviations are
// square roots of different variances, so the sum is checked to take one of each, in operand
// order (the order the square roots are emitted in is the C++ compiler's).
float shade(float x) { return x + sin(2.0 * x); }
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK-LABEL: %main = OpFunction
// CHECK: %[[LOADED:[0-9]+]] = OpLoad %float
// CHECK: OpLoad %float
// CHECK: %[[V:[0-9]+]] = OpExtInst %float %{{[0-9]+}} NMin %[[LOADED]] %float_3_40282347e_38
// CHECK: %[[V2:[0-9]+]] = OpExtInst %float %{{[0-9]+}} FMin
// CHECK: OpStore %[[V2P:[0-9]+]] %[[V2]]
// CHECK: OpFunctionCall %v2float %blc_sin_moments %{{[0-9]+}} %[[V2P]]
// CHECK-DAG: %[[S1:[0-9]+]] = OpExtInst %float %{{[0-9]+}} Sqrt %[[V]]
// CHECK-DAG: %[[S2:[0-9]+]] = OpExtInst %float %{{[0-9]+}} Sqrt %[[V2]]
// CHECK: %[[S:[0-9]+]] = OpFAdd %float %[[S1]] %[[S2]]
// CHECK: OpFMul %float %[[S]] %[[S]]
// CHECK-LABEL: ; ---- after inline-runtime ----
