#version 450
// Nested if/else becomes nested selects on the branch conditions themselves: the inner select's
// condition is not and-ed with the outer one (selects are read as mixtures later).
float shade(vec2 p) {
    float v;
    if (p.x > 1.0) {
        if (p.y > 2.0) {
            v = sin(p.x);
        } else {
            v = cos(p.y);
        }
    } else {
        v = p.x * p.y;
    }
    return v;
}
// CHECK-LABEL: ; ---- after eliminate-dead-branches ----
// CHECK: OpSelectionMerge
// CHECK-LABEL: ; ---- after flatten-branches ----
// CHECK-NOT: OpBranchConditional
// CHECK-NOT: OpLogicalAnd
// CHECK: [[OUTER:%[0-9]+]] = OpFOrdGreaterThan %bool {{%[0-9]+}} %float_1
// CHECK: [[INNER:%[0-9]+]] = OpFOrdGreaterThan %bool {{%[0-9]+}} %float_2
// CHECK: [[IN:%[0-9]+]] = OpSelect %float [[INNER]]
// CHECK: OpSelect %float [[OUTER]] [[IN]]
// CHECK-NOT: OpLabel
// CHECK: OpReturn
// CHECK-NEXT: OpFunctionEnd
