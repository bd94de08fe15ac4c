#version 450
float shade(vec2 p, out float coverage) {
    coverage = 1.0;
    return p.x;
}
