#version 450
float shade() { return 1.0; }
