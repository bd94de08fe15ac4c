#version 450
float pattern(vec2 p) { return p.x; }
