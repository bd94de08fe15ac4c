// MODE: bandlimited
#version 450
// Only x is smoothed: the code of t stays as it is, with no variance code, and x * k + 1 (fused
// to Fma) gains k (k v) of the variance v of x, held to the largest float.
float shade(float x, float t) {
    float k = sin(t) * cos(t);
    return x * k + 1.0;
}
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK: [[XVARIANCE:%[0-9]+]] = OpLoad %float
// CHECK: [[XMEAN:%[0-9]+]] = OpLoad %float
// CHECK: [[VX:%[0-9]+]] = OpExtInst %float %{{[0-9]+}} NMin [[XVARIANCE]] %float_3_40282347e_38
// CHECK: [[X:%[0-9]+]] = OpSelect %float %{{[0-9]+}} %{{[0-9]+}} [[XMEAN]]
// CHECK: [[S:%[0-9]+]] = OpExtInst %float %{{[0-9]+}} Sin
// CHECK: [[C:%[0-9]+]] = OpExtInst %float %{{[0-9]+}} Cos
// CHECK: [[K:%[0-9]+]] = OpFMul %float [[S]] [[C]]
// CHECK: [[MEAN:%[0-9]+]] = OpExtInst %float %{{[0-9]+}} Fma [[X]] [[K]] %float_1
// CHECK: [[KV:%[0-9]+]] = OpFMul %float [[K]] [[VX]]
// CHECK: [[K2V:%[0-9]+]] = OpFMul %float [[K]] [[KV]]
// CHECK: [[V:%[0-9]+]] = OpExtInst %float %{{[0-9]+}} NMin [[K2V]] %float_3_39999995e_38
// CHECK: OpStore %{{[0-9]+}} [[MEAN]]
// CHECK: OpStore %{{[0-9]+}} [[V]]
// CHECK-NOT: OpFunctionCall
// CHECK-LABEL: ; ---- after inline-runtime ----
