#include "floe/ice/crack_sites.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace floe::ice {

std::vector<CrackSite> find_crack_sites(std::span<const double> eps_p, long nx, long ny, double dx,
                                        double threshold) {
  if (nx < 1 || ny < 1 || eps_p.size() != static_cast<std::size_t>(nx * ny))
    throw std::invalid_argument("find_crack_sites: " + std::to_string(eps_p.size()) + " strains for a " +
                                std::to_string(nx) + " x " + std::to_string(ny) + " lattice");
  std::vector<CrackSite> sites;
  std::vector<char> row_cracked(static_cast<std::size_t>(ny));
  long c = 0;
  const auto column_cracked = [&](long col) {
    for (long r = 0; r < ny; ++r)
      if (eps_p[static_cast<std::size_t>(r * nx + col)] >= threshold) return true;
    return false;
  };
  while (c < nx) {
    if (!column_cracked(c)) {
      ++c;
      continue;
    }
    long last = c;  // the site's last cracked column; a single clean column does not end it
    for (long k = c + 1; k < nx && k <= last + 2; ++k)
      if (column_cracked(k)) last = k;
    std::fill(row_cracked.begin(), row_cracked.end(), 0);
    CrackSite s;
    double weight = 0.0, moment = 0.0;
    for (long col = c; col <= last; ++col)
      for (long r = 0; r < ny; ++r) {
        const double e = eps_p[static_cast<std::size_t>(r * nx + col)];
        if (e < threshold) continue;
        row_cracked[static_cast<std::size_t>(r)] = 1;
        weight += e;
        moment += e * (static_cast<double>(col) + 0.5) * dx;
        s.max_plastic_strain = std::max(s.max_plastic_strain, e);
      }
    s.along = moment / weight;
    s.begin = static_cast<double>(c) * dx;
    s.end = static_cast<double>(last + 1) * dx;
    s.depth_fraction = static_cast<double>(std::count(row_cracked.begin(), row_cracked.end(), 1)) /
                       static_cast<double>(ny);
    sites.push_back(s);
    c = last + 1;
  }
  return sites;
}

}  // namespace floe::ice
