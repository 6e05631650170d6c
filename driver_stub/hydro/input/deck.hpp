// The input deck of the mock host: a CTH-like subset (docs/host.md), as parsed. Host units:
// cm, g, s, eV (dyn/cm2, erg/g, cm/s).
#pragma once

#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ver::hydro {

enum class Mode { kLagrangian, kEulerian };
enum class EnergyForm { kCentred, kExplicit };

struct Control {
  double tstop = 0.0;  // s, required
  double cfl = 0.5;    // (0, 0.9]
  Mode mode = Mode::kLagrangian;
  double edit_interval = 0.0;  // s between profile edits; 0: only `edit times` and the end
  long progress = 100;         // cycles between log lines
  long max_cycles = 10'000'000;
  double dt_initial = 0.0;  // s; 0: 0.1 x the CFL step of the initial state
  double dt_max = std::numeric_limits<double>::infinity();
  double dt_growth = 1.1;  // largest ratio of two consecutive steps
  double q_quad = 2.0;     // quadratic artificial viscosity coefficient
  double q_lin = 0.2;      // linear artificial viscosity coefficient
  int block = 256;         // NBLK: largest block of cells per hook call
  int threads = 1;         // threads running a hook call's blocks (results independent of it)
  EnergyForm energy = EnergyForm::kCentred;
  int retries = 6;              // step cuts by 4 before a failing cycle stops the run
  double vf_min = 1e-10;        // Eulerian: smaller volume fractions are removed (and counted)
  bool debar = true;            // Eulerian: the remap's kinetic-energy loss goes to internal energy
  std::set<std::string> given;  // the keys the deck set (the others are defaulted)
};

struct Mesh {
  double x0 = 0.0, x1 = 0.0;  // cm
  int cells = 0;
  int line = 0;
};

enum class EosKind { kMieGruneisen, kIdealGas, kVer, kPAlpha };

/// mat<N> mgrun <name> [R0= CS= S1= G0= CV= T0=]
struct MieGruneisenParams {
  double rho0 = 8.93;                // g/cm3
  double c0 = 3.94e5;                // cm/s
  double s = 1.49;                   // Us-up slope
  double gamma0 = 2.02;              // Grueneisen (Gamma rho = const)
  double cv = 3.83e6 * 11604.51812;  // erg/(g eV) (383 J/(kg K))
  double t0 = 293.0 / 11604.51812;   // eV, reference temperature (e = 0 at rho0, T0)
};

/// mat<N> ideal <name> [GAMMA= CV=]
struct IdealGasParams {
  double gamma = 1.4;
  double cv = 7.175e6 * 11604.51812;  // erg/(g eV) (air, 717.5 J/(kg K))
};

/// mat<N> ve <name> R0= T0= CV= (report 5.3: rho0, rho0g, rho0s)
struct VeParams {
  double r0 = 0.0, t0 = 0.0, cv = 0.0;
};

/// mat<N> palpha <ROW> [R0= PE= PS= N= CE=]: Herrmann's P-alpha porosity over the solid EOS of
/// eq. 11 with the constants of VP_data row ROW (docs/palpha.md). Host units.
struct PAlphaParams {
  double r0 = 0.0;  // porous density rho0, g/cm3 (0: the row's RHO)
  double pe = 0.0;  // elastic limit Pe, dyn/cm2 (required)
  double ps = 0.0;  // full-compaction pressure Ps, dyn/cm2 (required)
  double n = 2.0;   // crush-curve exponent
  double ce = 0.0;  // elastic (bulk) sound speed of the porous material at rho0, cm/s (required)
};

struct EosEntry {
  int id = 0;
  int line = 0;
  EosKind kind = EosKind::kMieGruneisen;
  std::string name;  // the library name of the line ("copper", "air", "pmma")
  MieGruneisenParams mg;
  IdealGasParams gas;
  VeParams ve;
  PAlphaParams palpha;
  std::set<std::string> given;  // the KEY = VALUE keys of the line
};

/// Steinberg-Guinan strength (Steinberg 1996), host units.
struct SteinbergGuinanParams {
  double g0 = 4.77e11;  // dyn/cm2 (47.7 GPa)
  double y0 = 1.2e9;    // dyn/cm2 (0.12 GPa)
  double ymax = 6.4e9;  // dyn/cm2 (0.64 GPa)
  double beta = 36.0;
  double n = 0.45;
  double a = 2.83e-12;                   // 1/(dyn/cm2) (2.83 1/Mbar)
  double b = 3.77e-4 * 11604.51812;      // 1/eV (3.77e-4 1/K)
  double eps_i = 0.0;                    // initial plastic strain
  double t_melt = 1790.0 / 11604.51812;  // eV
  double t_ref = 300.0 / 11604.51812;    // eV, the reference of the temperature term
};

/// matep N VM <name> [G0= Y0=]: von Mises strength of a P-alpha material, the solid's shear
/// modulus and yield (0: from the row, rho0s b0^2 and Y1C), scaled by 1/alpha in the cell.
struct VonMisesParams {
  double g0 = 0.0;   // dyn/cm2
  double y0 = -1.0;  // dyn/cm2 (< 0: the row's Y1C)
};

enum class EpKind { kSteinbergGuinan, kVer, kVonMises };

struct EpEntry {
  int id = 0;
  int line = 0;
  EpKind kind = EpKind::kSteinbergGuinan;
  std::string name;  // VER: the VP_data row; SG: the table name ("copper")
  SteinbergGuinanParams sg;
  VonMisesParams vm;
  std::vector<std::pair<std::string, double>> overrides;  // VER: UI keys set by the deck
  std::set<std::string> given;                            // SG, VM: the keys of the line
};

/// The thermodynamic state of an insert or of an inflow: density with exactly one of
/// temperature, pressure or specific internal energy; velocity.
struct StateSpec {
  int material = 0;
  double density = 0.0;               // g/cm3
  std::optional<double> temperature;  // eV
  std::optional<double> pressure;     // dyn/cm2
  std::optional<double> energy;       // erg/g
  double velocity = 0.0;              // cm/s
};

struct Insert {
  std::string name;
  int line = 0;
  double x_lo = 0.0, x_hi = 0.0;  // cm
  StateSpec state;
};

enum class BoundaryKind { kFree, kWall, kInflow, kTransmissive };

struct Boundary {
  BoundaryKind kind = BoundaryKind::kFree;
  int line = 0;
  StateSpec inflow;  // kInflow only
};

struct Edit {
  std::vector<double> times;  // s, extra profile edits
  long restart_cycles = 0;    // a restart dump every N cycles (0: none)
  long restart_keep = 0;      // `restart N keep K`: only the K newest dumps kept (0: all)
};

struct TracerSpec {
  std::vector<double> x;  // cm, initial positions
  double interval = 0.0;  // s between history records; 0: tstop / 1000
};

struct Deck {
  std::string file;  // as given
  std::string title;
  unsigned long long hash = 0;  // of the deck text (restart compatibility)
  Control control;
  Mesh mesh;
  std::vector<EosEntry> eos;
  std::string vpdata;  // as given on the `vpdata` line (empty: default search)
  int vpdata_line = 0;
  std::vector<EpEntry> ep;
  std::vector<Insert> inserts;
  Boundary left, right;
  TracerSpec tracers;
  Edit edit;
};

}  // namespace ver::hydro
