#version 450
// nested 4x4 constant loops: box-filter supersampling of a pattern

float pattern(vec2 q)
{
    return step(0.5, fract(q.x * 6.0)) * step(0.5, fract(q.y * 6.0));
}

float shade(vec2 p)
{
    float acc = 0.0;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            vec2 off = (vec2(float(i), float(j)) + 0.5) / 4.0 - 0.5;
            acc += pattern(p + off * 0.01);
        }
    }
    return acc / 16.0;
}
