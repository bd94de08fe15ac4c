#version 450
// An array element at an index computed from the varying input: refused (exit 3) with its line,
// every missing rule named, never an internal error.
float shade(vec2 p) {
    float a[4] = float[4](1.0, 2.0, 3.0, 4.0);
    return a[int(p.x) & 3];
}
