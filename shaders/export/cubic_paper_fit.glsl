// @TITLE@ by the paper's power-of-two fits (Romanyuk et al. 2023, sec. 3, "simplified"): A2, B2, C2 printed as
// polynomials in n (B2 changes at n = 32), for n in [5, 256]. The host recombines them exactly (sums of powers of
// two, exact in double and in these float literals) into the u-form b_k = P_k(n) / n^k, u = n (1 - c), with
// P0 = A2 + B2 + C2, P1 = -(3 A2 + 2 B2 + C2), P2 = 3 A2 + B2, P3 = -A2: evaluating A2 c^3 + B2 c^2 + C2 c from the
// printed terms instead would cancel terms of order 0.08 n^2 to a sum near 0.84. Float error of the b_k: a few
// roundings (at most 2.7e-8 over n in [5, 256] in a float32 replay against the host's double, where the c-form
// route loses 2e-6). 4 Horner steps of 3 fma each, 3 divisions.
float fcomb_bx_fit_poly(vec4 p, float n) {
    return p.x + n * (p.y + n * (p.z + n * p.w));
}

vec4 fcomb_bx_cubic(float n) {
    bool low = n < 32.0;
    float p0 = fcomb_bx_fit_poly(low ? @P0_LOW@ : @P0_HIGH@, n);
    float p1 = fcomb_bx_fit_poly(low ? @P1_LOW@ : @P1_HIGH@, n);
    float p2 = fcomb_bx_fit_poly(low ? @P2_LOW@ : @P2_HIGH@, n);
    float p3 = fcomb_bx_fit_poly(low ? @P3_LOW@ : @P3_HIGH@, n);
    return vec4(p0, p1 / n, p2 / (n * n), p3 / (n * n * n));
}
