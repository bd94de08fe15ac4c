// The worked example of the clamped domain: exp(-x^2), whose argument is bounded above by 0.
float shade(float x) {
    return exp(-(x * x));
}
