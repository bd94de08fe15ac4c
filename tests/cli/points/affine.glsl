#version 450
// An entry whose results are easy to check by hand: a linear form and a product.
vec2 shade(vec2 p) { return vec2(p.x + 2.0 * p.y, p.x * p.y); }
