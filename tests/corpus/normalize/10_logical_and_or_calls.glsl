#version 450
// && and || with side-effect-free function calls on the right operand

bool insideCircle(vec2 q, vec2 c, float r)
{
    return length(q - c) < r;
}

bool onStripe(vec2 q)
{
    return fract(q.x * 10.0) < 0.5;
}

float shade(vec2 p)
{
    bool a = p.y > 0.2 && insideCircle(p, vec2(0.5), 0.4);
    bool b = p.x < 0.1 || onStripe(p);
    bool c = (a && !b) || (insideCircle(p, vec2(0.2, 0.8), 0.1) && onStripe(p.yx));
    float v = a ? 0.6 : 0.1;
    v += b ? 0.2 : 0.0;
    return c ? 1.0 - v : v;
}
