#version 450
// do-while: the body runs before the test, which reads the counter after its update

float shade(vec2 p)
{
    float v = 0.0;
    int n = 6;
    do {
        v = v * 0.8 + sin(p.x * float(n) * 0.3 + p.y);
        n -= 1;
    } while (n > 0);
    return v;
}
