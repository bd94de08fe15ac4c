#version 450
// Products of a value with a function of it, whose exact ranges the range analysis knows:
// (-x) x <= 0, so exp of it is in [0, 1], and x (3 - x) <= 9/4, also inside an fma.
float shade(float x) {
    float a = exp(-x * x);
    float b = x * (3.0 - x);
    return fma(x, 3.0 - x, a) + b;
}
