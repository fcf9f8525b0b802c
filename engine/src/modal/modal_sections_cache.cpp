// The blob of the modal model's precomputation (modal_sections_cache.hpp, docs/campaigns.md "Hydrodynamic cache").
#include "seaway/engine/modal/modal_sections_cache.hpp"

#include <array>
#include <complex>
#include <cstdio>
#include <cstring>

namespace seaway::engine {

namespace {

constexpr std::array<char, 8> magic{'S', 'W', 'M', 'O', 'D', 'A', 'L', '\0'};
constexpr std::array<char, 8> table_magic{'S', 'W', 'T', 'A', 'B', 'L', 'E', '\0'};
constexpr std::size_t header_bytes = 8 + 4 + 4 + 8;

class Writer {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    out_.insert(out_.end(), p, p + size);
  }
  void count(std::size_t n) {
    const auto v = static_cast<std::uint64_t>(n);
    bytes(&v, sizeof v);
  }
  void real(double v) { bytes(&v, sizeof v); }
  void reals(const std::vector<double>& v) {
    count(v.size());
    bytes(v.data(), v.size() * sizeof(double));
  }
  void text(const std::string& s) {
    count(s.size());
    bytes(s.data(), s.size());
  }
  template <typename Matrix>
  void matrix(const Matrix& m) {
    bytes(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double));
  }
  std::vector<unsigned char>& out() { return out_; }

 private:
  std::vector<unsigned char> out_;
};

class Reader {
 public:
  explicit Reader(std::span<const unsigned char> in) : in_(in) {}
  void bytes(void* data, std::size_t size) {
    if (size > in_.size() - at_) throw CorruptCacheError("truncated blob");
    std::memcpy(data, in_.data() + at_, size);
    at_ += size;
  }
  std::size_t count() {
    std::uint64_t v = 0;
    bytes(&v, sizeof v);
    if (v > in_.size()) throw CorruptCacheError("a count beyond the blob's size");
    return static_cast<std::size_t>(v);
  }
  double real() {
    double v = 0;
    bytes(&v, sizeof v);
    return v;
  }
  std::vector<double> reals() {
    std::vector<double> v(count());
    bytes(v.data(), v.size() * sizeof(double));
    return v;
  }
  std::string text() {
    std::string s(count(), '\0');
    bytes(s.data(), s.size());
    return s;
  }
  template <typename Matrix>
  void matrix(Matrix& m) {
    bytes(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double));
  }
  [[nodiscard]] bool done() const { return at_ == in_.size(); }

 private:
  std::span<const unsigned char> in_;
  std::size_t at_ = 0;
};

void write_station(Writer& w, const ModalStation& s) {
  w.real(s.x), w.real(s.weight), w.real(s.mass);
  w.real(static_cast<double>(s.solver));
  w.matrix(s.mu), w.matrix(s.gram_inv);
  w.real(s.half_breadth), w.real(s.area), w.real(s.zb);
  w.matrix(s.j), w.matrix(s.l);
}

ModalStation read_station(Reader& r) {
  ModalStation s;
  s.x = r.real(), s.weight = r.real(), s.mass = r.real();
  s.solver = static_cast<int>(r.real());
  r.matrix(s.mu), r.matrix(s.gram_inv);
  s.half_breadth = r.real(), s.area = r.real(), s.zb = r.real();
  r.matrix(s.j), r.matrix(s.l);
  return s;
}

void write_kernel(Writer& w, const kernels::RetardationKernel& k) {
  w.text(k.name);
  w.reals(k.t), w.reals(k.kdot), w.reals(k.k);
  w.real(k.a_inf);
  w.real(static_cast<double>(k.a_inf_source));
  w.real(k.tail.omega), w.real(k.tail.b), w.real(k.tail.exponent);
  const auto& c = k.check;
  for (double v : {c.band_min, c.band_max, c.rms_rel_error_b, c.max_rel_error_b, c.rms_rel_error_a, c.max_rel_error_a,
                   c.t_trunc, c.truncation_error, c.omega_cut}) {
    w.real(v);
  }
  w.real(c.accepted ? 1.0 : 0.0);
  w.text(c.reason);
}

kernels::RetardationKernel read_kernel(Reader& r) {
  kernels::RetardationKernel k;
  k.name = r.text();
  k.t = r.reals(), k.kdot = r.reals(), k.k = r.reals();
  k.a_inf = r.real();
  k.a_inf_source = static_cast<kernels::AddedMassSource>(static_cast<int>(r.real()));
  k.tail.omega = r.real(), k.tail.b = r.real(), k.tail.exponent = r.real();
  auto& c = k.check;
  for (double* v : {&c.band_min, &c.band_max, &c.rms_rel_error_b, &c.max_rel_error_b, &c.rms_rel_error_a,
                    &c.max_rel_error_a, &c.t_trunc, &c.truncation_error, &c.omega_cut}) {
    *v = r.real();
  }
  c.accepted = r.real() != 0.0;
  c.reason = r.text();
  return k;
}

void write_grid(Writer& w, const std::vector<std::vector<Eigen::Matrix3d>>& grid) {
  w.count(grid.size());
  for (const auto& station : grid) {
    w.count(station.size());
    for (const auto& m : station) w.matrix(m);
  }
}

std::vector<std::vector<Eigen::Matrix3d>> read_grid(Reader& r) {
  std::vector<std::vector<Eigen::Matrix3d>> grid(r.count());
  for (auto& station : grid) {
    station.resize(r.count());
    for (auto& m : station) r.matrix(m);
  }
  return grid;
}

void write_potentials(Writer& w, const std::vector<std::vector<std::vector<std::complex<double>>>>& grid) {
  w.count(grid.size());
  for (const auto& station : grid) {
    w.count(station.size());
    for (const auto& values : station) {
      w.count(values.size());
      w.bytes(values.data(), values.size() * sizeof(std::complex<double>));
    }
  }
}

std::vector<std::vector<std::vector<std::complex<double>>>> read_potentials(Reader& r) {
  std::vector<std::vector<std::vector<std::complex<double>>>> grid(r.count());
  for (auto& station : grid) {
    station.resize(r.count());
    for (auto& values : station) {
      values.resize(r.count());
      r.bytes(values.data(), values.size() * sizeof(std::complex<double>));
    }
  }
  return grid;
}

void write_table(Writer& w, const std::vector<std::vector<double>>& table) {
  w.count(table.size());
  for (const auto& row : table) w.reals(row);
}

std::vector<std::vector<double>> read_table(Reader& r) {
  std::vector<std::vector<double>> table(r.count());
  for (auto& row : table) row = r.reals();
  return table;
}

// magic · format · 0 · body size · body · FNV-1a 64 of body (modal_sections_cache.hpp).
std::vector<unsigned char> wrap(const std::array<char, 8>& kind, const std::vector<unsigned char>& body);

// The body of a wrapped blob, after checking its magic, format, size and checksum.
std::span<const unsigned char> unwrap(const std::array<char, 8>& kind, std::span<const unsigned char> blob);

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash) {
  for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return hash;
}

std::string hex64(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::vector<unsigned char> ModalSectionsCodec::encode(const ModalSections& s, double dt,
                                                      const std::vector<StationKernels>& kernels) {
  Writer body;
  body.count(s.stations_.size());
  for (const auto& station : s.stations_) write_station(body, station);
  body.reals(s.grid_);
  write_grid(body, s.a_grid_);
  write_grid(body, s.b_grid_);
  write_potentials(body, s.potential_grid_);
  body.real(s.band_max_);
  for (const auto* m : {&s.mass_, &s.mu_total_, &s.restoring_, &s.restraint_k_, &s.restraint_b_}) body.matrix(*m);
  body.real(s.b44_fraction_linear_), body.real(s.b44_fraction_quadratic_), body.real(s.roll_frequency_);
  body.reals(s.cuts_);
  write_table(body, s.cut_integral_);
  write_table(body, s.cut_at_);
  body.real(dt);
  body.count(kernels.size());
  for (const auto& station : kernels) {
    for (const auto& entry : station.entries) write_kernel(body, entry);
  }
  return wrap(magic, body.out());
}

RestoredModal ModalSectionsCodec::decode(std::span<const unsigned char> blob, const Vessel& vessel,
                                         const ModalOptions& options) {
  const auto body = unwrap(magic, blob);
  RestoredModal out{ModalSections(vessel, options, ModalSections::Restore{}), 0.0, {}};
  auto& s = out.sections;
  Reader r(body);
  s.stations_.resize(r.count());
  for (auto& station : s.stations_) station = read_station(r);
  s.grid_ = r.reals();
  s.a_grid_ = read_grid(r);
  s.b_grid_ = read_grid(r);
  s.potential_grid_ = read_potentials(r);
  s.band_max_ = r.real();
  for (auto* m : {&s.mass_, &s.mu_total_, &s.restoring_, &s.restraint_k_, &s.restraint_b_}) r.matrix(*m);
  s.b44_fraction_linear_ = r.real(), s.b44_fraction_quadratic_ = r.real(), s.roll_frequency_ = r.real();
  s.cuts_ = r.reals();
  s.cut_integral_ = read_table(r);
  s.cut_at_ = read_table(r);
  out.dt = r.real();
  out.kernels.resize(r.count());
  for (auto& station : out.kernels) {
    for (auto& entry : station.entries) entry = read_kernel(r);
  }
  if (!r.done()) throw CorruptCacheError("bytes left after the last kernel");
  // The stored stations must be those of the rebuilt strip model.
  const auto& x = s.strip_.x();
  const auto& solver = s.strip_.solver_of_station();
  bool fits = s.stations_.size() == x.size() && out.kernels.size() == x.size() && s.a_grid_.size() == x.size() &&
              s.b_grid_.size() == x.size() && s.potential_grid_.size() == x.size() && s.cuts_ == vessel.cuts;
  for (std::size_t k = 0; fits && k < x.size(); ++k) {
    fits = s.stations_[k].x == x[k] && s.stations_[k].solver == solver[k] && s.a_grid_[k].size() == s.grid_.size() &&
           s.b_grid_[k].size() == s.grid_.size() && s.potential_grid_[k].size() == s.grid_.size();
    for (std::size_t f = 0; fits && solver[k] >= 0 && f < s.grid_.size(); ++f) {
      fits =
          s.potential_grid_[k][f].size() == 3 * s.strip_.solvers()[static_cast<std::size_t>(solver[k])].panels().size();
    }
  }
  if (!fits) {
    throw CorruptCacheError("the stored stations are not those of the vessel");
  }
  // The speed-independent parts are stored; Ikeda's components are evaluated at the speed (the simulator's own).
  s.set_roll_damping_speed(vessel.speed.value_or(0.0));
  return out;
}

std::vector<unsigned char> encode_table(const std::vector<std::vector<double>>& rows) {
  Writer body;
  write_table(body, rows);
  return wrap(table_magic, body.out());
}

std::vector<std::vector<double>> decode_table(std::span<const unsigned char> blob) {
  Reader r(unwrap(table_magic, blob));
  auto rows = read_table(r);
  if (!r.done()) throw CorruptCacheError("bytes left after the last row");
  return rows;
}

std::string blob_checksum(std::span<const unsigned char> blob) {
  std::uint64_t checksum = 0;
  if (blob.size() >= sizeof checksum)
    std::memcpy(&checksum, blob.data() + blob.size() - sizeof checksum, sizeof checksum);
  return hex64(checksum);
}

namespace {

std::vector<unsigned char> wrap(const std::array<char, 8>& kind, const std::vector<unsigned char>& body) {
  Writer blob;
  blob.bytes(kind.data(), kind.size());
  const std::uint32_t format = modal_cache_format, reserved = 0;
  blob.bytes(&format, sizeof format);
  blob.bytes(&reserved, sizeof reserved);
  blob.count(body.size());
  blob.bytes(body.data(), body.size());
  const std::uint64_t checksum = fnv1a64({reinterpret_cast<const char*>(body.data()), body.size()});
  blob.bytes(&checksum, sizeof checksum);
  return std::move(blob.out());
}

std::span<const unsigned char> unwrap(const std::array<char, 8>& kind, std::span<const unsigned char> blob) {
  if (blob.size() < header_bytes + 8 || std::memcmp(blob.data(), kind.data(), kind.size()) != 0) {
    throw CorruptCacheError(std::string("not a blob of kind ") + kind.data());
  }
  std::uint32_t format = 0;
  std::uint64_t size = 0, checksum = 0;
  std::memcpy(&format, blob.data() + 8, sizeof format);
  std::memcpy(&size, blob.data() + 16, sizeof size);
  if (format != modal_cache_format) {
    throw CorruptCacheError("blob format " + std::to_string(format) + ", this seaway reads " +
                            std::to_string(modal_cache_format));
  }
  if (size != blob.size() - header_bytes - 8) throw CorruptCacheError("blob size differs from its header");
  const auto body = blob.subspan(header_bytes, static_cast<std::size_t>(size));
  std::memcpy(&checksum, blob.data() + header_bytes + size, sizeof checksum);
  if (fnv1a64({reinterpret_cast<const char*>(body.data()), body.size()}) != checksum) {
    throw CorruptCacheError("checksum mismatch");
  }
  return body;
}

}  // namespace

}  // namespace seaway::engine
