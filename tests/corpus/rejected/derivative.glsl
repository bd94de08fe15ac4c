#version 450
float shade(vec2 p) {
    float w = fwidth(p.x);
    return smoothstep(-w, w, sin(p.x));
}
