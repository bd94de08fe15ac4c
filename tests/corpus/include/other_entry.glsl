#version 450
// An entry function with another name, chosen with --entry.
float pattern(vec2 p) { return fract(p.x * 0.25) < 0.5 ? 1.0 : 0.0; }
