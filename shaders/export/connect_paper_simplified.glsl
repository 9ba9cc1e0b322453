// F_COMB's junction by the paper's "simplified" power-of-two polynomial (Romanyuk et al. 2023, sec. 3;
// host/models/connect.cpp: connect_angle_paper_simplified), n in [5, 256]: connect(n) in radians, three pieces
// (n < 32, [32, 100), >= 100), the printed sums of powers of two as constant expressions (exact in float; the same
// terms as the host's). Returned as u = 2 n sin^2(connect / 2), n (1 - cos connect) without its cancellation. Float
// error: a few roundings of the angle, relative. 2 fma, 1 sin, 3 mul.
float fcomb_bx_connect_paper(float n) {
    // (constant, n, n^2) coefficients of each piece.
    vec3 k;
    if (n < 32.0) {
        k = vec3(1.0 / 2.0 - 1.0 / 16.0 - 1.0 / 64.0 - 1.0 / 128.0 - 1.0 / 512.0, -1.0 / 64.0,
                 1.0 / 4096.0 + 1.0 / 262144.0);
    } else if (n < 100.0) {
        k = vec3(1.0 / 4.0 + 1.0 / 128.0 + 1.0 / 1024.0, -(1.0 / 128.0 - 1.0 / 256.0 - 1.0 / 1024.0 + 1.0 / 32768.0),
                 1.0 / 65536.0 - 1.0 / 1048576.0 - 1.0 / 2097152.0);
    } else {
        k = vec3(1.0 / 8.0 + 1.0 / 64.0 + 1.0 / 128.0, -(1.0 / 2048.0 + 1.0 / 16384.0 + 1.0 / 32768.0),
                 1.0 / 1048576.0);
    }
    float angle = k.x + n * (k.y + n * k.z);
    float s = sin(0.5 * angle);
    return 2.0 * n * s * s;
}
