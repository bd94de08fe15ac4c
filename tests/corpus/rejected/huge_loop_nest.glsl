#version 450
// A 64 x 64 x 64 nest of a one-instruction body: the trip counts multiply.
float shade(float x) {
    float s = 0.0;
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j < 64; ++j)
            for (int k = 0; k < 64; ++k) s += 1.0;
    return s * x;
}
