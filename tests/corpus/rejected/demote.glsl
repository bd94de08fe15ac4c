#version 450
#extension GL_EXT_demote_to_helper_invocation : require
float shade(vec2 p) {
    if (p.x < 0.0) demote;
    return p.x;
}
