#version 450
int shade(vec2 p) { return int(p.x); }
