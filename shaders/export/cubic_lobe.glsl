FcombBxLobe fcomb_bx_lobe(float n) {
    n = clamp(n, @NMIN@, @NMAX@);
    vec4 b = fcomb_bx_cubic(n);
    float u_tail = fcomb_bx_cubic_tail(b, n);
    return FcombBxLobe(b, fcomb_bx_kv_epicenter(n), vec4(n, u_tail, @CONNECT@, 0.0));
}

float fcomb_bx_specular(float c, float n) {
    return fcomb_bx_lobe_value(c, fcomb_bx_lobe(n));
}
