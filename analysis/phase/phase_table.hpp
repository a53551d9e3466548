#pragma once
// The phase-diagram table: one row per run with its parameters, protocol,
// label, margin and evidence. Rows come from classified runs or from earlier
// tables (a sweep classifies each point into a one-row CSV and merges them),
// matched by column name, so a row that only names a few columns (a failed
// point: parameters, protocol, label "failed") is fine. Fields are text and
// numbers are written as the shortest decimal that reads back exactly, so
// equal parameters compare equal across files.
//
// Metastability (thesis 3.4.2): a point -- equal A/d, phi, eps, H, g and
// seed -- run both from a random start and from a homogeneous state at a
// higher A (protocol anneal) is metastable = yes on those rows when their
// labels differ, no when they agree; other rows stay empty.
// The swap test (thesis 5.3.1) is its own evidence: a swap row (started
// from the random run at start_A_d) whose random labels at its own A and at
// start_A_d differ gets swap_test = keeps-start (the start's label: the
// structure survives the change of drive, irreversible), follows-A (the
// random start's label at its A) or neither.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "phase/boundary_fit.hpp"
#include "phase/run_classifier.hpp"

namespace granvdw {

class PhaseTable {
 public:
  using Row = std::vector<std::string>;  // fields in columns() order

  static const std::vector<std::string>& columns();
  static std::size_t column(const std::string& name);  // throws for an unknown name

  // A classified run; `protocol` empty: the run's init mode;
  // `start_amplitude`: A/d of the run its start frame came from (NaN: none).
  void add(const RunClassifier& run, const std::string& protocol, double start_amplitude = NAN);
  // Every row of a CSV file with a header line; unknown columns are errors,
  // missing ones stay empty.
  void read_csv(const std::string& path);

  // Sorted by eps, H, g, phi, A/d, seed, protocol; metastable and
  // swap_test columns filled.
  void finish();

  std::size_t size() const { return rows_.size(); }
  const Row& row(std::size_t i) const { return rows_[i]; }
  const std::string& get(std::size_t i, const std::string& name) const { return rows_[i][column(name)]; }

  void write_csv(const std::string& path) const;
  // The columns a reader needs, as a Markdown table; `appendix` follows it.
  void write_markdown(const std::string& path, const std::string& appendix = {}) const;

  // RCP-G/PC-G boundary points: for every (eps, phi, H, g), the midpoint
  // between the largest A/d labelled RCP-G below the smallest labelled PC-G
  // and that PC-G amplitude, the half-gap as its error, from the random and
  // anneal rows that are not metastable (swap, crystal and file starts
  // carry another run's structure; failed rows have no label).
  struct Boundary {
    double hamaker, gravity, phi;
    BoundaryPoint point;
  };
  std::vector<Boundary> rcp_pc_boundary() const;

 private:
  std::vector<Row> rows_;
};

}  // namespace granvdw
