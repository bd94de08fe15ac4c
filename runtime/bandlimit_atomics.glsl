// blc runtime: closed-form Gaussian moments of the atomic functions, compiled with every
// shader. Each function takes the mean m and variance v of its argument; `_mean` returns
// E[f(X)] and `_m2` returns E[f(X)^2] for X ~ N(m, v) (rules.md §2). All names start with blc_.
// This file grows with the rule table; for now it holds the trigonometric pair.

float blc_sin_mean(float m, float v) { return sin(m) * exp(-0.5 * v); }
float blc_sin_m2(float m, float v) { return 0.5 - 0.5 * cos(2.0 * m) * exp(-2.0 * v); }
float blc_cos_mean(float m, float v) { return cos(m) * exp(-0.5 * v); }
float blc_cos_m2(float m, float v) { return 0.5 + 0.5 * cos(2.0 * m) * exp(-2.0 * v); }
