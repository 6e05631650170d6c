#include "driver_stub/point/csv.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <iterator>
#include <string_view>

#include "common/units.hpp"

namespace ver::point {

namespace {

using Getter = double (*)(const Row&);

struct Column {
  std::string_view name;
  Getter get;
};

double seconds(double t) {
  return units::convert(t, units::kTime, units::kModel, units::kSI);
}
double per_second(double d) {
  return units::convert(d, units::kStrainRate, units::kModel, units::kSI);
}
const PointState& st(const Row& r) {
  return *r.state;
}
/// The step's record, or zeros for the initial row.
const CellResult& cell(const Row& r) {
  static const CellResult none{};
  return r.step != nullptr ? r.step->cell : none;
}
double dt(const Row& r) {
  return r.step != nullptr ? seconds(r.step->dt) : 0.0;
}
double sigma(const Row& r, int i) {
  return st(r).s[i] - st(r).eos.mix.p;
}

// clang-format off
const std::array<Column, 45> kColumns{{
    {"step", [](const Row& r) { return static_cast<double>(r.index); }},
    {"segment", [](const Row& r) { return static_cast<double>(r.segment); }},
    {"t_s", [](const Row& r) { return seconds(st(r).t); }},
    {"dt_s", dt},
    {"rho_g_cm3", [](const Row& r) { return st(r).rho; }},
    {"e_kJ_g", [](const Row& r) { return st(r).e; }},
    {"S_kJ_gK", [](const Row& r) { return st(r).eos.S; }},
    {"theta", [](const Row& r) { return st(r).isv.theta; }},
    {"chi_kJ_gK", [](const Row& r) { return st(r).isv.chi; }},
    {"p1_GPa", [](const Row& r) { return st(r).eos.gas.p; }},
    {"p2_GPa", [](const Row& r) { return st(r).eos.solid.p; }},
    {"p_GPa", [](const Row& r) { return st(r).eos.mix.p; }},
    {"T1_K", [](const Row& r) { return st(r).eos.gas.T; }},
    {"T2_K", [](const Row& r) { return st(r).eos.solid.T; }},
    {"sigma11_GPa", [](const Row& r) { return sigma(r, 0); }},
    {"sigma22_GPa", [](const Row& r) { return sigma(r, 1); }},
    {"sigma33_GPa", [](const Row& r) { return sigma(r, 2); }},
    {"D11_1_s", [](const Row& r) { return per_second(st(r).D[0]); }},
    {"D22_1_s", [](const Row& r) { return per_second(st(r).D[1]); }},
    {"D33_1_s", [](const Row& r) { return per_second(st(r).D[2]); }},
    {"eps11", [](const Row& r) { return st(r).strain[0]; }},
    {"e11_cm3_g", [](const Row& r) { return st(r).isv.e[0]; }},
    {"e22_cm3_g", [](const Row& r) { return st(r).isv.e[1]; }},
    {"e12_cm3_g", [](const Row& r) { return st(r).isv.e[2]; }},
    {"e23_cm3_g", [](const Row& r) { return st(r).isv.e[3]; }},
    {"e31_cm3_g", [](const Row& r) { return st(r).isv.e[4]; }},
    {"lambda11_cm3_g", [](const Row& r) { return st(r).isv.lambda[0]; }},
    {"lambda22_cm3_g", [](const Row& r) { return st(r).isv.lambda[1]; }},
    {"lambda12_cm3_g", [](const Row& r) { return st(r).isv.lambda[2]; }},
    {"lambda23_cm3_g", [](const Row& r) { return st(r).isv.lambda[3]; }},
    {"lambda31_cm3_g", [](const Row& r) { return st(r).isv.lambda[4]; }},
    {"dS_prod_kJ_gK", [](const Row& r) { return cell(r).entropy_production; }},
    {"dS_compaction_kJ_gK", [](const Row& r) { return cell(r).dS_compaction; }},
    {"dS_heat_kJ_gK", [](const Row& r) { return cell(r).dS_heat; }},
    {"dS_strength_kJ_gK", [](const Row& r) { return cell(r).dS_strength; }},
    {"S_prod_kJ_gK", [](const Row& r) { return st(r).entropy_produced; }},
    {"it_compaction", [](const Row& r) { return static_cast<double>(cell(r).compaction_iterations); }},
    {"it_heat", [](const Row& r) { return static_cast<double>(cell(r).heat_iterations); }},
    {"it_strength", [](const Row& r) { return static_cast<double>(cell(r).strength_iterations); }},
    {"it_energy", [](const Row& r) { return r.step ? static_cast<double>(r.step->energy_iterations) : 0.0; }},
    {"it_control", [](const Row& r) { return r.step ? static_cast<double>(r.step->control_iterations) : 0.0; }},
    {"usm_GPa", [](const Row& r) { return cell(r).usm; }},
    {"cs_km_s", [](const Row& r) { return st(r).eos.cs; }},
    {"T_K", [](const Row& r) { return st(r).eos.mix.T; }},
    {"s2_norm_GPa", [](const Row& r) { return std::sqrt(eos::contract(st(r).eos.s2, st(r).eos.s2)); }},
}};
// clang-format on

}  // namespace

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Column& c : kColumns) out.emplace_back(c.name);
    return out;
  }();
  return names;
}

std::string csv_header() {
  std::string out = "# ";
  for (std::size_t i = 0; i < kColumns.size(); ++i)
    out += fmt::format("{}{}", i == 0 ? "" : ",", kColumns[i].name);
  out += '\n';
  return out;
}

std::string csv_row(const Row& row) {
  fmt::memory_buffer buf;
  for (std::size_t i = 0; i < kColumns.size(); ++i)
    fmt::format_to(std::back_inserter(buf), "{}{:.17g}", i == 0 ? "" : ",", kColumns[i].get(row));
  buf.push_back('\n');
  return fmt::to_string(buf);
}

BalanceRow balance_row(const Row& row) {
  BalanceRow b;
  b.dt = dt(row);
  b.rho = st(row).rho;
  b.e = st(row).e;
  for (int i = 0; i < 3; ++i) {
    b.sigma[i] = sigma(row, i);
    b.D[i] = per_second(st(row).D[i]);
  }
  return b;
}

CsvWriter::CsvWriter(std::ostream& out) : out_(&out) {
  *out_ << csv_header();
}

void CsvWriter::operator()(const Row& row) {
  *out_ << csv_row(row);
}

}  // namespace ver::point
