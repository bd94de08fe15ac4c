#version 450
// Intervals from the range table: fract in [0, 1], doubled [0, 2], its square root [0, sqrt 2];
// log's argument, -1 - |x|, is never inside log's domain.
float shade(float x) {
    float r = sqrt(fract(x) * 2.0);
    return r + log(-1.0 - abs(x));
}
