#version 450
layout(std430, set = 1, binding = 0) buffer Debug { float last; };
float shade(vec2 p) {
    float v = sin(p.x);
    last = v;
    return v;
}
