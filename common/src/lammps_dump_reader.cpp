#include "granvdw/lammps_dump_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numeric>
#include <string_view>

#include "granvdw/error.hpp"
#include "granvdw/h5md_units.hpp"

namespace granvdw {
namespace {

// LAMMPS `units` styles: metres and seconds per unit of length and time
// (LAMMPS manual, units command); lj has none.
struct Style {
  double length, time;
};
const std::map<std::string, Style>& styles() {
  static const std::map<std::string, Style> table = {
      {"real", {1e-10, 1e-15}},  {"metal", {1e-10, 1e-12}}, {"si", {1, 1}},
      {"cgs", {1e-2, 1}},        {"micro", {1e-6, 1e-6}},   {"nano", {1e-9, 1e-9}},
      {"electron", {5.29177210903e-11, 1e-15}},
  };
  return table;
}
constexpr const char* kStyles = "lj, real, metal, si, cgs, electron, micro, nano";

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") + 1 - b);
}

std::vector<std::string_view> fields(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    const std::size_t b = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\r') ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

std::string shown(std::string_view s) {
  std::string t(s.substr(0, 60));
  return s.size() > 60 ? t + "..." : t;
}

template <class T>
bool number(std::string_view s, T& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// The dump's lines through zlib (plain files read transparently), with their
// numbers for the errors.
class Lines {
 public:
  Lines(gzFile f, const std::string& path) : f_(f), path_(path) {}

  // False at the end of the file (or of a gzip stream cut short: cut()).
  // A last line without its newline is returned, and unterminated() says so.
  bool next(std::string& line) {
    line.clear();
    unterminated_ = false;
    char buf[65536];
    while (true) {
      if (!gzgets(f_, buf, sizeof buf)) {
        int err = Z_OK;
        const char* msg = gzerror(f_, &err);
        if (err == Z_BUF_ERROR) cut_ = true;  // "unexpected end of file"
        else if (err != Z_OK) fail(path_, "unreadable after line " + std::to_string(line_) + " (gzip data corrupt?): " + msg);
        if (line.empty()) return false;
        unterminated_ = true;
        break;
      }
      line += buf;
      if (!line.empty() && line.back() == '\n') break;
    }
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    ++line_;
    return true;
  }
  std::size_t number() const { return line_; }
  bool cut() const { return cut_; }
  bool unterminated() const { return unterminated_; }
  z_off_t tell() const { return gztell(f_); }
  void seek(z_off_t offset, std::size_t line) {
    if (gzseek(f_, offset, SEEK_SET) != offset) {
      int err = Z_OK;
      fail(path_, "cannot return to line " + std::to_string(line + 1) + ": " + gzerror(f_, &err));
    }
    line_ = line;
  }

 private:
  gzFile f_;
  const std::string& path_;
  std::size_t line_ = 0;
  bool cut_ = false, unterminated_ = false;
};

// A frame that the file ends inside of.
struct Truncated {
  std::string what;
};

}  // namespace

LammpsDumpReader::LammpsDumpReader(const std::string& path, const ReaderOptions& options)
    : path_(path), walls_(options.walls) {
  file_.reset(gzopen(path.c_str(), "rb"));
  if (!file_) fail(path, "cannot open");
  gzbuffer(file_.get(), 1 << 18);
  index(options);
}

std::string LammpsDumpReader::where(std::size_t frame) const {
  return path_ + ": timestep " + std::to_string(frames_.at(frame).step) + " (frame " + std::to_string(frame) + ")";
}

LammpsDumpReader::Columns LammpsDumpReader::parse_columns(const std::string& line, const std::string& at) const {
  Columns c;
  c.header = line;
  const auto names = fields(std::string_view(line).substr(std::string_view("ITEM: ATOMS").size()));
  if (names.empty())
    fail(at, "the ATOMS line names no columns (a LAMMPS older than 2010?): dump with `dump custom` and id x y z");
  c.count = static_cast<int>(names.size());
  std::map<std::string, int> col;
  for (int k = 0; k < c.count; ++k)
    if (!col.emplace(std::string(names[static_cast<std::size_t>(k)]), k).second)
      fail(at, "column '" + std::string(names[static_cast<std::size_t>(k)]) + "' appears twice in the ATOMS line");
  const auto find = [&](const std::string& n) { return col.count(n) ? col.at(n) : -1; };
  std::string all;
  for (auto n : names) {
    if (!all.empty()) all += ' ';
    all += n;
  }
  c.id = find("id");
  if (c.id < 0)
    fail(at, "the ATOMS line has no 'id' column (it has: " + all + "): the particles must be numbered to follow them "
             "from frame to frame (dump custom ... id x y z)");
  const struct {
    const char* x;
    const char* y;
    const char* z;
    Coordinates kind;
  } kinds[] = {{"x", "y", "z", Coordinates::plain},
               {"xu", "yu", "zu", Coordinates::unwrapped},
               {"xs", "ys", "zs", Coordinates::scaled},
               {"xsu", "ysu", "zsu", Coordinates::scaled_unwrapped}};
  for (const auto& k : kinds) {
    if (find(k.x) >= 0 && find(k.y) >= 0 && find(k.z) >= 0) {
      c.pos[0] = find(k.x);
      c.pos[1] = find(k.y);
      c.pos[2] = find(k.z);
      c.kind = k.kind;
      break;
    }
  }
  if (c.pos[0] < 0)
    fail(at, "the ATOMS line has no complete set of positions (it has: " + all +
                 "): it needs x y z, xu yu zu, xs ys zs or xsu ysu zsu");
  if (find("vx") >= 0 && find("vy") >= 0 && find("vz") >= 0) {
    c.vel[0] = find("vx");
    c.vel[1] = find("vy");
    c.vel[2] = find("vz");
  }
  if (find("diameter") >= 0) {
    c.size = find("diameter");
  } else if (find("radius") >= 0) {
    c.size = find("radius");
    c.radius = true;
  }
  return c;
}

struct LammpsDumpReader::Cursor {
  Lines in;
  const std::string& path;
  std::string line;
  std::string frame_at;  // "timestep S" of the frame being read

  std::string at() const {
    return path + ": " + frame_at + (frame_at.empty() ? "" : ", ") + "line " + std::to_string(in.number());
  }
  void need(const std::string& what) {
    if (!in.next(line))
      throw Truncated{"the file ends (line " + std::to_string(in.number()) + ") where " + what + " should follow" +
                      (in.cut() ? " (the gzip stream is cut short)" : "")};
  }
  void item(const std::string& name) {
    need("ITEM: " + name);
    if (line.rfind("ITEM: " + name, 0) != 0) fail(at(), "expected 'ITEM: " + name + "', found '" + shown(line) + "'");
  }
};

void LammpsDumpReader::index(const ReaderOptions& options) {
  Cursor c{Lines(file_.get(), path_), path_, {}, {}};
  std::optional<std::string> style;
  double time = 0;
  try {
    while (c.in.next(c.line)) {
      if (trim(c.line).empty()) continue;
      FrameIndex f;
      if (!read_frame_header(c, time, style, f)) continue;
      c.item("NUMBER OF ATOMS");
      c.need("the number of atoms");
      std::size_t n = 0;
      if (!number(trim(c.line), n) || n == 0)
        fail(c.at(), "the number of atoms '" + shown(c.line) + "' is not a positive integer");
      if (frames_.empty()) n_ = n;
      else if (n != n_)
        fail(c.at(), "the number of atoms changes from " + std::to_string(n_) + " (first frame) to " +
                         std::to_string(n) + ": every frame must hold the same particles");
      read_box_bounds(c, f);
      c.item("ATOMS");
      if (frames_.empty())
        columns_ = parse_columns(c.line, c.at());
      else if (c.line != columns_.header)
        fail(c.at(),
             "the ATOMS line '" + shown(c.line) + "' differs from the first frame's '" + shown(columns_.header) + "'");
      f.offset = c.in.tell();
      f.line = c.in.number();
      skip_atoms(c, n);
      frames_.push_back(f);
      c.frame_at.clear();
      time = 0;
    }
  } catch (const Truncated& t) {
    if (frames_.empty()) fail(path_ + (c.frame_at.empty() ? "" : ": " + c.frame_at), t.what + ": no complete frame");
    warnings_.push_back(path_ + ": " + c.frame_at + ": " + t.what +
                        " (a running or killed run?); that last frame skipped");
  }
  finish_index(options, style);
}

// An ITEM line before a frame's NUMBER OF ATOMS: UNITS and TIME are noted
// (false), TIMESTEP starts frame f (true); anything else is refused.
bool LammpsDumpReader::read_frame_header(Cursor& c, double& time, std::optional<std::string>& style, FrameIndex& f) {
  if (c.line.rfind("ITEM:", 0) != 0) fail(c.at(), "expected an ITEM: line, found '" + shown(c.line) + "'");
  const std::string_view name = trim(std::string_view(c.line).substr(5));
  if (name == "UNITS") {
    c.need("the units style");
    style = std::string(trim(c.line));
    return false;
  }
  if (name == "TIME") {
    c.need("the time");
    if (!number(trim(c.line), time)) fail(c.at(), "the time '" + shown(c.line) + "' is not a number");
    return false;
  }
  if (name != "TIMESTEP")
    fail(c.at(), "unexpected '" + shown(c.line) +
                     "': a LAMMPS particle dump (dump atom or dump custom) has ITEM: "
                     "TIMESTEP, NUMBER OF ATOMS, BOX BOUNDS and ATOMS");
  c.need("the timestep");
  if (!number(trim(c.line), f.step)) fail(c.at(), "the timestep '" + shown(c.line) + "' is not an integer");
  c.frame_at = "timestep " + std::to_string(f.step);
  f.time = time;
  return true;
}

// ITEM: BOX BOUNDS with its boundary flags (x, y periodic; walls in z) and
// the three bounds lines; a triclinic box only with zero tilts.
void LammpsDumpReader::read_box_bounds(Cursor& c, FrameIndex& f) {
  c.item("BOX BOUNDS");
  const auto flags = fields(std::string_view(c.line).substr(std::string_view("ITEM: BOX BOUNDS").size()));
  const bool triclinic = flags.size() >= 3 && flags[0] == "xy";
  const std::size_t first_flag = triclinic ? 3 : 0;
  std::string bound[3] = {"pp", "pp", "ff"};
  if (flags.size() == first_flag + 3) {
    for (int a = 0; a < 3; ++a) bound[a] = std::string(flags[first_flag + static_cast<std::size_t>(a)]);
  } else if (flags.size() == first_flag) {
    if (frames_.empty()) warnings_.push_back(c.at() + ": BOX BOUNDS without boundary flags; taken as pp pp ff");
  } else {
    fail(c.at(), "cannot read the boundary flags of '" + shown(c.line) + "'");
  }
  const std::string all = bound[0] + " " + bound[1] + " " + bound[2];
  for (int a = 0; a < 2; ++a)
    if (bound[a] != "pp")
      fail(c.at(), std::string("the box is not periodic in ") + "xy"[a] + " (boundary " + all +
                       "): the slab analysis needs x and y periodic and walls in z");
  if (bound[2] == "pp" && !walls_)
    fail(c.at(), "the box is periodic in z (boundary " + all +
                     "): the slab analysis needs walls bounding z; give their planes with --walls ZLO,ZHI");
  if (bound[2].find_first_of("sm") != std::string::npos && !walls_ && !warned_shrink_) {
    warned_shrink_ = true;
    warnings_.push_back(c.at() + ": z is shrink-wrapped (boundary " + bound[2] +
                        "): the walls are taken at the box bounds LAMMPS wrote, which follow the particles; "
                        "give the wall planes with --walls ZLO,ZHI");
  }
  for (int a = 0; a < 3; ++a) {
    c.need(std::string("the box bounds in ") + "xyz"[a]);
    const auto v = fields(c.line);
    if (v.size() != (triclinic ? 3U : 2U) || !number(v[0], f.lo[a]) || !number(v[1], f.hi[a]))
      fail(c.at(), std::string("box bounds in ") + "xyz"[a] + " '" + shown(c.line) + "' are not " +
                       (triclinic ? "three" : "two") + " numbers");
    double tilt = 0;
    if (triclinic && (!number(v[2], tilt) || tilt != 0))
      fail(c.at(), "the box is triclinic (tilt " + std::string(v[2]) + "): only orthogonal boxes are analysed");
    if (!(f.hi[a] > f.lo[a]) || !std::isfinite(f.lo[a]) || !std::isfinite(f.hi[a]))
      fail(c.at(), std::string("box bounds in ") + "xyz"[a] + " '" + shown(c.line) + "' are not increasing and finite");
  }
}

// The n atom lines of a frame, only counted here (read_rows parses them).
void LammpsDumpReader::skip_atoms(Cursor& c, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    c.need("atom " + std::to_string(i + 1) + " of " + std::to_string(n));
    if (c.line.rfind("ITEM:", 0) == 0)
      fail(c.at(), "the frame holds " + std::to_string(i) + " atom lines, not the " + std::to_string(n) +
                       " its NUMBER OF ATOMS says (next item found: '" + shown(c.line) + "')");
    // A dump being written ends inside a line.
    if (c.in.unterminated())
      throw Truncated{"the file ends inside line " + std::to_string(c.in.number()) + " (atom " + std::to_string(i + 1) +
                      " of " + std::to_string(n) + ", no newline)" +
                      (c.in.cut() ? " (the gzip stream is cut short)" : "")};
  }
}

void LammpsDumpReader::finish_index(const ReaderOptions& options, const std::optional<std::string>& style) {
  if (frames_.empty()) fail(path_, "holds no frame (no ITEM: TIMESTEP)");
  for (std::size_t k = 1; k < frames_.size(); ++k)
    if (frames_[k].step < frames_[k - 1].step)
      fail(where(k), "timesteps must not decrease (" + std::to_string(frames_[k].step) + " after " +
                         std::to_string(frames_[k - 1].step) + ")");
  // The ids of the first frame and the size column, before units: a dump in
  // reduced units is scaled by its diameter.
  std::vector<std::vector<double>> none;
  double size = NAN;
  read_rows(0, {}, none, &size, &ids_);
  size_raw_ = size;
  if (columns_.size >= 0) dump_diameter_ = columns_.radius ? 2 * size : size;
  if (columns_.size >= 0 && !(dump_diameter_ > 0 && std::isfinite(dump_diameter_)))
    fail(where(0), std::string("the ") + (columns_.radius ? "radius" : "diameter") + " column holds " +
                       std::to_string(size) + ": not a positive length");
  settle_units(options, style);
  if (columns_.vel[0] >= 0) {
    if (time_scale_ > 0) has_velocity_ = true;
    else
      warnings_.push_back(path_ + ": velocities (vx vy vz) ignored: their time unit is unknown (give --length-unit as "
                                  "a LAMMPS units style, or write the dump with dump_modify units yes)");
  }
}

void LammpsDumpReader::settle_units(const ReaderOptions& options, const std::optional<std::string>& style) {
  const std::string text = options.length_unit ? *options.length_unit : style ? *style : "lj";
  if (text == "lj") {
    reduced_ = true;
    if (!options.diameter || !(*options.diameter > 0))
      fail(path_, std::string("the dump's lengths have no unit (") +
                      (style ? "LAMMPS units lj" : "no ITEM: UNITS in the dump") +
                      "): give it with --length-unit (m, mm, um, nm, Angstrom, or a LAMMPS units style: " + kStyles +
                      "), or read the lengths in particle diameters with --diameter");
    // The diameter column (else one length) becomes --diameter.
    length_scale_ = *options.diameter / (columns_.size >= 0 ? dump_diameter_ : 1.0);
    diameter_ = *options.diameter;
    return;
  }
  if (const auto s = styles().find(text); s != styles().end()) {
    length_scale_ = s->second.length;
    if (options.length_unit || style) time_scale_ = s->second.time;
  } else if (options.length_unit) {
    length_scale_ = unit_scale(text, "--length-unit (a length unit or a LAMMPS units style: " + std::string(kStyles) + ")");
  } else {
    fail(path_, "ITEM: UNITS '" + text + "' is not a LAMMPS units style (" + kStyles + ")");
  }
  if (columns_.size >= 0) diameter_ = dump_diameter_ * length_scale_;
}

void LammpsDumpReader::read_rows(std::size_t k, const std::vector<int>& wanted, std::vector<std::vector<double>>& out,
                                 double* size_value, std::vector<std::int64_t>* ids_out) const {
  const std::lock_guard lock(mutex_);
  const FrameIndex& f = frames_.at(k);
  Lines in(file_.get(), path_);
  in.seek(f.offset, f.line);
  std::vector<std::int64_t> id(n_);
  std::vector<std::vector<double>> value(wanted.size(), std::vector<double>(n_));
  std::string line;
  double first_size = NAN;
  const auto at = [&] { return path_ + ": timestep " + std::to_string(f.step) + ", line " + std::to_string(in.number()); };
  for (std::size_t i = 0; i < n_; ++i) {
    if (!in.next(line)) fail(at(), "the file changed since it was opened: atom line missing");
    const auto v = fields(line);
    if (static_cast<int>(v.size()) != columns_.count)
      fail(at(), "has " + std::to_string(v.size()) + " fields; the ATOMS line names " + std::to_string(columns_.count));
    if (!number(v[static_cast<std::size_t>(columns_.id)], id[i]))
      fail(at(), "the id '" + shown(v[static_cast<std::size_t>(columns_.id)]) + "' is not an integer");
    for (std::size_t c = 0; c < wanted.size(); ++c) {
      const std::string_view s = v[static_cast<std::size_t>(wanted[c])];
      if (!number(s, value[c][i]))
        fail(at(), "field " + std::to_string(wanted[c] + 1) + " '" + shown(s) + "' is not a number");
    }
    if (columns_.size >= 0) {
      const std::string_view s = v[static_cast<std::size_t>(columns_.size)];
      double d = 0;
      if (!number(s, d)) fail(at(), "the " + std::string(columns_.radius ? "radius" : "diameter") + " '" + shown(s) +
                                        "' is not a number");
      if (i == 0) first_size = d;
      const double expected = std::isnan(size_raw_) ? first_size : size_raw_;
      if (d != expected)
        fail(at(), "particle " + std::to_string(id[i]) + " has " + (columns_.radius ? "radius " : "diameter ") +
                       std::string(s) + ", another " + std::to_string(expected) +
                       ": polydisperse packings are not analysed (one diameter for all particles)");
    }
  }
  if (size_value) *size_value = first_size;
  std::vector<std::size_t> order(n_);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
  for (std::size_t i = 1; i < n_; ++i)
    if (id[order[i]] == id[order[i - 1]])
      fail(where(k), "particle id " + std::to_string(id[order[i]]) + " appears twice");
  if (ids_out) {
    ids_out->resize(n_);
    for (std::size_t i = 0; i < n_; ++i) (*ids_out)[i] = id[order[i]];
  } else {
    for (std::size_t i = 0; i < n_; ++i)
      if (id[order[i]] != ids_[i])
        fail(where(k), "the particle ids differ from the first frame's (id " + std::to_string(id[order[i]]) +
                           " here, " + std::to_string(ids_[i]) + " there): every frame must hold the same particles");
  }
  out.assign(wanted.size(), std::vector<double>(n_));
  for (std::size_t c = 0; c < wanted.size(); ++c)
    for (std::size_t i = 0; i < n_; ++i) out[c][i] = value[c][order[i]];
}

void LammpsDumpReader::positions(std::size_t frame, std::vector<double>& x, std::vector<double>& y,
                                 std::vector<double>& z) const {
  if (frame >= n_frames())
    fail(path_, "frame " + std::to_string(frame) + " out of range (" + std::to_string(n_frames()) + " frames)");
  std::vector<std::vector<double>> v;
  read_rows(frame, {columns_.pos[0], columns_.pos[1], columns_.pos[2]}, v, nullptr, nullptr);
  const FrameIndex& f = frames_[frame];
  const bool scaled = columns_.kind == Coordinates::scaled || columns_.kind == Coordinates::scaled_unwrapped;
  for (int a = 0; a < 3; ++a) {
    const double lo = f.lo[a], l = f.hi[a] - f.lo[a];
    for (double& c : v[static_cast<std::size_t>(a)]) {
      if (scaled) c = lo + c * l;
      if (a < 2) c -= lo;  // x, y from the box's corner, as in our files
      c *= length_scale_;
    }
  }
  x = std::move(v[0]);
  y = std::move(v[1]);
  z = std::move(v[2]);
  check_and_wrap(box(frame), x, y, z, where(frame), ids_.data());
}

void LammpsDumpReader::velocities(std::size_t frame, std::vector<double>& vx, std::vector<double>& vy,
                                  std::vector<double>& vz) const {
  if (!has_velocity_) fail(path_, "no usable velocities (vx vy vz with a known time unit)");
  if (frame >= n_frames())
    fail(path_, "frame " + std::to_string(frame) + " out of range (" + std::to_string(n_frames()) + " frames)");
  std::vector<std::vector<double>> v;
  read_rows(frame, {columns_.vel[0], columns_.vel[1], columns_.vel[2]}, v, nullptr, nullptr);
  const double s = length_scale_ / time_scale_;
  for (auto& c : v)
    for (double& e : c) e *= s;
  vx = std::move(v[0]);
  vy = std::move(v[1]);
  vz = std::move(v[2]);
}

Box LammpsDumpReader::box(std::size_t frame) const {
  const FrameIndex& f = frames_.at(frame);
  Box b;
  b.lx = (f.hi[0] - f.lo[0]) * length_scale_;
  b.ly = (f.hi[1] - f.lo[1]) * length_scale_;
  b.zlo = (walls_ ? (*walls_)[0] : f.lo[2]) * length_scale_;
  b.zhi = (walls_ ? (*walls_)[1] : f.hi[2]) * length_scale_;
  if (!(b.zhi > b.zlo) || !std::isfinite(b.zlo) || !std::isfinite(b.zhi))
    fail(where(frame), "the walls (--walls) must be finite with ZLO < ZHI");
  return b;
}

}  // namespace granvdw
