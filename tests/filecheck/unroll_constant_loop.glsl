#version 450
// Every loop is marked for full unrolling (no [[unroll]] in the source), then unrolled.
float shade(vec2 p) {
    float sum = 0.0;
    for (int i = 0; i < 4; ++i) {
        sum += sin(p.x * float(i + 1));
    }
    return sum;
}
// CHECK-LABEL: ; ---- after ccp ----
// CHECK: OpLoopMerge {{%[0-9]+}} {{%[0-9]+}} None
// CHECK-LABEL: ; ---- after mark-loops-for-unroll ----
// CHECK: OpLoopMerge {{%[0-9]+}} {{%[0-9]+}} Unroll
// CHECK-LABEL: ; ---- after loop-unroll ----
// CHECK-NOT: OpLoopMerge
// CHECK-LABEL: ; ---- after ccp ----
// CHECK-COUNT-4: OpExtInst %float {{%[0-9]+}} Sin
// CHECK-NOT: OpExtInst %float {{%[0-9]+}} Sin
// CHECK-LABEL: ; ---- after scalar-replacement=0 ----
