#version 450
// A recursive function the entry never calls: GLSL refuses it anyway; blc names the calls.
float f(float x) { return x < 0.0 ? x : f(x - 1.0); }
float shade(float x) { return x; }
