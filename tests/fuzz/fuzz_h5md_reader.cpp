// libFuzzer target, structure-aware: the input bytes choose an H5MD file
// (shapes, types, string kinds, units, steps, values), which is written with
// the HDF5 API and then read as the analyzer reads it. Only granvdw::Error
// may come out. libhdf5 parses only the well-formed files it wrote itself,
// so its own crashes on corrupt metadata (see README.md) stay out of the way.
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "granvdw/hdf5.hpp"
#include "reader_checks.hpp"

namespace {

using granvdw::h5::Id;

const char* const kUnits[] = {"",      "1",       "m",     "nm",    "um",      "\u00b5m", "\u00c5",  "A",
                              "mm",    "cm",      "m s-1", "nm ps-1", "nm/ps", "s",        "ps",      "furlong",
                              "m/",    "/s",      "m s^-1", "Angstrom fs-1", "m s-2", "1 m", "s-1", "m2"};
const char* const kBoundary[] = {"periodic", "none", "open", "", "Periodic"};

class Builder {
 public:
  explicit Builder(FuzzedDataProvider& p) : p_(p) {}

  std::string unit() {
    if (p_.ConsumeIntegralInRange(0, 9) == 0) return p_.ConsumeRandomLengthString(12);
    return p_.PickValueInArray(kUnits);
  }

  // Fixed (three paddings) or variable length, ASCII or UTF-8, scalar or
  // array; now and then not a string at all.
  void strings(hid_t obj, const char* name, const std::vector<std::string>& values) {
    const int kind = p_.ConsumeIntegralInRange(0, 7);
    if (kind == 7) {
      Id s(H5Screate(H5S_SCALAR));
      Id a(H5Acreate2(obj, name, H5T_NATIVE_INT, s, H5P_DEFAULT, H5P_DEFAULT));
      const int v = 3;
      H5Awrite(a, H5T_NATIVE_INT, &v);
      return;
    }
    const bool scalar = values.size() == 1 && p_.ConsumeBool();
    hsize_t n = values.size();
    Id space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr));
    Id t(H5Tcopy(H5T_C_S1));
    H5Tset_cset(t, kind % 2 ? H5T_CSET_UTF8 : H5T_CSET_ASCII);
    if (kind >= 5) {
      H5Tset_size(t, H5T_VARIABLE);
      std::vector<const char*> ptrs;
      for (const auto& v : values) ptrs.push_back(v.c_str());
      Id a(H5Acreate2(obj, name, t, space, H5P_DEFAULT, H5P_DEFAULT));
      if (!ptrs.empty()) H5Awrite(a, t, ptrs.data());
      return;
    }
    std::size_t len = 1;
    for (const auto& v : values) len = std::max(len, v.size() + (kind == 4 ? 1 : 0));
    H5Tset_size(t, len);
    H5Tset_strpad(t, kind == 2 ? H5T_STR_SPACEPAD : kind == 4 ? H5T_STR_NULLTERM : H5T_STR_NULLPAD);
    std::string buf(len * values.size(), kind == 2 ? ' ' : '\0');
    for (std::size_t i = 0; i < values.size(); ++i) buf.replace(i * len, values[i].size(), values[i]);
    Id a(H5Acreate2(obj, name, t, space, H5P_DEFAULT, H5P_DEFAULT));
    if (!buf.empty()) H5Awrite(a, t, buf.data());
  }

  // The expected shape mostly, else any of rank 0 to 3.
  std::vector<hsize_t> shape(std::vector<hsize_t> expected) {
    if (p_.ConsumeIntegralInRange(0, 5) > 0) return expected;
    std::vector<hsize_t> dims(p_.ConsumeIntegralInRange(0, 3));
    for (auto& d : dims) d = p_.ConsumeIntegralInRange(0, 5);
    return dims;
  }

  double value(double scale) {
    switch (p_.ConsumeIntegralInRange(0, 15)) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -scale;
      case 3: return 0;
      case 4: return p_.ConsumeFloatingPoint<double>();
      default: return p_.ConsumeFloatingPointInRange(0.0, scale);
    }
  }

  // A numeric dataset (double, float, int64 or a string now and then),
  // contiguous or chunked with gzip; its unit from unit().
  Id dataset(hid_t loc, const char* name, const std::vector<hsize_t>& dims, double scale, bool with_unit) {
    hsize_t n = 1;
    for (auto d : dims) n *= d;
    std::vector<double> v(n);
    for (auto& x : v) x = value(scale);
    const int type = p_.ConsumeIntegralInRange(0, 9);
    const hid_t ft = type == 0 ? H5T_IEEE_F32LE : type == 1 ? H5T_STD_I64LE : H5T_IEEE_F64LE;
    Id space(dims.empty() ? H5Screate(H5S_SCALAR)
                          : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
    Id dcpl(H5Pcreate(H5P_DATASET_CREATE));
    if (!dims.empty() && n > 0 && p_.ConsumeBool()) {
      std::vector<hsize_t> chunk(dims);
      chunk[0] = 1;
      H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
      H5Pset_deflate(dcpl, 1);
    }
    Id lcpl(H5Pcreate(H5P_LINK_CREATE));
    H5Pset_create_intermediate_group(lcpl, 1);
    Id d;
    if (type == 2) {  // strings where numbers belong
      Id t(H5Tcopy(H5T_C_S1));
      H5Tset_size(t, 4);
      d = Id(H5Dcreate2(loc, name, t, space, lcpl, H5P_DEFAULT, H5P_DEFAULT));
    } else {
      d = Id(H5Dcreate2(loc, name, ft, space, lcpl, dcpl, H5P_DEFAULT));
      if (d.valid() && n > 0) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    }
    if (d.valid() && with_unit && p_.ConsumeBool()) strings(d, "unit", {unit()});
    return d;
  }

  // step (and time) of a time-dependent element of `rows` rows: absent,
  // fixed-interval scalars or one-dimensional (of about `rows`).
  void axes(hid_t group, hsize_t rows) {
    for (const char* name : {"step", "time"}) {
      const int form = p_.ConsumeIntegralInRange(0, 7);
      if (form == 0) continue;
      if (form == 1) {
        Id d = dataset(group, name, {}, 10, name[0] == 't');
        if (d.valid() && p_.ConsumeBool()) granvdw::h5::write_attr(d, "offset", p_.ConsumeFloatingPoint<double>());
        continue;
      }
      const hsize_t n = form == 2 ? p_.ConsumeIntegralInRange<hsize_t>(0, 5) : rows;
      std::vector<double> v(n);
      double s = p_.ConsumeIntegralInRange(-2, 2);
      for (auto& x : v) x = s += p_.ConsumeIntegralInRange(form == 3 ? -3 : 1, 10);
      Id space(H5Screate_simple(1, &n, nullptr));
      Id d(H5Dcreate2(group, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
      if (d.valid() && n > 0) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
      if (name[0] == 't' && p_.ConsumeBool()) strings(d, "unit", {unit()});
    }
  }

  Id group(hid_t loc, const char* path) { return granvdw::h5::create_group(loc, path); }

  void build(hid_t file) {
    const hsize_t frames = p_.ConsumeIntegralInRange(0, 3), n = p_.ConsumeIntegralInRange(0, 6);
    const double l = 4e-4;
    if (p_.ConsumeBool()) group(file, "h5md");
    {
      Id g = group(file, "particles/all/position");
      axes(g, frames);
      dataset(g, "value", shape({frames, n, 3}), l, true);
    }
    if (p_.ConsumeBool()) {
      Id g = group(file, "particles/all/velocity");
      axes(g, frames);
      dataset(g, "value", shape({frames, n, 3}), 1, true);
    }
    Id box = group(file, "particles/all/box");
    if (p_.ConsumeBool()) granvdw::h5::write_attr(box, "dimension", std::int64_t{p_.ConsumeIntegralInRange(2, 4)});
    if (p_.ConsumeBool()) {
      std::vector<std::string> b(p_.ConsumeIntegralInRange(0, 4));
      for (auto& s : b) s = p_.PickValueInArray(kBoundary);
      if (p_.ConsumeIntegralInRange(0, 3) > 0) b = {"periodic", "periodic", "none"};
      strings(box, "boundary", b);
    }
    if (p_.ConsumeBool()) {
      dataset(box, "edges", shape(p_.ConsumeBool() ? std::vector<hsize_t>{3} : std::vector<hsize_t>{3, 3}), l, true);
    } else {
      Id g = group(box, "edges");
      const hsize_t rows = p_.ConsumeIntegralInRange(0, 4);
      axes(g, rows);
      dataset(g, "value", shape({rows, 3}), l, true);
    }
    if (p_.ConsumeBool()) {
      Id g = group(file, "observables/wall_position");
      axes(g, frames);
      dataset(g, "value", shape({frames, 2}), l, true);
    }
    for (const char* name : {"observables/kinetic_energy", "observables/elastic_energy", "observables/vdw_energy"})
      if (p_.ConsumeBool()) {
        Id g = group(file, name);
        const hsize_t rows = p_.ConsumeIntegralInRange(0, 6);
        axes(g, rows);
        dataset(g, "value", shape({rows}), 1, false);
      }
    if (p_.ConsumeBool()) {
      Id g = group(file, "parameters/particles");
      if (p_.ConsumeBool()) granvdw::h5::write_attr(g, "diameter", value(1e-4));
      else strings(g, "diameter", {"70um"});
    }
    if (p_.ConsumeBool()) {
      if (!granvdw::h5::exists(file, "parameters")) group(file, "parameters");
      granvdw::h5::write_string_dataset(file, "parameters/config", p_.ConsumeRandomLengthString(64));
    }
  }

 private:
  FuzzedDataProvider& p_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/granvdw-fuzz-" + std::to_string(::getpid()) + ".h5";
  granvdw::h5::silence_errors();
  FuzzedDataProvider p(data, size);
  {
    Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    if (!file.valid()) return 0;
    Builder(p).build(file);
  }
  granvdw::fuzz::read_everything(path);
  std::remove(path.c_str());
  return 0;
}
