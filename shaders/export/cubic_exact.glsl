// @TITLE@: the cubic through (u, value) = @NODES@, u = n (1 - c); @COEFFS@.
vec4 fcomb_bx_cubic(float n) {
    vec2 a = @NODE0@;
    vec2 r = fcomb_bx_node(@LNQ@, n);
    vec2 l = fcomb_bx_node(@LNG@, n);
    return fcomb_bx_cubic_through_nodes(vec4(a.x, r.x, l.x, n), vec4(a.y, r.y, l.y, 0.0), vec4(@V0@, @Q@, @G@, 0.0));
}
