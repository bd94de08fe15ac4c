// MODE: bandlimited
#version 450
// Both instructions of each pair carry the source line of the original: the mean of sin on line
// 8 and its variance are calls under "OpLine ... 8", the product on line 9 and its variance under
// "OpLine ... 9".
float shade(float x) {
    float y =
        sin(x);
    return y * x;
}
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK: OpLine %{{[0-9]+}} 8 0
// CHECK-NOT: OpLine
// CHECK: OpFunctionCall %v2float %blc_sin_moments
// CHECK: OpLine %{{[0-9]+}} 9 0
// CHECK-NOT: OpLine
// CHECK: OpFMul %float
// CHECK-NOT: OpLine
// CHECK: OpFMul %float
// CHECK-LABEL: ; ---- after inline-runtime ----
