#version 450
// Integer hashing of two cells' sum (a bit operation) has no band-limiting rule.
float shade(vec2 p) {
    int cell = int(floor(p.x)) + int(floor(p.y));
    return float((cell * 73) & 1);
}
