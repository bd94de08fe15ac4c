#version 450
// log has a blc rule but none in Yang & Barnes' set.
float shade(float x) { return log(x); }
