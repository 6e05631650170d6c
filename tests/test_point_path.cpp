// Path files of `ver point`: what parses, and that every error names file:line: key.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "driver_stub/point/path_file.hpp"
#include "test_point_support.hpp"

namespace {

using ver::point::EndKind;
using ver::point::parse_path_file;
using ver::point::PathKind;

/// The single error of `text`, formatted.
std::string only_error(const std::string& text) {
  const ver::point::PathFileResult r = parse_path_file(text, "p.path");
  EXPECT_FALSE(r.path.has_value());
  EXPECT_EQ(r.errors.size(), 1u) << ver::format_all(r.errors);
  return r.errors.empty() ? std::string() : r.errors.front().format();
}

TEST(PointPathFile, ParsesSegmentsAndSettings) {
  const std::string text =
      "# load, unload, reload into tension\n"
      "tolerance = 1e-5          ! settings may come anywhere\n"
      "control = theta\n"
      "max_strain_step=2e-3\n"
      "strength = off\n"
      "heat = adiabatic\n"
      "compaction = equilibrium\n"
      "dt = 1e-9\n"
      "UNIAXIAL_STRAIN rate = 1e5 density = 2.0\n"
      "\n"
      "uniaxial_strain rate = -1e3 duration = 1e-6\n"
      "uniaxial_stress rate = 1e3 strain = -0.01\n"
      "hydrostatic rate = 1e4 density = 1\n"
      "constant_pressure pressure = 0.5 ramp = 1e-6 duration = 1e-4\n";
  const ver::point::PathFileResult r = parse_path_file(text, "p.path");
  ASSERT_TRUE(r.path.has_value()) << ver::format_all(r.errors);
  const ver::point::Path& p = *r.path;
  EXPECT_EQ(p.source, "p.path");
  ASSERT_EQ(p.segments.size(), 5u);
  EXPECT_EQ(p.segments[0].kind, PathKind::kUniaxialStrain);
  EXPECT_EQ(p.segments[0].end, EndKind::kDensity);
  EXPECT_DOUBLE_EQ(p.segments[0].rate, 1e5);
  EXPECT_DOUBLE_EQ(p.segments[0].end_value, 2.0);
  EXPECT_EQ(p.segments[0].line, 9);
  EXPECT_EQ(p.segments[1].end, EndKind::kDuration);
  EXPECT_DOUBLE_EQ(p.segments[1].rate, -1e3);
  EXPECT_EQ(p.segments[1].line, 11);
  EXPECT_EQ(p.segments[2].kind, PathKind::kUniaxialStress);
  EXPECT_EQ(p.segments[2].end, EndKind::kStrain);
  EXPECT_DOUBLE_EQ(p.segments[2].end_value, -0.01);
  EXPECT_EQ(p.segments[3].kind, PathKind::kHydrostatic);
  EXPECT_EQ(p.segments[4].kind, PathKind::kConstantPressure);
  EXPECT_DOUBLE_EQ(p.segments[4].pressure, 0.5);
  EXPECT_DOUBLE_EQ(p.segments[4].ramp, 1e-6);
  EXPECT_DOUBLE_EQ(p.segments[4].end_value, 1e-4);
  EXPECT_DOUBLE_EQ(p.step.tolerance, 1e-5);
  EXPECT_EQ(p.step.variable, ver::point::ControlVariable::kTheta);
  EXPECT_DOUBLE_EQ(p.step.max_strain_step, 2e-3);
  EXPECT_DOUBLE_EQ(p.step.fixed_dt, 1e-9);
  const ver::ModelLevels levels = p.levels.apply(ver::ModelLevels{});
  EXPECT_FALSE(levels.strength);
  EXPECT_EQ(levels.heat, ver::HeatExchange::kAdiabatic);
  EXPECT_EQ(levels.compaction, ver::Compaction::kEquilibrium);
}

TEST(PointPathFile, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(only_error("uniaxial_strain rate = 1e5 density = 2\nshear rate = 1\n"),
            "p.path:2: key shear: unknown statement: a line is a segment (uniaxial_strain, "
            "uniaxial_stress, hydrostatic, constant_pressure followed by key = value pairs) or a "
            "setting 'key = value'");
  EXPECT_EQ(only_error("uniaxial_strain rate = 1e5 density = two\n"),
            "p.path:1: key density: 'two' is not a finite number");
  EXPECT_EQ(only_error("uniaxial_strain rate = 1e5 pressure = 2 density = 2\n"),
            "p.path:1: key pressure: not a key of a uniaxial_strain segment (allowed: rate, "
            "duration, density, strain)");
  EXPECT_EQ(only_error("\n\nhydrostatic rate = 1e5\n"),
            "p.path:3: key hydrostatic: needs one end: 'duration = T' (s), 'density = RHO' "
            "(g/cm3) or 'strain = EPS' (axial log strain)");
  EXPECT_EQ(only_error("uniaxial_strain rate = 1e5 density = 2 strain = -1\n"),
            "p.path:1: key strain: a segment has one end (duration, density or strain); strain "
            "is the second");
  EXPECT_EQ(only_error("uniaxial_strain density = 2\n"),
            "p.path:1: key rate: is required for a uniaxial_strain segment (strain rate, 1/s)");
  EXPECT_EQ(only_error("uniaxial_strain rate = -1e5 density = 2\n"),
            "p.path:1: key rate: -100000 1/s is not allowed with a density end (allowed: a "
            "magnitude in (0, 1e+12] 1/s; the end sets the direction)");
  EXPECT_EQ(only_error("uniaxial_stress rate = 1e5 density = 2\n"),
            "p.path:1: key density: a uniaxial_stress segment cannot end at a density (allowed "
            "ends: duration, strain)");
  EXPECT_EQ(only_error("constant_pressure duration = 1e-5\n"),
            "p.path:1: key pressure: is required for a constant_pressure segment (target p, GPa "
            "> 0)");
  EXPECT_EQ(only_error("constant_pressure pressure = 1 ramp = 1 duration = 1e-5\n"),
            "p.path:1: key ramp: 1 s is not allowed (allowed: 0 <= ramp <= duration = 1e-05 s)");
  EXPECT_EQ(only_error("constant_pressure pressure = 1 density = 2\n"),
            "p.path:1: key density: not a key of a constant_pressure segment (allowed: pressure, "
            "ramp, duration)");
  EXPECT_EQ(only_error("uniaxial_strain rate = 1e5 duration = -1\n"),
            "p.path:1: key duration: -1 s is not allowed (allowed: > 0 s)");
  EXPECT_EQ(only_error("uniaxial_strain rate = 1e5 rate = 2 duration = 1\n"),
            "p.path:1: key rate: given twice in the segment");
  EXPECT_EQ(only_error("uniaxial_strain rate 1e5 duration = 1\n"),
            "p.path:1: key rate: expected 'key = value' pairs after the segment kind");
  EXPECT_EQ(only_error("tolerance = 0.5\nhydrostatic rate = 1 duration = 1\n"),
            "p.path:1: key tolerance: '0.5' is not allowed (allowed: a real in (0, 0.1])");
  EXPECT_EQ(only_error("min_steps = 2.5\nhydrostatic rate = 1 duration = 1\n"),
            "p.path:1: key min_steps: '2.5' is not allowed (allowed: an integer in [1, 10000000])");
  EXPECT_EQ(only_error("heat = warm\nhydrostatic rate = 1 duration = 1\n"),
            "p.path:1: key heat: 'warm' is not allowed (allowed: kinetic, adiabatic or "
            "equilibrium)");
  EXPECT_EQ(
      only_error("tolerance = 1e-5\n# x\ntolerance = 1e-6\nhydrostatic rate = 1 duration = 1\n"),
      "p.path:3: key tolerance: given twice (first on line 1)");
  EXPECT_EQ(only_error("tolerance = 1e-5 1e-6\nhydrostatic rate = 1 duration = 1\n"),
            "p.path:1: key tolerance: a setting is 'key = value' with one value");
  EXPECT_EQ(only_error("# nothing but comments\n\n"),
            "p.path: no segment: a path needs at least one line starting with one of "
            "uniaxial_strain, uniaxial_stress, hydrostatic, constant_pressure");
}

TEST(PointPathFile, ReportsEveryErrorAndKeepsNoPath) {
  const ver::point::PathFileResult r = parse_path_file(
      "uniaxial_strain rate = 1e5 density = 2\nfoo = 1\nhydrostatic rate = x duration = 1\n",
      "q.path");
  EXPECT_FALSE(r.path.has_value());
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_EQ(r.errors[0].line, 2);
  EXPECT_EQ(r.errors[0].key, "foo");
  EXPECT_EQ(r.errors[1].line, 3);
  EXPECT_EQ(r.errors[1].key, "rate");
}

TEST(PointPathFile, UnreadableFileIsADiagnostic) {
  const ver::point::PathFileResult r = ver::point::read_path_file("/nonexistent/dir/x.path");
  EXPECT_FALSE(r.path.has_value());
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_EQ(r.errors[0].format(), "/nonexistent/dir/x.path: cannot open the path file");
}

TEST(PointPathFile, ShippedExamplesParse) {
  const std::filesystem::path dir = VER_DATA_DIR "/paths";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".path") continue;
    ++files;
    const ver::point::PathFileResult r = ver::point::read_path_file(entry.path());
    EXPECT_TRUE(r.path.has_value()) << ver::format_all(r.errors);
  }
  EXPECT_GE(files, 4);
}

TEST(PointPathFile, UnreachableEndNamesTheSegmentLine) {
  // SAND starts at rho0 = 0.4 g/cm3: a segment ending there has nowhere to go
  ver::point::PathFileResult parsed =
      parse_path_file("tolerance = 1e-4\nuniaxial_strain rate = 1e5 density = 0.4\n", "r.path");
  ASSERT_TRUE(parsed.path.has_value());
  const ver::point::RunResult r =
      ver::point::run_path(point_test::material(), *parsed.path, nullptr);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("r.path:2: key density: the density is already 0.4", 0), 0u) << r.error;
}

}  // namespace
