#version 450
// a hash multiplier on cell indices: the product passes 2^24, which floats hold exactly
float shade(vec2 p)
{
    ivec2 c = ivec2(floor(p / 4.0));
    int h = c.x * 1597334 + c.y;
    return float(h % 7) / 7.0;
}
