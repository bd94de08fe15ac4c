#version 450
// a checkerboard written with integers: the cell by ivec2(floor()), its parity by %, tested by ==
float shade(vec2 p)
{
    ivec2 cell = ivec2(floor(p * 0.25));
    int parity = (cell.x + cell.y) % 2;
    return parity == 0 ? 1.0 : 0.0;
}
