#version 999
float shade(vec2 p) { return p.x; }
