#version 450
#line 4294967295
float shade(float x) { return y; }
