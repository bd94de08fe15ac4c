#version 450
// loops whose condition tests the counter in an 'and' with other conditions, as ray marchers are
// often written: the counter's test bounds the trip count, the others leave early
float shade(vec2 p)
{
    float t = 0.0;
    float d = 1.0;
    for (int i = 0; i < 4 && d > 0.01; ++i) {
        d = length(fract(vec2(p.x * 0.1 + t, p.y * 0.1)) - 0.5) - 0.2;
        t += max(d, 0.05);
    }
    float s = 0.0;
    int j = 0;
    while (s < 1.5 && j < 4 && p.x > -100.0) {
        s += 0.25 + 0.25 * sin(p.y * 0.3 + float(j));
        ++j;
    }
    return t * 0.2 + s * 0.3;
}
