#version 450
// A fragment shader written by hand around blc's GLSL function of shaders/default.glsl
// (blc compile shaders/default.glsl --emit glsl -o default_bl.glsl): the function is included as
// it is and called with the pixel footprint of the interpolated position.
#extension GL_GOOGLE_include_directive : require
#include "default_bl.glsl"

layout(location = 0) in vec2 pixel;  // the pixel position, interpolated
layout(location = 0) out vec4 color;

void main() {
    vec2 footprint = 0.25 * (dFdx(pixel) * dFdx(pixel) + dFdy(pixel) * dFdy(pixel));
    color = vec4(shade_bl(pixel, footprint), 1.0);
}
