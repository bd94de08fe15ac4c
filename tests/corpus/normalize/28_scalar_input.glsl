#version 450
// scalar float input and output: 1D gradient ramp with smoothstep and mix

float ramp(float t, float lo, float hi)
{
    return smoothstep(lo, hi, t);
}

float shade(float x)
{
    float t = fract(x);
    float a = ramp(t, 0.1, 0.4);
    float b = 1.0 - ramp(t, 0.6, 0.9);
    return mix(0.2, 1.0, a * b) + 0.05 * sin(x * 31.4);
}
