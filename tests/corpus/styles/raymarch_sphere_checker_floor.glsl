#version 450
// raymarched sphere on a checkered floor: 12 steps left by 'break' at a hit or past the far plane, tetrahedral normal, material by the nearer surface, diffuse light and fog

const vec2 RES = vec2(240.0, 160.0);
const float FAR = 30.0;

float sdSphere(vec3 q) { return length(q - vec3(0.0, 1.0, 5.0)) - 1.0; }

float map(vec3 q) { return min(sdSphere(q), q.y); }

vec3 calcNormal(vec3 q)
{
    const vec2 k = vec2(1.0, -1.0);
    const float h = 0.002;
    return normalize(k.xyy * map(q + k.xyy * h) + k.yyx * map(q + k.yyx * h) +
                     k.yxy * map(q + k.yxy * h) + k.xxx * map(q + k.xxx * h));
}

vec3 shade(vec2 p)
{
    vec2 uv = (2.0 * p - RES) / RES.y;
    uv.y = -uv.y;
    vec3 ro = vec3(0.0, 1.0, 0.0);
    vec3 rd = normalize(vec3(uv, 1.6));

    float t = 0.0;
    for (int i = 0; i < 12; i++) {
        float d = map(ro + rd * t);
        if (d < 0.001 * t) break;
        t += d;
        if (t > FAR) break;
    }

    vec3 sky = vec3(0.55, 0.7, 0.9) - 0.4 * rd.y;
    if (t > FAR) return sky;

    vec3 pos = ro + rd * t;
    vec3 n = calcNormal(pos);
    vec3 light = normalize(vec3(0.6, 0.8, -0.4));
    float dif = clamp(dot(n, light), 0.0, 1.0);
    float checker = mod(floor(pos.x) + floor(pos.z), 2.0);
    vec3 albedo = sdSphere(pos) < pos.y ? vec3(0.8, 0.3, 0.2) : mix(vec3(0.15), vec3(0.85), checker);
    vec3 col = albedo * (0.2 + 0.8 * dif);
    return mix(col, sky, 1.0 - exp(-0.004 * t * t));
}
