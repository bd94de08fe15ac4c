#version 450
// a hash multiplier on the sum of two cells: the product passes 2^24, which floats hold exactly
float shade(vec2 p)
{
    int h = (int(floor(p.x / 4.0)) + int(floor(p.y / 4.0))) * 1597334;
    return float(h % 7) / 7.0;
}
