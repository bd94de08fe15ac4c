#version 450
// combined scene: helper SDFs, loop over shapes, early return, ?: and swizzles

const int SHAPES = 3;
const vec3 PALETTE[3] = vec3[3](vec3(0.9, 0.2, 0.2), vec3(0.2, 0.9, 0.3), vec3(0.2, 0.3, 0.9));

float sdCircle(vec2 q, float r) { return length(q) - r; }

float sdScene(vec2 q, int i)
{
    vec2 c = vec2(0.25 + 0.25 * float(i), 0.5 + 0.1 * sin(float(i) * 2.0));
    return sdCircle(q - c, 0.12);
}

vec4 shade(vec2 p)
{
    if (dot(p - 0.5, p - 0.5) > 0.5) {
        return vec4(0.0);
    }
    vec4 col = vec4(0.05, 0.05, 0.08, 1.0);
    for (int i = 0; i < SHAPES; ++i) {
        float d = sdScene(p, i);
        float k = d < 0.0 ? 1.0 : exp(-d * 40.0) * 0.3;
        col.rgb = mix(col.rgb, PALETTE[i], k);
    }
    col.a = max(col.r, max(col.g, col.b));
    return col;
}
