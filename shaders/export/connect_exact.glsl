// F_COMB's junction: the root of F_KV = F_KUB2 (both unclipped) in (0, min(u_tail, 1/0.786, n)) nearest the 0.6
// level point u_E; u_E itself where they do not cross (n below ~3.7, the host's connect_fallback). Their
// difference g is a cubic in u: the zeros of g' split the interval into pieces where g is monotone, and each
// piece whose ends differ in sign holds one root, found by bisection.
float fcomb_bx_connect_g(vec4 g, float u) {
    return g.x + u * (g.y + u * (g.z + u * g.w));
}

float fcomb_bx_connect(vec4 b, float n, float u_tail) {
    vec4 g = vec4(1.0 - b.x, -(@SLOPE@ + 1.0 / n) - b.y, @SLOPE@ / n - b.z, -b.w);
    float u_end = min(min(u_tail, 1.0 / @SLOPE@), n * (1.0 - 1.0e-6));
    float u_e = fcomb_bx_node(@LNE@, n).x;
    // Zeros of g' = g1 + 2 g2 u + 3 g3 u^2 inside (0, u_end), in increasing order.
    float c1 = u_end;
    float c2 = u_end;
    float qa = 3.0 * g.w;
    float qb = 2.0 * g.z;
    float disc = qb * qb - 4.0 * qa * g.y;
    if (qa != 0.0 && disc >= 0.0) {
        float q = -0.5 * (qb + (qb < 0.0 ? -sqrt(disc) : sqrt(disc)));
        float r1 = q / qa;
        float r2 = q != 0.0 ? g.y / q : r1;
        c1 = clamp(min(r1, r2), 0.0, u_end);
        c2 = clamp(max(r1, r2), 0.0, u_end);
    } else if (qa == 0.0 && qb != 0.0) {
        c1 = clamp(-g.y / qb, 0.0, u_end);
    }
    float best = -1.0;
    float a = 0.0;
    for (int piece = 0; piece < 3; ++piece) {
        float e = piece == 0 ? c1 : (piece == 1 ? c2 : u_end);
        float ga = fcomb_bx_connect_g(g, a);
        float ge = fcomb_bx_connect_g(g, e);
        if (e > a && ((ga < 0.0) != (ge < 0.0) || ge == 0.0)) {
            float lo = a;
            float hi = e;
            for (int i = 0; i < 40; ++i) {
                float mid = 0.5 * (lo + hi);
                if ((fcomb_bx_connect_g(g, mid) < 0.0) == (ga < 0.0)) lo = mid; else hi = mid;
            }
            float root = 0.5 * (lo + hi);
            if (best < 0.0 || abs(root - u_e) < abs(best - u_e)) best = root;
        }
        a = max(a, e);
    }
    return best < 0.0 ? u_e : best;
}
