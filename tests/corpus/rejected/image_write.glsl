#version 450
layout(set = 1, binding = 0, r32f) uniform writeonly image2D debugImage;
float shade(vec2 p) {
    imageStore(debugImage, ivec2(p), vec4(p.x));
    return p.x;
}
