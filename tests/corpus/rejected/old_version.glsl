#version 330
float shade(vec2 p) { return p.x; }
