#version 450
// A loop left by 'break' unrolls into one copy per iteration; each copy's exit becomes a select
// on that copy's own condition, nested in the select of the copy before it (no "and" with the
// earlier copies' conditions, which the mixture rules would count twice).
float shade(vec2 p) {
    float s = 0.0;
    for (int i = 0; i < 3; ++i) {
        if (s > p.x) break;
        s += p.y;
    }
    return s;
}
// CHECK-LABEL: ; ---- after eliminate-dead-branches ----
// CHECK: OpLoopMerge
// CHECK-LABEL: ; ---- after unroll-loops-with-exits ----
// CHECK-NOT: OpLoopMerge
// CHECK-LABEL: ; ---- after flatten-branches ----
// CHECK: [[C0:%[0-9]+]] = OpFOrdGreaterThan %bool %float_0
// CHECK: [[C1:%[0-9]+]] = OpFOrdGreaterThan %bool
// CHECK: [[C2:%[0-9]+]] = OpFOrdGreaterThan %bool
// CHECK-NOT: OpLogical
// CHECK: [[S2:%[0-9]+]] = OpSelect %float [[C2]]
// CHECK-NEXT: [[S1:%[0-9]+]] = OpSelect %float [[C1]] {{%[0-9]+}} [[S2]]
// CHECK-NEXT: OpSelect %float [[C0]] %float_0 [[S1]]
