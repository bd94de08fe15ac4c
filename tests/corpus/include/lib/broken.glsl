// An include with a type error on line 4.

float broken(float x) {
    return x + vec2(1.0);
}
