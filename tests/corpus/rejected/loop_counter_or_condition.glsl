#version 450
// the counter's test in an 'or' bounds nothing: the loop runs on while the other holds
float shade(vec2 p) {
    float s = 0.0;
    for (int i = 0; i < 8 || s < 0.5; ++i) {
        s += 0.1 * sin(p.x + float(i));
    }
    return s;
}
