#version 450
// A function without a rule is named as GLSL writes it (sinh(), not GLSL.std.450 Sinh).
float shade(vec2 p) {
    return sinh(p.x);
}
