// The minimax F_COMB (fcomb's own fit, host/models/f_comb_minimax.hpp): the host's table of direct fits at 32
// nodes uniform in 1/n over [5, 10000], two vec4 per node: (a1, a2, b0, b1) and (b2, b3, u_junction, u_tail),
// with 1 + a1 u + a2 u^2 the peak quadratic and b0 .. b3 the falloff cubic in u.
const vec4 FCOMB_BX_MINIMAX_A[@NODES@] = vec4[@NODES@](
@TABLE_A@);
const vec4 FCOMB_BX_MINIMAX_B[@NODES@] = vec4[@NODES@](
@TABLE_B@);

// 4-point Lagrange interpolation in 1/n between the nodes around n (one-sided at the ends), as
// minimax_fcomb_from_table. The tables are copied to locals once: indexing a const array with a variable
// makes some compilers copy the whole array at every access.
FcombBxLobe fcomb_bx_lobe(float n) {
    n = clamp(n, @NMIN@, @NMAX@);
    vec4 ta[@NODES@] = FCOMB_BX_MINIMAX_A;
    vec4 tb[@NODES@] = FCOMB_BX_MINIMAX_B;
    float s = (@X0@ - 1.0 / n) * @SCALE@;
    int i = clamp(int(floor(s)) - 1, 0, @LAST_ROW@);
    float r = s - float(i);
    float w0 = -(r - 1.0) * (r - 2.0) * (r - 3.0) / 6.0;
    float w1 = r * (r - 2.0) * (r - 3.0) / 2.0;
    float w2 = -r * (r - 1.0) * (r - 3.0) / 2.0;
    float w3 = r * (r - 1.0) * (r - 2.0) / 6.0;
    vec4 a = w0 * ta[i] + w1 * ta[i + 1] + w2 * ta[i + 2] + w3 * ta[i + 3];
    vec4 b = w0 * tb[i] + w1 * tb[i + 1] + w2 * tb[i + 2] + w3 * tb[i + 3];
    return FcombBxLobe(vec4(a.z, a.w, b.x, b.y), vec4(1.0, a.x, a.y, 0.0), vec4(n, b.w, b.z, 0.0));
}

float fcomb_bx_specular(float c, float n) {
    return fcomb_bx_lobe_value(c, fcomb_bx_lobe(n));
}
