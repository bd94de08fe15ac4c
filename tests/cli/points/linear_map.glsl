// A linear map of a varying vector by a deterministic matrix built from the second parameter.
vec2 shade(vec2 p, vec4 c) { mat2 m = mat2(c.x, c.y, c.z, c.w); return m * p; }
