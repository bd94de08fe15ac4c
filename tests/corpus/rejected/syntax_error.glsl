#version 450
float shade(vec2 p) {
    float x = p.x * 2.0
    return x;
}
