// rules: mc:8
// The Monte Carlo rule drew the bool operands of == and != between comparisons as Gaussians,
// and wrote an invalid module (an internal error).
float shade(float x) { return (x < 0.5) == (x > -0.5) ? 1.0 : float((x < 0.25) != (x > 0.0)); }
