// The set-up of a 2D run as plain data (docs/host2d.md sections 3 and 9): mesh, boundaries,
// materials, regions and the cycle's controls. The tests fill it in C++, the deck reader
// (input/deck2d) from a deck's mesh block, eos/matep lines and inserts.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "driver_stub/hydro/materials/host_material.hpp"
#include "driver_stub/hydro2d/mesh/rz_geometry.hpp"

namespace ver::hydro2d {

/// The four sides of the mesh, in this order in Setup2d::sides.
enum class Side { kRLow = 0, kRHigh = 1, kZLow = 2, kZHigh = 3 };

/// axis (r = 0: u_r = 0), rigid wall (the normal velocity is 0; free slip), free (no
/// traction), transmissive (an absorbing exterior: the boundary cell's initial pressure and
/// its current impedance rho c on the normal velocity), inflow (Lagrangian mode: the 1D host's
/// inflow, the traction -(p_in + Z (u_n - u_in,n)) of a material's state p_in, Z = sqrt(rho
/// usm) moving into the mesh at its speed: a semi-infinite flyer).
enum class Boundary2d { kAxis, kWall, kFree, kTransmissive, kInflow };

/// An ideal gas p = (gamma - 1) rho e, e = cv T (the 1D host's `ideal`).
struct Gas2d {
  std::string name = "gas";
  double gamma = 1.4;
  double cv = 7.175e6 * 11604.51812;  // erg/(g eV)
};

/// A material of the 2D host: one of the 1D host's materials (hydro::HostMaterial: the deck's
/// kinds, VER through the hooks), or, without a model, the 1D host's ideal gas of its Gas2d
/// part (a Gas2d converts implicitly, so a C++ set-up lists gases as before).
struct Material2d : Gas2d {
  Material2d() = default;
  Material2d(const Gas2d& gas) : Gas2d(gas) {}  // NOLINT(google-explicit-constructor)
  Material2d(std::string material_name, std::shared_ptr<hydro::HostMaterial> host_model)
      : model(std::move(host_model)) {
    name = std::move(material_name);
  }
  std::shared_ptr<hydro::HostMaterial> model;  // null: the ideal gas (gamma, cv)
};

/// The state of an inflow side (Setup2d::inflow, by side).
struct Inflow2d {
  int material = -1;   // index into Setup2d::materials
  double rho = 0.0;    // g/cm3
  double p = 0.0;      // dyn/cm2, used when e < 0 and T < 0
  double e = -1.0;     // erg/g (< 0: from T or p)
  double T = -1.0;     // eV, used when e < 0
  double speed = 0.0;  // cm/s into the mesh along the side's normal
};

/// The shape of a region: a box, or a disk of radius `radius` about (r_c, z_c) (a sphere, or a
/// torus off the axis, in r-z).
enum class Shape2d { kBox, kDisk };

/// The initial node velocity of a region: uniform (ur, uz), or `speed` towards the axis
/// (cylindrical) or towards the point (0, z_centre) (spherical).
enum class VelocityField { kUniform, kCylindrical, kSpherical };

/// A box [r_lo, r_hi] x [z_lo, z_hi] (cm) or a disk of one material. A cell belongs to the last
/// region holding its centre, a node takes the velocity of the last region holding it.
struct Region2d {
  int material = 0;  // index into Setup2d::materials
  Shape2d shape = Shape2d::kBox;
  double r_lo = 0.0, r_hi = 0.0, z_lo = 0.0, z_hi = 0.0;  // the box
  double r_c = 0.0, z_c = 0.0, radius = 0.0;              // the disk
  double rho = 1.0;                                       // g/cm3
  double p = 0.0;                                         // dyn/cm2, used when e < 0 and T < 0
  double e = -1.0;                                        // erg/g (< 0: from T or p)
  double T = -1.0;                                        // eV, used when e < 0 (< 0: from p)
  VelocityField velocity = VelocityField::kUniform;
  double ur = 0.0, uz = 0.0;           // cm/s (uniform)
  double speed = 0.0, z_centre = 0.0;  // cm/s towards the axis or the centre
};

struct Control2d {
  double cfl = 0.5;
  double q_quad = 1.0;  // edge viscosity rho (q_quad |du| + q_lin c) |du| (1 - psi)
  double q_lin = 0.5;
  bool limiter = true;  // psi from the neighbouring edges' velocity gradients
  // axisymmetric: area-weighted accelerations with compatible energy (lagrangian/area_forces2d)
  // instead of the control-volume forces alone
  bool area_weighted = false;
  double dv_max = 0.1;      // largest relative volume change of a cell in one step
  double dt_initial = 0.0;  // s (0: none)
  double dt_max = std::numeric_limits<double>::infinity();
  double dt_growth = 1.1;
  int retries = 6;  // step cuts (dt / 4 each) before a failing cycle stops the run
  // Eulerian mode: after every Lagrangian step the remap (driver_stub/hydro2d/remap) takes the
  // state back to the fixed mesh, before the end-of-cycle thermodynamics; the edges' exteriors
  // follow the sides (axis and wall: wall, free: void, transmissive: the edge cell's content)
  bool eulerian = false;
  double vf_min = 1e-10;  // the remap's smallest volume fraction (smaller ones are removed)
  // the remap's smallest mass fraction: a smaller one is discarded, its volume, mass and
  // energy given to the cell's other materials (remap/trace_discard.hpp; 0: none); the time
  // step skips such a material too
  double mf_min = 0.0;
  bool debar = true;   // the kinetic energy the remap loses goes to the internal energy
  bool lvira = false;  // LVIRA interface normals instead of Youngs' (remap/lvira.hpp)
  int block = 256;     // NBLK: the largest block of cells per VER hook call (as in 1D)
};

struct Setup2d {
  Geometry geometry = Geometry::kAxisymmetric;
  double r0 = 0.0, r1 = 1.0, z0 = 0.0, z1 = 1.0;  // cm
  int nr = 1, nz = 1;
  std::array<Boundary2d, 4> sides{Boundary2d::kAxis, Boundary2d::kWall, Boundary2d::kWall,
                                  Boundary2d::kWall};
  std::vector<Material2d> materials;
  std::array<Inflow2d, 4> inflow{};  // the inflow sides' states (by Side)
  std::vector<Region2d> regions;
  Control2d control;
};

}  // namespace ver::hydro2d
