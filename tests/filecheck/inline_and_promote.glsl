#version 450
// Calls are inlined into the wrapper's main, then locals become SSA values.
float twice(float x) { return 2.0 * x; }
float addOne(inout float x) { x += 1.0; return x; }
float shade(vec2 p) {
    float t = p.x;
    addOne(t);
    return twice(t) + twice(p.y);
}
// CHECK-LABEL: ; ---- after glslang ----
// CHECK: OpFunctionCall %float %shade_vf2_
// CHECK-LABEL: ; ---- after inline-entry-points-exhaustive ----
// CHECK: %main = OpFunction
// CHECK-NOT: OpFunctionCall
// CHECK: OpFunctionEnd
// CHECK-LABEL: ; ---- after eliminate-dead-functions ----
// CHECK: %main = OpFunction
// CHECK-NOT: OpFunction %float
// CHECK-LABEL: ; ---- after private-to-local ----
// CHECK: OpVariable %_ptr_Function_float
// CHECK-LABEL: ; ---- after flatten-branches ----
// CHECK-NOT: OpVariable %_ptr_Function
// CHECK: OpReturn
