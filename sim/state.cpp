#include "state.hpp"

#include "granvdw/parallel.hpp"

namespace granvdw {

void State::reorder(const std::vector<std::uint32_t>& order) {
  const std::size_t n = size();
  std::vector<double> tmp(n);
  for (auto* field : fields()) {
    const double* from = field->data();
#pragma omp parallel for schedule(static) if (n >= kMinParallel)
    for (std::size_t k = 0; k < n; ++k) tmp[k] = from[order[k]];
    field->swap(tmp);
  }
  std::vector<std::uint32_t> moved(n);
#pragma omp parallel for schedule(static) if (n >= kMinParallel)
  for (std::size_t k = 0; k < n; ++k) moved[k] = id[order[k]];
  id.swap(moved);
}

}  // namespace granvdw
