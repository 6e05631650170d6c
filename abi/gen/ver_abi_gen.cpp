// ver_abi_gen: writes, from the project's tables, the files that describe the ABI's arrays in
// three languages (docs/abi.md section 10):
//   OUT/abi/ver_abi.h    the C header: abi/ver_abi.h.in with every named constant inserted
//   OUT/abi/ver_abi.f90  the Fortran module: abi/ver_abi.f90.in with the same constants
//   OUT/isv/state.hpp    the C++ views of one cell's extra variables (eos::MixtureIsv, CeIsv)
//   OUT/isv/views.hpp    their load/store code over a host column and the UINISV/EOSVEK rows
// The tables: isv/table.hpp (extra variables), ep_module/vp_keys.hpp and vp_options.hpp (UI),
// abi/dc_table.hpp (DC); the other constants (sizes, GC, EC, codes) are listed below, once.
// Usage: ver_abi_gen SOURCE_DIR OUT_DIR. Built and run by CMake before the library; the
// output depends on nothing but the tables (the test abi_generated_files checks it).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "abi/dc_table.hpp"
#include "ep_module/vp_keys.hpp"
#include "ep_module/vp_options.hpp"
#include "isv/host_units.hpp"
#include "isv/table.hpp"

namespace {

using ver::isv::Group;
using ver::isv::Row;
using ver::isv::Type;

struct Constant {
  std::string name;
  long value;
  std::string comment;  // C header only ("" = none)
};

struct Section {
  std::string title;  // one line, both languages
  std::string note;   // extra lines of the C header's comment ("" = none)
  std::vector<Constant> constants;
};

std::string cat(std::string_view a, std::string_view b) {
  std::string s(a);
  s += b;
  return s;
}

/// "rho_old" -> "kRhoOld", "S_old" -> "kSOld", "theta" -> "kTheta".
std::string constant_name(std::string_view field) {
  std::string out = "k";
  bool up = true;
  for (char c : field) {
    if (c == '_') {
      up = true;
      continue;
    }
    out += up && c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
    up = false;
  }
  return out;
}

std::string host_unit(ver::units::Dimension d) {
  namespace u = ver::units;
  if (d == u::kDimensionless) return "";
  if (d == u::kSpecificStrain) return "cm3/g";
  if (d == u::kSpecificEntropy) return "erg/(g eV)";
  if (d == u::kDensity) return "g/cm3";
  return "?";
}

std::string dimension_literal(ver::units::Dimension d) {
  return "units::Dimension{" + std::to_string(d.length) + ", " + std::to_string(d.mass) + ", " +
         std::to_string(d.time) + ", " + std::to_string(d.temperature) + "}";
}

bool converted(const Row& r) {
  return ver::isv::host_factor(r.dimension).to_model != 1.0;
}

std::string key_of(const Row& r, Group g, std::size_t component) {
  const std::string_view base = g == Group::kEos ? r.eos_key : r.ce_key;
  return r.width == 1 ? std::string(base) : cat(base, ver::isv::kDeviatorSuffix[component]);
}

std::string name_of(const Row& r, Group g, std::size_t component) {
  std::string name = g == Group::kEos ? cat("EOS ", r.name) : std::string(r.name);
  if (r.width > 1) name += ver::isv::kDeviatorSuffix[component];
  return name;
}

int itype_of(const Row& r, std::size_t component) {
  if (r.type == Type::kScalar) return ver::isv::kTypeScalar;
  return component == 0 ? ver::isv::kTypeDeviatorFirst : ver::isv::kTypeDeviatorNext;
}

const char* initial_name(ver::isv::Initial i) {
  switch (i) {
    case ver::isv::Initial::kZero:
      return "Initial::kZero";
    case ver::isv::Initial::kGasMassFraction:
      return "Initial::kGasMassFraction";
    case ver::isv::Initial::kGasVolumeFraction:
      return "Initial::kGasVolumeFraction";
    case ver::isv::Initial::kDensity:
      return "Initial::kDensity";
  }
  return "";
}

const char* advection_name(ver::isv::Advection a) {
  switch (a) {
    case ver::isv::Advection::kMass:
      return "Advection::kMass";
    case ver::isv::Advection::kVolume:
      return "Advection::kVolume";
    case ver::isv::Advection::kNone:
      return "Advection::kNone";
  }
  return "";
}

// ---- the constants -------------------------------------------------------------------------

constexpr long kAbiVersion = 2;  // 2: UI grew to 34 slots (FRAME, docs/abi.md section 3)

std::vector<Section> sections() {
  using ver::isv::table::kRows;
  std::vector<Section> out;
  const long nui = static_cast<long>(ver::kKeyCount + ver::kOptionCount);
  out.push_back(
      {"Version and array sizes",
       "",
       {{"VER_ABI_VERSION", kAbiVersion, ""},
        {"VER_NUI", nui, "UI(VER_NUI): the 27 keys and the optional keys"},
        {"VER_NGC", 7, "GC(VER_NGC)"},
        {"VER_NDC", ver::abi::kDcCount, "DC(VER_NDC)"},
        {"VER_NEC", 6, "EC(VER_NEC)"},
        {"VER_NX_CE", static_cast<long>(ver::isv::kCeCount), "CE extra variables (UINISV)"},
        {"VER_NX_EOS", static_cast<long>(ver::isv::kEosCount), "EOS extra variables (EOSVEK)"},
        {"VER_NRDIM", static_cast<long>(ver::isv::kRdimRows),
         "RDIM(7,NX) rows: length, mass, time, temperature, count, current, luminosity"},
        {"VER_NIT_ROWS", 3, "NIT(3,NBLK) of VERDRV"}}});

  Section ui{"UI(" + std::to_string(nui) + "): the VP_data row exactly as read, model input units",
             "1..27 the report's keys (docs/vp_data.md); then the optional keys (model levels,\n"
             "solver controls) with their defaults when the row does not give them. The host\n"
             "may overwrite any slot with a deck value (\"matep 2 VER SAND RHO = 0.4 HEATX = 1\")\n"
             "before UINCHK, never after.",
             {}};
  long slot = 1;
  for (const ver::KeyInfo& k : ver::kKeys) {
    std::string comment(k.meaning);
    if (k.unit != "1") comment += cat(", ", k.unit);
    ui.constants.push_back({cat("VER_UI_", k.name), slot++, comment});
  }
  for (const ver::OptionInfo& o : ver::kOptions)
    ui.constants.push_back({cat("VER_UI_", o.name), slot++, std::string(o.meaning)});
  out.push_back(ui);

  out.push_back({"GC(7): global constants, filled by UINCHK, host units",
                 "",
                 {{"VER_GC_LAYOUT", 1, "VER_LAYOUT_TAG"},
                  {"VER_GC_P0", 2, "ambient pressure p0, dyn/cm2"},
                  {"VER_GC_T0", 3, "reference temperature of both phases (293 K), eV"},
                  {"VER_GC_UNIT_LENGTH", 4, "size of the model unit in host units: cm per cm (1)"},
                  {"VER_GC_UNIT_MASS", 5, "g per g (1)"},
                  {"VER_GC_UNIT_TIME", 6, "s per 10 us (1e-5)"},
                  {"VER_GC_UNIT_TEMPERATURE", 7, "eV per K (1/11604.51812)"}}});

  Section dc{
      "DC(" + std::to_string(ver::abi::kDcCount) +
          "): derived constants, filled by UINCHK, read-only for the host",
      "Slots 1.." + std::to_string(ver::abi::kDcPrivate - 1) +
          ": for the host's information, host units. Slots " +
          std::to_string(ver::abi::kDcPrivate) + ".." + std::to_string(ver::abi::kDcCount) +
          ": private (model units,\nused by the physics routines; abi/dc_table.hpp).",
      {{"VER_DC_LAYOUT", 1, "VER_LAYOUT_TAG"},
       {"VER_DC_CHECKSUM", 2, "checksum of UI and the private slots, an integer below 2^48"}}};
  slot = ver::abi::dc_table::kFirstRow;
  for (const ver::abi::DcRow& r : ver::abi::dc_table::kRows)
    dc.constants.push_back({cat("VER_DC_", r.name), slot++, std::string(r.meaning)});
  dc.constants.push_back({"VER_DC_PRIVATE", ver::abi::kDcPrivate, "first private slot"});
  out.push_back(dc);

  out.push_back({"EC(6): EOS constants of the \"mat2 ve\" deck line, filled by EOSVEI",
                 "",
                 {{"VER_EC_LAYOUT", 1, "VER_LAYOUT_TAG"},
                  {"VER_EC_R0", 2, "deck R0 = rho0, g/cm3"},
                  {"VER_EC_T0", 3, "deck T0 = rho0g, g/cm3 (a density despite its name)"},
                  {"VER_EC_CV", 4, "deck CV = rho0s, g/cm3"},
                  {"VER_EC_THETA_INIT", 5, "theta = (CV - R0) / (CV - T0)"},
                  {"VER_EC_C_INIT", 6, "c = theta T0 / R0"}}});

  // The extra variables, with the table the header shows.
  std::ostringstream note;
  note << "(isv/table.hpp; docs/abi.md section 4)\n"
       << "CE group, SV(1:" << ver::isv::kCeCount
       << ", i), host units; EOS group, SVE(1:" << ver::isv::kEosCount << ", i) = a copy of CE 1.."
       << ver::isv::kEosCount
       << "\n(same units, advection and types), refreshed by VERSWP after every remap.\n"
       << "  rows   CE keys     EOS keys      IADVCT ITYPE  meaning, host unit\n";
  for (const Row& r : kRows) {
    char line[200];
    const std::string rows =
        r.width == 1 ? std::to_string(r.offset)
                     : std::to_string(r.offset) + "-" + std::to_string(r.offset + r.width - 1);
    const std::string ce_keys =
        r.width == 1 ? key_of(r, Group::kCe, 0)
                     : key_of(r, Group::kCe, 0) + ".." + key_of(r, Group::kCe, r.width - 1);
    const std::string eos_keys =
        r.group == Group::kCe ? std::string("-")
        : r.width == 1        ? key_of(r, Group::kEos, 0)
                       : key_of(r, Group::kEos, 0) + ".." + key_of(r, Group::kEos, r.width - 1);
    const std::string types = r.width == 1 ? "1" : "5,-5";
    std::string meaning(r.meaning);
    if (!host_unit(r.dimension).empty()) meaning += ", " + host_unit(r.dimension);
    std::snprintf(line, sizeof line, "  %-6s %-11s %-13s %-6d %-6s %s\n", rows.c_str(),
                  ce_keys.c_str(), eos_keys.c_str(), static_cast<int>(r.advection), types.c_str(),
                  meaning.c_str());
    note << line;
  }
  std::string note_text = note.str();
  note_text.pop_back();
  Section ce{"Extra variables: rows of SV (CE group) and SVE (EOS group)", note_text, {}};
  Section eos{"", "", {}};
  for (const Row& r : kRows)
    for (std::size_t j = 0; j < r.width; ++j) {
      const long row = static_cast<long>(r.offset + j);
      ce.constants.push_back({"VER_CE_" + key_of(r, Group::kCe, j), row, ""});
      if (r.group == Group::kEos)
        eos.constants.push_back({"VER_EOS_" + key_of(r, Group::kEos, j), row, ""});
    }
  out.push_back(ce);
  out.push_back(eos);

  Section t6{"Component orders: full tensor (6) and deviator (5)", "", {}};
  const char* t6_names[] = {"11", "22", "33", "12", "23", "31"};
  for (long i = 0; i < 6; ++i) t6.constants.push_back({cat("VER_T6_", t6_names[i]), i + 1, ""});
  out.push_back(t6);
  Section d5{"", "", {}};
  for (std::size_t i = 0; i < ver::isv::kDeviatorSuffix.size(); ++i)
    d5.constants.push_back(
        {cat("VER_D5_", ver::isv::kDeviatorSuffix[i]), static_cast<long>(i + 1), ""});
  out.push_back(d5);

  using ver::isv::Advection;
  out.push_back({"IADVCT codes (MIG)",
                 "",
                 {{"VER_ADVECT_MASS", static_cast<long>(Advection::kMass), ""},
                  {"VER_ADVECT_VOLUME", static_cast<long>(Advection::kVolume), ""},
                  {"VER_ADVECT_NONE", static_cast<long>(Advection::kNone), ""}}});
  out.push_back(
      {"ITYPE codes (MIG; 5 / -5 is this library's code for a 5-component deviator)",
       "",
       {{"VER_ITYPE_SCALAR", ver::isv::kTypeScalar, ""},
        {"VER_ITYPE_SYM6_FIRST", 6, ""},
        {"VER_ITYPE_SYM6_NEXT", -6, "MIG: symmetric tensor (not used)"},
        {"VER_ITYPE_DEV5_FIRST", ver::isv::kTypeDeviatorFirst, ""},
        {"VER_ITYPE_DEV5_NEXT", ver::isv::kTypeDeviatorNext, "deviator 11, 22, 12, 23, 31"}}});
  out.push_back(
      {"Rows of NIT(3,NBLK) of VERDRV: Newton iterations of each part of the update",
       "",
       {{"VER_NIT_COMPACTION", 1, ""}, {"VER_NIT_HEAT", 2, ""}, {"VER_NIT_STRENGTH", 3, ""}}});
  out.push_back(
      {"Error codes (IERR)",
       "",
       {{"VER_OK", 0, ""},
        {"VER_ERR_ARGUMENT", 1,
         "bad scalar argument: NBLK <= 0, NX too small, DT < 0 or not finite, a null pointer, "
         "an absurd CHARACTER length"},
        {"VER_ERR_INPUT", 2, "VP_data unreadable or invalid, or UI fails the checks"},
        {"VER_ERR_UNKNOWN_MATERIAL", 3, "the material name is not in the VP_data file"},
        {"VER_ERR_DECK_MISMATCH", 4, "deck R0/T0/CV differ from RHO/rho0g/RHOS by > 1e-6 rel."},
        {"VER_ERR_LAYOUT", 5, "GC/DC/EC not filled by UINCHK/EOSVEI, or UI/DC changed"},
        {"VER_ERR_BUFFER", 6, "a CHARACTER output is too short"},
        {"VER_ERR_STATE", 7,
         "a cell's state is invalid (NaN, rho <= 0, c or theta outside (0, 1), T <= 0)"},
        {"VER_ERR_EOS_RANGE", 8,
         "a cell's state is outside the EOS (energy below the cold curve, no state at n+1)"},
        {"VER_ERR_NO_CONVERGENCE", 9, "an iteration reached its cap"},
        {"VER_ERR_NONFINITE", 10, "a result was not finite (nothing written)"},
        {"VER_ERR_INTERNAL", 99, "unexpected internal failure (e.g. out of memory)"}}});
  out.push_back(
      {"Per-cell status IST(NBLK) of the block routines",
       "EOSVEV / EOSVES / EOSVET: 0 ok, 1 bad input (NaN, rho <= 0, T <= 0), 2 c or theta\n"
       "  outside (0, 1), 3 energy below the cold curve, 4 no convergence, 5 imaginary sound "
       "speed\n"
       "  (a WARNING: (dp/drho)_S <= 0 in deep tension; every output is written, CS = 0, IERR is\n"
       "  not set), 7 a phase temperature or derivative outside the range of a double,\n"
       "  90 non-finite result.\n"
       "VERDRV: 0 ok, 1 bad input, 2 the state at n+1 could not be evaluated, 3 no convergence,\n"
       "  90 non-finite result.\n"
       "VERSWP / VERSTO: 0 ok, 1 bad input.\n"
       "A failed cell (status other than 0 and 5) gets nothing written into its output arrays;\n"
       "the other cells of the block are computed; IERR is the code of the first failed cell and\n"
       "one BOMBED message names that cell, its values and the number of failed cells.",
       {{"VER_CELL_OK", 0, ""}, {"VER_CELL_BAD_INPUT", 1, ""}, {"VER_CELL_NONFINITE", 90, ""}}});
  out.push_back({"",
                 "",
                 {{"VER_EOS_CELL_FRACTION", 2, "EOSVEV, EOSVES, EOSVET"},
                  {"VER_EOS_CELL_COLD_CURVE", 3, ""},
                  {"VER_EOS_CELL_NO_CONVERGENCE", 4, ""},
                  {"VER_EOS_CELL_IMAGINARY_CS", 5, ""},
                  {"VER_EOS_CELL_OUT_OF_RANGE", 7, ""}}});
  out.push_back(
      {"",
       "",
       {{"VER_DRV_CELL_EOS_FAILURE", 2, "VERDRV"}, {"VER_DRV_CELL_NO_CONVERGENCE", 3, ""}}});
  return out;
}

// ---- writers --------------------------------------------------------------------------------

std::string c_constants() {
  std::ostringstream o;
  o << "/* Value of GC(VER_GC_LAYOUT), DC(VER_DC_LAYOUT), EC(VER_EC_LAYOUT) once filled. */\n"
    << "#define VER_LAYOUT_TAG " << 100000 + kAbiVersion << ".0 /* 100000 + VER_ABI_VERSION */\n";
  for (const Section& s : sections()) {
    o << '\n';
    if (!s.title.empty()) {
      o << "/* ---- " << s.title;
      if (s.note.empty()) {
        o << " */\n";
      } else {
        std::istringstream lines(s.note);
        for (std::string line; std::getline(lines, line);) o << "\n * " << line;
        o << " */\n";
      }
    }
    o << "enum {\n";
    for (std::size_t i = 0; i < s.constants.size(); ++i) {
      const Constant& c = s.constants[i];
      o << "  " << c.name << " = " << c.value << (i + 1 < s.constants.size() ? "," : "");
      if (!c.comment.empty()) o << " /* " << c.comment << " */";
      o << '\n';
    }
    o << "};\n";
  }
  return o.str();
}

std::string fortran_parameters() {
  std::ostringstream o;
  o << "  real(c_double), parameter :: VER_LAYOUT_TAG = " << 100000 + kAbiVersion
    << ".0_c_double\n";
  for (const Section& s : sections()) {
    if (!s.title.empty()) o << "\n  ! ---- " << s.title << '\n';
    for (const Constant& c : s.constants)
      o << "  integer(c_int), parameter :: " << c.name << " = " << c.value << '\n';
  }
  return o.str();
}

/// A field's assignment from the column (load) or to it (store), as lines of code.
void load_field(std::ostringstream& o, const Row& r, const char* var) {
  const std::string f = std::string(var) + "." + std::string(r.field);
  const std::string scale =
      converted(r) ? " * detail::" + constant_name(r.field) + ".to_model" : "";
  const std::size_t at = r.offset - 1;
  if (r.width == 1)
    o << "  " << f << " = col[" << at << "]" << scale << ";\n";
  else
    o << "  for (std::size_t j = 0; j < " << r.width << "; ++j) " << f << "[j] = col[" << at
      << " + j]" << scale << ";\n";
}

std::string state() {
  using ver::isv::table::kRows;
  std::ostringstream o;
  o << "// GENERATED by ver_abi_gen (abi/gen/ver_abi_gen.cpp) from isv/table.hpp: do not edit.\n"
    << "// The typed views of one cell's extra variables, model units (public: part of the C++\n"
    << "// API, api/ver.hpp). Their load and store code is in isv/views.hpp.\n"
    << "#pragma once\n\n"
    << "#include <array>\n\n";
  auto member = [&](const Row& r) {
    o << "  " << (r.width == 1 ? "double " : "std::array<double, 5> ") << r.field
      << (r.width == 1 ? " = 0.0;" : "{};") << "  // " << key_of(r, Group::kCe, 0)
      << (r.width > 1 ? ".." + key_of(r, Group::kCe, r.width - 1) : "") << ": " << r.meaning
      << '\n';
  };
  o << "namespace ver::eos {\n\n"
    << "/// The " << ver::isv::kEosCount << " thermodynamic extra variables of the EOS group "
    << "(SVE rows 1.." << ver::isv::kEosCount << ").\n"
    << "struct MixtureIsv {\n";
  for (const Row& r : kRows)
    if (r.group == Group::kEos) member(r);
  o << "};\n\n}  // namespace ver::eos\n\n"
    << "namespace ver {\n\n"
    << "/// The " << ver::isv::kCeCount << " CE extra variables (SV rows 1.." << ver::isv::kCeCount
    << "): the EOS group's, then the state at the start of the cycle.\n"
    << "struct CeIsv : eos::MixtureIsv {\n";
  for (const Row& r : kRows)
    if (r.group == Group::kCe) member(r);
  o << "};\n\n}  // namespace ver\n";
  return o.str();
}

std::string views() {
  using ver::isv::table::kRows;
  std::ostringstream o;
  o << "// GENERATED by ver_abi_gen (abi/gen/ver_abi_gen.cpp) from isv/table.hpp: do not edit.\n"
    << "// The code that loads and stores the views of isv/state.hpp from and into one host\n"
    << "// column (host units in the column, model units in the views), and the UINISV / EOSVEK\n"
    << "// rows.\n"
    << "#pragma once\n\n"
    << "#include <array>\n#include <cmath>\n#include <cstddef>\n\n"
    << "#include \"isv/host_units.hpp\"\n#include \"isv/state.hpp\"\n#include \"isv/table.hpp\"\n\n"
    << "namespace ver::isv {\n\n"
    << "/// 0-based positions of each row inside one cell's column.\n"
    << "namespace ce {\n";
  for (const Row& r : kRows)
    o << "inline constexpr std::size_t " << constant_name(r.field) << " = " << r.offset - 1
      << ";\n";
  o << "}  // namespace ce\n\n"
    << "namespace detail {\n";
  for (const Row& r : kRows)
    if (converted(r))
      o << "inline constexpr Factor " << constant_name(r.field) << " = host_factor("
        << dimension_literal(r.dimension) << ");\n";
  o << "}  // namespace detail\n\n";

  o << "/// The " << ver::isv::kEosCount
    << " thermodynamic values (EOS group, or the first of the CE group) -> model units.\n"
    << "inline eos::MixtureIsv load_thermo(const double* col) {\n  eos::MixtureIsv v;\n";
  for (const Row& r : kRows)
    if (r.group == Group::kEos) load_field(o, r, "v");
  o << "  return v;\n}\n\n"
    << "/// The " << ver::isv::kCeCount << " CE values -> model units.\n"
    << "inline CeIsv load_ce(const double* col) {\n  CeIsv v;\n"
    << "  static_cast<eos::MixtureIsv&>(v) = load_thermo(col);\n";
  for (const Row& r : kRows)
    if (r.group == Group::kCe) load_field(o, r, "v");
  o << "  return v;\n}\n\n"
    << "/// True when the thermodynamic values (those the Lagrangian update changes) are finite.\n"
    << "inline bool finite_thermo(const eos::MixtureIsv& v) {\n  bool ok = true;\n";
  for (const Row& r : kRows) {
    if (r.group != Group::kEos) continue;
    if (r.width == 1)
      o << "  ok = ok && std::isfinite(v." << r.field << ");\n";
    else
      o << "  for (double x : v." << r.field << ") ok = ok && std::isfinite(x);\n";
  }
  o << "  return ok;\n}\n\n"
    << "/// Writes the thermodynamic values the Lagrangian update changes (the rest belongs to\n"
    << "/// the post-EOS store). A value with a unit conversion keeps the host's bits when the\n"
    << "/// update left it unchanged, so that it does not drift by the round-off of a round trip.\n"
    << "inline void store_ce(const eos::MixtureIsv& before, const eos::MixtureIsv& after, "
       "double* col) {\n";
  for (const Row& r : kRows) {
    if (r.group != Group::kEos) continue;
    const std::size_t at = r.offset - 1;
    const std::string f(r.field);
    if (!converted(r)) {
      if (r.width == 1)
        o << "  col[" << at << "] = after." << f << ";\n";
      else
        o << "  for (std::size_t j = 0; j < " << r.width << "; ++j) col[" << at << " + j] = after."
          << f << "[j];\n";
    } else {
      const std::string k = "detail::" + constant_name(r.field) + ".to_host";
      if (r.width == 1)
        o << "  if (after." << f << " != before." << f << ") col[" << at << "] = after." << f
          << " * " << k << ";\n";
      else
        o << "  for (std::size_t j = 0; j < " << r.width << "; ++j)\n    if (after." << f
          << "[j] != before." << f << "[j]) col[" << at << " + j] = after." << f << "[j] * " << k
          << ";\n";
    }
  }
  o << "}\n\n";

  for (Group g : {Group::kCe, Group::kEos}) {
    const bool ce = g == Group::kCe;
    o << "/// The " << (ce ? "CE" : "EOS") << " group as " << (ce ? "UINISV" : "EOSVEK")
      << " registers it.\n"
      << "inline constexpr std::array<Variable, " << (ce ? "kCeCount" : "kEosCount") << "> "
      << (ce ? "kCeVariables" : "kEosVariables") << "{{\n";
    for (const Row& r : kRows) {
      if (!ce && r.group != Group::kEos) continue;
      for (std::size_t j = 0; j < r.width; ++j)
        o << "    {\"" << key_of(r, g, j) << "\", \"" << name_of(r, g, j) << "\", "
          << dimension_literal(r.dimension) << ", " << advection_name(r.advection) << ", "
          << itype_of(r, j) << ", " << initial_name(r.initial) << "},\n";
    }
    o << "}};\n\n";
  }
  o << "}  // namespace ver::isv\n";
  return o.str();
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool write(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}

/// The template with its marker line replaced by `body`; empty when the marker is missing.
std::string fill(const std::string& tmpl, std::string_view marker, const std::string& body) {
  const std::size_t at = tmpl.find(marker);
  if (at == std::string::npos) return "";
  const std::size_t line_start = tmpl.rfind('\n', at) + 1;
  const std::size_t line_end = tmpl.find('\n', at);
  return tmpl.substr(0, line_start) + body +
         (line_end == std::string::npos ? std::string() : tmpl.substr(line_end + 1));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: ver_abi_gen SOURCE_DIR OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path src = argv[1];
  const std::filesystem::path out = argv[2];
  const std::string header =
      fill(read(src / "abi/ver_abi.h.in"), "@VER_ABI_CONSTANTS@", c_constants());
  const std::string module =
      fill(read(src / "abi/ver_abi.f90.in"), "@VER_ABI_PARAMETERS@", fortran_parameters());
  if (header.empty() || module.empty()) {
    std::fprintf(stderr, "ver_abi_gen: %s/abi/ver_abi.h.in or ver_abi.f90.in lacks its marker\n",
                 src.string().c_str());
    return 1;
  }
  if (!write(out / "abi/ver_abi.h", header) || !write(out / "abi/ver_abi.f90", module) ||
      !write(out / "isv/state.hpp", state()) || !write(out / "isv/views.hpp", views())) {
    std::fprintf(stderr, "ver_abi_gen: cannot write into %s\n", out.string().c_str());
    return 1;
  }
  return 0;
}
