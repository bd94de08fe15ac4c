#version 450
// Two inputs, either of which can be smoothed with --smooth.
float shade(vec2 p, float t) { return p.x + p.y + 3.0 * t; }
