#version 450
float shade(vec2 p) {
    float d = 0.0;
    for (int i = 0; i < 32 && d < 4.0; ++i) {
        d += length(p) * 0.1;
    }
    return d;
}
