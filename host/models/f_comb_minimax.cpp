#include "f_comb_minimax.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "domain.hpp"
#include "lobe_variable.hpp"
#include "remez.hpp"

namespace fcomb {
namespace {

// The exact lobe in u: (1 - u/n)^n for u in [0, n], 0 beyond; via log1p so that large n keeps its digits.
double lobe(double u, double n) { return u < n ? std::exp(n * std::log1p(-u / n)) : 0.0; }

// A root of g, increasing, in [lo_limit, hi_limit] near `guess`: bracket by steps growing outward from the
// guess, then the Illinois variant of regula falsi. Returns the limit itself when g keeps one sign (g < 0
// throughout -> hi_limit, g > 0 -> lo_limit). g must be bounded (the callers pass normalised differences).
double increasing_root(const std::function<double(double)>& g, double guess, double lo_limit, double hi_limit,
                       double step, double xtol, double gtol) {
  double lo = std::clamp(guess, lo_limit, hi_limit), glo = g(lo);
  double hi = lo, ghi = glo;
  if (glo == 0.0) return lo;
  for (double s = step; glo > 0.0; s *= 2.0) {  // walk down
    hi = lo, ghi = glo;
    if (lo == lo_limit) return lo_limit;
    lo = std::max(lo - s, lo_limit), glo = g(lo);
  }
  for (double s = step; ghi < 0.0; s *= 2.0) {  // walk up
    lo = hi, glo = ghi;
    if (hi == hi_limit) return hi_limit;
    hi = std::min(hi + s, hi_limit), ghi = g(hi);
  }
  if (ghi == 0.0) return hi;
  int side = 0;
  double x = lo;
  for (int it = 0; it < 100 && hi - lo > xtol; ++it) {
    x = hi - ghi * (hi - lo) / (ghi - glo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double gx = g(x);
    if (std::abs(gx) <= gtol) return x;
    if (gx < 0.0) {
      lo = x, glo = gx;
      if (side == -1) ghi *= 0.5;
      side = -1;
    } else {
      hi = x, ghi = gx;
      if (side == +1) glo *= 0.5;
      side = +1;
    }
  }
  return x;
}

// The nested fit at one n. Warm starts (each Remez reference, the last junction ratio) carry from one trial to
// the next, so most Remez calls converge in one or two iterations.
class Fitter {
 public:
  explicit Fitter(double n) : n_(n), f_([n](double u) { return lobe(u, n); }) {}

  MinimaxFcomb fit() {
    // Tail: balanced(u_t) - f(u_t) increases with u_t (the pieces' error grows, the tail's falls). Large n puts
    // the root near ln(1/E) ~ 5.2; f(12) < 1e-5 bounds it from above for every n.
    const double hi = std::min(n_, 12.0);
    auto tail_balance = [&](double ut) {
      const double e = balanced(ut), t = lobe(ut, n_);
      return (e - t) / (e + t + 1e-300);
    };
    const double ut = increasing_root(tail_balance, std::min(5.2, 0.9 * hi), 1e-3 * hi, hi, 0.1, 1e-9, 1e-9);
    balanced(ut);  // leave q_, p_, uj_ at the solution
    MinimaxFcomb m;
    m.n = n_;
    m.q = {1.0, q_.coefficients[1], q_.coefficients[2]};
    std::copy(p_.coefficients.begin(), p_.coefficients.end(), m.b.begin());
    m.u_junction = uj_;
    m.u_tail = ut;
    return m;
  }

 private:
  // For a tail u_t: the junction u_j where q's error equals p's (q's rises with u_j, p's falls), and that error.
  double balanced(double ut) {
    ut_ = ut;
    auto junction_balance = [&](double uj) {
      const double eq = fit_q(uj), ep = fit_p(uj);
      return (eq - ep) / (eq + ep + 1e-300);
    };
    const double uj =
        increasing_root(junction_balance, ratio_ * ut, 1e-3 * ut, (1.0 - 1e-3) * ut, 0.05 * ut, 1e-9 * ut, 1e-9);
    return set_junction(uj);
  }

  double set_junction(double uj) {
    uj_ = uj;
    ratio_ = uj / ut_;
    return std::max(fit_q(uj), fit_p(uj));
  }

  double fit_q(double uj) {
    RemezOptions o;
    o.pin = RemezPin::left;
    o.pin_value = 1.0;
    o.reference = q_.reference;
    o.tolerance = 1e-9;
    q_ = remez(f_, 2, 0.0, uj, o);
    return q_.max_error;
  }

  double fit_p(double uj) {
    RemezOptions o;
    o.reference = p_.reference;
    o.tolerance = 1e-9;
    p_ = remez(f_, 3, uj, ut_, o);
    return p_.max_error;
  }

  double n_;
  std::function<double(double)> f_;
  RemezResult q_, p_;
  double uj_ = 0.0, ut_ = 0.0, ratio_ = 0.35;
};

double q_at(const MinimaxFcomb& m, double u) { return m.q[0] + u * (m.q[1] + u * m.q[2]); }
double p_at(const MinimaxFcomb& m, double u) { return m.b[0] + u * (m.b[1] + u * (m.b[2] + u * m.b[3])); }

// max |F - f| on `samples` + 1 equispaced points of [lo, hi] for one piece, both ends included (so the
// falloff piece is measured at its one-sided limits), with the model's clamps.
double piece_error(const MinimaxFcomb& m, double lo, double hi, bool quadratic, int samples) {
  double e = 0.0;
  for (int i = 0; i <= samples; ++i) {
    const double u = lo + (hi - lo) * i / samples;
    const double F = std::clamp(quadratic ? q_at(m, u) : std::max(p_at(m, u), 0.0), 0.0, 1.0);
    e = std::max(e, std::abs(F - lobe(u, m.n)));
  }
  return e;
}

// Fills the measured fields (E and the jumps) from the coefficients.
void measure(MinimaxFcomb& m) {
  m.junction_jump = std::abs(q_at(m, m.u_junction) - p_at(m, m.u_junction));
  m.tail_jump = std::clamp(p_at(m, m.u_tail), 0.0, 1.0);
  m.max_error = minimax_fcomb_measured_error(m);
}

// The table's interpolation variable, x = 1/n, mapped to [0, kMinimaxTableNodes - 1] (node i at s = i).
double table_position(double n) {
  constexpr double x0 = 1.0 / kMinimaxTableMinN, x1 = 1.0 / kMinimaxTableMaxN;
  return (x0 - 1.0 / n) / (x0 - x1) * (kMinimaxTableNodes - 1);
}

using TableRow = std::array<double, 8>;  // a1, a2, b0, b1, b2, b3, u_junction, u_tail

// Generated by minimax_fcomb_table_source() (direct fits at minimax_table_node_n(i)).
constexpr std::array<TableRow, kMinimaxTableNodes> kTable{{
    {-0.976365318663, 0.310621825641, 0.918146189659, -0.810258843849, 0.245244703108, -0.0252919806486, 0.890784945392,
     3.58405934447},  // n = 5
    {-0.975353475056, 0.310769384456, 0.912932981083, -0.79949826906, 0.240283153404, -0.024606964419, 0.900160580123,
     3.62774127526},  // n = 5.16658
    {-0.97433547588, 0.310905070917, 0.907681017226, -0.788746605609, 0.235352200025, -0.023929540727, 0.909228415678,
     3.67206748451},  // n = 5.34464
    {-0.973311255658, 0.311028446159, 0.902396705504, -0.778015326333, 0.230458002084, -0.0232607291085, 0.918015331709,
     3.71703987451},  // n = 5.53542
    {-0.97228077737, 0.311139174753, 0.897086065439, -0.767314990151, 0.225606084211, -0.0226014161465, 0.926544980146,
     3.7626611008},  // n = 5.74032
    {-0.971244027288, 0.311237006289, 0.891754748744, -0.756655300297, 0.22080138474, -0.0219523673376, 0.934838281564,
     3.80893445851},  // n = 5.96097
    {-0.970201010817, 0.311321760599, 0.886408058147, -0.74604515861, 0.216048300324, -0.0213142379839, 0.942913829539,
     3.85586379218},  // n = 6.19926
    {-0.969151749141, 0.311393315849, 0.881050965312, -0.735492716596, 0.211350727473, -0.0206875832222, 0.950788222372,
     3.90345342126},  // n = 6.45739
    {-0.968096276465, 0.311451598815, 0.875688127671, -0.725005423105, 0.206712101043, -0.0200728672274, 0.95847633799,
     3.95170808119},  // n = 6.73796
    {-0.967034637765, 0.311496576939, 0.87032390455, -0.714590069329, 0.202135430128, -0.0194704716907, 0.965991562719,
     4.00063287377},  // n = 7.04401
    {-0.965966886924, 0.311528251774, 0.864962372469, -0.704252831063, 0.197623331417, -0.0188807036099, 0.973345983298,
     4.05023322667},  // n = 7.3792
    {-0.964893085195, 0.311546653548, 0.859607339733, -0.693999308491, 0.193178060245, -0.0183038024522, 0.980550548916,
     4.10051485974},  // n = 7.74787
    {-0.963813299905, 0.311551836632, 0.854262360349, -0.683834563646, 0.188801539491, -0.0177399467369, 0.987615208749,
     4.15148375706},  // n = 8.15532
    {-0.962727603386, 0.311543875751, 0.848930747321, -0.673763155723, 0.184495386479, -0.0171892600844, 0.99454902927,
     4.2031461431},  // n = 8.608
    {-0.961636072066, 0.311522862788, 0.843615585315, -0.663789174302, 0.180260937994, -0.0166518167678, 1.00136029489,
     4.25550846308},  // n = 9.11389
    {-0.96053878571, 0.311488904091, 0.838319742759, -0.653916270664, 0.176099273561, -0.0161276468098, 1.00805659464,
     4.30857736603},  // n = 9.68296
    {-0.959435826772, 0.311442118184, 0.833045883384, -0.64414768726, 0.172011237088, -0.0156167406549, 1.01464489717,
     4.36235969064},  // n = 10.3278
    {-0.958327279853, 0.311382633822, 0.827796477229, -0.634486285467, 0.167997456976, -0.0151190534525, 1.02113161593,
     4.41686245311},  // n = 11.0647
    {-0.957213231229, 0.311310588329, 0.822573811145, -0.624934571707, 0.164058364818, -0.0146345089789, 1.02752266599,
     4.47209283679},  // n = 11.9148
    {-0.956093768463, 0.311226126176, 0.817379998781, -0.615494722008, 0.160194212746, -0.0141630032251, 1.03382351386,
     4.52805818344},  // n = 12.9064
    {-0.954968980066, 0.311129397765, 0.812216990152, -0.606168605148, 0.156405089557, -0.0137044076799, 1.04003922108,
     4.58476598542},  // n = 14.0781
    {-0.953838955193, 0.31102055835, 0.807086580622, -0.596957804276, 0.152690935617, -0.0132585723202, 1.04617448303,
     4.64222387998},  // n = 15.4837
    {-0.952703783424, 0.310899767177, 0.801990419705, -0.587863637532, 0.149051556797, -0.0128253283569, 1.0522336626,
     4.70043964218},  // n = 17.2012
    {-0.951563554532, 0.310767186663, 0.796930019155, -0.578887177069, 0.145486637254, -0.0124044907185, 1.0582208207,
     4.75942118135},  // n = 19.3472
    {-0.950418358319, 0.310622981748, 0.791906760853, -0.570029267138, 0.141995751347, -0.0119958603243, 1.06413974288,
     4.81917653674},  // n = 22.105
    {-0.949268284407, 0.310467319225, 0.786921904108, -0.561290540865, 0.1385783746, -0.0115992261435, 1.06999396392,
     4.87971387402},  // n = 25.7796
    {-0.948113422163, 0.310300367319, 0.781976592917, -0.55267143634, 0.135233893968, -0.0112143670801, 1.07578678849,
     4.94104148175},  // n = 30.9196
    {-0.946953860624, 0.310122295277, 0.77707186264, -0.544172211448, 0.131961617219, -0.0108410536699, 1.08152131026,
     5.00316776923},  // n = 38.6197
    {-0.945789688278, 0.309933272844, 0.77220864624, -0.535792957693, 0.128760781595, -0.0104790496178, 1.08720042995,
     5.06610126406},  // n = 51.4267
    {-0.944620993042, 0.30973346998, 0.76738778028, -0.527533613182, 0.125630561787, -0.0101281131859, 1.09282687058,
     5.12985061224},  // n = 76.9422
    {-0.943447862238, 0.309523056652, 0.762610011057, -0.519393975388, 0.122570077539, -0.00978799847434, 1.09840319077,
     5.19442457163},  // n = 152.709
    {-0.94227038244, 0.309302202439, 0.757875999466, -0.51137371189, 0.119578400185, -0.00945845652253, 1.10393179853,
     5.25983201745},  // n = 10000
}};

}  // namespace

MinimaxFcomb fit_minimax_fcomb(double n) {
  require_shininess(n, kMinShininess, kMaxShininess, "minimax F_COMB");
  MinimaxFcomb m = Fitter(n).fit();
  measure(m);
  return m;
}

double minimax_table_node_n(int i) {
  constexpr double x0 = 1.0 / kMinimaxTableMinN, x1 = 1.0 / kMinimaxTableMaxN;
  const double n = 1.0 / (x0 + (x1 - x0) * i / (kMinimaxTableNodes - 1));
  return std::clamp(n, kMinimaxTableMinN, kMinimaxTableMaxN);  // the ends exactly, despite rounding
}

std::string minimax_fcomb_table_source() {
  std::string out;
  for (int i = 0; i < kMinimaxTableNodes; ++i) {
    const MinimaxFcomb m = fit_minimax_fcomb(minimax_table_node_n(i));
    // 12 digits: far below the interpolation's own error, and a row fits in two lines.
    out += fmt::format("    {{{:.12g}, {:.12g}, {:.12g}, {:.12g}, {:.12g}, {:.12g},\n", m.q[1], m.q[2], m.b[0], m.b[1],
                       m.b[2], m.b[3]);
    out += fmt::format("     {:.12g}, {:.12g}}},  // n = {:.6g}\n", m.u_junction, m.u_tail, m.n);
  }
  return out;
}

MinimaxFcomb minimax_fcomb_from_table(double n) {
  require_shininess(n, kMinimaxTableMinN, kMinimaxTableMaxN, "minimax F_COMB table");
  // 4-point Lagrange on the nodes around n (one-sided at the ends).
  const double s = table_position(n);
  const int i = std::clamp(static_cast<int>(std::floor(s)) - 1, 0, kMinimaxTableNodes - 4);
  const double r = s - i;
  const double w[4] = {-(r - 1) * (r - 2) * (r - 3) / 6, r * (r - 2) * (r - 3) / 2, -r * (r - 1) * (r - 3) / 2,
                       r * (r - 1) * (r - 2) / 6};
  TableRow v{};
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 8; ++k) v[k] += w[j] * kTable[i + j][k];
  MinimaxFcomb m;
  m.n = n;
  m.q = {1.0, v[0], v[1]};
  m.b = {v[2], v[3], v[4], v[5]};
  m.u_junction = v[6];
  m.u_tail = v[7];
  measure(m);
  return m;
}

double minimax_fcomb_u(double u, const MinimaxFcomb& m) {
  double F = 0.0;
  if (u <= m.u_junction) {
    F = q_at(m, u);
  } else if (u < m.u_tail) {
    F = std::max(p_at(m, u), 0.0);
  }
  return std::clamp(F, 0.0, 1.0);
}

double minimax_fcomb(double c, const MinimaxFcomb& m) { return minimax_fcomb_u(lobe_u(clamp_cosine(c), m.n), m); }

double minimax_fcomb_measured_error(const MinimaxFcomb& m) {
  constexpr int kSamples = 4096;
  double e = std::max(piece_error(m, 0.0, m.u_junction, true, kSamples),
                      piece_error(m, m.u_junction, m.u_tail, false, kSamples));
  if (m.u_tail < m.n) e = std::max(e, lobe(m.u_tail, m.n));
  return e;
}

}  // namespace fcomb
