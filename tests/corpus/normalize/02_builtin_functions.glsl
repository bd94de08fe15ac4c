#version 450
// math built-ins: sin cos exp log pow sqrt atan fract floor sign

float shade(vec2 p)
{
    float r = sqrt(dot(p, p) + 1e-4);
    float ang = atan(p.y, p.x);
    float w = sin(ang * 5.0) * 0.5 + 0.5;
    float g = exp(-r * 2.0) + log(1.0 + r);
    float h = pow(clamp(w, 0.0, 1.0), 2.2);
    float q = fract(r * 3.0) + floor(p.x * 2.0) * 0.1;
    return cos(g) * h + q * 0.25 * sign(p.y);
}
