#version 450
// local array written in one unrolled loop and read back in another

float shade(vec2 p)
{
    float samples[8];
    for (int i = 0; i < 8; ++i) {
        float t = float(i) / 7.0;
        samples[i] = sin((p.x + t) * 12.0) * cos((p.y - t) * 7.0);
    }
    float best = -1.0;
    float avg = 0.0;
    for (int i = 0; i < 8; ++i) {
        best = max(best, samples[i]);
        avg += samples[i] * 0.125;
    }
    return mix(avg, best, 0.3);
}
