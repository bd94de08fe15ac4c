#version 450
float shade(vec2 p) {
    memoryBarrier();
    return p.x;
}
