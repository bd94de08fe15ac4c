// blc runtime: the moments of the atomic functions for a Gaussian argument X ~ N(m, v), in
// GLSL, linked into band-limited shaders and inlined there. Each `blc_<f>_moments` returns
// vec2(E[f(X)], Var[f(X)]). Every function returns f(m) and a variance of exactly 0 when v is 0,
// so that a band-limited shader given zero variance computes the original shader. All names
// start with blc_. The mathematics: docs/rules.md, sections 2, 5 and 6, and docs/correlation.md.

const float BLC_PI = 3.14159265358979;
const float BLC_SQRT_HALF = 0.707106781186548;
const float BLC_INV_SQRT_2PI = 0.398942280401433;
const float BLC_SQRT_2_OVER_PI = 0.797884560802865;

// erfc(x) e^(x^2) for x >= 0: Abramowitz & Stegun 7.1.26's polynomial, whose erfc is within
// 1.5e-7 absolutely.
float blc_erfc_factor(float x) {
    float t = 1.0 / (1.0 + 0.3275911 * x);
    return t * (0.254829592 +
                t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429))));
}

// erfc(x) for x >= 0.
float blc_erfc_nonnegative(float x) { return blc_erfc_factor(x) * exp(-x * x); }

// The standard normal distribution function, computed from the near tail for precision there.
float blc_normal_cdf(float z) {
    float tail = 0.5 * blc_erfc_nonnegative(abs(z) * BLC_SQRT_HALF);
    return z < 0.0 ? tail : 1.0 - tail;
}

// vec2(the mass beyond |z|, the density at z) of the standard normal, one exp for both: the
// ends of the periods that the periodic rules below sum over.
vec2 blc_normal_tail_density(float z) {
    float x = abs(z) * BLC_SQRT_HALF;
    float e = exp(-x * x);
    return vec2(0.5 * blc_erfc_factor(x) * e, BLC_INV_SQRT_2PI * e);
}

// Phi(beta) - Phi(alpha) from the masses beyond |alpha| and |beta|, from the near tails.
float blc_mass_between(float alpha, float beta, float tailAlpha, float tailBeta) {
    if (alpha > 0.0) return tailAlpha - tailBeta;
    if (beta < 0.0) return tailBeta - tailAlpha;
    return 1.0 - tailAlpha - tailBeta;
}

float blc_normal_pdf(float z) { return BLC_INV_SQRT_2PI * exp(-0.5 * z * z); }

// P(D > 0) (strict) or P(D >= 0) for D ~ N(d, s^2); at s = 0 the comparison itself, and so for
// an infinite or NaN d (inf / inf was a NaN where inf - inf came out of a mean at infinity; a NaN
// compares false, as in the original).
float blc_probability_positive(float d, float s, bool strict) {
    if (s <= 0.0 || !(abs(d) <= 3.4e38)) return (strict ? d > 0.0 : d >= 0.0) ? 1.0 : 0.0;
    return blc_normal_cdf(d / s);
}

// A probability p as a Bernoulli value's moments.
vec2 blc_bernoulli(float p) { return vec2(p, p * (1.0 - p)); }

// A comparison of normals: P(D > 0) or P(D >= 0) for D ~ N(d, s^2), as a Bernoulli value.
vec2 blc_comparison_moments(float d, float s, bool strict) {
    return blc_bernoulli(blc_probability_positive(d, s, strict));
}

// step(edge, x) for D = x - edge ~ N(d, s^2): P(D >= 0) as a Bernoulli value; at s = 0 GLSL's
// step itself, 0 where x < edge and 1 elsewhere (1 for a NaN x, as the original gives).
vec2 blc_step_moments(float d, float s) {
    return blc_bernoulli(s <= 0.0 ? (d < 0.0 ? 0.0 : 1.0) : blc_normal_cdf(d / s));
}

// select(c, a, b) with P(c) = p: the mixture of a and b.
vec2 blc_mixture(float p, float ma, float va, float mb, float vb) {
    if (p >= 1.0) return vec2(ma, va);
    if (p <= 0.0) return vec2(mb, vb);
    float mean = p * ma + (1.0 - p) * mb;
    // The second moment less the mean's square, without their cancellation at a large mean.
    float gap = ma - mb;
    return vec2(mean, p * va + (1.0 - p) * vb + p * (1.0 - p) * gap * gap);
}

// Moments from a mean and a second moment: the variance never negative, 0 when v is 0.
vec2 blc_from_second_moment(float mean, float second, float v) {
    return vec2(mean, v == 0.0 ? 0.0 : max(second - mean * mean, 0.0));
}

vec2 blc_sin_moments(float m, float v) {
    if (v == 0.0) return vec2(sin(m), 0.0);
    float mean = sin(m) * exp(-0.5 * v);
    return blc_from_second_moment(mean, 0.5 - 0.5 * cos(2.0 * m) * exp(-2.0 * v), v);
}

vec2 blc_cos_moments(float m, float v) {
    if (v == 0.0) return vec2(cos(m), 0.0);
    float mean = cos(m) * exp(-0.5 * v);
    return blc_from_second_moment(mean, 0.5 + 0.5 * cos(2.0 * m) * exp(-2.0 * v), v);
}

// Log-normal moments; the variance is computed as mean^2 (e^v - 1) to avoid cancellation.
// Saturated at the largest float, where a huge v would overflow (0 * inf is kept from the
// variance of a vanishing mean).
vec2 blc_exp_moments(float m, float v) {
    if (v == 0.0) return vec2(exp(m), 0.0);
    float mean = min(exp(m + 0.5 * v), 3.4e38);
    return vec2(mean, mean == 0.0 ? 0.0 : min(mean * mean * (exp(v) - 1.0), 3.4e38));
}

// exp(k X^2) for X ~ N(m, v), exactly: the Gaussian integral E[e^(c X^2)] = e^(c m^2 / d) /
// sqrt(d), d = 1 - 2 c v, at c = k for the mean; infinite (the largest float) where d <= 0, a
// positive k against a variance of 1 / 2k or more. m / sqrt(d) first, so that a mean and a
// variance at the largest floats give 0, not inf / inf.
float blc_exp_square_mean(float m, float v, float c) {
    float d = 1.0 - 2.0 * c * v;
    if (!(d > 0.0)) return 3.4e38;
    float t = m / sqrt(d);
    return min(exp(c * t * t) / sqrt(d), 3.4e38);
}
// The variance as E[f]^2 (R - 1), R = E[f^2] / E[f]^2, without the cancellation of
// E[f^2] - E[f]^2 at small v (6% at v = 1e-6): with a = -2 k v, d1 = 1 + a, d2 = 1 + 2a,
// log R = log d1 - log(d2) / 2 + 4 k^2 m^2 v / (d1 d2), whose first two terms are a^2 / 2 - a^3
// + 7 a^4 / 4 below |a| = 1e-3; expm1 by its series below 1e-3. Held to E[f^2].
vec2 blc_exp_square_moments(float m, float v, float k) {
    if (v == 0.0) return vec2(exp(k * m * m), 0.0);
    float mean = blc_exp_square_mean(m, v, k);
    float a = -2.0 * k * v;
    if (!(1.0 + 2.0 * a > 0.0)) return vec2(mean, 3.4e38);
    float logs = abs(a) < 1e-3 ? a * a * (0.5 - a + 1.75 * a * a)
                               : log(1.0 + a) - 0.5 * log(1.0 + 2.0 * a);
    float t = m / sqrt(1.0 + a);  // 4 k^2 m^2 v / (d1 d2) = 2 (-k) a t^2 / d2
    float y = logs + 2.0 * (-k) * a * t * t / (1.0 + 2.0 * a);
    float excess = abs(y) < 1e-3 ? y * (1.0 + y * (0.5 + y / 6.0)) : exp(min(y, 88.0)) - 1.0;
    float second = blc_exp_square_mean(m, v, 2.0 * k);
    return vec2(mean, mean > 0.0 ? min(mean * mean * excess, second) : 0.0);
}
// The slope Cov(f(X), X) / v = E[f'(X)] = 2 k m E[f] / d (Stein's lemma).
float blc_exp_square_slope(float m, float v, float k) {
    float d = 1.0 - 2.0 * k * v;
    if (v == 0.0 || !(d > 0.0)) return 0.0;
    return 2.0 * k * (m / d) * blc_exp_square_mean(m, v, k);
}

vec2 blc_abs_moments(float m, float v) {
    if (v == 0.0) return vec2(abs(m), 0.0);
    float s = sqrt(v);
    float mean = m * (1.0 - 2.0 * blc_normal_cdf(-m / s)) + s * BLC_SQRT_2_OVER_PI * exp(-0.5 * m * m / v);
    return blc_from_second_moment(mean, m * m + v, v);
}

vec2 blc_sign_moments(float m, float v) {
    if (v == 0.0) return vec2(sign(m), 0.0);
    float mean = 2.0 * blc_normal_cdf(m / sqrt(v)) - 1.0;
    return vec2(mean, max(1.0 - mean * mean, 0.0));
}

// Phi(beta) - Phi(alpha), from the side of the tails so that no digits cancel there.
float blc_normal_mass(float alpha, float beta) {
    if (alpha > 0.0) return blc_normal_cdf(-alpha) - blc_normal_cdf(-beta);
    return blc_normal_cdf(beta) - blc_normal_cdf(alpha);
}

// |X| < c for X ~ N(m, s^2): P(-c < X < c) as a Bernoulli value (a band, a box's side); at s = 0
// the comparison itself, strict or not.
vec2 blc_inside_moments(float m, float s, float c, bool strict) {
    if (s <= 0.0) return vec2((strict ? abs(m) < c : abs(m) <= c) ? 1.0 : 0.0, 0.0);
    if (!(c > 0.0)) return vec2(0.0);
    return blc_bernoulli(
        blc_normal_mass(clamp((-c - m) / s, -40.0, 40.0), clamp((c - m) / s, -40.0, 40.0)));
}

// e^(x^2) erfc(x) for x >= 0 to a relative error below 1.2e-7 for every x, where A & S's
// absolute 1.5e-7 is up to 4% of a far tail: t exp(P(t)) with t = 1 / (1 + x / 2) and P the
// Chebyshev fit of Press et al., Numerical Recipes, 6.2 (erfcc). Twice the cost, so only where
// a tail's mass is amplified: the truncated moments of blc_polynomial_integral and the
// truncated means of blc_truncated_normal_mean.
float blc_scaled_erfc(float x) {
    float t = 1.0 / (1.0 + 0.5 * x);
    float p = -1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418 +
              t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587 +
              t * (-0.82215223 + t * 0.17087277))))))));
    return t * exp(p);
}
float blc_erfc_relative(float x) { return blc_scaled_erfc(x) * exp(-x * x); }

// Phi(beta) - Phi(alpha) to the relative precision of blc_erfc_relative, from the side of the
// tails (each end's tail once: the function is inlined at every call).
float blc_normal_mass_relative(float alpha, float beta) {
    float a = blc_erfc_relative(abs(alpha) * BLC_SQRT_HALF);
    float b = blc_erfc_relative(abs(beta) * BLC_SQRT_HALF);
    if (alpha > 0.0) return 0.5 * (a - b);
    if (beta < 0.0) return 0.5 * (b - a);
    return 1.0 - 0.5 * (a + b);
}

// The integral over [a, b) of p(x) times the N(m, s^2) density, for the polynomial
// p(x) = c0 + c1 x + ... + c6 x^6. Over an interval narrower than s the integrand is smooth
// and 5-point Gauss-Legendre is exact to float precision. Otherwise p is expanded about c, the
// point of [a, b] nearest m, as x = c + s w with w = z - z_c: the sum of its coefficients in w
// times the truncated moments K_n = int w^n phi(z) over [alpha, beta], by the recursion
// K_n = (n - 1) K_{n-2} - z_c K_{n-1} + (alpha - z_c)^{n-1} phi(alpha) - (beta - z_c)^{n-1} phi(beta)
// (one that would cancel on narrow intervals). About c, not m, the coefficients stay of the
// size of p on [a, b] where m lies far outside it; the recursion still amplifies K_0's error
// about |z_c|^n, hence its relative precision (docs/rules.md, "clamp and smoothstep"). Infinite
// ends are allowed.
float blc_polynomial_integral(float c[7], float m, float s, float a, float b) {
    if (s <= 0.0) {
        float p = c[6];
        for (int i = 5; i >= 0; --i) p = p * m + c[i];
        return (a <= m && m < b) ? p : 0.0;
    }
    // Beyond 40 standard deviations the density is 0 in float: clamping keeps 0 * inf away.
    float alpha = clamp((a - m) / s, -40.0, 40.0);
    float beta = clamp((b - m) / s, -40.0, 40.0);
    if (beta - alpha < 1.0) {
        const float nodes[5] = float[5](-0.906179846, -0.538469310, 0.0, 0.538469310, 0.906179846);
        const float weights[5] = float[5](0.236926885, 0.478628670, 0.568888889, 0.478628670, 0.236926885);
        float half_width = 0.5 * (beta - alpha);
        float centre = 0.5 * (alpha + beta);
        float total = 0.0;
        for (int k = 0; k < 5; ++k) {
            float z = centre + half_width * nodes[k];
            float x = m + s * z;
            float p = c[6];
            for (int i = 5; i >= 0; --i) p = p * x + c[i];
            total += weights[k] * p * blc_normal_pdf(z);
        }
        return total * half_width;
    }
    float pa = blc_normal_pdf(alpha);
    float pb = blc_normal_pdf(beta);
    float zc = clamp(0.0, alpha, beta);
    float xc = m + s * zc;
    // Coefficients of p(xc + s w) in w: d_n = s^n sum_i c_i binom(i, n) xc^(i-n).
    float d[7];
    for (int n = 0; n < 7; ++n) {
        float sum = 0.0;
        float binomial = 1.0;  // binom(i, n), starting at i = n
        float power = 1.0;     // xc^(i - n)
        for (int i = n; i < 7; ++i) {
            sum += c[i] * binomial * power;
            binomial = binomial * float(i + 1) / float(i + 1 - n);
            power *= xc;
        }
        d[n] = sum * pow(s, float(n));
    }
    float wa = alpha - zc;
    float wb = beta - zc;
    float previous = blc_normal_mass_relative(alpha, beta);  // K_0
    float current = pa - pb - zc * previous;        // K_1
    float total = d[0] * previous + d[1] * current;
    float aPower = 1.0;  // wa^(n-1), starting at n = 2
    float bPower = 1.0;
    for (int n = 2; n < 7; ++n) {
        aPower *= wa;
        bPower *= wb;
        float next = float(n - 1) * previous - zc * current + aPower * pa - bPower * pb;
        total += d[n] * next;
        previous = current;
        current = next;
    }
    return total;
}

// clamp(X, lo, hi) exactly: the two ends' probabilities and the identity's clamped moments.
vec2 blc_clamp_moments(float m, float v, float lo, float hi) {
    if (v == 0.0) return vec2(clamp(m, lo, hi), 0.0);
    float s = sqrt(v);
    float below = blc_normal_cdf((lo - m) / s);
    float above = 1.0 - blc_normal_cdf((hi - m) / s);
    float identity[7] = float[7](0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    float square[7] = float[7](0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0);
    float mean = lo * below + hi * above + blc_polynomial_integral(identity, m, s, lo, hi);
    float second = lo * lo * below + hi * hi * above + blc_polynomial_integral(square, m, s, lo, hi);
    return blc_from_second_moment(mean, second, v);
}

// smoothstep(e0, e1, X) exactly: the clamped cubic 3t^2 - 2t^3 of t = (X - e0) / (e1 - e0).
vec2 blc_smoothstep_moments(float e0, float e1, float m, float v) {
    if (v == 0.0) return vec2(smoothstep(e0, e1, m), 0.0);
    float scale = 1.0 / (e1 - e0);
    float mt = (m - e0) * scale;
    float st = sqrt(v) * abs(scale);
    // All the mass beyond one end (8 standard deviations): the polynomial's partial moments
    // would take powers of a huge mean to inf * 0.
    if (mt - 1.0 > 8.0 * st) return vec2(1.0, 0.0);
    if (-mt > 8.0 * st) return vec2(0.0, 0.0);
    float above = 1.0 - blc_normal_cdf((1.0 - mt) / st);
    float cubic[7] = float[7](0.0, 0.0, 3.0, -2.0, 0.0, 0.0, 0.0);
    float sextic[7] = float[7](0.0, 0.0, 0.0, 0.0, 9.0, -12.0, 4.0);
    float mean = above + blc_polynomial_integral(cubic, mt, st, 0.0, 1.0);
    float second = above + blc_polynomial_integral(sextic, mt, st, 0.0, 1.0);
    return blc_from_second_moment(mean, second, v);
}

// The periodic rules below integrate over the periods near m where s < 1/8 of a period: those
// within 6 s of m, at most 3 (the mass beyond is below 2e-9 and left out: the window's own ends
// take no tail, -40 and 40 deviations stand for them), each integer within taking its tail and
// density from one exp, shared by the periods it separates. Wider, by Fourier series whose
// harmonic n is damped by q^(n^2), q = exp(-2 pi^2 v) <= 0.74: below 3e-9 beyond n = 7, and
// summed only while above 1e-9. Each such loop ends when no point of a SIMD group needs another
// term: lavapipe runs every branch for all of them, a loop only while one is in it
// (docs/architecture.md, "Cost on lavapipe").

// (cos, sin) of the sum of two angles given as (cos, sin): the harmonics' phases by recurrence.
vec2 blc_angle_sum(vec2 a, vec2 b) { return vec2(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x); }

// Over one period, tau = X - k in [0, 1) for tau ~ N(mu, s^2), s < 1/8: vec3(E[x 1],
// E[x^2 1], E[x^4 1]) with x = a tau + b = c + d z (c = a mu + b, d = a s), from the truncated
// moments I_n of z over [alpha, beta], I_n = (n - 1) I_{n-2} + alpha^(n-1) phi(alpha) -
// beta^(n-1) phi(beta); `lower` and `upper` are blc_normal_tail_density at the ends. The
// interval is at least 1 / s > 8 standard deviations wide where it is whole, so the recursion
// keeps its digits; |c| stays within |a| (1 + 6 s) + |b|.
vec3 blc_affine_fract_piece(float c, float d, float alpha, float beta, vec2 lower, vec2 upper) {
    float pa = lower.y;
    float pb = upper.y;
    float i0 = blc_mass_between(alpha, beta, lower.x, upper.x);
    float i1 = pa - pb;
    float i2 = i0 + alpha * pa - beta * pb;
    float i3 = 2.0 * i1 + alpha * alpha * pa - beta * beta * pb;
    float i4 = 3.0 * i2 + alpha * alpha * alpha * pa - beta * beta * beta * pb;
    float c2 = c * c;
    float d2 = d * d;
    return vec3(c * i0 + d * i1, c2 * i0 + 2.0 * c * d * i1 + d2 * i2,
                c2 * c2 * i0 + 4.0 * c2 * c * d * i1 + 6.0 * c2 * d2 * i2 + 4.0 * c * d2 * d * i3 +
                    d2 * d2 * i4);
}

// vec4(E[x], E[x^2], E[x^4], the comb sum_k G(k) of the density at the integers) for
// x = a fract(X) + b, X ~ N(m, s^2), s < 1/8, f = fract(m): over the periods [k, k + 1) that
// m +- 6 s reaches, each by blc_affine_fract_piece, the integers within (at most two) where they
// meet.
vec4 blc_affine_fract_window(float f, float s, float a, float b) {
    float first = floor(f - 6.0 * s);
    float last = floor(f + 6.0 * s);
    vec3 sums = vec3(0.0);
    float comb = 0.0;
    float k = first;
    float z = -40.0;  // the current period's lower end, in standard deviations
    vec2 end = vec2(0.0);
    for (int i = 0; i < 2 && k < last; ++i) {
        float zNext = (k + 1.0 - f) / s;
        vec2 next = blc_normal_tail_density(zNext);
        sums += blc_affine_fract_piece(a * (f - k) + b, a * s, z, zNext, end, next);
        comb += next.y / s;
        k += 1.0;
        z = zNext;
        end = next;
    }
    sums += blc_affine_fract_piece(a * (f - k) + b, a * s, z, 40.0, end, vec2(0.0));
    return vec4(sums, comb);
}

// E[fract X], E[fract(X)^2] and the comb sum_k G(k) of the density at the integers, exactly up
// to float rounding and truncation. For small s, over the unit intervals near m
// (blc_affine_fract_window with x = fract X). Else by the Fourier series
// fract x = 1/2 - sum sin(2 pi k x) / (pi k), fract^2 x = 1/3 + sum cos(2 pi k x) / (pi k)^2 -
// sin(2 pi k x) / (pi k), each harmonic damped by exp(-2 pi^2 k^2 v).
vec3 blc_fract_terms(float m, float v) {
    float f = fract(m);  // fract(X) = fract(X - floor(m)): keeps the sums near 0
    float s = sqrt(v);
    if (s < 0.125) {
        vec4 w = blc_affine_fract_window(f, s, 1.0, 0.0);
        return vec3(w.xy, w.w);
    }
    // Harmonics by recurrence: sin and cos of k phase by the angle sum, the damping q^(k^2) by
    // q^((k+1)^2) = q^(k^2) q^(2k+1).
    vec2 phase1 = vec2(cos(2.0 * BLC_PI * f), sin(2.0 * BLC_PI * f));
    vec2 phase = phase1;  // cos and sin of k times the first
    float q = exp(-2.0 * BLC_PI * BLC_PI * v);
    float damping = q;
    float step = q * q * q;  // q^(2k+1) for k = 1
    float mean = 0.5;
    float second = 1.0 / 3.0;
    float comb = 1.0;
    for (int k = 1; k <= 7 && damping > 1e-9; ++k) {
        float pk = BLC_PI * float(k);
        mean -= phase.y * damping / pk;
        second += (phase.x / (pk * pk) - phase.y / pk) * damping;
        comb += 2.0 * phase.x * damping;
        phase = blc_angle_sum(phase, phase1);
        damping *= step;
        step *= q * q;
    }
    return vec3(mean, second, comb);
}

// Whether X ~ N(m, v) stays in one unit interval [k, k + 1) but for a mass below 1e-15 (8
// standard deviations): there floor X is the constant k and fract X = X - k, exactly in float.
// The 16 deviations must be narrower than the interval: beyond 2^24 m +- 8 s rounds to m (at
// m = 1e30, v = 1e30 fract X had come out as X - k, of variance 1e30).
bool blc_within_one_interval(float m, float v) {
    float s = sqrt(v);
    return 16.0 * s < 1.0 && floor(m - 8.0 * s) == floor(m + 8.0 * s);
}

vec2 blc_fract_moments(float m, float v) {
    if (v == 0.0) return vec2(fract(m), 0.0);
    if (blc_within_one_interval(m, v)) return vec2(fract(m), v);
    vec3 t = blc_fract_terms(m, v);
    return blc_from_second_moment(t.x, t.y, v);
}

// floor X = X - fract X; Cov(X, fract X) = v E[fract'(X)] = v (1 - sum_k G(k)) by Stein's lemma.
// Within one interval the floor is exactly constant, with no variance: a value computed from it
// (mod(floor(a) + floor(b), 2.0), say) is then exact too, where a rounding residue taken for a
// variance would put a Gaussian across the next jump.
vec2 blc_floor_moments(float m, float v) {
    if (v == 0.0 || blc_within_one_interval(m, v)) return vec2(floor(m), 0.0);
    vec3 t = blc_fract_terms(m, v);
    float fractVariance = max(t.y - t.x * t.x, 0.0);
    float covariance = v * (1.0 - t.z);
    return vec2(m - t.x, max(v + fractVariance - 2.0 * covariance, 0.0));
}

// Clark's max(A, B) for Gaussians whose difference has the standard deviation s > 0.
vec2 blc_clark_max(float ma, float va, float mb, float vb, float s) {
    float alpha = (ma - mb) / s;
    float pa = blc_normal_cdf(alpha);
    float density = blc_normal_pdf(alpha);
    float mean = ma * pa + mb * (1.0 - pa) + s * density;
    float second = (ma * ma + va) * pa + (mb * mb + vb) * (1.0 - pa) + (ma + mb) * s * density;
    return vec2(mean, max(second - mean * mean, 0.0));
}

// Clark's max is homogeneous, max(A / k, B / k) = max(A, B) / k for k > 0: operands beyond 1e18
// (whose squares and sums of variances overflow) are taken at the scale k of the largest of
// them, and the result scaled back (dividing by k, as 1 / k can be below the normal floats).
float blc_max_scale(float ma, float va, float mb, float vb) {
    float size = max(max(abs(ma), abs(mb)), sqrt(max(va, vb)));
    return size > 1e18 ? size : 1.0;
}

// Clark's max of Gaussians of covariance c, at any size: the mean within the floats and the
// variance held to the largest float.
vec2 blc_scaled_clark_max(float ma, float va, float mb, float vb, float c) {
    float k = blc_max_scale(ma, va, mb, vb);
    ma /= k;
    mb /= k;
    va = va / k / k;
    vb = vb / k / k;
    c = c / k / k;
    float s = sqrt(max(va + vb - 2.0 * c, 0.0));
    // Where s is 0, A - B is a constant and the larger is the maximum.
    vec2 r = s == 0.0 ? (ma >= mb ? vec2(ma, va) : vec2(mb, vb)) : blc_clark_max(ma, va, mb, vb, s);
    // E max(A, B) >= max(E A, E B), which the formula's rounding can miss: max(w - 0.2, 0) far
    // below its cut came out -1e-23, and sqrt's rule of it NaN.
    return vec2(max(r.x, max(ma, mb)) * k, min(r.y * k * k, 3.4028235e38));
}

// max(A, B) of independent Gaussians exactly (Clark 1961); min(a, b) = -max(-a, -b).
vec2 blc_max_moments(float ma, float va, float mb, float vb) {
    return va + vb == 0.0 ? vec2(max(ma, mb), 0.0) : blc_scaled_clark_max(ma, va, mb, vb, 0.0);
}

// The box average of x^q over [m - r, m + r], 0 < r < m.
float blc_box_power(float m, float r, float q) {
    if (q == -1.0) return log((m + r) / (m - r)) / (2.0 * r);
    return (pow(m + r, q + 1.0) - pow(m - r, q + 1.0)) / (2.0 * r * (q + 1.0));
}

// x^q for a constant q, by Yang & Barnes' box kernel of the same variance, narrowed to stay
// clear of the singularity at 0: half-width sqrt(3 t), t = min(v, (d / 2)^2), d = |m| for q < 0,
// max(m, 0) otherwise. Where the box is narrow against m, its second-order Taylor form avoids the
// cancellation of the difference of powers.
vec2 blc_power_moments(float m, float v, float q) {
    if (v == 0.0) return vec2(pow(m, q), 0.0);
    // An integer power of a negative mean, by symmetry: (-x)^q = (-1)^q x^q.
    float sign = 1.0;
    if (m < 0.0 && q == floor(q)) {
        sign = mod(q, 2.0) == 0.0 ? 1.0 : -1.0;
        m = -m;
    }
    if (isinf(m)) return vec2(sign * pow(m, q), 0.0);  // 0 or inf: no kernel spans it
    float d = q < 0.0 ? abs(m) : max(m, 0.0);
    float t = min(v, 0.25 * d * d);
    // sqrt(3 t) <= 0.866 d, but not in float once t is denormal: keep the box off the pole.
    float r = min(sqrt(3.0 * t), 0.8660254 * d);
    float base = pow(m, q);
    if (r == 0.0) return vec2(sign * base, 0.0);  // at the pole: no room for a kernel
    if (r < 0.05 * d) {
        // Relative to m^q, so that nothing overflows near the pole: E = m^q (1 + e1),
        // E[x^2q] = m^2q (1 + e2), Var = m^2q (e2 - 2 e1 - e1^2).
        float relative = t / m / m;
        float e1 = 0.5 * q * (q - 1.0) * relative;
        float e2 = q * (2.0 * q - 1.0) * relative;
        float spread = abs(base) * sqrt(max(e2 - 2.0 * e1 - e1 * e1, 0.0));
        spread = min(spread, 1.8e19);  // the variance saturates at the largest float
        return vec2(sign * base * (1.0 + e1), spread * spread);
    }
    // Saturated at the largest float: the box's far end can overflow where m^q does not.
    float mean = clamp(blc_box_power(m, r, q), 0.0, 3.4e38);
    float second = min(blc_box_power(m, r, 2.0 * q), 3.4e38);
    return blc_from_second_moment(sign * mean, second, v);
}

vec2 blc_sqrt_moments(float m, float v) {
    return v == 0.0 ? vec2(sqrt(m), 0.0) : blc_power_moments(m, v, 0.5);
}

vec2 blc_inversesqrt_moments(float m, float v) {
    return v == 0.0 ? vec2(inversesqrt(m), 0.0) : blc_power_moments(m, v, -0.5);
}

// log x by the same narrowed box: the antiderivatives x log x - x and x log^2 x - 2 x log x + 2x.
vec2 blc_log_moments(float m, float v) {
    if (v == 0.0) return vec2(log(m), 0.0);
    // In units of m, log X = log m + log(X / m), so that nothing overflows at the largest floats:
    // X / m has mean 1 and variance u = v / m^2, the box's half-width over m is r.
    float u = m > 0.0 ? min(v / m / m, 0.25) : 0.0;  // not v / (m * m), which underflows
    // sqrt(3 u) <= 0.866, but not in float once u is denormal: keep the box off the pole.
    float r = min(sqrt(3.0 * u), 0.8660254);
    if (r <= 0.0) return vec2(log(m), 0.0);
    float lm = log(m);
    // The box's Taylor form: E = log m - u / 2, Var = u + 1.4 u^2 (from the box's
    // E d^4 = 1.8 t^2), the variance directly: log^2 m - E^2 would cancel.
    if (r < 0.05) return vec2(lm - 0.5 * u, u * (1.0 + 1.4 * u));
    float hi = 1.0 + r;
    float lo = 1.0 - r;
    float lhi = log(hi);
    float llo = log(lo);
    float mean = (hi * lhi - lo * llo) / (2.0 * r) - 1.0;
    float second = (hi * (lhi * lhi - 2.0 * lhi + 2.0) - lo * (llo * llo - 2.0 * llo + 2.0)) / (2.0 * r);
    return vec2(lm + mean, max(second - mean * mean, 0.0));
}

// ---- Yang & Barnes 2018 (the yb18 and dorn rule sets) ---------------------------------------

// For y = X - floor(m), whose mean a = fract(m) is in [0, 1): E[fract y], E[fract^2 y] and
// E[y fract y] under Yang & Barnes' tent kernel of half-width w = sqrt(6 v), which has the
// Gaussian's variance. (Shifting by floor(m) keeps the antiderivatives small; fract repeats.)
// A tent narrower than 1 spans at most one jump, at k = 0 or 1: there
// fract(a + t) = a + t + c0 - [t >= k - a], with the tent's probability and first moment above
// the jump in closed form. Wider tents go through the second antiderivatives: the average is
// (G(a + w) - 2 G(a) + G(a - w)) / w^2. Beyond w = 1e3 the averages are their limits to float
// precision (and the antiderivatives would overflow).
vec3 blc_tent_fract_terms(float a, float v) {
    float w = sqrt(6.0 * v);
    if (w > 1e3) return vec3(0.5, 1.0 / 3.0, 0.5 * a);
    if (w < 0.5) {
        float k = a - w < 0.0 ? 0.0 : 1.0;
        if (a - w >= 0.0 && a + w <= 1.0) return vec3(a, a * a + v, a * a + v);  // no jump
        float d = k - a;
        float c0 = d <= 0.0 ? 1.0 : 0.0;
        float u = d / w;
        float above = u >= 0.0 ? 0.5 * (1.0 - u) * (1.0 - u) : 1.0 - 0.5 * (1.0 + u) * (1.0 + u);
        float firstAbove = w / 6.0 - d * d / (2.0 * w) + abs(d) * d * d / (3.0 * w * w);
        float c = c0 - above;                       // E[c]
        float c2 = c0 + above * (1.0 - 2.0 * c0);  // E[c^2]
        float tc = -firstAbove;                     // E[t c]
        return vec3(a + c, a * a + v + 2.0 * (a * c + tc) + c2, a * a + v + a * c + tc);
    }
    vec3 sum = vec3(0.0);
    for (int i = -1; i <= 1; ++i) {
        float y = a + float(i) * w;
        float n = floor(y);
        float f = y - n;
        float whole = 0.5 * (n - 1.0) * n + f * n;  // the integral of floor from 0 to y
        vec3 g = vec3(0.5 * whole + n / 6.0 + f * f * f / 6.0,
                      whole / 3.0 + n / 12.0 + f * f * f * f / 12.0,
                      n * n * n / 12.0 + f * (0.25 * n * (n - 1.0) + n / 3.0) + n * f * f * f / 6.0 +
                          f * f * f * f / 12.0);
        sum += (i == 0 ? -2.0 : 1.0) * g;
    }
    return sum / (w * w);
}

vec2 blc_yb18_fract_moments(float m, float v) {
    if (v == 0.0) return vec2(fract(m), 0.0);
    vec3 t = blc_tent_fract_terms(fract(m), v);
    return blc_from_second_moment(t.x, t.y, v);
}

// floor X = floor(m) + y - fract y. Yang & Barnes' code takes E[y] for E[y^2] in the second
// moment; here E[y^2] = a^2 + v.
vec2 blc_yb18_floor_moments(float m, float v) {
    if (v == 0.0) return vec2(floor(m), 0.0);
    float a = fract(m);
    vec3 t = blc_tent_fract_terms(a, v);
    float mean = a - t.x;
    float second = a * a + v - 2.0 * t.z + t.y;
    return vec2(floor(m) + mean, max(second - mean * mean, 0.0));
}

// clamp(X, lo, hi) as min(max(X, lo), hi), each by Clark's formula, the intermediate treated as
// Gaussian (so the paper composes them).
vec2 blc_yb18_clamp_moments(float m, float v, float lo, float hi) {
    if (v == 0.0) return vec2(clamp(m, lo, hi), 0.0);
    vec2 low = blc_max_moments(m, v, lo, 0.0);
    vec2 high = blc_max_moments(-low.x, low.y, -hi, 0.0);
    // Kept to what a value in [lo, hi] can have (the Gaussian intermediate can leave it, and
    // overflows for huge v): a mean inside, a variance at most (mean - lo)(hi - mean).
    float mean = clamp(-high.x, lo, hi);
    return vec2(mean, min(high.y, (mean - lo) * (hi - mean)));
}

// smoothstep(e0, e1, X) as the cubic 3t^2 - 2t^3 of t = clamp((X - e0) / (e1 - e0), 0, 1), with
// t treated as Gaussian: its raw moments up to the sixth.
vec2 blc_yb18_smoothstep_moments(float e0, float e1, float m, float v) {
    if (v == 0.0) return vec2(smoothstep(e0, e1, m), 0.0);
    float scale = 1.0 / (e1 - e0);
    vec2 t = blc_yb18_clamp_moments((m - e0) * scale, v * scale * scale, 0.0, 1.0);
    float u = t.x;
    float s = t.y;
    float u2 = u * u;
    float e2 = u2 + s;
    float e3 = u * (u2 + 3.0 * s);
    float e4 = u2 * u2 + 6.0 * u2 * s + 3.0 * s * s;
    float e5 = u * (u2 * u2 + 10.0 * u2 * s + 15.0 * s * s);
    float e6 = u2 * u2 * u2 + 15.0 * u2 * u2 * s + 45.0 * u2 * s * s + 15.0 * s * s * s;
    return blc_from_second_moment(3.0 * e2 - 2.0 * e3, 9.0 * e4 - 12.0 * e5 + 4.0 * e6, v);
}

// select(c, a, b) as c a + (1 - c) b for a condition of probability p, by the product rule: the
// condition a value of mean p and variance p (1 - p), independent of a and b, and the two
// products independent of each other.
vec2 blc_yb18_select_moments(float p, float ma, float va, float mb, float vb) {
    if (p >= 1.0) return vec2(ma, va);
    if (p <= 0.0) return vec2(mb, vb);
    float q = 1.0 - p;
    float c = p * q;  // the condition's variance
    float mean = p * ma + q * mb;
    return vec2(mean, p * p * va + (ma * ma + va) * c + q * q * vb + (mb * mb + vb) * c);
}

// ---- derived from the above -------------------------------------------------------------------

// ceil X = -floor(-X).
vec2 blc_ceil_moments(float m, float v) {
    if (v == 0.0) return vec2(ceil(m), 0.0);
    vec2 f = blc_floor_moments(-m, v);
    return vec2(-f.x, f.y);
}

// round X = floor(X + 1/2) but at the ties, which have no mass.
vec2 blc_round_moments(float m, float v) {
    return v == 0.0 ? vec2(round(m), 0.0) : blc_floor_moments(m + 0.5, v);
}

vec2 blc_roundeven_moments(float m, float v) {
    return v == 0.0 ? vec2(roundEven(m), 0.0) : blc_floor_moments(m + 0.5, v);
}

// exp2 X = exp(X ln 2), log2 X = log X / ln 2.
vec2 blc_exp2_moments(float m, float v) {
    const float ln2 = 0.693147180559945;
    return v == 0.0 ? vec2(exp2(m), 0.0) : blc_exp_moments(m * ln2, v * ln2 * ln2);
}

vec2 blc_log2_moments(float m, float v) {
    const float ln2 = 0.693147180559945;
    if (v == 0.0) return vec2(log2(m), 0.0);
    vec2 l = blc_log_moments(m, v);
    return vec2(l.x / ln2, l.y / (ln2 * ln2));
}

// atan X by its second-order Taylor expansion about the mean (approximate): atan' = 1 / (1 + m^2),
// atan'' = -2 m / (1 + m^2)^2.
vec2 blc_atan_moments(float m, float v) {
    if (v == 0.0) return vec2(atan(m), 0.0);
    float d = 1.0 / (1.0 + m * m);
    return vec2(atan(m) - (m * d) * (v * d), v * d * d);  // no inf * 0 for huge m
}

// ---- Li et al. 2020: the clamped domain (docs/rules.md §5) ---------------------------------------
// A value X of mean m and variance v whose range is [a, b] (an end may be infinite). A bound
// beyond 8 standard deviations of m changes nothing in float, and the functions below then give
// the Gaussian on the whole line.

bool blc_bounds_far(float m, float v, float a, float b) {
    float reach = 8.0 * sqrt(v);
    return m - a > reach && b - m > reach;
}

// For exp the moments E[e^X] and E[e^2X] are integrals of the density tilted to m + v and
// m + 2v: a bound 8 standard deviations from m can still hold most of their mass when v is large
// (m = -200, v = 400 has E[e^X] = 1 from around X = 200), so the tilted means must be clear too.
bool blc_exp_bounds_far(float m, float v, float a, float b) {
    return blc_bounds_far(m, v, a, b) && blc_bounds_far(m + 2.0 * v, v, a, b);
}

// The partial moments of N(m, v) over [a, b]: vec3(M0, M1, M2) with M0 = Phi(beta) - Phi(alpha),
// M1 = s (phi(alpha) - phi(beta)) and M2 = s^2 (M0 + alpha phi(alpha) - beta phi(beta)), that is
// the integrals of 1, x - m and (x - m)^2 against the density over [a, b].
vec3 blc_partial_moments(float m, float v, float a, float b) {
    if (v == 0.0) return vec3((a <= m && m <= b) ? 1.0 : 0.0, 0.0, 0.0);
    float s = sqrt(v);
    float alpha = clamp((a - m) / s, -40.0, 40.0);  // no inf * 0 at infinite ends
    float beta = clamp((b - m) / s, -40.0, 40.0);
    float pa = blc_normal_pdf(alpha);
    float pb = blc_normal_pdf(beta);
    float m0 = blc_normal_mass(alpha, beta);
    return vec3(m0, s * (pa - pb), v * (m0 + alpha * pa - beta * pb));
}

// E[(X - m)^k | a <= X <= b] for k = 1..4: M1 / M0 and M2 / M0, then by the recursion of the
// truncated moments I_k = (k - 1) I_{k-2} + alpha^(k-1) phi(alpha) - beta^(k-1) phi(beta).
// Where [a, b] holds no mass in float, X is the point of [a, b] nearest m.
vec4 blc_truncated_central_moments(float m, float v, float a, float b) {
    float nearest = clamp(m, a, b) - m;
    if (v == 0.0) return vec4(nearest, 0.0, 0.0, 0.0);
    vec3 partial = blc_partial_moments(m, v, a, b);
    if (partial.x < 1e-30) return vec4(nearest, nearest * nearest, 0.0, 0.0);
    float s = sqrt(v);
    float alpha = clamp((a - m) / s, -40.0, 40.0);
    float beta = clamp((b - m) / s, -40.0, 40.0);
    float pa = blc_normal_pdf(alpha) / partial.x;
    float pb = blc_normal_pdf(beta) / partial.x;
    float i1 = pa - pb;
    float i2 = 1.0 + alpha * pa - beta * pb;
    float i3 = 2.0 * i1 + alpha * alpha * pa - beta * beta * pb;
    float i4 = 3.0 * i2 + alpha * alpha * alpha * pa - beta * beta * beta * pb;
    return vec4(partial.y / partial.x, partial.z / partial.x, v * s * i3, v * v * i4);
}

// E[Z | alpha <= Z <= beta] for a standard normal Z, also deep in a tail and on a short
// interval. Mirrored so that beta >= -alpha; then g = (beta^2 - alpha^2) / 2 is how far the
// log-density falls across the interval.
// - Short and nearly flat (g < 0.01, width < 0.1): the density to first order in its slope,
//   mean c (1 - w^2 / 12) for the midpoint c and width w (the next terms are below 1e-4 w).
// - alpha <= 0: (phi(alpha) - phi(beta)) / (Phi(beta) - Phi(alpha)).
// - alpha > 0: the densities and the tail masses Q(z) = e^(-z^2 / 2) erfcx(z / sqrt 2) / 2 taken
//   relative to e^(-alpha^2 / 2), where they would underflow or cancel.
float blc_truncated_normal_mean(float alpha, float beta) {
    float sign = 1.0;
    if (alpha + beta < 0.0) {
        float lower = -beta;
        beta = -alpha;
        alpha = lower;
        sign = -1.0;
    }
    float width = beta - alpha;
    float centre = alpha + 0.5 * width;
    float fall = centre * width;
    if (!(fall >= 1e-2) && width < 0.1) return sign * centre * (1.0 - width * width / 12.0);
    if (alpha <= 0.0)
        return sign * (blc_normal_pdf(alpha) - blc_normal_pdf(beta)) / blc_normal_mass(alpha, beta);
    float drop = exp(-fall);
    float tails = blc_scaled_erfc(alpha * BLC_SQRT_HALF) - blc_scaled_erfc(beta * BLC_SQRT_HALF) * drop;
    return sign * 2.0 * BLC_INV_SQRT_2PI * (1.0 - drop) / tails;
}

// A two-point Gauss rule for X ~ N(m, v) on one piece [lo, hi) of a cell's edges (docs/rules.md,
// "Values of a cell and its fraction"): vec4(P(lo <= X < hi), x0, x1, w0), where
// w0 f(x0) + (1 - w0) f(x1) is E[f(X) | lo <= X < hi], exactly for a polynomial of degree 3. The
// nodes are the roots of the second orthogonal polynomial of the truncated law: its mean plus
// h -+ sqrt(h^2 + c), with c its variance and h = t / 2c (t its third central moment), in
// standard deviations. At v = 0, X is m (the piece that holds it has mass 1).
vec4 blc_piece_nodes(float m, float v, float lo, float hi) {
    if (v == 0.0) return vec4((lo <= m && m < hi) ? 1.0 : 0.0, m, m, 1.0);
    float s = sqrt(v);
    float alpha = clamp((lo - m) / s, -40.0, 40.0);
    float beta = clamp((hi - m) / s, -40.0, 40.0);
    float mass = blc_normal_mass(alpha, beta);
    float nearest = clamp(m, lo, hi);
    if (mass < 1e-30) return vec4(0.0, nearest, nearest, 1.0);
    float pa = blc_normal_pdf(alpha) / mass;
    float pb = blc_normal_pdf(beta) / mass;
    float i1 = pa - pb;  // E[Z^k | alpha <= Z < beta] for k = 1, 2, 3
    float i2 = 1.0 + alpha * pa - beta * pb;
    float i3 = 2.0 * i1 + alpha * alpha * pa - beta * beta * pb;
    float c = i2 - i1 * i1;
    if (!(c > 1e-12)) return vec4(mass, clamp(m + s * i1, lo, hi), nearest, 1.0);
    float h = (i3 - 3.0 * i1 * i2 + 2.0 * i1 * i1 * i1) / (2.0 * c);
    float r = sqrt(h * h + c);
    float x0 = clamp(m + s * (i1 + h - r), lo, hi);
    float x1 = clamp(m + s * (i1 + h + r), lo, hi);
    return vec4(mass, x0, x1, clamp((h + r) / (2.0 * r), 0.0, 1.0));
}

// log(Phi(beta) - Phi(alpha)), also deep in a tail where the mass itself underflows: there
// log Q(z) = log phi(z) - log z + log(1 - 1/z^2 + 3/z^4) (Mills' ratio, z > 5).
float blc_log_upper_tail(float z) {
    if (z < 5.0) return log(blc_normal_cdf(-z));
    float r = 1.0 / (z * z);
    return -0.5 * z * z - log(z / BLC_INV_SQRT_2PI) + log(1.0 - r + 3.0 * r * r);
}
float blc_log_normal_mass(float alpha, float beta) {
    if (alpha > 0.0 || beta < 0.0) {  // one tail: Q(lo) - Q(hi) of the mirrored interval
        float lo = alpha > 0.0 ? alpha : -beta;
        float hi = alpha > 0.0 ? beta : -alpha;
        float near = blc_log_upper_tail(lo);
        float far = hi >= 40.0 ? -1e30 : blc_log_upper_tail(hi);
        return near + log(max(1.0 - exp(far - near), 1e-30));
    }
    return log(max(blc_normal_mass(alpha, beta), 1e-30));
}

// v / (m - a)^2 of N(mu, s^2) truncated to [a, inf), a function of alpha = (a - mu) / s alone:
// with lambda = phi(alpha) / Q(alpha) and k = lambda - alpha, m - a = s k and
// v = s^2 (1 + alpha lambda - lambda^2). It rises from 0 (alpha -> -inf) to 1 (the exponential
// distribution, alpha -> inf). Returned as vec2(k, v / (m - a)^2).
// - Beyond alpha = 2 the spread's numerator cancels (by 150 times at alpha = 3, where the erfc
//   approximation's relative error is 5e-5): Laplace's continued fraction
//   Q / phi = 1 / (alpha + 1 / (alpha + 2 / (alpha + 3 / ...))) gives k = 1 / (alpha + L), with
//   L = 2 / (alpha + 3 / (alpha + ...)), and the spread L (alpha + L) - 1 without cancellation;
//   60 / alpha terms (8 to 30) are within 1e-6 of it for alpha >= 2.
// - Below, lambda from the normal's tail.
vec2 blc_truncated_shape(float alpha) {
    if (alpha >= 2.0) {
        float l = 0.0;
        for (int k = clamp(int(60.0 / alpha), 8, 30); k >= 2; --k) l = float(k) / (alpha + l);
        return vec2(1.0 / (alpha + l), l * (alpha + l) - 1.0);
    }
    float lambda = exp(-0.5 * alpha * alpha + log(BLC_INV_SQRT_2PI) - blc_log_upper_tail(alpha));
    float gap = lambda - alpha;
    return vec2(gap, (1.0 + alpha * lambda - lambda * lambda) / (gap * gap));
}

// Rule #1's Gaussian kernel: the N(mu, s^2) whose truncation to [a, b] has mean m and variance
// v, as vec3(mu, s, 1); vec3(..., 0) where no truncated Gaussian has these moments.
// - One bound within 8 standard deviations: the truncation's shape depends on alpha alone, found
//   by 12 steps of regula falsi on v / (m - a)^2 over alpha in [-8, 12] (30 to 60 operations a
//   step). No truncated Gaussian matches where v / (m - a)^2 is 1 or more; beyond alpha = 12
//   (0.987) float cannot tell.
// - Both bounds near: 20 steps of moment matching (mu moved by the mean's miss, s^2 scaled by
//   the variance's ratio), accepted when within 1% of the standard deviation and 2% of v.
vec3 blc_truncated_gaussian_fit(float m, float v, float a, float b) {
    float reach = 8.0 * sqrt(v);
    bool lowerNear = m - a <= reach;
    if (lowerNear != (b - m <= reach)) {
        float gap = lowerNear ? m - a : b - m;  // mirrored for an upper bound
        float target = v / (gap * gap);
        float lo = -8.0;
        float hi = 12.0;
        float above = blc_truncated_shape(hi).y - target;
        if (!(above > 0.0)) return vec3(m, sqrt(v), 0.0);
        // The Illinois variant of regula falsi on [-8, 12] (spread 0.0156 to 0.987): 12 steps
        // reach the root to 1e-10 where bisection needs 34.
        vec2 shape = blc_truncated_shape(lo);
        float below = shape.y - target;
        float alpha = lo;
        int kept = 0;  // which end the last step kept: halving its value keeps the steps short
        for (int i = 0; i < 12 && above != below; ++i) {
            alpha = clamp((lo * above - hi * below) / (above - below), lo, hi);
            shape = blc_truncated_shape(alpha);
            float miss = shape.y - target;
            if ((miss > 0.0) == (above > 0.0)) {
                hi = alpha;
                above = miss;
                if (kept == 1) below *= 0.5;
                kept = 1;
            } else {
                lo = alpha;
                below = miss;
                if (kept == -1) above *= 0.5;
                kept = -1;
            }
        }
        float s = gap / shape.x;
        return vec3(lowerNear ? a - alpha * s : b + alpha * s, s, 1.0);
    }
    float mu = m;
    float s2 = v;
    for (int i = 0; i < 20; ++i) {
        vec4 t = blc_truncated_central_moments(mu, s2, a, b);
        float variance = t.y - t.x * t.x;
        if (!(variance > 0.0)) return vec3(m, sqrt(v), 0.0);
        mu += m - (mu + t.x);
        s2 *= v / variance;
    }
    vec4 t = blc_truncated_central_moments(mu, s2, a, b);
    float missMean = abs(mu + t.x - m);
    float missVariance = abs(t.y - t.x * t.x - v);
    bool matched = missMean <= 0.01 * sqrt(v) && missVariance <= 0.02 * v;
    return vec3(mu, sqrt(s2), matched ? 1.0 : 0.0);
}

// The truncated Gaussian's mean m + s E[Z | alpha <= Z <= beta], the centre its covariances
// are taken about (docs/correlation.md, "Slopes in the clamped domain").
float blc_truncated_mean(float mu, float s, float a, float b) {
    return mu + s * blc_truncated_normal_mean(clamp((a - mu) / s, -40.0, 40.0),
                                              clamp((b - mu) / s, -40.0, 40.0));
}

// _cov and _cov2 of exp: vec3(int_a^b e^x G, int_a^b e^2x G) / M0 for G = N(mu, s^2), that is
// the moments of e^X under the truncated Gaussian, from
// int_a^b e^(k x) G dx = e^(k mu + k^2 s^2 / 2) (Phi(beta - k s) - Phi(alpha - k s)), in logs so
// that neither the exponential nor a tail's mass overflows or underflows; and Cov(e^X, X). Since
// e^x G is G moved to mu + s^2 times a constant, Cov(e^X, X) = E[e^X] (m' - m) for the means m
// and m' of the truncations of G and of the moved Gaussian. Saturates at the largest float.
// The moved bounds: the lower one beyond 40 standard deviations is as good as infinite however
// far it moves down, the upper one may come within reach of the moved law, so only an infinite
// one is held (at 1e4, beyond any move that leaves e^X finite).
vec3 blc_exp_cov(float mu, float s, float a, float b) {
    float alpha = clamp((a - mu) / s, -40.0, 40.0);
    float beta = (b - mu) / s;
    float top = min(beta, 1e4);
    float logMass = blc_log_normal_mass(alpha, clamp(beta, -40.0, 40.0));
    float first = mu + 0.5 * s * s + blc_log_normal_mass(alpha - s, top - s) - logMass;
    float second =
        2.0 * mu + 2.0 * s * s + blc_log_normal_mass(alpha - 2.0 * s, top - 2.0 * s) - logMass;
    float mean = exp(min(first, 88.0));
    float moved = s * s + s * (blc_truncated_normal_mean(alpha - s, top - s) -
                               blc_truncated_normal_mean(alpha, clamp(beta, -40.0, 40.0)));
    return vec3(mean, exp(min(second, 88.0)), min(mean * moved, 3.4e38));
}

// _cov and _cov2 of sin: vec3(E[sin X], E[sin^2 X], Cov(sin X, X)) under N(mu, s^2) truncated to
// [a, b], by Gauss-Legendre quadrature over the part within 8 standard deviations, in panels of
// at most 2 radians of 2X (6 nodes each, at most 24 panels: up to 144 evaluations). There is no
// closed form over a finite interval short of the error function of a complex argument. The
// covariance is taken about the truncation's mean c, s (E[sin(X) u] - E[u] E[sin X]) with
// u = Z - (c - mu) / s, whose mean under the quadrature is near 0: nothing cancels.
void blc_sin_node(float z, float weight, float mu, float s, float zc, inout vec3 sums,
                  inout vec2 offsets) {
    float w = weight * blc_normal_pdf(z);
    float x = mu + s * z;
    float y = sin(x);
    sums += w * vec3(1.0, y, cos(2.0 * x));
    offsets += w * (z - zc) * vec2(1.0, y);
}
vec3 blc_sin_cov(float mu, float s, float a, float b) {
    float lo = clamp((a - mu) / s, -8.0, 8.0);
    float hi = clamp((b - mu) / s, -8.0, 8.0);
    if (hi <= lo) {
        float x = clamp(mu, a, b);
        return vec3(sin(x), sin(x) * sin(x), 0.0);
    }
    float zc = (blc_truncated_mean(mu, s, a, b) - mu) / s;
    int panels = clamp(int(ceil((hi - lo) * s)), 1, 24);
    float width = (hi - lo) / float(panels);
    float half_width = 0.5 * width;
    vec3 sums = vec3(0.0);  // mass, sin, cos 2x
    vec2 offsets = vec2(0.0);  // u, u sin
    // 6-point Gauss-Legendre, its nodes in symmetric pairs (constant arrays are slow on lavapipe)
    for (int p = 0; p < panels; ++p) {
        float c = lo + (float(p) + 0.5) * width;
        blc_sin_node(c - half_width * 0.932469514, 0.171324492, mu, s, zc, sums, offsets);
        blc_sin_node(c + half_width * 0.932469514, 0.171324492, mu, s, zc, sums, offsets);
        blc_sin_node(c - half_width * 0.661209386, 0.360761573, mu, s, zc, sums, offsets);
        blc_sin_node(c + half_width * 0.661209386, 0.360761573, mu, s, zc, sums, offsets);
        blc_sin_node(c - half_width * 0.238619186, 0.467913935, mu, s, zc, sums, offsets);
        blc_sin_node(c + half_width * 0.238619186, 0.467913935, mu, s, zc, sums, offsets);
    }
    float mean = sums.y / sums.x;
    return vec3(mean, 0.5 - 0.5 * sums.z / sums.x, s * (offsets.y - offsets.x * mean) / sums.x);
}

// exp X and sin X under Rule #1's Gaussian kernel, as vec3(mean, variance, slope); where no
// truncated Gaussian matches, the renormalised box of the same moments (docs/rules.md §5). The
// slope is the truncation's Cov(f(X), X) / v, under the box E[f'(X)] (docs/correlation.md).
float blc_exp_slope(float m, float v);
float blc_sin_slope(float m, float v);
vec3 blc_box_exp_linear(float m, float v, float a, float b);
vec3 blc_box_sin_linear(float m, float v, float a, float b);
vec3 blc_gaussian_exp_linear(float m, float v, float a, float b) {
    if (v == 0.0 || blc_exp_bounds_far(m, v, a, b) || m < -3.4e38)
        return vec3(blc_exp_moments(m, v), blc_exp_slope(m, v));
    m = clamp(m, a, b);
    vec3 fit = blc_truncated_gaussian_fit(m, v, a, b);
    if (fit.z == 0.0) return blc_box_exp_linear(m, v, a, b);
    vec3 c = blc_exp_cov(fit.x, fit.y, a, b);
    return vec3(blc_from_second_moment(min(c.x, 3.4e38), min(c.y, 3.4e38), v), c.z / v);
}
vec3 blc_gaussian_sin_linear(float m, float v, float a, float b) {
    if (v == 0.0 || blc_bounds_far(m, v, a, b)) return vec3(blc_sin_moments(m, v), blc_sin_slope(m, v));
    m = clamp(m, a, b);
    vec3 fit = blc_truncated_gaussian_fit(m, v, a, b);
    if (fit.z == 0.0) return blc_box_sin_linear(m, v, a, b);
    vec3 c = blc_sin_cov(fit.x, fit.y, a, b);
    return vec3(blc_from_second_moment(c.x, c.y, v), c.z / v);
}
vec2 blc_gaussian_exp_moments(float m, float v, float a, float b) {
    return blc_gaussian_exp_linear(m, v, a, b).xy;
}
vec2 blc_gaussian_sin_moments(float m, float v, float a, float b) {
    return blc_gaussian_sin_linear(m, v, a, b).xy;
}

// _cov and _cov2 of x^q for 0 <= a: vec3(E[X^q], E[X^2q], Cov(X^q, X)) under N(mu, s^2)
// truncated to [a, b]. The mass is the normal's; the integrals by Gauss-Legendre quadrature over
// the part within 8 standard deviations and, for q > 0, above hi e^(-16 / q), below which x^q is
// under e^-16 of its largest value, in panels over which neither q log x nor the density changes
// much (6 nodes each, at most 24 panels). The covariance is E[X^q (X - c)] about `c`, the
// truncation's mean (blc_truncated_mean, which the caller has), so the part left out holds none
// of it either; a caller that reads the moments alone passes any c.
void blc_power_node(float x, float weight, float mu, float s, float q, float c, inout vec3 sums) {
    float w = weight * blc_normal_pdf((x - mu) / s);
    float y = pow(x, q);
    sums += w * y * vec3(1.0, y, x - c);
}
vec3 blc_power_cov(float mu, float s, float q, float a, float b, float c) {
    float hi = min(b, mu + 8.0 * s);
    float lo = max(a, mu - 8.0 * s);
    if (q > 0.0) lo = max(lo, hi * exp(-16.0 / q));  // x^q is negligible below
    float mass = blc_normal_mass(clamp((a - mu) / s, -40.0, 40.0), clamp((b - mu) / s, -40.0, 40.0));
    if (!(hi > lo) || !(mass > 1e-30)) {
        float x = clamp(mu, a, b);
        return vec3(pow(x, q), pow(x, 2.0 * q), 0.0);
    }
    // Panels as short as x^q's relative change demands at the end where it is steepest.
    float steps = max(0.5 * abs(q) * (hi - lo) / (q > 0.0 ? hi : lo), 0.5 * (hi - lo) / s);
    int panels = clamp(int(ceil(steps)), 1, 24);
    float width = (hi - lo) / float(panels);
    float half_width = 0.5 * width;
    vec3 sums = vec3(0.0);
    // 6-point Gauss-Legendre, its nodes in symmetric pairs (constant arrays are slow on lavapipe)
    for (int p = 0; p < panels; ++p) {
        float centre = lo + (float(p) + 0.5) * width;
        blc_power_node(centre - half_width * 0.932469514, 0.171324492, mu, s, q, c, sums);
        blc_power_node(centre + half_width * 0.932469514, 0.171324492, mu, s, q, c, sums);
        blc_power_node(centre - half_width * 0.661209386, 0.360761573, mu, s, q, c, sums);
        blc_power_node(centre + half_width * 0.661209386, 0.360761573, mu, s, q, c, sums);
        blc_power_node(centre - half_width * 0.238619186, 0.467913935, mu, s, q, c, sums);
        blc_power_node(centre + half_width * 0.238619186, 0.467913935, mu, s, q, c, sums);
    }
    return sums * (half_width / (s * mass));  // the nodes' weights over [-1, 1], the density's 1 / s
}

// x^q, q > 0, for a base in [a, b], 0 <= a, through the renormalised box: its average of x^q
// from the antiderivative x^(q+1) / (q+1), and the slope E[q X^(q-1)] from x^q's differences.
// Where the upper bound is beyond 8 standard deviations, the box kernel of blc_power_moments.
vec2 blc_kernel_extent(float m, float v, float a, float b, float c);
float blc_box_mix(float left, float right, vec2 y);
float blc_power_side(float lo, float hi, float q);
float blc_power_slope(float m, float v, float q);
vec3 blc_box_bounded_power_linear(float m, float v, float q, float a, float b) {
    if (v == 0.0 || !(q > 0.0) || !(b - m <= 8.0 * sqrt(v)))
        return vec3(blc_power_moments(m, v, q), blc_power_slope(m, v, q));
    m = clamp(m, a, b);
    vec2 y = blc_kernel_extent(m, v, a, b, 3.0);
    if (y.x == 0.0 || y.y == 0.0) return vec3(pow(m, q), 0.0, 0.0);
    float lo = m - y.x;
    float hi = m + y.y;
    float mean = blc_box_mix(blc_power_side(lo, m, q), blc_power_side(m, hi, q), y);
    float second = blc_box_mix(blc_power_side(lo, m, 2.0 * q), blc_power_side(m, hi, 2.0 * q), y);
    float slope = q * blc_box_mix(blc_power_side(lo, m, q - 1.0), blc_power_side(m, hi, q - 1.0), y);
    return vec3(blc_from_second_moment(min(mean, 3.4e38), min(second, 3.4e38), v),
                min(slope, 3.4e38));
}
vec2 blc_box_bounded_power_moments(float m, float v, float q, float a, float b) {
    return blc_box_bounded_power_linear(m, v, q, a, b).xy;
}

// The same with Rule #1's truncated Gaussian (where none matches, the box above), its slope
// the truncation's Cov(X^q, X) / v. The Gaussian on the whole line would put mass above b,
// which a large q turns into most of the mean.
vec3 blc_bounded_power_linear(float m, float v, float q, float a, float b) {
    if (v == 0.0 || !(q > 0.0) || !(b - m <= 8.0 * sqrt(v)))
        return vec3(blc_power_moments(m, v, q), blc_power_slope(m, v, q));
    m = clamp(m, a, b);
    vec3 fit = blc_truncated_gaussian_fit(m, v, a, b);
    if (fit.z == 0.0) return blc_box_bounded_power_linear(m, v, q, a, b);
    vec3 c = blc_power_cov(fit.x, fit.y, q, a, b, blc_truncated_mean(fit.x, fit.y, a, b));
    return vec3(blc_from_second_moment(min(c.x, 3.4e38), min(c.y, 3.4e38), v), c.z / v);
}
vec2 blc_bounded_power_moments(float m, float v, float q, float a, float b) {
    return blc_bounded_power_linear(m, v, q, a, b).xy;
}

// e^x E1(x) for x > 0, E1 the exponential integral: Abramowitz & Stegun 5.1.53 below 1
// (E1(x) + ln x as a polynomial, error below 2e-7) and 5.1.56 above (x e^x E1(x) as a rational
// function, error below 2e-8).
float blc_scaled_exponential_integral(float x) {
    if (x < 1.0) {
        float p = -0.57721566 +
                  x * (0.99999193 + x * (-0.24991055 + x * (0.05519968 + x * (-0.00976004 + x * 0.00107857))));
        return exp(x) * (p - log(x));
    }
    float num = x * (x * (x * (x + 8.5733287401) + 18.0590169730) + 8.6347608925) + 0.2677737343;
    float den = x * (x * (x * (x + 9.5733223454) + 25.6329561486) + 21.0996530827) + 3.9584969228;
    return num / (den * x);
}

// Gamma(x) for 0 < x <= 1: Gamma(1 + x) / x, Gamma(1 + x) by Abramowitz & Stegun 6.1.36 (error
// below 3e-7).
float blc_gamma_function(float x) {
    float p = x * (-0.577191652 + x * (0.988205891 + x * (-0.897056937 + x * (0.918206857 +
              x * (-0.756704078 + x * (0.482199394 + x * (-0.193527818 + x * 0.035868343)))))));
    return (1.0 + p) / x;
}

// E[1 / (r + T)] for T ~ Gamma(k, 1), k < 1, 0 < r <= 1: e^r r^(k-1) Gamma(1 - k, r), the upper
// incomplete gamma function as Gamma(1 - k) less the lower one's series, r^s sum (-r)^n /
// (n! (s + n)) with s = 1 - k (16 terms: the next is below 1e-14).
float blc_gamma_reciprocal_series(float k, float r) {
    float s = 1.0 - k;
    float sum = 0.0;
    float term = 1.0;
    for (int n = 0; n < 16; ++n) {
        sum += term / (s + float(n));
        term *= -r / float(n + 1);
    }
    return exp(r) * pow(r, k - 1.0) * (blc_gamma_function(s) - pow(r, s) * sum);
}

// The same over 6-point Gauss-Legendre panels in u = T^k, whose density e^(-u^(1/k)) /
// Gamma(k + 1) is bounded: 8 up to 4 r^k, where 1 / (r + T) bends, and 8 more up to 30^k, beyond
// which T's mass is below 1e-12; the weights' own sum normalises. For r >= 1 within 7e-4 of
// fine quadrature from k = 0.01 (1e-5 from k = 0.03).
void blc_gamma_reciprocal_node(float u, float weight, float k, float r, inout vec3 sums) {
    float t = pow(u, 1.0 / k);
    float y = 1.0 / (r + t);
    sums += weight * exp(-t) * vec3(1.0, y, y * y);
}
vec2 blc_gamma_reciprocal_quadrature(float k, float r) {
    float end = pow(30.0, k);
    float bend = min(end, 4.0 * pow(r, k));
    vec3 sums = vec3(0.0);
    for (int part = 0; part < 2; ++part) {
        float lo = part == 0 ? 0.0 : bend;
        float width = ((part == 0 ? bend : end) - lo) / 8.0;
        float half_width = 0.5 * width;
        for (int p = 0; p < 8; ++p) {
            float centre = lo + (float(p) + 0.5) * width;
            blc_gamma_reciprocal_node(centre - half_width * 0.932469514, 0.171324492 * width, k, r, sums);
            blc_gamma_reciprocal_node(centre + half_width * 0.932469514, 0.171324492 * width, k, r, sums);
            blc_gamma_reciprocal_node(centre - half_width * 0.661209386, 0.360761573 * width, k, r, sums);
            blc_gamma_reciprocal_node(centre + half_width * 0.661209386, 0.360761573 * width, k, r, sums);
            blc_gamma_reciprocal_node(centre - half_width * 0.238619186, 0.467913935 * width, k, r, sums);
            blc_gamma_reciprocal_node(centre + half_width * 0.238619186, 0.467913935 * width, k, r, sums);
        }
    }
    return sums.yz / sums.x;
}

// E[1 / X] and E[1 / X^2] for X = a + theta T, T ~ Gamma(k, 1), k < 1.02, r = a / theta: by the
// series for r <= 1, the quadrature beyond, and within 0.02 of k = 1 as the exponential
// (k = 1: e^r E1(r)), where the series' two terms would cancel. With F = E[1 / (r + T)],
// E[1 / (r + T)^2] = -F'(r) = (1 - (r + k - 1) F) / r.
vec2 blc_gamma_reciprocal_moments(float a, float theta, float k) {
    float r = a / theta;
    if (k < 0.98 && r > 1.0) return blc_gamma_reciprocal_quadrature(k, r) / vec2(theta, theta * theta);
    if (k >= 0.98) k = 1.0;
    float f = k == 1.0 ? blc_scaled_exponential_integral(r) : blc_gamma_reciprocal_series(k, r);
    return vec2(f / theta, (1.0 - (r + k - 1.0) * f) / (r * theta * theta));
}

// 1 / x for a divisor bounded below by a > 0. Where a is within 8 standard deviations of the
// mean m and the spread is not small against m, the divisor is taken as a + Y for a law of Y on
// [0, inf) of its mean d = m - a and variance v: with k = d^2 / v, Rule #1's truncated Gaussian
// on [a, inf) where k >= 1.02 (near k = 1 none fits), else a Gamma law (exact for a
// sum of squares of centred normals of equal variances: x * x + c, dot(q, q) + c). The box of
// blc_power_moments has to stay clear of the pole at 0 and so loses the variance of a divisor
// piled up against a; it is taken elsewhere. Under each law the slope is
// Cov(1 / X, X) / v = (1 - m E[1 / X]) / v, whatever the law, so that E[X / X] = 1.
float blc_power_slope(float m, float v, float q);
vec3 blc_reciprocal_box_linear(float m, float v) {
    return vec3(blc_power_moments(m, v, -1.0), blc_power_slope(m, v, -1.0));
}
vec3 blc_bounded_reciprocal_linear(float m, float v, float a) {
    float s = sqrt(v);
    if (v == 0.0 || !(a > 0.0) || !(m - a <= 8.0 * s) || s < 0.05 * m)
        return blc_reciprocal_box_linear(m, v);
    float box_m = m;  // the box takes the mean as it is
    m = max(m, a);
    float d = m - a;
    float k = d * d / v;
    vec2 r;  // E[1 / X], E[1 / X^2]
    if (k >= 1.02) {
        vec3 fit = blc_truncated_gaussian_fit(m, v, a, 3.4e38);
        if (fit.z == 0.0) return blc_reciprocal_box_linear(box_m, v);
        r = blc_power_cov(fit.x, fit.y, -1.0, a, 3.4e38, m).xy;
    } else if (d > 0.0) {
        r = blc_gamma_reciprocal_moments(a, v / d, k);
    } else {
        r = vec2(1.0 / a, 1.0 / (a * a));
    }
    r = blc_from_second_moment(min(r.x, 1.0 / a), min(r.y, 1.0 / (a * a)), v);
    return vec3(r, (1.0 - m * r.x) / v);
}
vec2 blc_bounded_reciprocal_moments(float m, float v, float a) {
    return blc_bounded_reciprocal_linear(m, v, a).xy;
}
float blc_bounded_reciprocal_slope(float m, float v, float a) {
    return blc_bounded_reciprocal_linear(m, v, a).z;
}

// The renormalised kernels of Li et al. on [m - y.x, m + y.y] within [a, b]: mass 1, mean m and
// variance v = y.x y.y / c, with c = 3 for the box and 6 for the tent. Far from the bounds the
// kernel is symmetric, of half-width sqrt(c v); a side nearer a bound is cut at it and the other
// widened; where both bounds are that near the variance cannot be kept, and the kernel spans
// [a, b]. A side of length 0 (m on a bound) leaves no kernel: the value is then the point m.
vec2 blc_kernel_extent(float m, float v, float a, float b, float c) {
    float s = sqrt(c) * sqrt(v);  // c v overflows at the largest variances
    float left = m - a;
    float right = b - m;
    if (left < s && right < s) return vec2(max(left, 0.0), max(right, 0.0));
    // The near side never leaves [a, b] (held to 1e-6 of the spread, it reached past a bound 2
    // away at a spread of 2e8, and the box exp(348)); the far side stays within the floats.
    float near = min(max(min(left, right), 0.0), s);
    float far = min(min(c * (v / near), max(left, right)), 3.4e38);
    return left < right ? vec2(near, far) : vec2(far, near);
}

// The box: density y.y / (y.x (y.x + y.y)) left of m and y.x / (y.y (y.x + y.y)) right. Its
// average of f from f's antiderivative F at m - y.x, m, m + y.y.
float blc_box_average(float lower, float middle, float upper, vec2 y) {
    float total = y.x + y.y;
    return y.y / (y.x * total) * (middle - lower) + y.x / (y.y * total) * (upper - middle);
}

// The box as the two sides' averages of f, weighted by their masses y.y / (y.x + y.y) (left)
// and y.x / (y.x + y.y). Each side's average comes from a form that stays exact however short
// the side: from F's differences, a side of 1e-14 beside a mean of 1 gave exp's average as 1e6.
float blc_box_mix(float left, float right, vec2 y) {
    return (y.y * left + y.x * right) / (y.x + y.y);
}
// (1 - e^-w) / w for w > 0: e^m times it is the average of e^x over [m - w, m], and e^(m + w)
// times it the average over [m, m + w].
float blc_exp_side(float w) {
    return w < 1e-3 ? 1.0 - w * (0.5 - w / 6.0) : (1.0 - exp(-w)) / w;
}
// sin(x) / x: sin(m -+ w / 2) times sinc(w / 2) is the average of sin over [m - w, m] or [m, m + w].
float blc_sinc(float x) { return abs(x) < 1e-2 ? 1.0 - x * x / 6.0 : sin(x) / x; }
// The average of x^q over [lo, hi], 0 <= lo < hi: from the antiderivative, or where the
// interval is too short against hi for its difference, at the midpoint (relative error
// q^2 (w / hi)^2 / 24 < 1e-6 q^2 there).
float blc_power_side(float lo, float hi, float q) {
    float w = hi - lo;
    if (w < 1e-3 * hi) return pow(0.5 * (lo + hi), q);
    return (pow(hi, q + 1.0) - pow(lo, q + 1.0)) / ((q + 1.0) * w);
}

// exp X through the renormalised box. Saturates at the largest float. Since exp' = exp, the
// slope E[exp'(X)] under the box is the mean.
vec3 blc_box_exp_linear(float m, float v, float a, float b) {
    if (v == 0.0) return vec3(exp(m), 0.0, 0.0);
    m = clamp(m, a, b);  // the value never leaves its range
    vec2 y = blc_kernel_extent(m, v, a, b, 3.0);
    if (y.x == 0.0 || y.y == 0.0) return vec3(exp(m), 0.0, 0.0);
    float mean = blc_box_mix(exp(m) * blc_exp_side(y.x), exp(m + y.y) * blc_exp_side(y.y), y);
    float second = blc_box_mix(exp(2.0 * m) * blc_exp_side(2.0 * y.x),
                               exp(2.0 * (m + y.y)) * blc_exp_side(2.0 * y.y), y);
    mean = min(mean, 3.4e38);
    return vec3(blc_from_second_moment(mean, min(second, 3.4e38), v), mean);
}
vec2 blc_box_exp_moments(float m, float v, float a, float b) {
    return blc_box_exp_linear(m, v, a, b).xy;
}

// sin X through the renormalised box; the slope E[cos X] under it.
vec3 blc_box_sin_linear(float m, float v, float a, float b) {
    if (v == 0.0) return vec3(sin(m), 0.0, 0.0);
    m = clamp(m, a, b);
    vec2 y = blc_kernel_extent(m, v, a, b, 3.0);
    if (y.x == 0.0 || y.y == 0.0) return vec3(sin(m), 0.0, 0.0);
    float mean = blc_box_mix(sin(m - 0.5 * y.x) * blc_sinc(0.5 * y.x),
                             sin(m + 0.5 * y.y) * blc_sinc(0.5 * y.y), y);
    // sin^2 t = (1 - cos 2t) / 2, and cos 2t averages cos(2m -+ w) sinc(w) over a side.
    float second = 0.5 - 0.5 * blc_box_mix(cos(2.0 * m - y.x) * blc_sinc(y.x),
                                           cos(2.0 * m + y.y) * blc_sinc(y.y), y);
    float slope = blc_box_mix(cos(m - 0.5 * y.x) * blc_sinc(0.5 * y.x),
                              cos(m + 0.5 * y.y) * blc_sinc(0.5 * y.y), y);
    return vec3(blc_from_second_moment(mean, second, v), slope);
}
vec2 blc_box_sin_moments(float m, float v, float a, float b) {
    return blc_box_sin_linear(m, v, a, b).xy;
}

// The tent: left piece 2 y.y / (y.x^2 (y.x + y.y)) (t - m + y.x), right piece
// 2 y.x / (y.y^2 (y.x + y.y)) (m + y.y - t). Each piece's integral of f is a weight times
// H = int_0^w (w - u) f(m -+ u) du / w^2, so the average is
// 2 (y.y H_left + y.x H_right) / (y.x + y.y), with nothing divided by a short side.
// For f = e^(k t): H = e^(k m) g(-+k w) with g(x) = (e^x - 1 - x) / x^2, by its series near 0.
float blc_tent_exp_piece(float km, float x) {
    if (abs(x) < 0.5)
        return exp(km) * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x * (1.0 / 120.0 + x * (1.0 / 720.0 + x / 5040.0)))));
    // (e^(km + x) - e^km (1 + x)) / x^2, in logs so that a long side saturates, never overflows
    return exp(min(km + x - 2.0 * log(abs(x)), 88.0)) * (1.0 - (1.0 + x) * exp(-x));
}
// For f = e^(i k t): H = e^(i k m) (C(x) -+ i S(x)) with x = k w, C = (1 - cos x) / x^2 and
// S = (x - sin x) / x^2: vec2(C, S), by their series near 0.
vec2 blc_tent_wave_piece(float x) {
    float x2 = x * x;
    if (abs(x) < 0.5)
        return vec2(0.5 - x2 * (1.0 / 24.0 - x2 * (1.0 / 720.0 - x2 / 40320.0)),
                    x * (1.0 / 6.0 - x2 * (1.0 / 120.0 - x2 / 5040.0)));
    return vec2((1.0 - cos(x)) / x2, (x - sin(x)) / x2);
}

// exp X through the renormalised tent. Saturates at the largest float.
vec2 blc_tent_exp_moments(float m, float v, float a, float b) {
    if (v == 0.0) return vec2(exp(m), 0.0);
    m = clamp(m, a, b);
    vec2 y = blc_kernel_extent(m, v, a, b, 6.0);
    if (y.x == 0.0 || y.y == 0.0) return vec2(exp(m), 0.0);
    vec2 weight = 2.0 * y.yx / (y.x + y.y);
    float mean = weight.x * blc_tent_exp_piece(m, -y.x) + weight.y * blc_tent_exp_piece(m, y.y);
    float second = weight.x * blc_tent_exp_piece(2.0 * m, -2.0 * y.x) +
                   weight.y * blc_tent_exp_piece(2.0 * m, 2.0 * y.y);
    return blc_from_second_moment(min(mean, 3.4e38), min(second, 3.4e38), v);
}

// sin X through the renormalised tent: sin from e^(i t), sin^2 t = (1 - cos 2t) / 2 from
// e^(2 i t). On the left piece u runs towards lower t, which turns the sign of S.
vec2 blc_tent_sin_moments(float m, float v, float a, float b) {
    if (v == 0.0) return vec2(sin(m), 0.0);
    m = clamp(m, a, b);
    vec2 y = blc_kernel_extent(m, v, a, b, 6.0);
    if (y.x == 0.0 || y.y == 0.0) return vec2(sin(m), 0.0);
    vec2 weight = 2.0 * y.yx / (y.x + y.y);
    vec2 left = blc_tent_wave_piece(y.x);
    vec2 right = blc_tent_wave_piece(y.y);
    vec2 left2 = blc_tent_wave_piece(2.0 * y.x);
    vec2 right2 = blc_tent_wave_piece(2.0 * y.y);
    float mean = weight.x * (sin(m) * left.x - cos(m) * left.y) +
                 weight.y * (sin(m) * right.x + cos(m) * right.y);
    float cos2 = weight.x * (cos(2.0 * m) * left2.x + sin(2.0 * m) * left2.y) +
                 weight.y * (cos(2.0 * m) * right2.x - sin(2.0 * m) * right2.y);
    return blc_from_second_moment(mean, 0.5 - 0.5 * cos2, v);
}

// Rule #2, mode matching (Li et al. Eq. 11-12): the mean is the mode y* of the density of f(X)
// and the variance matches its peak, 1 / (2 pi p(y*)^2). For exp, y* = e^(m - v) and the peak
// gives v e^(2m - v).
vec2 blc_mode_exp_moments(float m, float v) {
    return vec2(exp(min(m - v, 88.0)), min(v * exp(min(2.0 * m - v, 88.0)), 3.4e38));
}

// For X^2: y* = r^2 with r = (|m| + sqrt(m^2 - 4v)) / 2, the larger root of r^2 - |m| r + v = 0
// (the density's local peak away from its pole at 0), and p(y*) from both roots of y* =
// X^2. Where m^2 < 4v there is no such peak, only the pole; the exact moments are given then.
vec2 blc_mode_square_moments(float m, float v) {
    float d = m * m - 4.0 * v;
    if (v == 0.0 || d < 0.0) return vec2(min(m * m + v, 3.4e38), min(4.0 * m * m * v + 2.0 * v * v, 3.4e38));
    float r = 0.5 * (abs(m) + sqrt(d));
    float s = sqrt(v);
    float density = (blc_normal_pdf((r - abs(m)) / s) + blc_normal_pdf((r + abs(m)) / s)) / (2.0 * s * r);
    return vec2(r * r, 1.0 / (2.0 * BLC_PI * density * density));
}

// mod(K, c) for an integer-valued K of mean m and variance v: K taken as the normal N(m, v)
// discretized, P(K = k) proportional to its mass within 1/2 of k, over the integers within 8
// standard deviations (at most 33 of them). Wider, for a whole c >= 1, through X = K + 1/2 + U
// with U uniform on [-1/2, 1/2), nearly N(m + 1/2, v + 1/12): mod(K, c) = c fract(X / c) -
// fract(X) exactly, so E = c E[fract(X / c)] - E[fract X], and with fract X independent of
// mod(K, c), Var = c^2 Var fract(X / c) - Var fract X (uniform residues: (c^2 - 1) / 12). For any
// other c the Gaussian c fract(K / c), which takes K for continuous.
vec2 blc_integer_mod_moments(float m, float v, float c) {
    if (v == 0.0) return vec2(mod(m, c), 0.0);
    float s = sqrt(v);
    if (s > 2.0 && c >= 1.0 && floor(c) == c) {
        float widened = v + 1.0 / 12.0;
        vec2 periods = blc_fract_moments((m + 0.5) / c, widened / (c * c));
        vec2 within = blc_fract_moments(m + 0.5, widened);
        return vec2(c * periods.x - within.x, max(c * c * periods.y - within.y, 0.0));
    }
    if (s > 2.0) {
        vec2 f = blc_fract_moments(m / c, v / (c * c));
        return vec2(c * f.x, c * c * f.y);
    }
    float first = floor(m - 8.0 * s + 0.5);
    float mass = 0.0;
    float mean = 0.0;
    float second = 0.0;
    float below = blc_normal_cdf((first - 0.5 - m) / s);
    for (int i = 0; i < 33; ++i) {
        float k = first + float(i);
        if (k > m + 8.0 * s + 0.5) break;
        float above = blc_normal_cdf((k + 0.5 - m) / s);
        float p = max(above - below, 0.0);
        float g = mod(k, c);
        mass += p;
        mean += p * g;
        second += p * g * g;
        below = above;
    }
    if (mass <= 0.0) return vec2(mod(floor(m + 0.5), c), 0.0);
    mean /= mass;
    return vec2(mean, max(second / mass - mean * mean, 0.0));
}

// ---- regression slopes: the linear part of f(X) (docs/correlation.md) -----------------------
// Each `blc_<f>_slope` returns beta = Cov(f(X), X) / v, which for a Gaussian X is E[f'(X)]
// (Stein's lemma) and the derivative of E[f(X)] in m: the coefficient that carries X's linear
// dependence on the smoothed inputs through f. Where a rule integrates against a box instead of
// the Gaussian, beta is E[f'] under that box, the difference of f across it over its width. At
// v = 0 every slope is 0, since it then multiplies coefficients that are exactly 0.

// beta clamped so that beta^2 v never exceeds f's variance (Cauchy-Schwarz: the linear part
// cannot carry more than the whole), and 0 where nothing is finite to go by.
float blc_linear_slope(float beta, float fVariance, float v) {
    if (!(v > 0.0) || !(fVariance >= 0.0) || isinf(v) || isnan(beta)) return 0.0;
    float most = sqrt(fVariance / v);
    if (isinf(most)) return clamp(beta, -3.4e38, 3.4e38);
    return clamp(beta, -most, most);
}

float blc_sin_slope(float m, float v) { return v == 0.0 ? 0.0 : cos(m) * exp(-0.5 * v); }
float blc_cos_slope(float m, float v) { return v == 0.0 ? 0.0 : -sin(m) * exp(-0.5 * v); }
float blc_exp_slope(float m, float v) { return v == 0.0 ? 0.0 : min(exp(m + 0.5 * v), 3.4e38); }

float blc_exp2_slope(float m, float v) {
    const float ln2 = 0.693147180559945;
    return v == 0.0 ? 0.0 : ln2 * blc_exp_slope(m * ln2, v * ln2 * ln2);
}

// E[sign X] = 1 - 2 Phi(-m / s); E[2 delta(X)] = 2 phi(m / s) / s.
float blc_abs_slope(float m, float v) {
    return v == 0.0 ? 0.0 : 1.0 - 2.0 * blc_normal_cdf(-m / sqrt(v));
}
float blc_sign_slope(float m, float v) {
    if (v == 0.0) return 0.0;
    float s = sqrt(v);
    return 2.0 * blc_normal_pdf(m / s) / s;
}

// The mass between the bounds, where clamp' = 1.
float blc_clamp_slope(float m, float v, float lo, float hi) {
    if (v == 0.0) return 0.0;
    float s = sqrt(v);
    return blc_normal_mass((lo - m) / s, (hi - m) / s);
}

// smoothstep' = 6 t (1 - t) / (e1 - e0) for t = (x - e0) / (e1 - e0) in [0, 1].
float blc_smoothstep_slope(float e0, float e1, float m, float v) {
    if (v == 0.0) return 0.0;
    float scale = 1.0 / (e1 - e0);
    float derivative[7] = float[7](0.0, 6.0, -6.0, 0.0, 0.0, 0.0, 0.0);
    return scale * blc_polynomial_integral(derivative, (m - e0) * scale, sqrt(v) * abs(scale), 0.0, 1.0);
}

// x^q under blc_power_moments' box (the same narrowing, the same mirrored negative mean):
// (f(m + r) - f(m - r)) / 2r, or for a narrow box its Taylor form
// q m^(q-1) (1 + (q-1)(q-2) t / 2m^2), t = r^2 / 3.
float blc_power_slope(float m, float v, float q) {
    if (v == 0.0) return 0.0;
    float sign = 1.0;
    if (m < 0.0 && q == floor(q)) {
        sign = mod(q, 2.0) == 0.0 ? -1.0 : 1.0;  // d/dm of (+-1) |m|^q carries -1 more
        m = -m;
    }
    float d = q < 0.0 ? abs(m) : max(m, 0.0);
    float t = min(v, 0.25 * d * d);
    float r = min(sqrt(3.0 * t), 0.8660254 * d);
    if (r == 0.0) return 0.0;
    float beta;
    if (r < 0.05 * d) {
        float relative = t / m / m;
        beta = q * (pow(m, q) / m) * (1.0 + 0.5 * (q - 1.0) * (q - 2.0) * relative);
    } else {
        beta = (pow(m + r, q) - pow(m - r, q)) / (2.0 * r);
    }
    return sign * clamp(beta, -3.4e38, 3.4e38);
}
float blc_sqrt_slope(float m, float v) { return blc_power_slope(m, v, 0.5); }
float blc_inversesqrt_slope(float m, float v) { return blc_power_slope(m, v, -0.5); }

// log x under blc_log_moments' box.
float blc_log_slope(float m, float v) {  // in units of m, as blc_log_moments
    if (v == 0.0) return 0.0;
    float u = m > 0.0 ? min(v / m / m, 0.25) : 0.0;
    float r = min(sqrt(3.0 * u), 0.8660254);
    if (r <= 0.0) return 0.0;
    if (r < 0.05) return (1.0 / m) * (1.0 + u);
    return (log(1.0 + r) - log(1.0 - r)) / (2.0 * r) / m;
}
float blc_log2_slope(float m, float v) { return blc_log_slope(m, v) / 0.693147180559945; }

// atan by the same second-order Taylor form as its moments: atan'(m) + atan'''(m) v / 2.
float blc_atan_slope(float m, float v) {
    if (v == 0.0) return 0.0;
    float d = 1.0 / (1.0 + m * m);
    return d + (v * d) * (3.0 * m * m - 1.0) * d * d;
}

// The density of D ~ N(d, s^2) at 0: the slope of P(D > 0) in d.
float blc_comparison_slope(float d, float s) { return s > 0.0 ? blc_normal_pdf(d / s) / s : 0.0; }
float blc_step_slope(float d, float s) { return blc_comparison_slope(d, s); }
// dP/dm of P(-c < X < c): (phi((-c - m) / s) - phi((c - m) / s)) / s.
float blc_inside_slope(float m, float s, float c) {
    if (!(s > 0.0) || !(c > 0.0)) return 0.0;
    return (blc_normal_pdf(clamp((-c - m) / s, -40.0, 40.0)) -
            blc_normal_pdf(clamp((c - m) / s, -40.0, 40.0))) / s;
}

// max(A, B) of correlated Gaussians of covariance c (Clark 1961): as blc_max_moments with
// theta^2 = va + vb - 2c. Where theta is 0, A - B is a constant and the larger is the maximum.
vec2 blc_max_cov_moments(float ma, float va, float mb, float vb, float c) {
    // at zero variance the max itself: scaled by the operands' size, 0.2 against -3.4e38 had
    // come back as 0.200000122
    return va + vb == 0.0 ? vec2(max(ma, mb), 0.0) : blc_scaled_clark_max(ma, va, mb, vb, c);
}

// d E[max(A, B)] / d ma = P(A > B), the same at any scale.
float blc_max_cov_slope(float ma, float va, float mb, float vb, float c) {
    float k = blc_max_scale(ma, va, mb, vb);
    float s = sqrt(max(va / k / k + vb / k / k - 2.0 * c / k / k, 0.0));
    if (s == 0.0) return ma >= mb ? 1.0 : 0.0;
    return blc_normal_cdf((ma / k - mb / k) / s);
}

// ---- step of a periodic function: a square wave of a Gaussian (docs/correlation.md) ---------
// vec2(P(fract(X) in [lo, hi)), its derivative in m) for X ~ N(m, v), 0 <= lo <= hi <= 1:
// exactly the probability that a threshold of fract, sin or cos of X is passed, where composing
// their rules would take fract(X) or sin(X) for a Gaussian. For small s by the normal masses of
// the periods near m, the derivative the densities at the ends; else by the Fourier series
// 1[lo, hi)(t) = w + sum 2 sin(pi n w) cos(2 pi n (t - c)) / (pi n), w = hi - lo,
// c = (lo + hi) / 2, each harmonic damped by exp(-2 pi^2 n^2 v), sin and cos of n times an angle
// by the angle sum.
vec2 blc_periodic_interval(float m, float v, float lo, float hi) {
    float f = fract(m);  // the probability depends on m modulo 1 only
    if (v == 0.0) return vec2(f >= lo && f < hi ? 1.0 : 0.0, 0.0);
    float s = sqrt(v);
    if (s < 0.125) {
        float p = 0.0;
        float slope = 0.0;
        float first = floor(f - 6.0 * s);
        float last = floor(f + 6.0 * s);
        for (int i = 0; i < 3 && first + float(i) <= last; ++i) {
            float k = first + float(i);
            float alpha = (k + lo - f) / s;
            float beta = (k + hi - f) / s;
            vec2 a = blc_normal_tail_density(alpha);
            vec2 b = blc_normal_tail_density(beta);
            p += blc_mass_between(alpha, beta, a.x, b.x);
            slope += (a.y - b.y) / s;
        }
        return vec2(clamp(p, 0.0, 1.0), slope);
    }
    float q = exp(-2.0 * BLC_PI * BLC_PI * v);
    float p = hi - lo;
    float slope = 0.0;
    float damping = q;
    float step = q * q * q;  // q^(2n+1) for n = 1
    float theta = 2.0 * BLC_PI * (f - 0.5 * (lo + hi));
    vec2 phase1 = vec2(cos(theta), sin(theta));
    vec2 width1 = vec2(cos(BLC_PI * (hi - lo)), sin(BLC_PI * (hi - lo)));
    vec2 phase = phase1;  // cos and sin of n theta
    vec2 width = width1;  // of pi n w
    for (int n = 1; n <= 7 && damping > 1e-9; ++n) {
        float amplitude = 2.0 * width.y * damping;
        p += amplitude * phase.x / (BLC_PI * float(n));
        slope -= 2.0 * amplitude * phase.y;
        damping *= step;
        step *= q * q;
        phase = blc_angle_sum(phase, phase1);
        width = blc_angle_sum(width, width1);
    }
    return vec2(clamp(p, 0.0, 1.0), slope);
}

vec2 blc_periodic_step_moments(float m, float v, float lo, float hi) {
    return blc_bernoulli(blc_periodic_interval(m, v, lo, hi).x);
}

// ---- the square of an affine function of fract: x = a fract(X) + b --------------------------
// x^2 is a periodic piecewise quadratic of X; its moments are integrated over X's Gaussian in
// three regimes: X within one period (fract is X - k there: x is Gaussian); s < 1/8, over the
// periods near m; wider, by the Fourier series of x^2 and x^4 (docs/correlation.md).

// The Fourier series for s >= 1/8: tau^j has the coefficients c_k(j) = (i / w)(1 - j c_k(j-1))
// on [0, 1), w = 2 pi k, c_k(0) = 0, c_0(j) = 1 / (j + 1); x^2 and x^4 by the binomial sums of
// a^j b^(n-j) tau^j; each harmonic damped by q^(k^2), q = exp(-2 pi^2 v).
// vec3(E[x^2], E[x^4], d E[x^2] / dm).
vec3 blc_affine_fract_fourier(float f, float v, float a, float b) {
    float a2 = a * a;
    float b2 = b * b;
    float second = b2 + a * b + a2 / 3.0;
    float fourth = b2 * b2 + 2.0 * a * b * b2 + 2.0 * a2 * b2 + a2 * a * b + a2 * a2 / 5.0;
    float slope = 0.0;
    float q = exp(-2.0 * BLC_PI * BLC_PI * v);
    float damping = q;
    float step = q * q * q;  // q^(2k+1) for k = 1
    vec2 phase1 = vec2(cos(2.0 * BLC_PI * f), sin(2.0 * BLC_PI * f));
    vec2 phase = phase1;  // cos and sin of w f, by the angle sum
    for (int k = 1; k <= 7 && damping > 1e-9; ++k) {
        float w = 2.0 * BLC_PI * float(k);
        // c_k(1) to c_k(4), and x^2's and x^4's sums of a^j b^(n-j) binom(n, j) c_k(j)
        vec2 t1 = vec2(0.0, 1.0) / w;
        vec2 r = vec2(1.0, 0.0) - 2.0 * t1;
        vec2 t2 = vec2(-r.y, r.x) / w;
        r = vec2(1.0, 0.0) - 3.0 * t2;
        vec2 t3 = vec2(-r.y, r.x) / w;
        r = vec2(1.0, 0.0) - 4.0 * t3;
        vec2 t4 = vec2(-r.y, r.x) / w;
        vec2 c2 = 2.0 * a * b * t1 + a2 * t2;
        vec2 c4 = 4.0 * a * b * b2 * t1 + 6.0 * a2 * b2 * t2 + 4.0 * a2 * a * b * t3 + a2 * a2 * t4;
        second += 2.0 * damping * (c2.x * phase.x - c2.y * phase.y);
        fourth += 2.0 * damping * (c4.x * phase.x - c4.y * phase.y);
        slope -= 2.0 * damping * w * (c2.x * phase.y + c2.y * phase.x);
        damping *= step;
        step *= q * q;
        phase = blc_angle_sum(phase, phase1);
    }
    return vec3(second, fourth, slope);
}

// vec3(E[x^2], E[x^4], d E[x^2] / dm) for x = a fract(X) + b, X ~ N(m, v), v > 0.
vec3 blc_affine_fract_terms(float m, float v, float a, float b) {
    float f = fract(m);
    if (blc_within_one_interval(m, v)) {
        float mx = a * f + b;
        float vx = a * a * v;
        return vec3(mx * mx + vx, mx * mx * mx * mx + 6.0 * mx * mx * vx + 3.0 * vx * vx, 2.0 * a * mx);
    }
    float s = sqrt(v);
    if (s >= 0.125) return blc_affine_fract_fourier(f, v, a, b);
    // d E[x^2] / dm = E[2 a x] plus the jumps of x^2 at the integers, b^2 - (a + b)^2, each
    // weighted by the density there.
    vec4 w = blc_affine_fract_window(f, s, a, b);
    return vec3(w.y, w.z, 2.0 * a * w.x + (b * b - (a + b) * (a + b)) * w.w);
}

// x * x for x = a fract(X) + b: exactly, where the product rule would take x for a Gaussian
// (one that wraps is far from it).
vec2 blc_square_of_fract_moments(float m, float v, float a, float b) {
    if (v == 0.0) {
        float x = a * fract(m) + b;
        return vec2(x * x, 0.0);
    }
    vec3 t = blc_affine_fract_terms(m, v, a, b);
    return vec2(t.x, max(t.y - t.x * t.x, 0.0));
}

// E[x 1{z in [alpha, beta)}] and P(z in [alpha, beta)) for z ~ N(0, 1), x = c + d z; `lower`
// and `upper` are blc_normal_tail_density at the ends.
vec2 blc_affine_partial(float c, float d, float alpha, float beta, vec2 lower, vec2 upper) {
    float mass = blc_mass_between(alpha, beta, lower.x, upper.x);
    return vec2(c * mass + d * (lower.y - upper.y), mass);
}

// The integral of (p tau + r) e^(-i w tau) over [lo, hi), as vec2(re, im): the antiderivative
// e^(-i w tau) (p / w^2 + i (p tau + r) / w) at the two ends.
vec2 blc_linear_harmonic(float p, float r, float w, float lo, float hi) {
    float c1 = cos(w * lo);
    float s1 = sin(w * lo);
    float c2 = cos(w * hi);
    float s2 = sin(w * hi);
    float re = p / (w * w);
    float im1 = (p * lo + r) / w;
    float im2 = (p * hi + r) / w;
    return vec2(c2 * re + s2 * im2 - c1 * re - s1 * im1, c2 * im2 - s2 * re - c1 * im1 + s1 * re);
}

// |x| for x = a fract(X) + b, X ~ N(m, v): |x| is a periodic piecewise-linear function of X (a
// triangle wave for abs(2 fract(X) - 1), a sawtooth where x keeps its sign), integrated against X's
// Gaussian as blc_affine_fract_terms integrates x^2: within one period x is Gaussian (the folded
// normal); for s < 1/8 over the pieces [0, c) and [c, 1) of each period near m, c = -b / a
// where x changes sign; wider, by the Fourier series of |x| on [0, 1), each harmonic k damped by
// q^(k^2), q = exp(-2 pi^2 v). E[x^2] is
// blc_affine_fract_terms'. The slope adds to a E[sign x] the jumps of |x| at the integers,
// |b| - |a + b|, weighted by the density there. vec3(E|x|, Var|x|, slope).
vec3 blc_abs_of_fract_linear(float m, float v, float a, float b) {
    float f = fract(m);
    if (v == 0.0) return vec3(abs(a * f + b), 0.0, 0.0);
    if (blc_within_one_interval(m, v))
        return vec3(blc_abs_moments(a * f + b, a * a * v), a * blc_abs_slope(a * f + b, a * a * v));
    float second = blc_affine_fract_terms(m, v, a, b).x;
    float cut = a == 0.0 ? 0.0 : clamp(-b / a, 0.0, 1.0);
    float low = sign(a * 0.5 * cut + b);  // x's sign on [0, cut) and on [cut, 1)
    float high = sign(a * 0.5 * (1.0 + cut) + b);
    float s = sqrt(v);
    float mean = 0.0;
    float slope = 0.0;
    if (s >= 0.125) {
        mean = low * (0.5 * a * cut * cut + b * cut) + high * (0.5 * a * (1.0 - cut * cut) + b * (1.0 - cut));
        float q = exp(-2.0 * BLC_PI * BLC_PI * v);
        float damping = q;
        float step = q * q * q;  // q^(2k+1) for k = 1
        vec2 phase1 = vec2(cos(2.0 * BLC_PI * f), sin(2.0 * BLC_PI * f));
        vec2 phase = phase1;  // cos and sin of w f, by the angle sum
        for (int k = 1; k <= 7 && damping > 1e-9; ++k) {
            float w = 2.0 * BLC_PI * float(k);
            vec2 c = blc_linear_harmonic(low * a, low * b, w, 0.0, cut) +
                     blc_linear_harmonic(high * a, high * b, w, cut, 1.0);
            mean += 2.0 * damping * (c.x * phase.x - c.y * phase.y);
            slope -= 2.0 * damping * w * (c.x * phase.y + c.y * phase.x);
            damping *= step;
            step *= q * q;
            phase = blc_angle_sum(phase, phase1);
        }
    } else {
        float first = floor(f - 6.0 * s);
        float last = floor(f + 6.0 * s);
        float signs = 0.0;
        float comb = 0.0;
        float z = -40.0;  // the current period's lower end, the window's own with no tail
        vec2 end = vec2(0.0);
        for (int i = 0; i < 3 && first + float(i) <= last; ++i) {
            float k = first + float(i);
            float zCut = clamp((k + cut - f) / s, -40.0, 40.0);
            float zNext = clamp((k + 1.0 - f) / s, -40.0, 40.0);
            vec2 atCut = blc_normal_tail_density(zCut);
            vec2 next = blc_normal_tail_density(zNext);
            float c = a * (f - k) + b;
            vec2 below = blc_affine_partial(c, a * s, z, zCut, end, atCut);
            vec2 above = blc_affine_partial(c, a * s, zCut, zNext, atCut, next);
            mean += low * below.x + high * above.x;
            signs += low * below.y + high * above.y;
            comb += end.y / s;
            z = zNext;
            end = next;
        }
        slope = a * signs + (abs(b) - abs(a + b)) * comb;
    }
    mean = max(mean, 0.0);
    return vec3(mean, max(second - mean * mean, 0.0), slope);
}
vec2 blc_abs_of_fract_moments(float m, float v, float a, float b) {
    return blc_abs_of_fract_linear(m, v, a, b).xy;
}

// ---- moments and slope in one call, where they share their work ------------------------------
// blc_<f>_linear returns vec3(E[f(X)], Var[f(X)], beta): where it exists the transform calls it
// instead of blc_<f>_moments and a separate blc_<f>_slope, which these functions therefore lack
// (fract's slope is 1 - the comb of its terms, floor's the comb; ceil, round and roundeven through
// floor's).
vec3 blc_fract_linear(float m, float v) {
    if (v == 0.0) return vec3(fract(m), 0.0, 0.0);
    if (blc_within_one_interval(m, v)) return vec3(fract(m), v, 1.0);
    vec3 t = blc_fract_terms(m, v);
    return vec3(blc_from_second_moment(t.x, t.y, v), 1.0 - t.z);
}
// The angle of (x, y) about the means' direction by its second-order Taylor expansion
// (approximate), the mean t and variance u of a normal, not wrapped: for an angle read only
// through functions of period 2 pi (docs/rules.md, "Angles"). In units of the larger |mean| s,
// so that neither r^2 nor r^4 overflows (x = mx / s, u = v / s^2:
// mx my (vx - vy) / r^4 = x y (ux - uy) / (x^2 + y^2)^2). About the origin a spread of many
// turns, over which a function of period 2 pi takes its average; for
// means beyond the floats, the means' angle, which no spread turns.
vec2 blc_angle_moments(float my, float vy, float mx, float vx) {
    float angle = atan(my, mx);
    if (vx + vy == 0.0) return vec2(angle, 0.0);
    float s = max(abs(mx), abs(my));
    if (isinf(s)) return vec2(angle, 0.0);
    if (!(s > 0.0)) return vec2(0.0, 3.4e38);
    float x = mx / s;
    float y = my / s;
    float ux = vx / s / s;
    float uy = vy / s / s;
    float r4 = (x * x + y * y) * (x * x + y * y);  // in [1, 4]
    float u = (x * x * uy + y * y * ux) / r4;
    float t = angle + x * y * (ux - uy) / r4;
    // A spread past the floats (ux and uy inf, their difference NaN): many turns.
    if (!(u < 3.4e38) || isnan(t)) return vec2(0.0, 3.4e38);
    return vec2(t, u);
}

// atan2(y, x) (approximate): blc_angle_moments' normal wrapped into [-pi, pi) as atan2 wraps it,
// 2 pi (fract(Y) - 1/2) for Y ~ N(t / 2 pi + 1/2, u / 4 pi^2), by fract's exact moments. A spread
// across the cut at +-pi (the means' angle near pi) takes both ends, as atan2 does; one much wider
// than a turn, as about the origin, the uniform angle's mean 0 and variance pi^2 / 3. Returns the
// mean, the variance and fract's slope there, the factor on the gradient at the means.
vec3 blc_atan2_terms(float my, float vy, float mx, float vx) {
    vec2 n = blc_angle_moments(my, vy, mx, vx);
    if (n.y == 0.0) return vec3(n.x, 0.0, 0.0);
    // fract is uniform to float precision long before u = 1e8
    if (!(n.y < 1e8)) return vec3(0.0, BLC_PI * BLC_PI / 3.0, 0.0);
    vec3 f = blc_fract_linear(n.x / (2.0 * BLC_PI) + 0.5, n.y / (4.0 * BLC_PI * BLC_PI));
    return vec3(2.0 * BLC_PI * (f.x - 0.5), 4.0 * BLC_PI * BLC_PI * f.y, f.z);
}
// atan2 under the other sets that share blc's table (li20): blc_angle_moments' normal held to
// atan2's range [-pi, pi], whose variance is at most pi^2, as blc had it before the wrap (but
// about the origin, where it had given the means' undefined angle with no variance: now pi^2).
vec2 blc_atan2_moments(float my, float vy, float mx, float vx) {
    vec2 n = blc_angle_moments(my, vy, mx, vx);
    return vec2(clamp(n.x, -BLC_PI, BLC_PI), min(n.y, BLC_PI * BLC_PI));
}

// fract X for X of mean m and variance v on its range [a, b], through Rule #1's renormalised
// box: the Gaussian on the whole line would spread X over periods it never reaches.
// fract(1.7 q + 0.13) for a uniform q lives on [0.13, 1.83] and comes out twice as dense on
// [0.13, 0.83) as elsewhere; the whole line's Gaussian of the same moments gives a uniform fract
// instead. The box rather than the truncated Gaussian (three times dearer in a loop of them):
// such values are nearly uniform on their range, as an iterated fract is (docs/rules.md §6).
// Its averages by the antiderivatives of fract t, fract(t)^2 and t fract t: with n = floor t and
// f = fract t, n/2 + f^2/2, n/3 + f^3/3 and n/3 + n (n - 1)/4 + f^3/3 + n f^2/2; beta =
// Cov(fract X, X) / v under the same box; a box within one period is X - floor(m) exactly,
// which the antiderivatives' differences would lose to rounding. Bounds beyond 8 standard
// deviations, or a box over more than 8 periods (where fract is nearly uniform either way): the
// whole line's rule.
vec3 blc_box_fract_antiderivatives(float t) {
    float n = floor(t);
    float f = t - n;
    return vec3(0.5 * (n + f * f), (n + f * f * f) / 3.0,
                n / 3.0 + 0.25 * n * (n - 1.0) + f * f * f / 3.0 + 0.5 * n * f * f);
}
vec3 blc_bounded_fract_linear(float m, float v, float a, float b) {
    if (v == 0.0 || blc_bounds_far(m, v, a, b)) return blc_fract_linear(m, v);
    m = clamp(m, a, b);
    vec2 y = blc_kernel_extent(m, v, a, b, 3.0);
    if (y.x == 0.0 || y.y == 0.0) return vec3(fract(m), 0.0, 0.0);
    if (y.x + y.y > 8.0) return blc_fract_linear(m, v);
    float c = floor(m);
    if (floor(m - y.x) == c && floor(m + y.y) == c) {  // one period: fract X = X - c exactly
        float boxVariance = y.x * y.y / 3.0;
        return vec3(m - c, boxVariance, boxVariance / v);
    }  // fract X = fract(X - c): the antiderivatives stay near 0
    vec3 lower = blc_box_fract_antiderivatives(m - y.x - c);
    vec3 middle = blc_box_fract_antiderivatives(m - c);
    vec3 upper = blc_box_fract_antiderivatives(m + y.y - c);
    float mean = blc_box_average(lower.x, middle.x, upper.x, y);
    float second = blc_box_average(lower.y, middle.y, upper.y, y);
    float product = blc_box_average(lower.z, middle.z, upper.z, y);  // E[(X - c) fract X]
    return vec3(mean, max(second - mean * mean, 0.0), (product - (m - c) * mean) / v);
}
vec2 blc_bounded_fract_moments(float m, float v, float a, float b) {
    return blc_bounded_fract_linear(m, v, a, b).xy;
}
vec3 blc_floor_linear(float m, float v) {
    if (v == 0.0 || blc_within_one_interval(m, v)) return vec3(floor(m), 0.0, 0.0);
    vec3 t = blc_fract_terms(m, v);
    float fractVariance = max(t.y - t.x * t.x, 0.0);
    return vec3(m - t.x, max(v + fractVariance - 2.0 * v * (1.0 - t.z), 0.0), t.z);
}
vec3 blc_ceil_linear(float m, float v) {
    if (v == 0.0) return vec3(ceil(m), 0.0, 0.0);
    vec3 f = blc_floor_linear(-m, v);
    return vec3(-f.x, f.y, f.z);
}
vec3 blc_round_linear(float m, float v) {
    return v == 0.0 ? vec3(round(m), 0.0, 0.0) : blc_floor_linear(m + 0.5, v);
}
vec3 blc_roundeven_linear(float m, float v) {
    return v == 0.0 ? vec3(roundEven(m), 0.0, 0.0) : blc_floor_linear(m + 0.5, v);
}
vec3 blc_periodic_step_linear(float m, float v, float lo, float hi) {
    vec2 t = blc_periodic_interval(m, v, lo, hi);
    return vec3(blc_bernoulli(t.x), t.y);
}
vec3 blc_square_of_fract_linear(float m, float v, float a, float b) {
    if (v == 0.0) return vec3(blc_square_of_fract_moments(m, v, a, b), 0.0);
    vec3 t = blc_affine_fract_terms(m, v, a, b);
    return vec3(t.x, max(t.y - t.x * t.x, 0.0), t.z);
}

// The gradient of atan2(y, x) at the means, vec2(d/dy, d/dx) = (x, -y) / (x^2 + y^2): the linear
// part of its first-order Taylor form; 0 at the origin, where it has none.
vec2 blc_atan2_gradient(float my, float mx) {
    float r2 = mx * mx + my * my;
    if (!(r2 > 0.0) || isinf(r2)) return vec2(0.0);
    return vec2(mx, -my) / r2;
}

// x^q of max(u, c) for q > 0, c >= 0 and u ~ N(m, v): the point c with u's mass below it, and
// x^q over the rest of u's normal by blc_power_cov's quadrature. A max that cuts u holds that
// point mass, which x^q's rules on the max's own moments spread into a continuum
// (sqrt(max(x - 0.5, 0)) at x ~ N(0.5, 0.01) had come out 0.192 for 0.130). The slope is
// Cov(f, u) / v from E[f u], whose part above c comes from the same quadrature and whose
// point's part c^q E[u; u < c] has the partial moment m P - s phi (it loses digits where m / s is
// large, for a cut within 8 standard deviations). Where c lies 8 standard deviations
// below m, the max is u itself: blc_power_moments' box, as for x^q of u.
vec3 blc_power_of_max_linear(float m, float v, float c, float q) {
    if (v == 0.0) return vec3(pow(max(m, c), q), 0.0, 0.0);
    float s = sqrt(v);
    float alpha = (c - m) / s;
    if (alpha < -8.0) return vec3(blc_power_moments(m, v, q), blc_power_slope(m, v, q));
    if (alpha > 8.0) return vec3(pow(c, q), 0.0, 0.0);  // all of u below c
    float below = blc_normal_cdf(alpha);
    float above = blc_normal_cdf(-alpha);  // not 1 - below, which loses the tail
    float point = pow(c, q);
    // E[u^q | u > c], E[u^2q | u > c] and E[u^(q+1) | u > c] from Cov(u^q, u | u > c)
    float centre = blc_truncated_mean(m, s, c, 3.4e38);
    vec3 f = blc_power_cov(m, s, q, c, 3.4e38, centre);
    float fu = f.z + centre * f.x;
    // Saturated at the largest float, as blc_bounded_power_moments is.
    float mean = min(below * point + above * f.x, 3.4e38);
    float second = min(below * point * point + above * f.y, 3.4e38);
    float partial = m * below - s * blc_normal_pdf(alpha);  // E[u; u < c]
    float slope = clamp((point * partial + above * fu - mean * m) / v, -3.4e38, 3.4e38);
    return vec3(mean, max(second - mean * mean, 0.0), slope);
}
vec2 blc_power_of_max_moments(float m, float v, float c, float q) {
    return blc_power_of_max_linear(m, v, c, q).xy;
}
