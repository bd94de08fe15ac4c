#version 450
// nested if/else two levels deep, computations in every arm

vec3 shade(vec2 p)
{
    vec3 col = vec3(0.0);
    if (p.x > 0.5) {
        float a = (p.x - 0.5) * 2.0;
        if (p.y > 0.5) {
            col = vec3(a, p.y, 0.2);
        } else {
            col = vec3(0.2, a * p.y, a);
        }
        col *= 0.9;
    } else {
        float b = p.x * 2.0;
        if (p.y > b) {
            col = vec3(b * b, 0.3, p.y);
        } else {
            float m = mix(b, p.y, 0.5);
            col = vec3(m, m * 0.5, 1.0 - m);
        }
        col += 0.05;
    }
    return col;
}
