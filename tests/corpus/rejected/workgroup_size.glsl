#version 450
// The shader's own workgroup size clashes with the kernels': named as the shader's, not the wrapper's.
layout(local_size_x = 8) in;
float shade(float x) { return x; }
