#version 450
// A constant colour, COLOR (-DCOLOR=r,g,b, or one value for all three): images whose
// differences are known.
vec3 shade(vec2 p) { return vec3(COLOR); }
