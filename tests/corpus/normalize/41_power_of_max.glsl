#version 450
// Powers of a max that cuts its argument: a ridge sqrt(max(h, 0)) of a height that grows
// across the plane, and a glint pow(max(w, 0.3), 4) of a wave, which lies in [-1, 1]
// (docs/rules.md, "Powers of a max").

float shade(vec2 p)
{
    float wave = sin(p.x * 0.7) * cos(p.y * 0.5);
    float ridge = sqrt(max(0.01 * p.x - 1.0 + 0.5 * wave, 0.0));
    float glint = pow(max(wave, 0.3), 4.0);
    return 0.1 + 0.5 * ridge + 0.8 * glint;
}
