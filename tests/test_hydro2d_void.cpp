// Void in the 2D host (docs/host2d.md section 10, "Void"): what no package fills is void (no
// mass, no stress), a cell reaching into it gets volume fractions, the Lagrangian step shares a
// cell's volume change with its void by the 1D host's rule, the remap advects the void as a
// component without mass, momentum or energy, and the output writes the void fraction.
//  - An ideal gas (gamma 1.4, rho 1, p 1) expanding into vacuum, Eulerian: the exact centred
//    rarefaction (head at z0 - c0 t, front at z0 + 2 c0 t / (gamma - 1)) against the run, along
//    z in r-z and along x in a planar strip: L1 of the density, the head's and the mass front's
//    positions, on two meshes;
//  - a copper slab moving through void, Eulerian (two free surfaces): it keeps its mass, its
//    momentum, its volume and its velocity, the total energy to 1e-6;
//  - the deck: a package edge inside a cell gives fractions, the void fraction in the cells CSV
//    and the VTK file; Lagrangian mode and a package outside the mesh are refused.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "driver_stub/hydro/input/deck_error.hpp"
#include "driver_stub/hydro2d/cycle/balance2d.hpp"
#include "driver_stub/hydro2d/cycle/cycle2d.hpp"
#include "driver_stub/hydro2d/cycle/node_mass2d.hpp"
#include "driver_stub/hydro2d/input/deck2d.hpp"
#include "driver_stub/hydro2d/output/cell_fields.hpp"
#include "driver_stub/hydro2d/output/cell_values2d.hpp"
#include "tests/test_hydro2d_support.hpp"
#include "tests/test_hydro_support.hpp"

namespace {

using ver::hydro2d::Boundary2d;
using ver::hydro2d::Geometry;
namespace t2 = ver::test2d;
namespace h2 = ver::hydro2d;

constexpr double kGamma = 1.4;
constexpr double kEdge = 0.4;  // the gas fills [0, kEdge] along the expansion, void beyond

/// The centred rarefaction of a gas (rho 1, p 1, at rest) into vacuum at z = kEdge, t > 0:
/// rho = (c / c0)^(2 / (gamma - 1)) with u = 2 / (gamma + 1) (c0 + xi), c = c0 - (gamma - 1) u / 2,
/// xi = (z - kEdge) / t, between the head xi = -c0 and the front xi = 2 c0 / (gamma - 1).
double exact_density(double z, double t) {
  const double c0 = std::sqrt(kGamma), xi = (z - kEdge) / t;
  if (xi <= -c0) return 1.0;
  if (xi >= 2.0 * c0 / (kGamma - 1.0)) return 0.0;
  const double u = 2.0 / (kGamma + 1.0) * (c0 + xi), c = c0 - 0.5 * (kGamma - 1.0) * u;
  return std::pow(c / c0, 2.0 / (kGamma - 1.0));
}

struct Expansion {
  double l1 = 0.0;       // sum |rho - exact| dz over the line, per unit of the initial mass
  double head = 0.0;     // where the density first falls below 0.9 (from the wall)
  double front = 0.0;    // where the gas beyond is 1e-3 of the gas's mass
  double mass = 0.0;     // (M - M0) / M0
  double energy = 0.0;   // energy_error
  double void_lo = 1.0;  // the smallest void fraction beyond the exact front
  double fill_hi = 0.0;  // the largest sum of fractions
  double reach = 0.0;    // the far face of the last cell with gas (a fraction above 1e-9)
  long cycles = 0;
};

/// The gas in [0, kEdge] of a line of n cells over [0, 1] (along z in r-z, nr = 2 over r < 0.1;
/// along x, planar, nz = 2), void beyond, walls on every side, Eulerian, to t.
Expansion expand(bool along_z, int n, double t) {
  const Geometry g = along_z ? Geometry::kAxisymmetric : Geometry::kPlanar;
  auto s = along_z ? t2::gas_setup(g, 2, n, 0.1, 1.0, kGamma, 1.0)
                   : t2::gas_setup(g, n, 2, 1.0, 0.1, kGamma, 1.0, 0.0);
  s.sides = {along_z ? Boundary2d::kAxis : Boundary2d::kWall, Boundary2d::kWall, Boundary2d::kWall,
             Boundary2d::kWall};
  (along_z ? s.regions[0].z_hi : s.regions[0].r_hi) = kEdge;
  s.control.eulerian = true;
  auto h = h2::make_host2d(s);
  h2::advance2d(h, t);
  const auto& st = h.state;
  const auto& m = st.mesh;
  Expansion out;
  out.cycles = st.cycle;
  out.mass = (h2::totals(st).mass - st.initial_mass) / st.initial_mass;
  out.energy = h2::energy_error(st);
  // the profile along the line (the first row or column; the other agrees to round-off)
  const double d = 1.0 / n;
  double beyond = 0.0, total = 0.0;
  std::vector<double> rho(static_cast<std::size_t>(n)), fill(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) {
    const int c = along_z ? m.cell(0, a) : m.cell(a, 0);
    const double v = along_z ? m.cell_volume(0, a) : m.cell_volume(a, 0);
    const auto& f = st.mats[0];
    rho[a] = f.mass[c] / v;  // the mixture's density (the void has no mass)
    fill[a] = f.vol[c] / v;
    total += rho[a] * d;
  }
  out.head = 1.0;
  for (int a = 0; a < n; ++a) {
    const double zc = (a + 0.5) * d;
    out.l1 += std::abs(rho[a] - exact_density(zc, t)) * d / kEdge;
    out.fill_hi = std::max(out.fill_hi, fill[a]);
    if (fill[a] > 1e-9) out.reach = (a + 1) * d;
    if (zc > kEdge + 2.0 * std::sqrt(kGamma) / (kGamma - 1.0) * t + d)
      out.void_lo = std::min(out.void_lo, 1.0 - fill[a]);
    if (rho[a] < 0.9 && out.head == 1.0)  // linear between the centres
      out.head = a == 0 ? zc : zc - d * (0.9 - rho[a]) / (rho[a - 1] - rho[a]);
  }
  for (int a = n - 1; a >= 0; --a) {
    beyond += rho[a] * d;
    if (beyond >= 1e-3 * total) {
      out.front = (a + 1) * d - d * (beyond - 1e-3 * total) / (rho[a] * d);
      break;
    }
  }
  return out;
}

/// The exact positions of expand()'s head (rho = 0.9) and mass front (1e-3 of the mass beyond).
struct ExactMarks {
  double head, front;
};

ExactMarks exact_marks(double t) {
  const double c0 = std::sqrt(kGamma), fast = 2.0 * c0 / (kGamma - 1.0);
  // rho = (c / c0)^5 = 0.9: c / c0 = 0.9^0.2, u = 2 (c0 - c) / (gamma - 1), xi = u - c
  const double c = c0 * std::pow(0.9, (kGamma - 1.0) / 2.0), u = 2.0 * (c0 - c) / (kGamma - 1.0);
  ExactMarks out{kEdge + (u - c) * t, 0.0};
  // the mass beyond xi: t int_xi^fast rho dxi, rho a polynomial in xi: by Simpson on 4000 panels
  const double lo = -c0, step = (fast - lo) / 4000.0;
  const auto rho = [&](double xi) { return exact_density(kEdge + xi * t, t); };
  double beyond = 0.0, xi = fast;
  const double total = kEdge;  // the gas's mass per unit area (rho 1 over kEdge)
  while (xi > lo) {
    const double a = xi - step;
    const double part = step / 6.0 * (rho(a) + 4.0 * rho(a + 0.5 * step) + rho(xi)) * t;
    if (beyond + part >= 1e-3 * total) {  // within this panel: linear in the panel's mass
      out.front = kEdge + (xi - step * (1e-3 * total - beyond) / part) * t;
      return out;
    }
    beyond += part;
    xi = a;
  }
  return out;
}

void print(const char* what, int n, const Expansion& e, const ExactMarks& x) {
  fmt::print(
      "void expansion {} {:4d}: L1 {:.4f}, head {:.4f} (exact {:.4f}), 1e-3 mass front {:.4f} "
      "(exact {:.4f}), gas up to {:.3f} (front {:.4f}), mass {:.1e}, energy {:.1e}, {} cycles\n",
      what, n, e.l1, e.head, x.head, e.front, x.front, e.reach,
      kEdge + 2.0 * std::sqrt(kGamma) / (kGamma - 1.0) * 0.08, e.mass, e.energy, e.cycles);
}

void expect_expansion(bool along_z) {
  const double t = 0.08;  // the head at 0.305, the front at 0.873 (before any wall)
  const ExactMarks x = exact_marks(t);
  const Expansion a = expand(along_z, 100, t), b = expand(along_z, 200, t);
  const char* what = along_z ? "along z (r-z)" : "along x (planar)";
  print(what, 100, a, x);
  print(what, 200, b, x);
  for (const Expansion* e : {&a, &b}) {
    EXPECT_LT(std::abs(e->mass), 1e-13) << what;
    EXPECT_LT(std::abs(e->energy), 1e-6) << what;
    EXPECT_LT(e->fill_hi, 1.0 + 1e-12) << what;
    EXPECT_GT(e->void_lo, 1.0 - 1e-12) << what;  // nothing beyond the exact front
  }
  const double d100 = 0.01, d200 = 0.005;
  // the head within 2 cells, the mass front within 3 cells (the front's density is ~ distance^5)
  EXPECT_LT(std::abs(a.head - x.head), 2.0 * d100) << what;
  EXPECT_LT(std::abs(b.head - x.head), 2.0 * d200) << what;
  EXPECT_LT(std::abs(a.front - x.front), 3.0 * d100) << what;
  EXPECT_LT(std::abs(b.front - x.front), 3.0 * d200) << what;
  // the last cell with gas lags the exact front (the density there is ~ distance^5, below 1e-3
  // of the gas's): the lag falls with the mesh
  const double front = kEdge + 2.0 * std::sqrt(kGamma) / (kGamma - 1.0) * t;
  EXPECT_LT(front - b.reach, 0.6 * (front - a.reach)) << what;
  // the density: within 3 % of the gas's mass in L1, falling with the mesh
  EXPECT_LT(a.l1, 0.03) << what;
  EXPECT_LT(b.l1, 0.8 * a.l1) << what;
}

TEST(Hydro2dVoid, GasExpandsIntoVacuumAlongZ) {
  expect_expansion(true);
}

TEST(Hydro2dVoid, GasExpandsIntoVacuumAlongXInAPlanarStrip) {
  expect_expansion(false);
}

TEST(Hydro2dVoid, TwoThreadsGiveTheOneThreadStateBitForBit) {
  // the gas into vacuum on 24 x 30 cells (several row chunks), r-z: a box of gas with a disk
  // of gas on its top, so that mixed gas-void cells lie along a curved edge
  const auto run = [](int threads) {
    auto s = t2::gas_setup(Geometry::kAxisymmetric, 24, 30, 1.0, 1.0, kGamma, 1.0);
    s.sides = {Boundary2d::kAxis, Boundary2d::kFree, Boundary2d::kWall, Boundary2d::kFree};
    s.regions[0].z_hi = 0.55;
    h2::Region2d cap = s.regions[0];
    cap.shape = h2::Shape2d::kDisk;
    cap.r_c = 0.0;
    cap.z_c = 0.55;
    cap.radius = 0.3;
    s.regions.push_back(cap);
    s.control.eulerian = true;
    auto h = h2::make_host2d(s);
    h2::use_threads2d(h, threads);
    h2::advance2d(h, 0.05);
    return h;
  };
  const auto one = run(1), two = run(2);
  EXPECT_GT(one.state.cycle, 10);
  EXPECT_TRUE(t2::same_state(one.state, two.state));
  double gas_above = 0.0;  // the gas has moved into the void
  const auto& m = one.state.mesh;
  for (int j = 0; j < m.nz; ++j)
    for (int i = 0; i < m.nr; ++i)
      if (m.z[j] >= 0.9) gas_above += one.state.mats[0].mass[m.cell(i, j)];
  EXPECT_GT(gas_above, 0.0);
}

/// A planar copper slab (2 cells wide) in z in [0.3, 0.5] of [0, 1], 100 rows, moving at u,
/// void on both sides, free sides along z.
std::string slab_deck(const std::string& mode, const std::string& package) {
  return fmt::format(R"(control
  tstop = 1.0e-6  mode = {}  edit = 1.0e-6
endcontrol
mesh
  geometry = planar  r1 = 0.02  z1 = 1.0  nr = 2  nz = 100
  rlow = wall  rhigh = wall  zlow = free  zhigh = free
endmesh
eos
  mat1 mgrun copper
endeos
epdata
  matep 1 sg copper
endepdata
diatom
{}enddiatom
)",
                     mode, package);
}

const std::string kSlab =
    "  package slab\n    material 1  box 0 0.02 0.3 0.5  density 8.93  velocity 0 1.0e5\n"
    "  endpackage\n";

TEST(Hydro2dVoid, CopperSlabMovesThroughVoidKeepingMassMomentumAndEnergy) {
  const auto d = h2::parse_deck2d(slab_deck("eulerian", kSlab), "slab.in");
  auto h = h2::make_host2d(h2::setup_of(d, ver::test::kVpFile));
  const auto& s = h.state;
  const auto& m = s.mesh;
  const auto moments = [&] {
    std::array<double, 4> out{};  // mass, volume, z-moment of the volume, z-momentum
    for (int j = 0; j < m.nz; ++j)
      for (int i = 0; i < m.nr; ++i) {
        const int c = m.cell(i, j);
        out[0] += s.mats[0].mass[c];
        out[1] += s.mats[0].vol[c];
        out[2] += s.mats[0].vol[c] * 0.5 * (m.z[j] + m.z[j + 1]);
      }
    std::vector<double> mass;
    h2::node_masses(s, mass);
    for (std::size_t n = 0; n < mass.size(); ++n) out[3] += mass[n] * s.uz[n];
    return out;
  };
  const auto start = moments();
  EXPECT_NEAR(start[1], 0.02 * 0.2, 1e-15);
  const double t = 1.0e-6;  // the slab moves by 0.1 cm (10 cells)
  h2::advance2d(h, t);
  const auto end = moments();
  const double mass_error = (end[0] - start[0]) / start[0];
  const double energy = h2::energy_error(s);
  const double centroid = end[2] / end[1], expected = start[2] / start[1] + 1.0e5 * t;
  fmt::print(
      "copper slab through void: mass {:.1e}, volume {:.1e}, centroid {:.6f} (expected {:.6f}), "
      "momentum {:.1e}, energy {:.1e}, {} cycles\n",
      mass_error, (end[1] - start[1]) / start[1], centroid, expected,
      (end[3] - start[3]) / start[3], energy, s.cycle);
  EXPECT_LT(std::abs(mass_error), 1e-13);
  EXPECT_LT(std::abs(energy), 1e-6);
  EXPECT_LT(std::abs(end[3] - start[3]), 1e-6 * start[3]);  // no pressure: momentum kept
  EXPECT_LT(std::abs(end[1] - start[1]), 1e-3 * start[1]);  // the copper's volume (its density)
  EXPECT_LT(std::abs(centroid - expected), 0.05 * 0.01);    // to 1/20 of a cell
  // every cell of the slab's interior at rest in its frame: the velocity of the nodes with mass
  std::vector<double> mass;
  h2::node_masses(s, mass);
  double spread = 0.0;
  for (std::size_t n = 0; n < mass.size(); ++n)
    if (mass[n] > 1e-6 * start[0] / m.nz) spread = std::max(spread, std::abs(s.uz[n] - 1.0e5));
  EXPECT_LT(spread, 1e-3 * 1.0e5);
  // the void ahead and behind: nothing beyond the slab's translated faces by more than a cell
  for (int j = 0; j < m.nz; ++j) {
    const double zc = 0.5 * (m.z[j] + m.z[j + 1]);
    if (zc < 0.3 + 0.1 - 0.01 || zc > 0.5 + 0.1 + 0.01) {
      EXPECT_EQ(s.mats[0].vol[m.cell(0, j)], 0.0) << "row " << j;
    }
  }
}

TEST(Hydro2dVoid, APackageEdgeInsideACellGivesFractionsAndTheOutputWritesTheVoid) {
  // the slab's top at z = 0.505: the cell [0.50, 0.51] is half copper, half void
  const std::string package =
      "  package slab\n    material 1  box 0 0.02 0.3 0.505  density 8.93\n  endpackage\n";
  const auto d = h2::parse_deck2d(slab_deck("eulerian", package), "half.in");
  const auto h = h2::make_host2d(h2::setup_of(d, ver::test::kVpFile));
  const auto& m = h.state.mesh;
  const int c_half = m.cell(0, 50), c_full = m.cell(0, 49), c_void = m.cell(0, 51);
  EXPECT_NEAR(h.state.mats[0].vol[c_half] / m.cell_volume(0, 50), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(h.state.mats[0].vol[c_full], m.cell_volume(0, 49));
  EXPECT_EQ(h.state.mats[0].vol[c_void], 0.0);
  EXPECT_NEAR(h.state.mats[0].mass[c_half], 8.93 * 0.5 * m.cell_volume(0, 50), 1e-15);
  // the void fraction in the VTK fields and the cells CSV's row
  const auto fields = h2::cell_fields(h);
  const auto it = std::find_if(fields.begin(), fields.end(),
                               [](const h2::CellField& f) { return f.name == "void_fraction"; });
  ASSERT_NE(it, fields.end());
  EXPECT_NEAR(it->values[c_half], 0.5, 1e-12);
  EXPECT_NEAR(it->values[c_full], 0.0, 1e-14);  // the moved quadrilateral's volume, round-off
  EXPECT_EQ(it->values[c_void], 1.0);
  const auto cols = h2::cell_columns2d(h, {});
  const auto at = std::find(cols.begin(), cols.end(), "void_fraction") - cols.begin();
  ASSERT_LT(at, static_cast<long>(cols.size()));
  std::vector<double> row;
  h2::cell_values2d(h, c_half, {}, row);
  EXPECT_NEAR(row[static_cast<std::size_t>(at)], 0.5, 1e-12);
  // an axisymmetric cell: the fraction is the r-z volume's (the outer half of a cell on the
  // axis holds 3/4 of its volume)
  {
    auto s = t2::gas_setup(Geometry::kAxisymmetric, 1, 1, 1.0, 1.0, kGamma, 1.0);
    s.control.eulerian = true;
    s.regions[0].r_lo = 0.5;
    const auto g = h2::make_host2d(s);
    EXPECT_NEAR(g.state.mats[0].vol[0] / g.state.mesh.cell_volume(0, 0), 0.75, 1e-12);
  }
}

TEST(Hydro2dVoid, LagrangianModeAndAPackageOutsideTheMeshAreRefused) {
  const auto error_of = [](const std::string& deck) {
    try {
      h2::parse_deck2d(deck, "bad.in");
    } catch (const ver::hydro::DeckError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string lagrangian = error_of(slab_deck("lagrangian", kSlab));
  EXPECT_NE(lagrangian.find("bad.in"), std::string::npos) << lagrangian;
  EXPECT_NE(lagrangian.find("keyword 'diatom': in Lagrangian mode the packages must fill the "
                            "mesh (no void; void needs mode = eulerian)"),
            std::string::npos)
      << lagrangian;
  const std::string outside =
      error_of(slab_deck("eulerian", kSlab + "  package far\n    material 1  box 0 0.02 2 3  "
                                             "density 8.93\n  endpackage\n"));
  EXPECT_NE(outside.find("bad.in:18: keyword 'package': package 'far' holds no part of the mesh"),
            std::string::npos)
      << outside;
  // the C++ set-up refuses void in Lagrangian mode too
  auto s = t2::gas_setup(Geometry::kPlanar, 4, 4, 1.0, 1.0, kGamma, 1.0);
  s.regions[0].z_hi = 0.6;
  EXPECT_THROW(h2::make_host2d(s), std::invalid_argument);
  s.control.eulerian = true;
  EXPECT_NO_THROW(h2::make_host2d(s));
}

}  // namespace
