#version 450
// 1,500 sines unroll to 9,000 instructions, well within --max-unrolled, but each sine's
// band-limited code (the truncated Gaussian on a bounded range, inlined) is about 120
// instructions: refused while the band-limited code is written, before the inliner, the
// validator and the driver see it (lavapipe takes minutes on 150,000 instructions).
float shade(vec2 p) {
    float s = 0.0;
    for (int i = 0; i < 1500; ++i) s += sin(p.x * float(i));
    return s;
}
