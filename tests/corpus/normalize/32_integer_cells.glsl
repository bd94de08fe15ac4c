#version 450
// integer cells compared, scaled, negated, and an unsigned cell counted modulo 3
float shade(vec2 p)
{
    int i = int(floor(p.x * 0.3));
    int j = int(floor(p.y * 0.3));
    int d = 3 * i - j;
    uint u = uint(floor(abs(p.x)));
    float a = (i > j) ? 0.8 : 0.2;
    float b = (d <= -2) ? 0.3 : 0.0;
    float c = float(u % 3u) * 0.25;
    return a + b + c + float(-i) * 0.01;
}
