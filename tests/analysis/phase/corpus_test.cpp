// The labelled phase corpus (corpus/corpus.csv): synthetic and simulated
// states, each with its label and why. Every label must come out right; the
// confusion matrix is printed. Then every threshold is moved by +-10 %: a
// label may change only where the case lies within 10 % of that threshold
// (a decision threshold) or within 10 % of any (a threshold that sets what
// the evidence counts), and never to a phase that is not a neighbour of its
// own.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "frame.hpp"
#include "granvdw/trajectory_reader.hpp"
#include "phase/phase_classifier.hpp"
#include "phase/phase_evidence.hpp"
#include "phase/phase_thresholds.hpp"
#include "pipeline.hpp"

namespace granvdw {
namespace {

const std::string kDir = std::string(GRANVDW_SOURCE_DIR) + "/tests/analysis/phase/corpus/";

struct Case {
  std::string file, label, options, why;
  std::vector<Frame> frames;
  std::vector<FrameAnalysis> analyses;
};

// corpus.csv: file,label,options,why (why is the rest of the line; options
// "walls=ZLO:ZHI" for a LAMMPS dump, whose box is taller than the wall gap).
std::vector<Case> read_corpus() {
  std::ifstream in(kDir + "corpus.csv");
  std::vector<Case> cases;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
    cases.push_back(
        {line.substr(0, a), line.substr(a + 1, b - a - 1), line.substr(b + 1, c - b - 1), line.substr(c + 1), {}, {}});
  }
  return cases;
}

// Every frame of the file, analysed once.
void load(Case& c) {
  ReaderOptions how;
  how.diameter = 70e-6;  // every corpus file stores it; this is only the fallback
  if (c.options.rfind("walls=", 0) == 0) {
    const auto colon = c.options.find(':');
    how.walls =
        std::array<double, 2>{std::stod(c.options.substr(6, colon - 6)), std::stod(c.options.substr(colon + 1))};
  }
  const auto reader = open_trajectory(kDir + c.file, how);
  const double d = reader->diameter().value_or(70e-6);
  for (std::size_t i = 0; i < reader->n_frames(); ++i) {
    c.frames.push_back(load_frame(*reader, i, d));
    c.analyses.emplace_back();
    c.analyses.back().compute(c.frames.back());
  }
}

Evidence evidence(const Case& c, const PhaseThresholds& t) {
  PhaseEvidence e(t);
  for (std::size_t i = 0; i < c.frames.size(); ++i) e.accumulate(c.frames[i], c.analyses[i]);
  return e.evidence();
}

struct Labelled {
  std::string label;
  PhaseClassifier classifier;
};

Labelled classify(const Case& c, const PhaseThresholds& t) {
  Labelled l{"", PhaseClassifier(t)};
  l.classifier.compute(evidence(c, t));
  l.label = to_string(l.classifier.phase());
  return l;
}

// Phases one decision apart: a threshold that moves a little may turn a
// label into a neighbour, never further.
bool neighbours(const std::string& a, const std::string& b) {
  static const std::set<std::pair<std::string, std::string>> n = {{"cluster", "RCP-G"},
                                                                  {"cluster", "PC-G"},
                                                                  {"RCP-G", "PC-G"},
                                                                  {"RCP-G", "L-G"},
                                                                  {"RCP-G", "homogeneous-gas"},
                                                                  {"PC-G", "homogeneous-gas"},
                                                                  {"L-G", "homogeneous-gas"},
                                                                  {"L-G", "homogeneous-liquid"},
                                                                  {"homogeneous-gas", "homogeneous-liquid"},
                                                                  {"traveling-wave", "homogeneous-gas"},
                                                                  {"traveling-wave", "homogeneous-liquid"},
                                                                  {"cluster", "homogeneous-liquid"}};
  return a == b || a == "undecided" || b == "undecided" || n.count({a, b}) || n.count({b, a});
}

// The threshold a criterion is measured against ("noise_factor x_noise" is
// noise_factor's).
std::string threshold_of(const Criterion& k) {
  return k.threshold_name == "noise_factor x_noise" ? "noise_factor" : k.threshold_name;
}

// Thresholds that name a criterion of the decisions (the others set what
// the evidence counts).
std::set<std::string> decision_thresholds(const std::vector<Labelled>& base) {
  std::set<std::string> names;
  for (const Labelled& l : base)
    for (const Decision& d : l.classifier.decisions())
      for (const Criterion& k : d.criteria) names.insert(threshold_of(k));
  return names;
}

// The smallest |distance| of a decision taken to the threshold `name`.
double distance_to(const PhaseClassifier& c, const std::string& name) {
  double best = INFINITY;
  for (const Decision& d : c.decisions())
    for (const Criterion& k : d.criteria)
      if (threshold_of(k) == name) best = std::min(best, std::fabs(k.distance));
  return best;
}

class Corpus : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cases_ = new std::vector<Case>(read_corpus());
    for (Case& c : *cases_) load(c);
  }
  static void TearDownTestSuite() {
    delete cases_;
    cases_ = nullptr;
  }
  static std::vector<Case>* cases_;
};
std::vector<Case>* Corpus::cases_ = nullptr;

TEST_F(Corpus, EveryLabelIsRightAndTheMatrixIsPrinted) {
  const std::vector<Case>& cases = *cases_;
  ASSERT_GE(cases.size(), 40u);
  std::vector<std::string> labels;
  for (int p = 0; p <= static_cast<int>(Phase::undecided); ++p) labels.emplace_back(to_string(static_cast<Phase>(p)));
  std::map<std::pair<std::string, std::string>, int> matrix;
  std::size_t synthetic = 0, right = 0;
  for (const Case& c : cases) {
    const Labelled l = classify(c, {});
    ++matrix[{c.label, l.label}];
    synthetic += c.file.rfind("syn-", 0) == 0;
    right += l.label == c.label;
    EXPECT_EQ(l.label, c.label) << c.file << ": " << c.why << " (margin " << l.classifier.margin() << ", nearest "
                                << l.classifier.nearest().quantity << ")";
    std::printf("  %-48s %-19s margin %.3f (%s)\n", c.file.c_str(), l.label.c_str(), l.classifier.margin(),
                l.classifier.nearest().quantity.c_str());
  }
  std::printf(
      "\nconfusion matrix (rows: corpus label, columns: classify), %zu states (%zu synthetic, %zu "
      "simulated), %zu right\n%-19s",
      cases.size(), synthetic, cases.size() - synthetic, right, "");
  // Columns by short names: the homogeneous pair would read alike cut to six letters.
  auto shortname = [](const std::string& l) {
    return l == "homogeneous-gas"      ? std::string("gas")
           : l == "homogeneous-liquid" ? std::string("liquid")
           : l == "traveling-wave"     ? std::string("wave")
           : l == "undecided"          ? std::string("undec.")
                                       : l;
  };
  for (const std::string& l : labels) std::printf(" %7s", shortname(l).c_str());
  std::printf("\n");
  for (const std::string& row : labels) {
    std::printf("%-19s", row.c_str());
    for (const std::string& col : labels) std::printf(" %7d", matrix[{row, col}]);
    std::printf("\n");
  }
}

TEST_F(Corpus, ThresholdsMovedByTenPercentChangeOnlyTheCasesNearThem) {
  const std::vector<Case>& cases = *cases_;
  std::vector<Labelled> base;
  for (const Case& c : cases) base.push_back(classify(c, {}));
  const std::set<std::string> decisive = decision_thresholds(base);
  const std::set<std::string> integers = {"aggregate_min", "z_crystal", "profile_modes", "swings_min"};
  std::size_t moved = 0, changed = 0;
  for (const auto& [name, value] : threshold_values(PhaseThresholds{})) {
    for (const double factor : {0.9, 1.1}) {
      PhaseThresholds t;
      double v = value * factor;
      if (integers.count(name)) v = std::round(v);
      if (v == value) continue;  // an integer threshold 10 % does not move
      apply_thresholds(t, {name + "=" + std::to_string(v)});
      ++moved;
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const Labelled l = classify(cases[i], t);
        if (l.label == base[i].label) continue;
        ++changed;
        const double near = decisive.count(name) ? distance_to(base[i].classifier, name) : base[i].classifier.margin();
        // An integer threshold moves by its rounded step, not by 10 %.
        const double allowed = std::fabs(v - value) / value + 1e-9;
        EXPECT_LE(near, allowed) << name << " x " << factor << " turns " << cases[i].file << " from " << base[i].label
                                 << " into " << l.label << " though it lies " << near << " from it";
        EXPECT_TRUE(neighbours(base[i].label, l.label)) << name << " x " << factor << " makes " << cases[i].file
                                                        << " jump from " << base[i].label << " to " << l.label;
      }
    }
  }
  std::printf("  %zu threshold moves, %zu label changes over %zu states\n", moved, changed, cases.size());
  EXPECT_GT(moved, 40u);
}

}  // namespace
}  // namespace granvdw
