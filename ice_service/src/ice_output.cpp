// Snapshots and the exact binary checkpoint of the ice solver.
#include <cstring>
#include <istream>
#include <ostream>

#include "floe/ice/ice_solver.hpp"
#include "floe/sph/snapshot_series.hpp"

namespace floe::ice {

void IceSolver::write_snapshot(sph::SnapshotSeries& series) const {
  std::vector<double> p(size());
  for (std::size_t i = 0; i < size(); ++i) p[i] = pressure(stress(i));
  const sph::IdColumn ids[] = {{"id", id_}, {"piece", piece_}};
  const sph::Column cols[] = {{"x", x_},     {"y", y_},     {"vx", vx_},   {"vy", vy_},
                              {"rho", rho_}, {"p", p},      {"sxx", sxx_}, {"syy", syy_},
                              {"sxy", sxy_}, {"szz", szz_}, {"plastic_strain", eps_p_}};
  series.write(time_, ids, cols);
}

namespace {
constexpr char kMagic[8] = {'F', 'L', 'O', 'E', 'I', 'C', 'E', '2'};

template <class T>
void put(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void put_vec(std::ostream& out, const std::vector<T>& v) {
  put<std::uint64_t>(out, v.size());
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
T get(std::istream& in) {
  T v{};
  in.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!in) throw std::runtime_error("ice checkpoint: truncated file");
  return v;
}
template <class T>
void get_vec(std::istream& in, std::vector<T>& v, std::size_t expected, const char* name) {
  const auto n = get<std::uint64_t>(in);
  if (n != expected)
    throw std::runtime_error(std::string("ice checkpoint: ") + name + " has " + std::to_string(n) +
                             " entries, expected " + std::to_string(expected) +
                             "; restore into a solver built from the same case");
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!in) throw std::runtime_error("ice checkpoint: truncated file");
}
}  // namespace

void IceSolver::save(std::ostream& out) const {
  out.write(kMagic, sizeof kMagic);
  put(out, time_);
  put(out, steps_);
  for (const auto* v : {&x_, &y_, &vx_, &vy_, &rho_, &volume_, &sxx_, &syy_, &sxy_, &szz_, &eps_p_,
                        &aix_, &aiy_, &ax_, &ay_, &fx_ext_, &fy_ext_})
    put_vec(out, *v);
  std::vector<std::uint8_t> flags(bonds_.broken_flags().begin(), bonds_.broken_flags().end());
  put_vec(out, flags);
  put_vec(out, torn_);
  put_vec(out, fluid_x_);
  put_vec(out, fluid_y_);
  put<std::uint64_t>(out, events_.size());
  for (const BreakEvent& e : events_) put(out, e);
  if (!out) throw std::runtime_error("ice checkpoint: write failed");
}

void IceSolver::restore(std::istream& in) {
  char magic[sizeof kMagic];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error("ice checkpoint: not one of the SPH ice solver (bad magic); expected one written by "
                             "ice_service --model elastoplastic or elastic (a rigid floe's needs --model rigid)");
  time_ = get<double>(in);
  steps_ = get<std::uint64_t>(in);
  const std::size_t n = size();
  for (auto* v : {&x_, &y_, &vx_, &vy_, &rho_, &volume_, &sxx_, &syy_, &sxy_, &szz_, &eps_p_, &aix_,
                  &aiy_, &ax_, &ay_, &fx_ext_, &fy_ext_})
    get_vec(in, *v, n, "a particle array");
  std::vector<std::uint8_t> flags;
  get_vec(in, flags, bonds_.size(), "the bond list");
  bonds_.set_broken_flags(flags);
  get_vec(in, torn_, n, "the torn-particle flags");
  const auto nf = get<std::uint64_t>(in);
  fluid_x_.resize(nf);
  in.read(reinterpret_cast<char*>(fluid_x_.data()), static_cast<std::streamsize>(nf * sizeof(double)));
  get_vec(in, fluid_y_, nf, "the fluid points");
  fluid_grid_.build(fluid_x_, fluid_y_);
  const auto ne = get<std::uint64_t>(in);
  events_.resize(ne);
  for (auto& e : events_) e = get<BreakEvent>(in);
  update_pieces();
}

}  // namespace floe::ice
