// F_KV needs no coefficients: the block holds n and F_KV as the epicenter (no cubic, no tail).
FcombBxLobe fcomb_bx_lobe(float n) {
    n = clamp(n, @NMIN@, @NMAX@);
    return FcombBxLobe(vec4(0.0), fcomb_bx_kv_epicenter(n), vec4(n, n, -1.0, 0.0));
}

// F_KV (Romanyuk et al. 2023, sec. 2): 0.786 n c^2 + (1 - 0.786 n) c factored as c (1 - 0.786 u), clipped at 0
// (fcomb_f_kv in fcomb/f_kv.glsl).
float fcomb_bx_specular(float c, float n) {
    n = clamp(n, @NMIN@, @NMAX@);
    c = c > 0.0 ? min(c, 1.0) : 0.0;
    return max(0.0, c * (1.0 - @SLOPE@ * (n * (1.0 - c))));
}
