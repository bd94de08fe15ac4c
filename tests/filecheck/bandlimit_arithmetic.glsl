// MODE: bandlimited
#version 450
// A difference (fused into an Fma by normalization) adds variances and a constant factor scales them by its square; x * x of one
// operand is recognised: E = m^2 + v. The mean of each is the original instruction, kept.
vec2 shade(vec2 p) { return vec2(3.0 * p.x - p.y, p.x * p.x); }
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK-LABEL: ; ---- after inline-runtime ----
// Each smoothed input: its variance held within the floats, its mean where that is not 0.
// CHECK: %[[XVARIANCE:[0-9]+]] = OpLoad %float
// CHECK: %[[XMEAN:[0-9]+]] = OpLoad %float
// CHECK: %[[VX:[0-9]+]] = OpExtInst %float %{{[0-9]+}} NMin %[[XVARIANCE]] %float_3_40282347e_38
// CHECK: %[[X:[0-9]+]] = OpSelect %float %{{[0-9]+}} %{{[0-9]+}} %[[XMEAN]]
// CHECK: %[[YVARIANCE:[0-9]+]] = OpLoad %float
// CHECK: %[[YMEAN:[0-9]+]] = OpLoad %float
// CHECK: %[[VY:[0-9]+]] = OpExtInst %float %{{[0-9]+}} NMin %[[YVARIANCE]] %float_3_40282347e_38
// CHECK: %[[Y:[0-9]+]] = OpSelect %float %{{[0-9]+}} %{{[0-9]+}} %[[YMEAN]]
// CHECK: OpExtInst %float %{{[0-9]+}} Fma %float_3 %[[X]]
// CHECK: %[[THRICE:[0-9]+]] = OpFMul %float %float_3 %[[VX]]
// CHECK: %[[NINE:[0-9]+]] = OpFMul %float %float_3 %[[THRICE]]
// CHECK: %[[SCALED:[0-9]+]] = OpExtInst %float %{{[0-9]+}} NMin %[[NINE]] %float_3_39999995e_38
// CHECK: OpFAdd %float %[[SCALED]] %[[VY]]
// CHECK: %[[SQUARE:[0-9]+]] = OpFMul %float %[[X]] %[[X]]
// CHECK: OpFAdd %float %[[SQUARE]] %[[VX]]
