#version 450
// Uses a macro that only the command line defines (-DBLC_TEST_SCALE=...).

float shade(vec2 p) {
    return sin(p.x * BLC_TEST_SCALE);
}
