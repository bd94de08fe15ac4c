#version 450
// A switch on a varying selector becomes integer compares and selects.
float shade(vec2 p) {
    int k = int(floor(p.x));
    float v = 0.0;
    switch (k) {
        case 0: v = 0.25; break;
        case 1: v = 0.5; break;
        default: v = 1.0; break;
    }
    return v * p.y;
}
// CHECK-LABEL: ; ---- after eliminate-dead-branches ----
// CHECK: OpSwitch
// CHECK-LABEL: ; ---- after flatten-branches ----
// CHECK-NOT: OpSwitch
// CHECK-DAG: OpIEqual %bool {{%[0-9]+}} %int_0
// CHECK-DAG: OpIEqual %bool {{%[0-9]+}} %int_1
// CHECK: OpSelect %float
// CHECK: OpReturn
