#version 450
// raymarched field of rounded boxes repeated by mod(), blended into a sphere by smooth-min; 8 steps with early exits, shaded by step count and depth

const vec2 RES = vec2(240.0, 160.0);

float sdBox(vec3 q, vec3 b)
{
    vec3 d = abs(q) - b;
    return length(max(d, 0.0)) + min(max(d.x, max(d.y, d.z)), 0.0);
}

float smin(float a, float b, float k)
{
    float h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
    return mix(b, a, h) - k * h * (1.0 - h);
}

float map(vec3 q)
{
    vec3 r = q;
    r.xz = mod(r.xz + 1.0, 2.0) - 1.0;
    float boxes = sdBox(r - vec3(0.0, -0.6, 0.0), vec3(0.35, 0.35, 0.35)) - 0.05;
    float ball = length(q - vec3(0.3, 0.2, 4.0)) - 0.9;
    return smin(boxes, ball, 0.4);
}

vec3 shade(vec2 p)
{
    vec2 uv = (p - 0.5 * RES) / RES.y;
    uv.y = -uv.y;
    vec3 ro = vec3(0.2, 0.9, -1.0);
    vec3 rd = normalize(vec3(uv.x, uv.y - 0.35, 1.0));

    float t = 0.0;
    float steps = 0.0;
    for (int i = 0; i < 8; ++i) {
        float d = map(ro + rd * t);
        if (d < 0.002) break;
        t += d;
        steps += 1.0;
        if (t > 12.0) break;
    }

    float ao = 1.0 - steps / 8.0;
    float fog = exp(-0.15 * t);
    vec3 col = vec3(0.9, 0.8, 0.6) * ao * fog;
    return col + vec3(0.1, 0.12, 0.2) * (1.0 - fog);
}
