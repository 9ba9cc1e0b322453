// expm1(x) = e^x - 1 without the cancellation of exp(x) - 1 near 0 (GLSL has no expm1): the Taylor series through
// x^9 for |x| < 0.5 (truncation below 6e-9 relative), exp(x) - 1 beyond (there |e^x - 1| > 0.39).
float fcomb_bx_expm1(float x) {
    if (abs(x) < 0.5) {
        return x * (1.0 + x / 2.0 * (1.0 + x / 3.0 * (1.0 + x / 4.0 * (1.0 + x / 5.0 * (1.0 + x / 6.0 *
               (1.0 + x / 7.0 * (1.0 + x / 8.0 * (1.0 + x / 9.0))))))));
    }
    return exp(x) - 1.0;
}

// The node where c^n falls to a level, as (u, n - u): u = n (1 - level^(1/n)) = -n expm1(ln(level) / n) and its
// distance to the c = 0 node, n level^(1/n), each with a few roundings of relative error (for small n the nodes
// crowd towards u = n, where n - u computed from u would lose digits).
vec2 fcomb_bx_node(float ln_level, float n) {
    return vec2(-n * fcomb_bx_expm1(ln_level / n), n * exp(ln_level / n));
}

float fcomb_bx_cubic_u(vec4 b, float u) {
    return b.x + u * (b.y + u * (b.z + u * b.w));
}

// u_j - u_i from whichever pair is smaller, the u or the distances w = n - u to the last node.
float fcomb_bx_gap(float ui, float wi, float uj, float wj) {
    return ui + uj <= wi + wj ? uj - ui : wi - wj;
}

// The cubic in u through (u.x, v.x) ... (u.w, v.w), u.w = n, w = n - u: Newton divided differences, then
// monomials (the host's CubicCoefficients::through_nodes; in u the nodes are O(1) apart or, for small n, their
// gaps come from w).
vec4 fcomb_bx_cubic_through_nodes(vec4 u, vec4 w, vec4 v) {
    float g01 = fcomb_bx_gap(u.x, w.x, u.y, w.y);
    float g12 = fcomb_bx_gap(u.y, w.y, u.z, w.z);
    float g02 = fcomb_bx_gap(u.x, w.x, u.z, w.z);
    float d01 = (v.y - v.x) / g01;
    float d12 = (v.z - v.y) / g12;
    float d23 = (v.w - v.z) / w.z;
    float d012 = (d12 - d01) / g02;
    float d123 = (d23 - d12) / w.y;
    float d0123 = (d123 - d012) / w.x;
    // d0 + (x - u0) (d01 + (x - u1) (d012 + (x - u2) d0123)), expanded from the inside out.
    float e0 = d012 - d0123 * u.z;
    float e1 = d0123;
    float f0 = d01 - e0 * u.y;
    float f1 = e0 - e1 * u.y;
    float f2 = e1;
    return vec4(v.x - f0 * u.x, f0 - f1 * u.x, f1 - f2 * u.x, f2);
}

// The tail rule (host/models/cubic.cpp): the cubic is 0 from its first local minimum in (0, n) on (the smaller
// root of p'(u) = b1 + 2 b2 u + 3 b3 u^2 with p'' > 0, by the cancellation-free quadratic formula), if p is
// still positive there; else from its first zero (only 2 < n < 3; bisection); else from u = n (c = 0).
float fcomb_bx_cubic_tail(vec4 b, float n) {
    float qa = 3.0 * b.w;
    float qb = 2.0 * b.z;
    float qc = b.y;
    float best = n;
    if (qa == 0.0) {
        if (qb > 0.0 && -qc / qb > 0.0 && -qc / qb < best) best = -qc / qb;
    } else {
        float disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
            float q = -0.5 * (qb + (qb < 0.0 ? -sqrt(disc) : sqrt(disc)));
            float r1 = q / qa;
            if (r1 > 0.0 && r1 < best && qb + 2.0 * qa * r1 > 0.0) best = r1;
            if (q != 0.0) {
                float r2 = qc / q;
                if (r2 > 0.0 && r2 < best && qb + 2.0 * qa * r2 > 0.0) best = r2;
            }
        }
    }
    if (best < n && fcomb_bx_cubic_u(b, best) > 0.0) return best;
    float lo = 0.0;
    float hi = best;
    for (int i = 0; i < 40; ++i) {
        float mid = 0.5 * (lo + hi);
        if (fcomb_bx_cubic_u(b, mid) > 0.0) lo = mid; else hi = mid;
    }
    return lo;
}
