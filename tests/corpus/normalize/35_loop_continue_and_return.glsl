#version 450
// 'continue' skips the rest of a pass; a helper returns from inside its loop (a 'break' once
// merge-return has run), and an inner loop is left by 'break' in every pass of the outer one

float firstCrossing(float x)
{
    for (int i = 0; i < 6; ++i) {
        float level = 0.25 * float(i);
        if (sin(x + level) > 0.5) return level;
    }
    return 1.5;
}

float shade(vec2 p)
{
    float sum = 0.0;
    for (int i = 0; i < 5; ++i) {
        float s = sin(p.x * 0.7 + float(i));
        if (s < 0.0) continue;
        sum += s * cos(p.y * 0.3 * float(i + 1));
    }
    for (int j = 0; j < 3; ++j) {
        float x = p.y * 0.2 + float(j);
        for (int k = 0; k < 4; ++k) {
            if (x > 1.5) break;
            x = x * x + 0.1;
        }
        sum += 0.1 * x;
    }
    return sum * 0.25 + firstCrossing(p.x * 0.4 + p.y * 0.1);
}
