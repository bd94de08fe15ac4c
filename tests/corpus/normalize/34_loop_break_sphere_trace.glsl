#version 450
// sphere tracing: a loop left by 'break' at a surface, or once the ray has left the scene

float sceneDistance(vec3 q)
{
    vec2 cell = fract(q.xy) - 0.5;
    return length(vec3(cell, q.z - 2.0)) - 0.3;
}

vec3 shade(vec2 p)
{
    vec3 origin = vec3(p * 0.05, 0.0);
    vec3 dir = normalize(vec3(0.3, 0.2, 1.0));
    float t = 0.0;
    float glow = 0.0;
    for (int i = 0; i < 8; ++i) {
        float d = sceneDistance(origin + dir * t);
        if (d < 0.002) break;
        glow += 0.02 / (1.0 + 40.0 * d * d);
        t += d;
        if (t > 4.0) break;
    }
    float lit = exp(-0.4 * t);
    return vec3(lit, 0.5 * lit + glow, glow);
}
