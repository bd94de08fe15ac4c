#version 450
// After flattening, simplify-instructions fuses a*b+c into Fma (the rule table must cover it),
// and redundancy-elimination computes a repeated expression once.
float shade(vec2 p) {
    float a = p.x * p.y + 1.0;
    float b = sin(p.x * p.y + 1.0);
    return a + b;
}
// CHECK-LABEL: ; ---- after flatten-branches ----
// CHECK-LABEL: ; ---- after simplify-instructions ----
// CHECK: OpExtInst %float {{%[0-9]+}} Fma
// CHECK-LABEL: ; ---- after redundancy-elimination ----
// CHECK: [[FMA:%[0-9]+]] = OpExtInst %float {{%[0-9]+}} Fma
// CHECK-NOT: Fma
// CHECK: OpExtInst %float {{%[0-9]+}} Sin [[FMA]]
// CHECK: OpFAdd %float [[FMA]]
// CHECK-LABEL: ; ---- after eliminate-dead-code-aggressive ----
