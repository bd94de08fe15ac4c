// 2^32 + 450: read into 32 bits it was 450 and compiled.
#version 4294967746
float shade(vec2 p) { return p.x; }
