#version 450
// hexagonal tiling: two offset rectangular grids, the nearer centre chosen, hexagon distance for the edges

const vec2 S = vec2(1.0, 1.7320508);

float hexDist(vec2 q)
{
    q = abs(q);
    return max(dot(q, S * 0.5), q.x);
}

vec3 shade(vec2 p)
{
    vec2 u = p / 7.0;
    vec4 c = floor(vec4(u, u - vec2(0.5, 1.0)) / S.xyxy) + 0.5;
    vec4 h = vec4(u - c.xy * S, u - (c.zw + 0.5) * S);
    vec4 hex = dot(h.xy, h.xy) < dot(h.zw, h.zw) ? vec4(h.xy, c.xy) : vec4(h.zw, c.zw + 0.5);
    float d = 0.5 - hexDist(hex.xy);
    float tint = fract(sin(dot(hex.zw, vec2(17.1, 91.7))) * 5381.37);
    vec3 col = mix(vec3(0.2, 0.5, 0.7), vec3(0.9, 0.8, 0.3), tint);
    return col * smoothstep(0.02, 0.06, d);
}
