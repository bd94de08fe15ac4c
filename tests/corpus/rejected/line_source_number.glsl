#version 450
#line 10 7
float shade(float x) { return y; }
