// Included from uses_include.glsl.
float stripes(float x) { return step(0.5, fract(x * 0.1)); }
