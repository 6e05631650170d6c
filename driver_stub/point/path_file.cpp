#include "driver_stub/point/path_file.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "driver_stub/point/path_settings.hpp"
#include "driver_stub/point/path_tokens.hpp"

namespace ver::point {

namespace {

constexpr double kMaxRate = 1e12;    // 1/s
constexpr double kMaxStrain = 20.0;  // |log strain|

constexpr std::string_view kKinds =
    "uniaxial_strain, uniaxial_stress, hydrostatic, constant_pressure";

std::string_view segment_keys(PathKind kind) {
  return kind == PathKind::kConstantPressure ? "pressure, ramp, duration"
                                             : "rate, duration, density, strain";
}

bool key_allowed(PathKind kind, std::string_view key) {
  if (kind == PathKind::kConstantPressure)
    return key == "pressure" || key == "ramp" || key == "duration";
  return key == "rate" || key == "duration" || key == "density" || key == "strain";
}

struct Parser {
  std::string file;
  Path path;
  std::vector<Diagnostic> errors;
  std::map<std::string, int> setting_line;  // line where each setting was first given

  void error(int line, std::string_view key, std::string message) {
    errors.push_back({file, line, std::string(key), std::move(message)});
  }

  void setting(int line, const std::vector<std::string>& w) {
    const std::string key = lower(w[0]);
    if (w.size() != 3) {
      error(line, key, "a setting is 'key = value' with one value");
      return;
    }
    if (const auto it = setting_line.find(key); it != setting_line.end()) {
      error(line, key, fmt::format("given twice (first on line {})", it->second));
      return;
    }
    const SettingResult r = apply_setting(path, key, w[2]);
    if (r.outcome == SettingOutcome::kUnknownKey) {
      error(line, key,
            fmt::format("unknown setting (settings: {}; segments: {})", setting_keys(), kKinds));
      return;
    }
    setting_line.emplace(key, line);
    if (r.outcome == SettingOutcome::kBadValue) error(line, key, r.message);
  }

  void segment(int line, PathKind kind, const std::vector<std::string>& w) {
    std::map<std::string, double> values;
    bool ok = true;
    for (std::size_t i = 1; i < w.size(); i += 3) {
      const std::string key = lower(w[i]);
      if (i + 2 >= w.size() || w[i + 1] != "=" || w[i + 2] == "=" || key == "=") {
        error(line, key == "=" ? "" : key, "expected 'key = value' pairs after the segment kind");
        return;
      }
      if (!key_allowed(kind, key)) {
        error(
            line, key,
            fmt::format("not a key of a {} segment (allowed: {})", name(kind), segment_keys(kind)));
        ok = false;
        continue;
      }
      const std::optional<double> v = parse_number(w[i + 2]);
      if (!v) {
        error(line, key, fmt::format("'{}' is not a finite number", w[i + 2]));
        ok = false;
        continue;
      }
      if (!values.emplace(key, *v).second) {
        error(line, key, "given twice in the segment");
        ok = false;
      }
    }
    if (!ok) return;

    Segment s;
    s.kind = kind;
    s.line = line;
    int ends = 0;
    for (const EndKind end : {EndKind::kDuration, EndKind::kDensity, EndKind::kStrain}) {
      const auto it = values.find(std::string(name(end)));
      if (it == values.end()) continue;
      if (++ends > 1) {
        error(line, name(end),
              fmt::format("a segment has one end (duration, density or strain); {} is the second",
                          name(end)));
        return;
      }
      s.end = end;
      s.end_value = it->second;
    }
    if (ends == 0) {
      error(line, name(kind),
            kind == PathKind::kConstantPressure
                ? std::string("needs 'duration = T' (s)")
                : std::string("needs one end: 'duration = T' (s), 'density = RHO' (g/cm3) or "
                              "'strain = EPS' (axial log strain)"));
      return;
    }
    if (kind == PathKind::kConstantPressure) {
      if (!values.count("pressure")) {
        error(line, "pressure", "is required for a constant_pressure segment (target p, GPa > 0)");
        return;
      }
      s.pressure = values["pressure"];
      if (values.count("ramp")) s.ramp = values["ramp"];
    } else {
      if (!values.count("rate")) {
        error(line, "rate",
              fmt::format("is required for a {} segment (strain rate, 1/s)", name(kind)));
        return;
      }
      s.rate = values["rate"];
    }
    std::vector<Diagnostic> bad = check_segment(s, file);
    if (!bad.empty()) {
      errors.insert(errors.end(), bad.begin(), bad.end());
      return;
    }
    path.segments.push_back(s);
  }

  void statement(int line, const std::vector<std::string>& w) {
    if (const std::optional<PathKind> kind = path_kind_from(lower(w[0]))) {
      segment(line, *kind, w);
    } else if (w.size() >= 2 && w[1] == "=") {
      setting(line, w);
    } else {
      error(line, w[0],
            fmt::format("unknown statement: a line is a segment ({} followed by key = value "
                        "pairs) or a setting 'key = value'",
                        kKinds));
    }
  }
};

}  // namespace

std::vector<Diagnostic> check_segment(const Segment& s, std::string_view file) {
  std::vector<Diagnostic> out;
  const auto bad = [&](std::string_view key, std::string message) {
    out.push_back({std::string(file), s.line, std::string(key), std::move(message)});
  };
  if (!end_allowed(s.kind, s.end)) {
    bad(name(s.end),
        fmt::format("a {} segment cannot end at a {} (allowed ends: {})", name(s.kind), name(s.end),
                    s.kind == PathKind::kUniaxialStress ? "duration, strain" : "duration"));
    return out;
  }
  switch (s.end) {
    case EndKind::kDuration:
      if (!(s.end_value > 0.0) || !std::isfinite(s.end_value))
        bad("duration", fmt::format("{} s is not allowed (allowed: > 0 s)", s.end_value));
      break;
    case EndKind::kDensity:
      if (!(s.end_value > 0.0) || !std::isfinite(s.end_value))
        bad("density", fmt::format("{} g/cm3 is not allowed (allowed: > 0 g/cm3)", s.end_value));
      break;
    case EndKind::kStrain:
      if (!(std::abs(s.end_value) <= kMaxStrain))
        bad("strain", fmt::format("{} is not allowed (allowed: a log strain in [-{}, {}])",
                                  s.end_value, kMaxStrain, kMaxStrain));
      break;
  }
  if (s.kind == PathKind::kConstantPressure) {
    if (!(s.pressure > 0.0) || !std::isfinite(s.pressure))
      bad("pressure", fmt::format("{} GPa is not allowed (allowed: > 0 GPa)", s.pressure));
    if (!(s.ramp >= 0.0) || !(s.ramp <= s.end_value))
      bad("ramp", fmt::format("{} s is not allowed (allowed: 0 <= ramp <= duration = {} s)", s.ramp,
                              s.end_value));
    return out;
  }
  if (s.end == EndKind::kDuration) {
    if (!(std::abs(s.rate) <= kMaxRate))
      bad("rate", fmt::format("{} 1/s is not allowed with a duration (allowed: a signed rate in "
                              "[-{:g}, {:g}] 1/s, < 0 compresses, 0 holds)",
                              s.rate, kMaxRate, kMaxRate));
  } else if (!(s.rate > 0.0) || !(s.rate <= kMaxRate)) {
    bad("rate",
        fmt::format("{} 1/s is not allowed with a {} end (allowed: a magnitude in (0, {:g}] "
                    "1/s; the end sets the direction)",
                    s.rate, name(s.end), kMaxRate));
  }
  return out;
}

PathFileResult parse_path_file(std::string_view text, std::string_view file) {
  Parser p;
  p.file = std::string(file);
  p.path.source = p.file;
  int line = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t stop = text.find('\n', start);
    if (stop == std::string_view::npos) stop = text.size();
    ++line;
    const std::vector<std::string> words = tokenize(text.substr(start, stop - start));
    if (!words.empty()) p.statement(line, words);
    start = stop + 1;
  }
  if (p.errors.empty() && p.path.segments.empty())
    p.error(
        0, "",
        fmt::format("no segment: a path needs at least one line starting with one of {}", kKinds));
  PathFileResult r;
  r.errors = std::move(p.errors);
  if (r.errors.empty()) r.path = std::move(p.path);
  return r;
}

PathFileResult read_path_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    PathFileResult r;
    r.errors.push_back({file.string(), 0, "", "cannot open the path file"});
    return r;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_path_file(text.str(), file.string());
}

}  // namespace ver::point
