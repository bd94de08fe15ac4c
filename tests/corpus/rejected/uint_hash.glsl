#version 450
// a wrapping uint hash of two cells: beyond 2^24 (a hash of one cell takes the cell's law)
float shade(vec2 p)
{
    uint x = uint(floor(p.x / 4.0));
    uint y = uint(floor(p.y / 4.0));
    uint h = x * 1597334677u + y * 3812015801u;
    h = h * 747796405u + 2891336453u;
    return float(h % 1000u) / 1000.0;
}
