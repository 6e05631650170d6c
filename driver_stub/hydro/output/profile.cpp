#include "driver_stub/hydro/output/profile.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string_view>

#include "driver_stub/hydro/cycle/cycle.hpp"
#include "driver_stub/hydro/cycle/kick.hpp"

namespace ver::hydro {

namespace {

/// The extra variables written for material m: all of a host material's; VER's CE group only
/// (the EOS group is a copy of it after VERSWP).
int written_extra(const Material& m) {
  return m.model->written_extra();
}

}  // namespace

void append_csv_number(fmt::memory_buffer& out, double v) {
  if (!std::isfinite(v)) {
    out.append(std::string_view("nan"));
  } else if (v == 0.0) {
    out.push_back('0');  // also -0
  } else {
    fmt::format_to(std::back_inserter(out), FMT_COMPILE("{}"), v);
  }
}

std::string csv_number(double v) {
  fmt::memory_buffer out;
  append_csv_number(out, v);
  return fmt::to_string(out);
}

std::vector<std::string> value_columns(const Hydro& h) {
  std::vector<std::string> c;
  for (const auto& m : h.materials) c.push_back("vf_" + m.name);
  for (const char* name : {"rho", "p", "T", "u", "sigma_xx", "q", "e"}) c.emplace_back(name);
  for (const auto& m : h.materials) {
    for (const char* name : {"rho", "p", "T", "e", "sxx"})
      c.push_back(std::string(name) + "_" + m.name);
    for (int r = 0; r < written_extra(m); ++r) c.push_back(m.vars[r].key + "_" + m.name);
    for (const auto& name : m.model->output_columns()) c.push_back(name + "_" + m.name);
  }
  return c;
}

OutputValues output_values(const Hydro& h, const std::vector<int>& cells) {
  OutputValues out;
  out.n = cells.size();
  std::vector<int> here;
  std::vector<double> rho, e, xv, values;
  for (int k = 0; k < h.nmat(); ++k) {
    const Material& m = h.materials[k];
    const MaterialField& f = h.state.mats[k];
    const std::size_t columns = m.model->output_columns().size();
    std::vector<double>& v = out.values.emplace_back(columns * out.n, 0.0);
    if (columns == 0) continue;
    const auto nxv = static_cast<std::size_t>(m.nxv());
    here.clear();
    rho.clear();
    e.clear();
    xv.clear();
    for (std::size_t i = 0; i < out.n; ++i) {
      const int j = cells[i];
      if (!f.present(j)) continue;
      here.push_back(static_cast<int>(i));
      rho.push_back(f.rho[j]);
      e.push_back(f.e[j]);
      const auto col = f.xv.begin() + static_cast<std::ptrdiff_t>(nxv * j);
      xv.insert(xv.end(), col, col + static_cast<std::ptrdiff_t>(nxv));
    }
    if (here.empty()) continue;
    const auto n = here.size();
    values.assign(columns * n, 0.0);
    const BlockFailure fail = m.model->output_values(static_cast<int>(n), h.nblk(), rho.data(),
                                                     e.data(), xv.data(), values.data());
    if (fail.failed)
      throw CycleError(fmt::format("output of material '{}' at cell {}: {}", m.name,
                                   cells[here[fail.cell]] + 1, fail.reason));
    for (std::size_t c = 0; c < columns; ++c)
      for (std::size_t i = 0; i < n; ++i) v[c * out.n + here[i]] = values[c * n + i];
  }
  return out;
}

void cell_values(const Hydro& h, int j, const std::vector<double>& u_now, const OutputValues& out,
                 std::size_t at, std::vector<double>& row) {
  const State& s = h.state;
  row.clear();
  const double v = s.x[j + 1] - s.x[j];
  double mass = 0.0, p = 0.0, sig = 0.0, me = 0.0, mT = 0.0;
  for (const auto& f : s.mats) {
    row.push_back(f.present(j) ? f.vol[j] / v : 0.0);
    if (!f.present(j)) continue;
    mass += f.mass[j];
    p += f.vol[j] / v * f.p[j];
    sig += f.vol[j] / v * (f.s[6 * j] - f.p[j]);
    me += f.mass[j] * f.e[j];
    mT += f.mass[j] * f.T[j];
  }
  const double any = mass > 0.0 ? 1.0 / mass : 0.0;
  row.push_back(mass / v);
  row.push_back(p);
  row.push_back(mT * any);
  row.push_back(0.5 * (u_now[j] + u_now[j + 1]));
  row.push_back(sig - s.q[j]);
  row.push_back(s.q[j]);
  row.push_back(me * any);
  for (int k = 0; k < h.nmat(); ++k) {
    const auto& f = s.mats[k];
    const Material& m = h.materials[k];
    const bool here = f.present(j);
    for (const double value : {f.rho[j], f.p[j], f.T[j], f.e[j], f.s[6 * j]})
      row.push_back(here ? value : 0.0);
    for (int r = 0; r < written_extra(m); ++r)
      row.push_back(here ? f.xv[static_cast<std::size_t>(m.nxv()) * j + r] : 0.0);
    const std::vector<double>& outputs = out.values[k];
    const std::size_t columns = out.n > 0 ? outputs.size() / out.n : 0;
    for (std::size_t c = 0; c < columns; ++c) row.push_back(outputs[c * out.n + at]);
  }
}

void write_profile(const Hydro& h, const std::filesystem::path& file, const std::string& comment) {
  const State& s = h.state;
  std::vector<int> cells(static_cast<std::size_t>(s.cells));
  for (int j = 0; j < s.cells; ++j) cells[j] = j;
  const OutputValues extra = output_values(h, cells);  // before the file: a failure leaves none
  std::ofstream out(file);
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
  out << fmt::format(
      "# t = {} s, cycle {}; units: x cm, rho g/cm3, p and sigma_xx and q and s dyn/cm2 "
      "(tension positive), T and T1 and T2 eV, u cm/s, e erg/g, extra variables in host units "
      "(ver_abi.h)\n",
      csv_number(s.t), s.cycle);
  out << comment;
  out << "x";
  for (const auto& c : value_columns(h)) out << ',' << c;
  out << '\n';
  const std::vector<double> u = velocity_now(h);
  std::vector<double> row;
  std::string line;
  for (int j = 0; j < s.cells; ++j) {
    cell_values(h, j, u, extra, static_cast<std::size_t>(j), row);
    line = csv_number(0.5 * (s.x[j] + s.x[j + 1]));
    for (const double v : row) {
      line += ',';
      line += csv_number(v);
    }
    out << line << '\n';
  }
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", file.string()));
}

}  // namespace ver::hydro
