#version 450
float shade(vec2 p) { return p.x; }
float shade(float x) { return x; }
