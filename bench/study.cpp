// cobra_study: the paper's experiments (section 6) on every animation of COBRA_DATA (COBRA_BENCH_ONLY=a,b restricts),
// as CSV files for scripts/study_report.py (plots, tables; docs/paper-reproduction.md discusses them).
//   build/bench/cobra_study OUTPUT_DIR
// 1. table1.csv   Table 1: basis residual entropy (bits per symbol) of LPC1-4 (weights per vector, and one set for
//                 all vectors: slpc) and Cob1-4 at N_B = 25 and 50, with
//                 COBRA's power-law steps, coefficients quantised finely, and Q such that the basis adds 10% or
//                 0.01% of the truncation error (at least KG 0.3's) (the paper's entropies, 8-10 bits, suggest the finer); the KG of
//                 each row.
// 2. tripling.csv Figures 6-8: at N_B = 20, fine coefficients and Q such that the basis error equals the truncation
//                 error (at least KG 0.3's), the KG when basis vector i's step alone is tripled, under uniform, inverse-eigenvalue (Heu)
//                 and COBRA quantisation.
// 3. shares.csv   Figure 12: at KG <= 0.3 (rate control), bytes of connectivity, basis, means and coefficients for
//                 direct 8-byte, uniform without prediction (Amjoun) and COBRA basis coding.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bench_data.hpp"
#include "cobra/cobra.hpp"
#include "codec/segment_encoder.hpp"
#include "coders/connectivity/connectivity.hpp"

using namespace cobra;

namespace {

struct Study {
  Animation animation;
  TraversalPlan plan;
  double spread = 0;
  std::unique_ptr<TrajectoryView> view;
  std::unique_ptr<SegmentEncoder> segment;

  double kg(const SegmentEncoding& e) const { return 100.0 * std::sqrt(e.squared_error / spread); }
  // The error the basis quantisation is set against: N_B's truncation error, but at least that of KG 0.3 (short
  // clips are nearly lossless at N_B = 50).
  double reference_error(uint32_t n) const {
    return std::max(segment->truncation_error(n), (0.3 / 100) * (0.3 / 100) * spread);
  }
};

Study open_study(const std::string& name) {
  Study s;
  const std::string base = (bench::data_directory() / name / name).string();
  s.animation = read_animation(base + ".pc2", base + ".obj");
  ByteWriter unused;
  s.plan = plan_traversal(encode_connectivity(s.animation.vertices, s.animation.triangles, unused));
  s.spread = centroid_spread(s.animation);
  const Animation& a = s.animation;
  s.view = std::make_unique<TrajectoryView>(a.positions.data(), a.frames, a.vertices);
  PcaRequest request;
  request.max_bases = std::min<Eigen::Index>({3 * Eigen::Index(a.frames), a.vertices, 60});
  s.segment = std::make_unique<SegmentEncoder>(SegmentFrames{a.positions.data(), 0, a.frames, a.vertices, 0}, *s.view,
                                               trajectory_gram(*s.view, 2), request, s.plan, 2);
  return s;
}

// Knobs at n bases: coefficients so fine their error is 1e-4 of `basis_error`, and Q giving that basis error.
Knobs knobs_for(const SegmentEncoder& seg, uint32_t n, double basis_error, const BasisScheme& scheme) {
  Knobs k;
  k.bases = n;
  k.scheme = scheme;
  k.coefficient_step = std::max(std::sqrt(1e-4 * basis_error / seg.modelled_coefficient_error(n, 1.0)),
                                seg.finest_coefficient_step(n));
  k.basis_step = std::max(std::sqrt(basis_error / seg.modelled_basis_error(n, 1.0, scheme)),
                          seg.finest_basis_step(n, scheme));
  return k;
}

void table1(const std::string& name, const Study& s, std::ofstream& out) {
  for (double basis_share : {1e-1, 1e-4})
  for (uint32_t n : {50u, 25u}) {
    if (n > s.segment->max_bases()) continue;
    const Knobs base = knobs_for(*s.segment, n, basis_share * s.reference_error(n), BasisScheme());
    out << name << ',' << n << ',' << basis_share;
    double kg = 0;
    std::string entropies;
    const PredictorChoice kinds[] = {{SignalPredictor::kLpc, 0, false}, {SignalPredictor::kPhysical, 0, false},
                                     {SignalPredictor::kLpc, 0, true}};
    for (const PredictorChoice& kind : kinds)
      for (int order = 1; order <= 4; ++order) {
        Knobs k = base;
        k.scheme.predictor = kind;
        k.scheme.predictor.order = order;
        const SegmentEncoding e = s.segment->encode(k);
        kg = s.kg(e);  // the same for every row: prediction is lossless on the quantised values
        entropies += ',' + std::to_string(e.coded.basis_entropy_bits / (double(n) * 3 * s.animation.frames));
      }
    out << ',' << kg << entropies << '\n';
    std::printf("table 1  %-18s N_B %u  basis share %g  KG %.3f\n", name.c_str(), n, basis_share, kg);
  }
}

void tripling(const std::string& name, const Study& s, std::ofstream& out) {
  const uint32_t n = std::min(20u, s.segment->max_bases());
  const double basis_error = s.reference_error(n);
  const std::pair<const char*, BasisQuantiser> modes[] = {{"uniform", BasisQuantiser::kUniform},
                                                          {"heu", BasisQuantiser::kInverseEigenvalue},
                                                          {"cobra", BasisQuantiser::kCobraExact}};
  for (const auto& [mode, quantiser] : modes) {
    BasisScheme scheme;
    scheme.quantiser = quantiser;
    Knobs k = knobs_for(*s.segment, n, basis_error, scheme);
    const double baseline = s.kg(s.segment->encode(k));
    for (uint32_t i = 0; i < n; ++i) {
      Knobs tripled = k;
      tripled.scheme.step_factors.assign(n, 1.0);
      tripled.scheme.step_factors[i] = 3.0;
      out << name << ',' << mode << ',' << (i + 1) << ',' << baseline << ',' << s.kg(s.segment->encode(tripled))
          << '\n';
    }
    std::printf("tripling %-18s %-8s N_B %u  baseline KG %.3f\n", name.c_str(), mode, n, baseline);
  }
}

void shares(const std::string& name, const Study& s, std::ofstream& out) {
  struct Coder {
    const char* label;
    BasisCoding coding;
    BasisQuantisation quantisation;
    BasisPrediction prediction;
  };
  const Coder coders[] = {{"direct8", BasisCoding::kFloat64, BasisQuantisation::kCobra, BasisPrediction::kCobra},
                          {"amjoun", BasisCoding::kCobra, BasisQuantisation::kUniform, BasisPrediction::kNone},
                          {"cobra", BasisCoding::kCobra, BasisQuantisation::kCobra, BasisPrediction::kCobra}};
  for (const Coder& c : coders) {
    EncodeOptions o;
    o.target_kg = 0.3;
    o.basis_coding = c.coding;
    o.basis_quantisation = c.quantisation;
    o.basis_prediction = c.prediction;
    EncodeReport r;
    encode(s.animation, o, &r);
    const size_t basis = r.section_bytes["basis"] - r.means_bytes;
    out << name << ',' << c.label << ',' << r.kg_error << ',' << r.bases << ',' << r.section_bytes["connectivity"]
        << ',' << basis << ',' << r.means_bytes << ',' << r.section_bytes["coefficients"] << ','
        << r.total_bytes - r.section_bytes["connectivity"] - r.section_bytes["basis"] - r.section_bytes["coefficients"]
        << ',' << r.total_bytes << ',' << r.bpfv << '\n';
    std::printf("shares   %-18s %-8s KG %.3f  N_B %u  %zu bytes\n", name.c_str(), c.label, r.kg_error, r.bases,
                r.total_bytes);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cobra_study OUTPUT_DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const std::vector<std::string> names = bench::data_set_names();
  if (names.empty()) {
    std::fprintf(stderr, "cobra_study: no animations in %s (set COBRA_DATA)\n", bench::data_directory().c_str());
    return 1;
  }
  std::ofstream t1(dir / "table1.csv"), tr(dir / "tripling.csv"), sh(dir / "shares.csv");
  t1 << "dataset,bases,basis_share,kg,lpc1,lpc2,lpc3,lpc4,cob1,cob2,cob3,cob4,slpc1,slpc2,slpc3,slpc4\n";
  tr << "dataset,quantisation,index,baseline_kg,tripled_kg\n";
  sh << "dataset,coder,kg,bases,connectivity,basis,means,coefficients,container,total,bpfv\n";
  for (const std::string& name : names) {
    Study s = open_study(name);
    // An experiment whose settings a data set cannot take (e.g. steps finer than its range allows) is left out of
    // the tables with a note, not the whole study.
    auto attempt = [&](const char* what, auto&& run) {
      try {
        run();
      } catch (const Error& e) {
        std::printf("%-8s %-18s skipped: %s\n", what, name.c_str(), e.what());
      }
    };
    attempt("table 1", [&] { table1(name, s, t1); });
    attempt("tripling", [&] { tripling(name, s, tr); });
    attempt("shares", [&] { shares(name, s, sh); });
    t1.flush(), tr.flush(), sh.flush();
  }
  return 0;
}
