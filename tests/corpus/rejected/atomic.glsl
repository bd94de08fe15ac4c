#version 450
layout(std430, set = 1, binding = 0) buffer Counter { uint count; };
float shade(vec2 p) {
    atomicAdd(count, 1u);
    return p.x;
}
