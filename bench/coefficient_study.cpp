// Experiment: what other coefficient coders would cost on the quantised coefficients the encoder chooses today.
//   build/bench/cobra_coefficient_study [KG ...]
#include <cmath>
#include <cstdio>
#include <map>

#include <Eigen/Dense>

#include "bench_data.hpp"
#include "cobra/cobra.hpp"
#include "codec/stream_sections.hpp"
#include "coders/coefficients/coefficient_coder.hpp"
#include "container/container.hpp"

using namespace cobra;

namespace {

struct SegmentCoefficients {
  uint32_t bases = 0;
  size_t bytes = 0;
  std::vector<int32_t> q;  // N_B x V
};

struct Parsed {
  TraversalPlan plan;
  uint32_t vertices = 0;
  std::vector<SegmentCoefficients> segments;
  std::map<std::string, size_t> section_bytes;
};

Parsed parse(const std::vector<uint8_t>& stream) {
  Parsed p;
  std::vector<Section> sections = read_sections(stream.data(), stream.size());
  auto reader = [](const Section& s) { return ByteReader(s.payload, s.size, tag_name(s.tag)); };
  const Section* conn = nullptr;
  for (const Section& s : sections) {
    p.section_bytes[tag_name(s.tag)] += s.size;
    if (s.tag == kConnectivityTag) conn = &s;
  }
  StreamPrelude prelude =
      decode_prelude(reader(sections[0]), reader(*conn), DecodeLimits(), DecodedExtent::kAllFrames);
  p.plan = prelude.plan;
  p.vertices = prelude.header.vertices;
  for (const Section& s : sections) {
    if (s.tag != kCoefficientsTag) continue;
    ByteReader in = reader(s);
    read_segment_index(in, prelude.header);
    SegmentCoefficients c;
    c.bases = uint32_t(in.get_varint());
    in.get_f64();
    c.bytes = in.remaining();
    c.q = decode_coefficients(in, p.plan, c.bases, p.vertices);
    p.segments.push_back(std::move(c));
  }
  return p;
}

// An adaptive binary probability (12-bit, LZMA's shift-5 update) and the ideal code length of its decisions.
struct Bit {
  uint16_t p = 2048;  // probability of 0, of 4096
};
struct CostCounter {
  double bits = 0;
  int shift = 5;
  void code(Bit& b, int bit) {
    double p0 = b.p / 4096.0;
    bits -= std::log2(bit ? 1 - p0 : p0);
    if (bit)
      b.p -= b.p >> shift;
    else
      b.p += (4096 - b.p) >> shift;
  }
  void bypass(int n) { bits += n; }
};

// Two-rate mixing (fast and slow adaptation averaged), as in modern coders.
struct Bit2 {
  uint16_t fast = 32768, slow = 32768;
};
struct Cost2 {
  double bits = 0;
  int fast_shift = 4, slow_shift = 7;
  void code(Bit2& b, int bit) {
    double p0 = (double(b.fast) + b.slow) / 131072.0;
    p0 = std::min(std::max(p0, 1.0 / 4096), 1 - 1.0 / 4096);
    bits -= std::log2(bit ? 1 - p0 : p0);
    if (bit) {
      b.fast -= b.fast >> fast_shift;
      b.slow -= b.slow >> slow_shift;
    } else {
      b.fast += (65535 - b.fast) >> fast_shift;
      b.slow += (65535 - b.slow) >> slow_shift;
    }
  }
  void bypass(int n) { bits += n; }
};

// Residual binarisation: zero flag, sign, then the magnitude's exponent in unary (contexts by position), mantissa
// top bit contexted, rest bypass.
template <class Counter, class B>
struct ResidualModel {
  static constexpr int kExp = 20;
  std::vector<B> zero, sign, gt1, exponent, mantissa;
  int classes;
  explicit ResidualModel(int classes_)
      : zero(classes_), sign(classes_), gt1(classes_), exponent(size_t(classes_) * kExp), mantissa(size_t(classes_) * kExp),
        classes(classes_) {}
  void code(Counter& c, int cls, int32_t r) {
    c.code(zero[cls], r != 0);
    if (r == 0) return;
    c.bypass(1);
    uint32_t m = uint32_t(std::abs(r));
    c.code(gt1[cls], m > 1);
    if (m == 1) return;
    uint32_t v = m - 2;  // >= 0
    // Elias-gamma on v + 1: e = floor(log2(v + 1)) in unary with contexts.
    uint32_t w = v + 1;
    int e = 31 - __builtin_clz(w);
    for (int k = 0; k < e; ++k) c.code(exponent[size_t(cls) * kExp + std::min(k, kExp - 1)], 1);
    c.code(exponent[size_t(cls) * kExp + std::min(e, kExp - 1)], 0);
    if (e >= 1) {
      c.code(mantissa[size_t(cls) * kExp + std::min(e, kExp - 1)], (w >> (e - 1)) & 1);
      c.bypass(e - 1);
    }
  }
};

enum class Predictor { kPlan, kZero, kNeighbourMean, kHalfPlan, kHalfNeighbour, kBlend, kThreeQuarterPlan, kFitted };

// Residuals of basis index row under a predictor, in traversal order.
std::vector<int32_t> residuals_of(const TraversalPlan& plan, const int32_t* row, Predictor p,
                                  const std::vector<std::vector<uint32_t>>& neighbours) {
  const size_t n = plan.order.size();
  std::vector<int32_t> r(n);
  for (size_t s = 0; s < n; ++s) {
    const uint32_t v = plan.order[s];
    int64_t pred = 0;
    int64_t para = predict_step(plan, s, row, 1), mean = 0;
    const auto& nb = neighbours[s];
    if (!nb.empty()) {
      int64_t sum = 0;
      for (uint32_t u : nb) sum += row[u];
      mean = rounded_mean(sum, int64_t(nb.size()));
    }
    switch (p) {
      case Predictor::kPlan: pred = para; break;
      case Predictor::kZero: pred = 0; break;
      case Predictor::kNeighbourMean: pred = mean; break;
      case Predictor::kHalfPlan: pred = rounded_mean(para, 2); break;
      case Predictor::kHalfNeighbour: pred = rounded_mean(mean, 2); break;
      case Predictor::kBlend: pred = rounded_mean(para + mean, 2); break;
      case Predictor::kThreeQuarterPlan: pred = rounded_mean(3 * para, 4); break;
      case Predictor::kFitted: pred = para; break;
    }
    r[s] = int32_t(row[v] - pred);
  }
  return r;
}

// Coded neighbours at step s: the distinct vertices of the step's references (with_far: also the parallelograms'
// far vertices), at most max_k.
std::vector<std::vector<uint32_t>> coded_neighbours(const TraversalPlan& plan, bool with_far = false,
                                                    size_t max_k = 1000) {
  std::vector<std::vector<uint32_t>> nb(plan.order.size());
  for (size_t s = 0; s < plan.order.size(); ++s) {
    for (uint32_t i = plan.ref_begin[s]; i < plan.ref_begin[s + 1]; ++i) {
      uint32_t u = plan.refs[i];
      if (!with_far && plan.kind[s] == PredictionKind::kParallelogram && (i - plan.ref_begin[s]) % 3 == 2) continue;
      if (nb[s].size() < max_k && std::find(nb[s].begin(), nb[s].end(), u) == nb[s].end()) nb[s].push_back(u);
    }
  }
  return nb;
}

struct FitConfig {
  double shrink = 1e-3;
  uint32_t lag = 0;          // rows i - lag .. i - 1 are not used for row i's weights
  int weight_bits = 0;       // weights rounded to 2^-bits (0: exact)
  double refit_ratio = 0;    // refit only when i >= last refit * ratio (0: every row)
  uint32_t fit_rows = UINT32_MAX;
  bool scaled = true;
  int scale_mode = 0;  // 0: 1/RMS of values, 1: 1/RMS of the row's residuals, 2: 0 rounded to 2^(k/4)
};

// Least-squares neighbour weights per vertex fitted on the rows already coded (each row scaled to unit RMS),
// shrunk toward the plain mean: the residuals of every row (row 0 and vertices without neighbours: the plan's).
std::vector<std::vector<int32_t>> fitted_residual_rows(const TraversalPlan& plan, const int32_t* q, uint32_t V,
                                                       uint32_t rows, const std::vector<std::vector<uint32_t>>& nb,
                                                       const FitConfig& cfg) {
  const size_t n = plan.order.size();
  std::vector<std::vector<int32_t>> out(rows, std::vector<int32_t>(n));
  std::vector<double> scale(rows);
  for (uint32_t j = 0; j < rows; ++j) {
    double ss = 0;
    for (uint32_t v = 0; v < V; ++v) ss += double(q[size_t(j) * V + v]) * q[size_t(j) * V + v];
    scale[j] = !cfg.scaled ? 1.0 : ss > 0 ? 1 / std::sqrt(ss / V) : 0;
  }
  std::vector<Eigen::MatrixXf> A(n);
  std::vector<Eigen::VectorXf> b(n), w(n);
  for (size_t s = 0; s < n; ++s) {
    const Eigen::Index k = Eigen::Index(nb[s].size());
    A[s] = Eigen::MatrixXf::Identity(k, k) * float(cfg.shrink);
    b[s] = Eigen::VectorXf::Constant(k, k ? float(cfg.shrink / double(k)) : 0.f);
  }
  uint32_t used = 0;      // rows accumulated into A, b
  uint32_t last_fit = 0;  // rows the current weights were fitted on (0: none)
  for (uint32_t i = 0; i < rows; ++i) {
    const int32_t* row = q + size_t(i) * V;
    const uint32_t available = std::min(cfg.fit_rows, i >= cfg.lag ? i - cfg.lag : 0);
    const bool refit = available > last_fit && (cfg.refit_ratio == 0 || last_fit == 0 ||
                                                available >= cfg.refit_ratio * last_fit);
    if (refit) {
      for (; used < available; ++used) {
        const int32_t* rj = q + size_t(used) * V;
        if (cfg.scale_mode == 1) {
          double ss = 0;
          for (int32_t r : out[used]) ss += double(r) * r;
          scale[used] = ss > 0 ? 1 / std::sqrt(ss / V) : 0;
        }
        if (cfg.scale_mode == 2 && scale[used] > 0)
          scale[used] = std::exp2(std::round(std::log2(scale[used]) * 4) / 4);
        for (size_t s = 0; s < n; ++s) {
          const auto& N = nb[s];
          Eigen::VectorXf x(Eigen::Index(N.size()));
          for (size_t a = 0; a < N.size(); ++a) x[Eigen::Index(a)] = float(rj[N[a]] * scale[used]);
          A[s] += x * x.transpose();
          b[s] += x * float(rj[plan.order[s]] * scale[used]);
        }
      }
      for (size_t s = 0; s < n; ++s) {
        if (nb[s].empty()) continue;
        w[s] = A[s].llt().solve(b[s]);
        if (cfg.weight_bits)
          for (Eigen::Index a = 0; a < w[s].size(); ++a)
            w[s][a] = std::round(w[s][a] * (1 << cfg.weight_bits)) / (1 << cfg.weight_bits);
      }
      last_fit = available;
    }
    for (size_t s = 0; s < n; ++s) {
      const uint32_t v = plan.order[s];
      const auto& N = nb[s];
      double pred = 0;
      if (N.empty() || last_fit == 0) {
        pred = double(predict_step(plan, s, row, 1));
      } else {
        for (size_t a = 0; a < N.size(); ++a) pred += double(w[s][Eigen::Index(a)]) * row[N[a]];
      }
      out[i][s] = int32_t(row[v] - std::llround(pred));
    }
  }
  return out;
}

int activity_class(uint64_t activity, int classes, bool half_steps) {
  if (!half_steps) {
    int c = 0;
    while (c + 1 < classes && activity >= (uint64_t(1) << c)) ++c;
    return c;
  }
  // activity in units of 1/2: classes at 0, 1/2, 1, 3/2, 2, 3, 4, 6, 8, 12, ...
  int c = 0;
  uint64_t bound = 1;
  while (c + 1 < classes && activity >= bound) {
    ++c;
    bound = (c % 2) ? bound + (bound + 1) / 2 : bound * 4 / 3;
  }
  return c;
}

struct Scheme {
  const char* name;
  int classes;
  bool half_steps;
  int index_buckets;   // contexts also by basis index bucket (1: none)
  bool mixing;
  bool choose_predictor;  // per basis index the predictor of lowest cost (3 bits each)
  bool fitted = false;     // the fitted neighbour weights among the candidates
};

// Activity in units: 2 * (1.5 mean of refs' |r| + 0.5 previous index's), in units of 1/2 when half_steps.
template <class Counter, class B>
double scheme_bits(const Parsed& p, const Scheme& sc, const std::vector<std::vector<uint32_t>>& nb) {
  double bits = 0;
  const TraversalPlan& plan = p.plan;
  const size_t steps = plan.order.size();
  for (const SegmentCoefficients& seg : p.segments) {
    std::vector<ResidualModel<Counter, B>> models;
    for (int b = 0; b < sc.index_buckets; ++b) models.emplace_back(sc.classes);
    std::vector<uint32_t> mag(p.vertices), prev(p.vertices);
    Counter counter;
    std::vector<std::vector<int32_t>> fitted;
    FitConfig fit;
    fit.weight_bits = 8;
    if (sc.fitted) fitted = fitted_residual_rows(plan, seg.q.data(), p.vertices, seg.bases, coded_neighbours(plan, true, 8), fit);
    for (uint32_t i = 0; i < seg.bases; ++i) {
      const int32_t* row = seg.q.data() + size_t(i) * p.vertices;
      std::vector<int32_t> r = residuals_of(plan, row, Predictor::kPlan, nb);
      if (sc.choose_predictor) {
        // pick by zero-order entropy proxy: sum of log2(1+|r|)
        double best = 1e300;
        for (Predictor pr : {Predictor::kPlan, Predictor::kZero, Predictor::kNeighbourMean, Predictor::kHalfPlan,
                             Predictor::kHalfNeighbour, Predictor::kBlend, Predictor::kThreeQuarterPlan}) {
          std::vector<int32_t> t = residuals_of(plan, row, pr, nb);
          double cost = 0;
          for (int32_t x : t) cost += std::log2(1.0 + std::abs(x));
          if (cost < best) {
            best = cost;
            r = t;
          }
        }
        if (sc.fitted) {
          const std::vector<int32_t>& t = fitted[i];
          double cost = 0;
          for (int32_t x : t) cost += std::log2(1.0 + std::abs(x));
          if (cost < best) r = t;
        }
        counter.bypass(3);
      }
      const int bucket = int(std::min<uint64_t>(sc.index_buckets - 1, uint64_t(i) * sc.index_buckets / seg.bases));
      auto& model = models[size_t(bucket)];
      for (size_t s = 0; s < steps; ++s) {
        const uint32_t* refs = plan.refs.data() + plan.ref_begin[s];
        const size_t n = plan.ref_begin[s + 1] - plan.ref_begin[s];
        uint64_t sum = 0;
        for (size_t k = 0; k < n; ++k) sum += mag[refs[k]];
        uint64_t act2 = n ? (3 * sum + n) / n : 0;  // 2 * 1.5 * mean, rounded
        if (i) act2 += prev[plan.order[s]];
        const int cls = sc.half_steps ? activity_class(act2, sc.classes, true) : activity_class(act2 / 2, sc.classes, false);
        model.code(counter, cls, r[s]);
        mag[plan.order[s]] = uint32_t(std::abs(r[s]));
      }
      std::swap(mag, prev);
    }
    bits += counter.bits;
  }
  return bits;
}

// Proxy cost (sum of log2(1+|r|)) per row: the best of the simple predictors, and of those and each fit variant.
void fitted_study(const Parsed& p) {
  struct Variant {
    const char* name;
    bool with_far;
    size_t max_k;
    FitConfig cfg;
  };
  std::vector<Variant> variants = {
      {"values", true, 8, {3e-4, 0, 8}},
      {"residuals", true, 8, {3e-4, 0, 8, 0, UINT32_MAX, true, 1}},
      {"quarter", true, 8, {3e-4, 0, 8, 0, UINT32_MAX, true, 2}},
  };



  auto proxy = [](const std::vector<int32_t>& t) {
    double c = 0;
    for (int32_t x : t) c += std::log2(1.0 + std::abs(x));
    return c;
  };
  auto nb = coded_neighbours(p.plan);
  for (const SegmentCoefficients& seg : p.segments) {
    std::vector<double> best(seg.bases, 1e300);
    double plan_only = 0, simple = 0;
    for (uint32_t i = 0; i < seg.bases; ++i) {
      const int32_t* row = seg.q.data() + size_t(i) * p.vertices;
      for (Predictor pr : {Predictor::kPlan, Predictor::kZero, Predictor::kNeighbourMean, Predictor::kHalfPlan,
                           Predictor::kHalfNeighbour, Predictor::kBlend, Predictor::kThreeQuarterPlan}) {
        double c = proxy(residuals_of(p.plan, row, pr, nb));
        if (pr == Predictor::kPlan) plan_only += c;
        best[i] = std::min(best[i], c);
      }
      simple += best[i];
    }
    std::printf("   proxy: plan %.0f, best simple %.0f;", plan_only, simple);
    for (const Variant& v : variants) {
      auto rows = fitted_residual_rows(p.plan, seg.q.data(), p.vertices, seg.bases,
                                       coded_neighbours(p.plan, v.with_far, v.max_k), v.cfg);
      double total = 0, alone = 0;
      for (uint32_t i = 0; i < seg.bases; ++i) {
        double c = proxy(rows[i]);
        alone += c;
        total += std::min(best[i], c);
      }
      std::printf(" %s %.0f (%.0f)", v.name, total, alone);
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<double> kgs;
  for (int i = 1; i < argc; ++i) kgs.push_back(std::atof(argv[i]));
  if (kgs.empty()) kgs = {0.3, 0.1};
  const Scheme schemes[] = {
      {"adapt6", 6, false, 1, false, false},       {"adapt12h", 12, true, 1, false, false},
      {"adapt16h", 16, true, 1, false, false},     {"adapt12h-idx4", 12, true, 4, false, false},
      {"adapt12h-mix", 12, true, 1, true, false},  {"adapt12h-mix-idx4", 12, true, 4, true, false},
      {"adapt12h-mix-pred", 12, true, 1, true, true, false},
      {"adapt12h-mix-fit", 12, true, 1, true, true, true},
  };
  std::printf("%-20s %5s %4s %9s %9s", "set", "KG", "N_B", "total", "coefB");
  for (const Scheme& s : schemes) std::printf(" %9s", s.name);
  std::printf("\n");
  for (const std::string& name : bench::data_set_names()) {
    const std::string base = (bench::data_directory() / name / name).string();
    Animation a = read_animation(base + ".pc2", base + ".obj");
    for (double kg : kgs) {
      EncodeOptions o;
      o.target_kg = kg;
      o.clusters = 1;  // one PCA over all vertices: the coefficient layout parse() reads
      EncodeReport report;
      std::vector<uint8_t> stream = encode(a, o, &report);
      Parsed p = parse(stream);
      size_t coef_bytes = p.section_bytes["COEF"];
      auto nb = coded_neighbours(p.plan);
      std::printf("%-20s %5.2f %4u %9zu %9zu", name.c_str(), kg, report.bases, stream.size(), coef_bytes);
      for (const Scheme& s : schemes) {
        double bits = s.mixing ? scheme_bits<Cost2, Bit2>(p, s, nb) : scheme_bits<CostCounter, Bit>(p, s, nb);
        std::printf(" %9.0f", bits / 8);
      }
      std::printf("\n");
      if (std::getenv("FITTED")) fitted_study(p);
      std::fflush(stdout);
    }
  }
}
