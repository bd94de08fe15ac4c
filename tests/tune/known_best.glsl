#version 450
// blc tune's test program: stripes whose variance decides the image, and a factor whose variance
// cannot matter (sin(y) >= -1 > -2, so the step is 1 everywhere).
float shade(vec2 p) {
    float stripes = step(0.5, fract(p.x * 0.4));
    float one = step(-2.0, sin(p.y * 0.3));
    return stripes * one;
}
