// Shared helpers of the test_point* suites: the SAND material, running a path given as path-file
// text, and reading the CSV the driver wrote back into numbers.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "driver_stub/point/csv.hpp"
#include "driver_stub/point/integrator.hpp"
#include "driver_stub/point/path_file.hpp"
#include "ep_module/material.hpp"

namespace point_test {

inline const ver::Material& material(const std::string& name = "SAND") {
  static std::map<std::string, ver::Material> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    ver::MaterialResult r = ver::load_material(VER_DATA_DIR "/VP_data", name);
    if (!r.material) throw std::runtime_error(ver::format_all(r.errors));
    it = cache.emplace(name, *r.material).first;
  }
  return it->second;
}

/// The CSV as written: column names from the '#' header, rows of numbers.
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;

  std::size_t index(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
  double at(std::size_t row, const std::string& name) const { return rows.at(row)[index(name)]; }
  std::vector<double> column(const std::string& name) const {
    const std::size_t i = index(name);
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& r : rows) out.push_back(r[i]);
    return out;
  }
  std::size_t size() const { return rows.size(); }
};

inline Csv parse_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (line.rfind("# ", 0) != 0) throw std::runtime_error("no '# ' header: " + line);
  std::istringstream header(line.substr(2));
  for (std::string name; std::getline(header, name, ',');) csv.names.push_back(name);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');)
      row.push_back(std::strtod(f.c_str(), nullptr));
    if (row.size() != csv.names.size()) throw std::runtime_error("short row: " + line);
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

struct Run {
  ver::point::RunResult result;
  Csv csv;
};

/// Parses `text` as a path file (throws if it does not parse) and runs it on the material `m`.
inline Run run_text(const ver::Material& m, const std::string& text) {
  ver::point::PathFileResult parsed = ver::point::parse_path_file(text, "test.path");
  if (!parsed.path) throw std::runtime_error(ver::format_all(parsed.errors));
  std::ostringstream out;
  ver::point::CsvWriter writer(out);
  Run run;
  run.result =
      ver::point::run_path(m, *parsed.path, [&](const ver::point::Row& row) { writer(row); });
  run.csv = parse_csv(out.str());
  return run;
}

/// The same on the VP_data row `name` of data/VP_data.
inline Run run_text(const std::string& text, const std::string& name = "SAND") {
  return run_text(material(name), text);
}

/// The energy balance recomputed here from the CSV columns alone: e(end) - e(0) against the
/// trapezoidal integral of sigma : D / rho dt (D of the row ending the step); relative to the gross
/// work.
struct Balance {
  double delta_e = 0.0, work = 0.0, gross = 0.0;
  double relative() const { return std::abs(delta_e - work) / std::max(std::abs(delta_e), gross); }
};

inline Balance balance(const Csv& c) {
  const std::size_t dt = c.index("dt_s"), rho = c.index("rho_g_cm3"), e = c.index("e_kJ_g");
  const std::size_t s[3] = {c.index("sigma11_GPa"), c.index("sigma22_GPa"), c.index("sigma33_GPa")};
  const std::size_t d[3] = {c.index("D11_1_s"), c.index("D22_1_s"), c.index("D33_1_s")};
  Balance b;
  for (std::size_t k = 1; k < c.size(); ++k) {
    const auto& p = c.rows[k - 1];
    const auto& r = c.rows[k];
    double w0 = 0.0, w1 = 0.0;
    for (int i = 0; i < 3; ++i) {
      w0 += p[s[i]] * r[d[i]];
      w1 += r[s[i]] * r[d[i]];
    }
    w0 /= p[rho];
    w1 /= r[rho];
    b.work += 0.5 * r[dt] * (w0 + w1);
    b.gross += 0.5 * r[dt] * (std::abs(w0) + std::abs(w1));
  }
  b.delta_e = c.rows.back()[e] - c.rows.front()[e];
  return b;
}

/// Every step's entropy production is >= 0 beyond the round-off of S itself (eps |S|).
inline void expect_entropy_production_nonnegative(const Csv& c) {
  const std::size_t dS = c.index("dS_prod_kJ_gK"), S = c.index("S_kJ_gK");
  long negative = 0;
  double worst = 0.0;
  for (std::size_t k = 1; k < c.size(); ++k) {
    const double floor = -2.2e-16 * std::abs(c.rows[k][S]);
    if (c.rows[k][dS] < floor) {
      ++negative;
      worst = std::min(worst, c.rows[k][dS]);
    }
  }
  EXPECT_EQ(negative, 0) << "steps with negative entropy production; most negative " << worst;
}

}  // namespace point_test
