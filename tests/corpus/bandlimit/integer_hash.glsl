#version 450
// Integer hashing of a varying value has no band-limiting rule.
float shade(vec2 p) {
    int cell = int(floor(p.x));
    return float((cell * 73) & 1);
}
