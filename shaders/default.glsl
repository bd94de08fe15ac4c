#version 450
// The default demo: concentric rings over a checkerboard, seen at growing frequency. Its
// fine rings alias badly when sampled once per pixel, which is what blc is for.

const float kScale = 0.008;

float checker(vec2 q) {
    vec2 cell = floor(q);
    return mod(cell.x + cell.y, 2.0);
}

float rings(vec2 q) {
    float r = length(q);
    return 0.5 + 0.5 * sin(r * r * kScale);
}

vec3 shade(vec2 p) {
    vec2 q = p - vec2(240.0, 160.0);
    float board = checker(q / 24.0);
    float ring = rings(q);
    vec3 dark = vec3(0.10, 0.12, 0.20);
    vec3 light = vec3(0.95, 0.85, 0.60);
    vec3 color = mix(dark, light, ring);
    if (board > 0.5) {
        color = color.bgr * 0.8;
    }
    return color;
}
