#version 450
// while loop with a constant trip count (8), counter advanced once per pass

float shade(vec2 p)
{
    float v = 0.0;
    vec2 q = p;
    int n = 0;
    while (n < 8) {
        q = fract(q * 1.7 + 0.13);
        v += length(q - 0.5) * 0.125;
        n++;
    }
    return v;
}
