#pragma once
// What the two translation units of the granvdw module share: the parts
// each registers, and small conversions between C++ results and numpy.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <span>
#include <vector>

namespace granvdw::python {

namespace py = pybind11;

void bind_analysis(py::module_& m);    // Box, FrameAnalysis, threads
void bind_trajectory(py::module_& m);  // open, Trajectory, classify

// A numpy copy of `v`, so that the array outlives the next compute().
template <class T, class Out = T>
py::array_t<Out> to_numpy(std::span<const T> v) {
  py::array_t<Out> a(static_cast<py::ssize_t>(v.size()));
  Out* p = a.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i) p[i] = static_cast<Out>(v[i]);
  return a;
}
template <class T, class Out = T>
py::array_t<Out> to_numpy(const std::vector<T>& v) {
  return to_numpy<T, Out>(std::span<const T>(v));
}

// The warnings the C++ code collected during a call (log::collect_warnings),
// issued as Python warnings (UserWarning), which notebooks show.
void issue_warnings();

// OpenMP threads for one call, as --threads of the CLI: set for the calling
// thread and restored afterwards (granvdw.set_num_threads sets it for good).
class ThreadScope {
 public:
  explicit ThreadScope(std::optional<int> threads);
  ~ThreadScope();
  ThreadScope(const ThreadScope&) = delete;
  ThreadScope& operator=(const ThreadScope&) = delete;

 private:
  int previous_ = 0;
};

}  // namespace granvdw::python
