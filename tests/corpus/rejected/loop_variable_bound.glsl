#version 450
float shade(vec2 p) {
    float sum = 0.0;
    for (int i = 0; i < int(p.x); ++i) {
        sum += sin(float(i));
    }
    return sum;
}
