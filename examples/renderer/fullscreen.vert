#version 450

// One triangle that covers the whole viewport; no vertex buffers, positions come from
// gl_VertexIndex: (-1,-1), (3,-1), (-1,3) in normalized device coordinates.

layout(push_constant) uniform Size {
    vec2 size;  // framebuffer width and height in pixels
};

// Pixel position: (x + 0.5, y + 0.5) at the centre of pixel (x, y), row 0 at the top
// (Vulkan's framebuffer y points down, so the viewport {0, 0, W, H} needs no flip).
layout(location = 0) out vec2 p;

void main() {
    vec2 ndc = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2)) * 2.0 - 1.0;
    p = (ndc * 0.5 + 0.5) * size;
    gl_Position = vec4(ndc, 0.0, 1.0);
}
