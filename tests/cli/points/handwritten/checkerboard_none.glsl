#version 450
// The flat checkerboard's mean grey, a hand-written stand-in for the scene: blc bench --methods
// tests/cli/points/handwritten/ takes it for checkerboard_none (DIR/SCENE.glsl).
float shade(vec2 p) { return 0.25; }
