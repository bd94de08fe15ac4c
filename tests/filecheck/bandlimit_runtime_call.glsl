// MODE: bandlimited
#version 450
// A varying sin becomes a call of the runtime's moments, per component of the vector, which the
// clean-up then inlines: the final module is one function without calls.
vec2 shade(vec2 p) { return sin(p); }
// After bandlimit: main calls the moments once per component, and the runtime's function is
// in the module.
// CHECK-LABEL: ; ---- after bandlimit ----
// CHECK-LABEL: %main = OpFunction %void
// CHECK: OpFunctionCall %v2float %blc_sin_moments
// CHECK: OpFunctionCall %v2float %blc_sin_moments
// CHECK-NOT: OpFunctionCall %v2float
// CHECK: OpFunctionEnd
// CHECK: %blc_sin_moments = OpFunction %v2float
// The last step's module: main alone, the sines inlined in its body, no call in it and no other
// function before or after it.
// CHECK-LABEL: ; ---- after inline-runtime ----
// CHECK-NOT: OpFunction
// CHECK: %main = OpFunction %void
// CHECK-NOT: OpFunctionCall
// CHECK: OpExtInst %float {{%[0-9]+}} Sin
// CHECK-NOT: OpFunctionCall
// CHECK: OpReturn
// CHECK-NEXT: OpFunctionEnd
// CHECK-NOT: OpFunction
// CHECK-NOT: ; ----
