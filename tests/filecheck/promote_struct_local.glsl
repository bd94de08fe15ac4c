#version 450
// A struct local is split into its members (scalar-replacement), which then become SSA values.
struct Sample {
    vec2 offset;
    float weight;
};
float shade(vec2 p) {
    Sample s;
    s.offset = p * 0.5;
    s.weight = 0.25;
    return s.weight * (s.offset.x + s.offset.y);
}
// CHECK-LABEL: ; ---- after private-to-local ----
// CHECK: OpVariable %_ptr_Function_Sample Function
// CHECK-LABEL: ; ---- after scalar-replacement=0 ----
// CHECK-NOT: OpVariable %_ptr_Function_Sample Function
// CHECK-LABEL: ; ---- after convert-local-access-chains ----
// CHECK-LABEL: ; ---- after eliminate-dead-code-aggressive ----
// CHECK-NOT: OpVariable %_ptr_Function
// CHECK-LABEL: ; ---- after ccp ----
