#version 450
// metaballs: nested 4x3 loops place the balls, their 1/d^2 fields are summed and thresholded with an outline

const vec2 RES = vec2(240.0, 160.0);

vec3 shade(vec2 p)
{
    vec2 q = p / RES.y;
    float field = 0.0;
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 3; j++) {
            vec2 c = vec2(0.2 + 0.35 * float(i), 0.2 + 0.3 * float(j));
            c += 0.08 * vec2(sin(float(i * 3 + j) * 1.7), cos(float(i + j * 5) * 2.3));
            vec2 d = q - c;
            field += 0.004 / dot(d, d);
        }
    }
    float inside = smoothstep(0.95, 1.05, field);
    float rim = smoothstep(0.9, 1.0, field) - smoothstep(1.0, 1.1, field);
    vec3 col = mix(vec3(0.05, 0.05, 0.1), vec3(0.3, 0.8, 0.6), inside);
    return col + vec3(1.0) * rim;
}
