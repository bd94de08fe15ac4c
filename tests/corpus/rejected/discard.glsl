#version 450
float shade(vec2 p) {
    if (p.x < 0.0) discard;
    return p.x;
}
