#version 450
float shade(vec2 p) {
    return noise(p);
}
