// MODE: bandlimited
#version 450
// A varying sin becomes a call of the runtime's moments, per component of the vector, which the
// clean-up then inlines: the final module is one function without calls.
vec2 shade(vec2 p) { return sin(p); }
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK: OpFunctionCall %v2float
// CHECK: OpFunctionCall %v2float
// CHECK-NOT: OpFunctionCall %v2float
// CHECK: OpFunctionEnd
// CHECK-LABEL: ; ---- after eliminate-dead-code-aggressive ----
// CHECK-NOT: OpFunctionCall
// CHECK: OpFunction %void
// CHECK-NOT: OpFunction %
