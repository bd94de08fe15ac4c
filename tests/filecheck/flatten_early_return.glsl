#version 450
// An early return becomes a select between the returned value and the rest of the function.
vec3 shade(vec2 p) {
    if (p.x < 0.0) {
        return vec3(1.0, 0.0, 0.0);
    }
    vec3 c = vec3(p, 0.5);
    return c * c;
}
// CHECK-LABEL: ; ---- after merge-return ----
// CHECK-LABEL: ; ---- after flatten-branches ----
// CHECK-NOT: OpBranch
// CHECK: [[COND:%[0-9]+]] = OpFOrdLessThan %bool
// CHECK: [[MASK:%[0-9]+]] = OpCompositeConstruct %v3bool [[COND]] [[COND]] [[COND]]
// CHECK: OpSelect %v3float [[MASK]]
// CHECK: OpReturn
