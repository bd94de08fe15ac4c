#version 450
// straight-line arithmetic on a vec2 input, no control flow

float shade(vec2 p)
{
    float a = p.x * 0.75 + p.y * 0.25;
    float b = (p.x - p.y) * (p.x + p.y);
    float c = a * a - 0.5 * b;
    return c / (1.0 + abs(c));
}
