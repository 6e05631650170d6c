#include "driver_stub/hydro/output/shock_state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ver::hydro {

namespace {

constexpr double kPresent = 1e-6;  // smallest volume fraction counted as the target
constexpr double kPure = 0.999;    // a core cell holds only the target

/// Cell edges from the cell centres (midpoints; the end cells mirrored).
std::vector<double> edges_of(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<double> e(n + 1);
  for (std::size_t j = 1; j < n; ++j) e[j] = 0.5 * (x[j - 1] + x[j]);
  e[0] = x[0] - 0.5 * (x[1] - x[0]);
  e[n] = x[n - 1] + 0.5 * (x[n - 1] - x[n - 2]);
  return e;
}

/// The value at quantile q of v (sorted in place; linear between order statistics).
double quantile(std::vector<double>& v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

struct Crossing {
  int cell = -1;  // p[cell] > level >= p[cell + 1]
  double x = 0.0;
};

/// The rightmost place in [j0, jl] where pxx falls through level.
Crossing rightmost_crossing(const MaterialProfile& m, const std::vector<double>& pxx, int j0,
                            int jl, double level) {
  for (int j = jl - 1; j >= j0; --j) {
    if (pxx[j] > level && pxx[j + 1] <= level) {
      const double w = (pxx[j] - level) / (pxx[j] - pxx[j + 1]);
      return {j, m.x[j] + w * (m.x[j + 1] - m.x[j])};
    }
  }
  return {};
}

ShockedLayer not_found(std::string reason) {
  ShockedLayer l;
  l.reason = std::move(reason);
  return l;
}

}  // namespace

ShockedLayer shocked_layer(const MaterialProfile& m, double p_floor) {
  const int n = static_cast<int>(m.x.size());
  if (n < 8) return not_found("fewer than 8 cells");
  int j0 = -1, jl = -1;
  for (int j = 0; j < n; ++j) {
    if (m.vf[j] > kPresent) {
      if (j0 < 0) j0 = j;
      jl = j;
    }
  }
  if (j0 < 0) return not_found("the material is absent");
  std::vector<double> pxx(m.p.size());
  for (std::size_t j = 0; j < pxx.size(); ++j) pxx[j] = m.p[j] - (m.sxx.empty() ? 0.0 : m.sxx[j]);
  const double p_ahead = pxx[jl];
  const double p_max = *std::max_element(pxx.begin() + j0, pxx.begin() + jl + 1);
  if (p_max - p_ahead < p_floor) return not_found("not shocked");
  const auto level = [&](double f) { return p_ahead + f * (p_max - p_ahead); };
  const Crossing front = rightmost_crossing(m, pxx, j0, jl, level(0.5));
  const Crossing c90 = rightmost_crossing(m, pxx, j0, jl, level(0.9));
  const Crossing c10 = rightmost_crossing(m, pxx, j0, jl, level(0.1));
  if (front.cell < 0 || c90.cell < 0 || c10.cell < 0) return not_found("no pressure front");
  if (jl - c10.cell < 5) return not_found("the front has reached the end of the material");
  const std::vector<double> edge = edges_of(m.x);
  ShockedLayer l;
  l.x_interface = edge[j0] + (1.0 - m.vf[j0]) * (edge[j0 + 1] - edge[j0]);
  l.x_front = front.x;
  l.front_width = std::max(c10.x - c90.x, 0.0);
  l.cell = edge[front.cell + 1] - edge[front.cell];
  if (l.thickness() < 4.0 * l.cell) return not_found("layer thinner than 4 cells");
  // target mass in [x_interface, x_front]: the interface cell holds it right of x_interface
  for (int j = j0; j <= front.cell + 1; ++j) {
    const double lo = j == j0 ? l.x_interface : edge[j];
    const double hi = std::min(edge[j + 1], l.x_front);
    if (hi <= lo) continue;
    l.mass += m.rho[j] * (j == j0 ? 1.0 : m.vf[j]) * (hi - lo);
  }
  l.rho_mean = l.mass / l.thickness();
  std::vector<double> ahead;
  for (int j = c10.cell + 1; j <= jl; ++j)
    if (m.vf[j] > kPure && m.x[j] > c10.x + 2.0 * l.cell) ahead.push_back(m.rho[j]);
  l.rho_ahead = ahead.empty() ? m.rho[jl] : quantile(ahead, 0.5);
  // the core: pure target cells, not the two next to the interface, clear of the front
  const double x_core = l.x_front - std::max(0.15 * l.thickness(), l.front_width);
  std::vector<double> p, u, sn;
  for (int j = j0 + 2; j <= front.cell; ++j) {
    if (m.vf[j] < kPure || m.x[j] >= x_core) continue;
    p.push_back(m.p[j]);
    sn.push_back(pxx[j]);
    u.push_back(m.u[j]);
    l.rho_peak = std::max(l.rho_peak, m.rho[j]);
  }
  if (p.empty()) return not_found("no pure cell in the layer's core");
  l.core_cells = static_cast<int>(p.size());
  l.p = quantile(p, 0.5);
  l.p_spread = 0.5 * (quantile(p, 0.75) - quantile(p, 0.25));
  l.pxx = quantile(sn, 0.5);
  l.pxx_spread = 0.5 * (quantile(sn, 0.75) - quantile(sn, 0.25));
  l.up = quantile(u, 0.5);
  l.up_spread = 0.5 * (quantile(u, 0.75) - quantile(u, 0.25));
  l.found = true;
  return l;
}

ShockState shock_state(const std::vector<MaterialProfile>& profiles, double p_floor) {
  ShockState s;
  std::vector<std::pair<double, ShockedLayer>> layers;
  for (const auto& m : profiles) {
    ShockedLayer l = shocked_layer(m, p_floor);
    if (l.found) layers.emplace_back(m.t, std::move(l));
  }
  if (profiles.empty()) {
    s.reason = "no profile";
    return s;
  }
  if (const ShockedLayer last = shocked_layer(profiles.back(), p_floor); !last.found) {
    // the state is always the last profile's, so that runs are compared at the same time
    s.reason = fmt::format("the last profile (t = {:.6g} s) has no shocked layer: {}",
                           profiles.back().t, last.reason);
    return s;
  }
  if (layers.size() < 2) {
    s.reason = fmt::format("{} profile(s) with a shocked layer; the shock velocity needs two",
                           layers.size());
    return s;
  }
  // Us: least squares over the last three (or two) front positions; its error from the fit's
  // residuals and from half a cell of position error at each point
  const std::size_t k = std::min<std::size_t>(3, layers.size());
  const auto first = layers.end() - static_cast<long>(k);
  double tm = 0.0, xm = 0.0, half_cell = 0.0;
  for (auto it = first; it != layers.end(); ++it) {
    tm += it->first / static_cast<double>(k);
    xm += it->second.x_front / static_cast<double>(k);
    half_cell = std::max(half_cell, 0.5 * it->second.cell);
  }
  double sxx = 0.0, sxy = 0.0;
  for (auto it = first; it != layers.end(); ++it) {
    sxx += (it->first - tm) * (it->first - tm);
    sxy += (it->first - tm) * (it->second.x_front - xm);
  }
  if (!(sxx > 0.0)) {
    s.reason = "the profiles with a layer have the same time";
    return s;
  }
  const double slope = sxy / sxx;
  double fit_var = 0.0;
  if (k > 2) {
    double r2 = 0.0;
    for (auto it = first; it != layers.end(); ++it) {
      const double r = it->second.x_front - (xm + slope * (it->first - tm));
      r2 += r * r;
    }
    fit_var = r2 / static_cast<double>(k - 2) / sxx;
  }
  s.us = {slope, std::sqrt(fit_var + half_cell * half_cell / sxx)};
  s.t = layers.back().first;
  s.profiles = static_cast<int>(k);
  s.layer = layers.back().second;
  const ShockedLayer& l = s.layer;
  s.rho0 = l.rho_ahead;
  s.p = {l.p, l.p_spread};
  s.pxx = {l.pxx, l.pxx_spread};
  s.up = {l.up, l.up_spread};
  // the layer's ends are uncertain by about the front width (and a cell); the mass there is
  // compressed by a fraction of rho - rho0
  s.rho = {l.rho_mean,
           std::abs(l.rho_mean - s.rho0) * (0.5 * l.front_width + l.cell) / l.thickness()};
  const double us = s.us.value, up = s.up.value, gap = us - up;
  if (gap > 0.0) {
    const double a = s.rho0 * up / (gap * gap), b = s.rho0 * us / (gap * gap);
    s.rho_rh = {s.rho0 * us / gap, std::hypot(a * s.us.err, b * s.up.err)};
  } else {
    s.rho_rh = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  }
  s.pxx_rh = {s.rho0 * us * up, s.rho0 * std::hypot(up * s.us.err, us * s.up.err)};
  s.ok = true;
  return s;
}

namespace {

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(line);
  while (std::getline(in, cur, ',')) out.push_back(cur);
  return out;
}

int column(const std::vector<std::string>& names, const std::string& name,
           const std::filesystem::path& file) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw std::runtime_error(fmt::format("{}: no column '{}'", file.string(), name));
  return static_cast<int>(it - names.begin());
}

MaterialProfile read_profile(const std::filesystem::path& file, std::string& material) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", file.string()));
  std::string head, names_line;
  std::getline(in, head);
  int row = 1;
  while (std::getline(in, names_line) && !names_line.empty() && names_line[0] == '#') ++row;
  ++row;
  const auto at = head.find("t = ");
  if (head.empty() || head[0] != '#' || at == std::string::npos)
    throw std::runtime_error(
        fmt::format("{}:1: not a profile (no '# t = ...' line)", file.string()));
  MaterialProfile m;
  m.t = std::strtod(head.c_str() + at + 4, nullptr);
  const std::vector<std::string> names = split_commas(names_line);
  if (material.empty()) {
    for (const auto& n : names)
      if (n.rfind("TET_", 0) == 0) material = n.substr(4);
    if (material.empty())
      throw std::runtime_error(fmt::format(
          "{}: no VER material (no TET_ column); name the target material", file.string()));
  }
  const int cx = column(names, "x", file), cu = column(names, "u", file);
  const int cvf = column(names, "vf_" + material, file);
  const int crho = column(names, "rho_" + material, file);
  const int cp = column(names, "p_" + material, file);
  const int csxx = column(names, "sxx_" + material, file);
  std::string line;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    const std::vector<std::string> v = split_commas(line);
    if (v.size() != names.size())
      throw std::runtime_error(fmt::format("{}:{}: {} values where the header has {}",
                                           file.string(), row, v.size(), names.size()));
    const auto num = [&](int c) { return std::strtod(v[c].c_str(), nullptr); };
    m.x.push_back(num(cx));
    m.u.push_back(num(cu));
    m.vf.push_back(num(cvf));
    m.rho.push_back(num(crho));
    m.p.push_back(num(cp));
    m.sxx.push_back(num(csxx));
  }
  return m;
}

}  // namespace

std::vector<MaterialProfile> read_profiles(const std::filesystem::path& run_dir,
                                           std::string& material) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(run_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("profile_", 0) == 0 && e.path().extension() == ".csv") files.push_back(e.path());
  }
  if (ec) throw std::runtime_error(fmt::format("{}: {}", run_dir.string(), ec.message()));
  if (files.empty())
    throw std::runtime_error(fmt::format("{}: no profile_NNNN.csv", run_dir.string()));
  std::sort(files.begin(), files.end());
  std::vector<MaterialProfile> out;
  for (const auto& f : files) out.push_back(read_profile(f, material));
  std::sort(out.begin(), out.end(),
            [](const MaterialProfile& a, const MaterialProfile& b) { return a.t < b.t; });
  return out;
}

}  // namespace ver::hydro
