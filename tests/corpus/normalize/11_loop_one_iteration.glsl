#version 450
// degenerate constant for loop with exactly 1 iteration

float shade(vec2 p)
{
    float acc = 0.25;
    for (int i = 0; i < 1; ++i) {
        acc += sin(p.x * 6.2831 + float(i)) * 0.5;
        acc *= 1.0 + p.y;
    }
    return acc;
}
