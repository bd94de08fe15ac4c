// MODE: bandlimited
// ARGS: --rules mc:3
#version 450
// Under mc:3, a varying sin is evaluated at its mean and at three points drawn around it, and
// no runtime function is called.
float shade(float x) { return sin(x); }
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK-NOT: OpFunctionCall
// CHECK-COUNT-4: OpExtInst %float %{{[0-9]+}} Sin
// CHECK-NOT: Sin
// CHECK-LABEL: ; ---- after remove-dead-code ----
