#version 450
// pow with a varying exponent has no rule: --fallback=mean evaluates it at the means, with Dorn's
// variance, the square of the mean standard deviation of its varying operands.
vec2 shade(vec2 p) { return vec2(pow(p.x, p.y), pow(3.0, p.y)); }
