#version 450
// a constant loop whose integer counter offsets a varying integer cell: every third column lit
float shade(vec2 p)
{
    int column = int(floor(p.x * 0.5));
    float v = 0.0;
    for (int k = 0; k < 3; ++k) {
        if ((column + k) % 3 == 0 && column != 4)
            v += 0.25 * float(k + 1);
    }
    return v;
}
