// MODE: bandlimited
#version 450
// Composites act on means and variances alike: the vector built from the input's components has
// its variance built from theirs, and sin then runs once per component.
vec2 shade(vec2 p) { return sin(vec2(p.y, 2.0)); }
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK: %[[YVARIANCE:[0-9]+]] = OpLoad %float
// CHECK: %[[YMEAN:[0-9]+]] = OpLoad %float
// CHECK: %[[VY:[0-9]+]] = OpExtInst %float %{{[0-9]+}} NMin %[[YVARIANCE]] %float_3_40282347e_38
// CHECK: %[[Y:[0-9]+]] = OpSelect %float %{{[0-9]+}} %{{[0-9]+}} %[[YMEAN]]
// CHECK: OpCompositeConstruct %v2float %[[Y]] %float_2
// CHECK: OpCompositeConstruct %v2float %[[VY]] %float_0
// CHECK-COUNT-2: OpFunctionCall %v2float %blc_sin_moments
// CHECK-LABEL: ; ---- after inline-runtime ----
