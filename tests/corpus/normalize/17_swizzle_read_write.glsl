#version 450
// swizzle reads, repeated components, and swizzled writes (v.xz = ..., v.yx = ...)

vec4 shade(vec2 p)
{
    vec4 v = vec4(p, p.yx * 0.5);
    v.xz = v.zx + vec2(0.1, 0.2);
    v.w = v.x * v.y;
    vec3 t = v.wzy * 2.0 - 1.0;
    v.yx = t.xx * vec2(0.3, 0.7);
    vec2 s = v.zw;
    s.y += t.z;
    v.zw = s.yx;
    return v.xyzw * 0.5 + v.wzyx.xxyy * 0.25;
}
