// x (2 - x) of x = p.x + p.y / 2: E = m (2 - m) - v, which taking the factors for independent
// misses by v (0.055 at the point of correlated.txt: 0.8225 against 0.8775).
float shade(vec2 p) { float x = p.x + 0.5 * p.y; return x * (2.0 - x); }
