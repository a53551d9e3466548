#pragma once
// The phase-diagram table: one row per run with its parameters, protocol,
// label, margin and evidence. Rows come from classified runs or from earlier
// tables (a sweep classifies each point into a one-row CSV and merges them),
// matched by column name, so a row that only names a few columns (a failed
// point: parameters, protocol, label "failed") is fine. Fields are text and
// numbers are written as the shortest decimal that reads back exactly, so
// equal parameters compare equal across files.
//
// Metastability (thesis 3.4.2): runs of the same point -- equal A/d, phi,
// eps, H, g and seed -- started by different protocols (random, anneal,
// swap) whose labels differ are marked metastable = yes; points with
// several protocols that agree get no; single-protocol points stay empty.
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

  // A classified run; `protocol` empty: the run's init mode.
  void add(const RunClassifier& run, const std::string& protocol);
  // Every row of a CSV file with a header line; unknown columns are errors,
  // missing ones stay empty.
  void read_csv(const std::string& path);

  // Sorted by eps, H, g, phi, A/d, seed, protocol; metastable column filled.
  void finish();

  std::size_t size() const { return rows_.size(); }
  const Row& row(std::size_t i) const { return rows_[i]; }
  const std::string& get(std::size_t i, const std::string& name) const { return rows_[i][column(name)]; }

  void write_csv(const std::string& path) const;
  // The columns a reader needs, as a Markdown table; `appendix` follows it.
  void write_markdown(const std::string& path, const std::string& appendix = {}) const;

  // RCP-G/PC-G boundary points: for every (eps, phi, H, g), the midpoint
  // between the largest A/d labelled RCP-G below the smallest labelled PC-G
  // and that PC-G amplitude, the half-gap as its error. Metastable and
  // failed rows are left out.
  struct Boundary {
    double hamaker, gravity, phi;
    BoundaryPoint point;
  };
  std::vector<Boundary> rcp_pc_boundary() const;

 private:
  std::vector<Row> rows_;
};

}  // namespace granvdw
