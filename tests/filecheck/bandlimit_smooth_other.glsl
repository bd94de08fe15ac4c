// MODE: bandlimited
// ARGS: --smooth t
#version 450
// With --smooth t, the first parameter is deterministic: sin(p.x) keeps its instruction and gets
// no runtime call; only t varies, so the result's variance is t's.
float shade(vec2 p, float t) { return sin(p.x) + t; }
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK-NOT: blc_sin_moments
// CHECK: OpExtInst %float %{{[0-9]+}} Sin
// CHECK-NOT: blc_sin_moments
// CHECK-LABEL: ; ---- after inline-runtime ----
