#version 450
// 100,000 iterations: refused from the trip count before unrolling (which took minutes).
float shade(float x) {
    float s = 0.0;
    for (int i = 0; i < 100000; ++i) s += sin(x * float(i));
    return s;
}
