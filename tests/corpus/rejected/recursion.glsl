#version 450
float odd(float x, int n);
float even(float x, int n) { return n == 0 ? x : odd(x * 0.5, n - 1); }
float odd(float x, int n) { return n == 0 ? -x : even(x + 1.0, n - 1); }
float shade(vec2 p) { return even(p.x, 4); }
