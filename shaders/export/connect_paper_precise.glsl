// F_COMB's junction by the paper's "precise" formula (Romanyuk et al. 2023, sec. 3; host/models/connect.cpp:
// connect_angle_paper_precise), n in [5, 256]: cos(connect) = x(n) by the quadratic formula for F_KV = F_KUB2
// with decimal fits of A2, B2, C2, two pieces at n = 32 (the n < 32 print joins its two fractions with a centred dot,
// read as "-"). Returned as u = n (1 - x), what the block compares against (the host's 2 n sin^2(connect / 2)).
// Float error: x to a few roundings (the terms do not cancel: the largest is ~1e18 at n = 256), hence u to
// ~n * 1e-7. About 25 mul/add, 1 sqrt, 1 division.
float fcomb_bx_connect_paper(float n) {
    float n2 = n * n;
    float n3 = n2 * n;
    float n4 = n3 * n;
    float x;
    if (n >= 32.0) {
        float disc = 15625.0 * n4 + 8453383423744.0 * n2 - 564728000.0 * n3 + 31208448000000.0 - 16664864256000.0 * n;
        x = (1304125.0 * n2 - 5360000.0 + 5522912.0 * n - sqrt(disc)) /
            (2.0 * (652125.0 * n2 + 1632000.0 * n + 92000.0));
    } else {
        float n5 = n4 * n;
        float n6 = n5 * n;
        float num = -110336.0e3 + 1875.0 * n3 + 20744.0e3 * n2 + 90990592.0 * n;
        float disc = 12808617984.0e6 + 86744733184.0e3 * n3 + 1636015759294464.0 * n2 - 918864330752.0e4 * n +
                     3515625.0 * n6 + 7779.0e7 * n5 - 473520128.0e4 * n4;
        float den = 2.0 * (26112000.0 * n + 10434000.0 * n2 + 1472000.0);
        x = num / den - sqrt(disc) / den;
    }
    return n * (1.0 - clamp(x, -1.0, 1.0));
}
