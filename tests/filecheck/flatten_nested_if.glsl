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
// The function, up to the next step's dump: no branch anywhere in it, and no "and" in any of the
// gaps between the conditions and the selects that use them, where one would go.
// CHECK: %main = OpFunction
// CHECK-NOT: OpBranchConditional
// CHECK-NOT: OpLogicalAnd
// CHECK: [[OUTER:%[0-9]+]] = OpFOrdGreaterThan %bool {{%[0-9]+}} %float_1
// CHECK-NOT: OpBranchConditional
// CHECK-NOT: OpLogicalAnd
// CHECK: [[INNER:%[0-9]+]] = OpFOrdGreaterThan %bool {{%[0-9]+}} %float_2
// CHECK-NOT: OpBranchConditional
// CHECK-NOT: OpLogicalAnd
// CHECK: [[IN:%[0-9]+]] = OpSelect %float [[INNER]]
// CHECK-NOT: OpBranchConditional
// CHECK-NOT: OpLogicalAnd
// CHECK: OpSelect %float [[OUTER]] [[IN]]
// CHECK-NOT: OpLabel
// CHECK-NOT: OpLogicalAnd
// CHECK: OpReturn
// CHECK-NEXT: OpFunctionEnd
// CHECK-NOT: OpLogicalAnd
// CHECK-LABEL: ; ---- after simplify-instructions ----
