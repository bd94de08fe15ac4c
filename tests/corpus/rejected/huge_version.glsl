// A version number past any integer type (found by fuzzing: it threw out of stoul).
#version 99999999999999999999
float shade(vec2 p) { return p.x; }
