#version 450
// Voronoi: ivec2 cell from floor, 3x3 neighbour loop, jittered feature points by a sin hash, F1/F2 border and a palette by the nearest cell's id % 5

const vec2 RES = vec2(240.0, 160.0);

vec2 hash2(ivec2 c)
{
    vec2 q = vec2(c);
    q = vec2(dot(q, vec2(127.1, 311.7)), dot(q, vec2(269.5, 183.3)));
    return fract(sin(q) * 43758.5453);
}

vec3 shade(vec2 p)
{
    vec2 x = p / 10.0;
    ivec2 cell = ivec2(floor(x));
    vec2 f = fract(x);
    float f1 = 8.0;
    float f2 = 8.0;
    ivec2 nearest = cell;
    for (int j = -1; j <= 1; j++) {
        for (int i = -1; i <= 1; i++) {
            ivec2 g = ivec2(i, j);
            vec2 o = hash2(cell + g);
            vec2 r = vec2(g) + o - f;
            float d = dot(r, r);
            if (d < f1) {
                f2 = f1;
                f1 = d;
                nearest = cell + g;
            } else if (d < f2) {
                f2 = d;
            }
        }
    }
    int id = (nearest.x * 7 + nearest.y * 13) % 5;
    vec3 col = 0.5 + 0.5 * cos(6.2831 * (float(id) / 5.0 + vec3(0.0, 0.33, 0.67)));
    float border = smoothstep(0.0, 0.08, sqrt(f2) - sqrt(f1));
    return col * border;
}
