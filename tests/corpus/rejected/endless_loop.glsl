#version 450
// A loop with no way out: spirv-opt would drop it and compute what follows, so it is refused.
float shade(float x) {
    while (true) {
        x = x * 0.5;
    }
    return x;
}
