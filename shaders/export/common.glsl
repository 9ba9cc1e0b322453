// The parameter block of fcomb's shaders (FcombLobe, shaders/include/fcomb/lobe.glsl), computed here from n:
//   cubic = (b0, b1, b2, b3), the cubic in u = n (1 - c); epicenter = F_KV as a cubic in u (F_COMB's peak);
//   shape = (n, u_tail, u_connect, 0): 0 from u_tail on, the epicenter polynomial for u <= u_connect.
struct FcombBxLobe {
    vec4 cubic;
    vec4 epicenter;
    vec4 shape;
};

// F_KV = c (1 - 0.786 u) with c = 1 - u/n, exactly: 1 - (0.786 + 1/n) u + (0.786/n) u^2.
vec4 fcomb_bx_kv_epicenter(float n) {
    return vec4(1.0, -(@SLOPE@ + 1.0 / n), @SLOPE@ / n, 0.0);
}

// The exact Blinn-Phong lobe c^n (c clamped to [0, 1]; 0 at c <= 0, where pow is undefined).
float fcomb_bx_blinn_phong(float c, float n) {
    return c > 0.0 ? pow(min(c, 1.0), n) : 0.0;
}

// The library's evaluation of a block (fcomb_f_comb in fcomb/f_comb.glsl, with the [0, 1] clamp of the host):
// u from the unclamped c (c > 1 gives the peak; c <= 0 gives u >= n, past every tail; NaN fails every test),
// one Horner on the coefficients of the side u falls on, 0 from the tail on.
float fcomb_bx_lobe_value(float c, FcombBxLobe lobe) {
    float u = lobe.shape.x * (1.0 - c);
    u = u < 0.0 ? 0.0 : u;
    vec4 k = u <= lobe.shape.z ? lobe.epicenter : lobe.cubic;
    float p = k.x + u * (k.y + u * (k.z + u * k.w));
    return u < lobe.shape.y ? clamp(p, 0.0, 1.0) : 0.0;
}
