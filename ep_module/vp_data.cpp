#include "ep_module/vp_data.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <exception>
#include <fstream>
#include <map>
#include <system_error>
#include <utility>

#include "ep_module/vp_data_lexer.hpp"

namespace ver {
namespace {

using vp_lex::LineKind;
using vp_lex::NumberError;

constexpr std::size_t kMaxErrors = 1000;  // a reader of garbage stops here
constexpr double kMaxLogRate = 30.0;      // |LGEP| <= 30: 10^LGEP is a finite positive double

std::string number_message(std::string_view text, NumberError error, const KeyInfo& k) {
  const std::string range = "allowed range " + vp_lex::range_text(k);
  switch (error) {
    case NumberError::kNotFinite:
      return fmt::format("value {} is not a finite number; {}", vp_lex::quoted(text), range);
    case NumberError::kOutOfRange:
      return fmt::format("value {} is out of the range of a double; {}", vp_lex::quoted(text),
                         range);
    case NumberError::kNotNumber:
    case NumberError::kNone:
      break;
  }
  return fmt::format("value {} is not a number; expected a decimal number (0.4, 1e3, 1.0d-3); {}",
                     vp_lex::quoted(text), range);
}

// ---- validation -----------------------------------------------------------------------

class Checker {
 public:
  Checker(const MaterialRecord& r, std::vector<Diagnostic>& out) : r_(r), out_(out) {}
  double v(Key k) const { return r_.input[k]; }
  int line(Key k) const { return r_.key_line[index(k)]; }
  bool good(Key k) const { return !bad_[index(k)]; }
  template <class... K>
  bool good(Key k, K... more) const {
    return good(k) && good(more...);
  }
  void fail(Key k, std::string message) {
    out_.push_back(Diagnostic{r_.file, line(k), std::string(info(k).name), std::move(message)});
    bad_[index(k)] = true;
  }
  /// "NAME = value unit (line N)"
  std::string show(Key k) const {
    return fmt::format("{} = {} (line {})", info(k).name,
                       vp_lex::with_unit(fmt::format("{}", v(k)), info(k).unit), line(k));
  }

 private:
  const MaterialRecord& r_;
  std::vector<Diagnostic>& out_;
  std::array<bool, kKeyCount> bad_{};
};

bool within_bound(const KeyInfo& k, double x, double y1t) {
  switch (k.bound) {
    case Bound::kPositive:
      return x > 0.0;
    case Bound::kNonNegative:
      return x >= 0.0;
    case Bound::kAboveOne:
      return x > 1.0;
    case Bound::kUnitInterval:
      return x >= 0.0 && x < 1.0;
    case Bound::kFinite:
      return true;
    case Bound::kTensileYield:
      return k.key == Key::Y1T ? x != 0.0 : (y1t <= 0.0 || x > 0.0);
  }
  return false;
}

void check_bounds(Checker& c) {
  const double y1t = c.v(Key::Y1T);
  for (const KeyInfo& k : kKeys) {
    const double x = c.v(k.key);
    if (k.key == Key::Y2T && y1t < 0.0) continue;  // tension = compression: Y2T is ignored
    if (std::isfinite(x) && within_bound(k, x, y1t)) continue;
    const std::string value = vp_lex::with_unit(fmt::format("{}", x), k.unit);
    if (k.key == Key::Y1T && x == 0.0) {
      c.fail(k.key,
             "value 0 is not allowed: Y1T < 0 means tension = compression, Y1T > 0 is "
             "the tensile yield; allowed range " +
                 vp_lex::range_text(k));
    } else {
      c.fail(k.key, fmt::format("value {} is out of range; allowed range {}", value,
                                vp_lex::range_text(k)));
    }
  }
}

void check_densities(Checker& c) {
  if (!c.good(Key::RHO, Key::RHOS)) return;
  const double rho = c.v(Key::RHO);
  const double rhos = c.v(Key::RHOS);
  if (!(rho < rhos)) {
    c.fail(Key::RHO, fmt::format("{} is not below {}: the porous material must be lighter than "
                                 "its solid; allowed range rho0g < RHO < RHOS",
                                 c.show(Key::RHO), c.show(Key::RHOS)));
    return;
  }
  if (!c.good(Key::GAMG, Key::PRS0, Key::C0G)) return;
  const double rho0g = c.v(Key::GAMG) * c.v(Key::PRS0) / (c.v(Key::C0G) * c.v(Key::C0G));
  if (!std::isfinite(rho0g) || !(rho0g > 0.0)) {
    c.fail(Key::C0G, fmt::format("the gas reference density rho0g = GAMG*PRS0/C0G^2 = {} g/cm3 "
                                 "is not a positive finite number; allowed range of C0G (0, inf) "
                                 "km/s with rho0g > 0 finite",
                                 rho0g));
    return;
  }
  const double theta = (rhos - rho) / (rhos - rho0g);
  if (!(rho > rho0g) || !(theta > 0.0 && theta < 1.0)) {
    c.fail(Key::RHO,
           fmt::format("{} must exceed the gas reference density rho0g = GAMG*PRS0/C0G^2 = {} "
                       "g/cm3, so that the initial gas volume fraction theta = (RHOS - RHO)/"
                       "(RHOS - rho0g) = {} lies in (0, 1); allowed range ({}, {}) g/cm3",
                       c.show(Key::RHO), rho0g, theta, rho0g, rhos));
  }
}

void check_strain_rates(Checker& c) {
  for (Key k : {Key::LGEP1, Key::LGEP2}) {
    if (!c.good(k)) continue;
    const double rate = std::pow(10.0, c.v(k));
    if (std::abs(c.v(k)) <= kMaxLogRate && std::isfinite(rate) && rate > 0.0) continue;
    c.fail(k, fmt::format("value {} gives the strain rate 10^{} 1/s, outside the supported "
                          "rates; allowed range {}",
                          c.v(k), c.v(k), vp_lex::range_text(info(k))));
  }
  if (c.good(Key::LGEP1, Key::LGEP2) && c.v(Key::LGEP1) == c.v(Key::LGEP2)) {
    c.fail(Key::LGEP2, fmt::format("{} equals {}: the yield fit (eq. 17) needs two different "
                                   "strain rates; allowed: LGEP2 != LGEP1, both in [-30, 30]",
                                   c.show(Key::LGEP2), c.show(Key::LGEP1)));
  }
}

void check_yield_growth(Checker& c, Key y1, Key y2) {
  if (!c.good(y1, y2, Key::LGEP1, Key::LGEP2)) return;
  const bool rate_up = c.v(Key::LGEP2) > c.v(Key::LGEP1);
  const bool yield_up = c.v(y2) > c.v(y1);
  if (c.v(y2) != c.v(y1) && rate_up == yield_up) return;
  const std::string_view n1 = info(y1).name;
  const std::string_view n2 = info(y2).name;
  c.fail(y2, fmt::format("the yield must grow with the strain rate: {} at 10^{} 1/s, {} at "
                         "10^{} 1/s; allowed: {} > {} when LGEP2 > LGEP1 ({} < {} when "
                         "LGEP2 < LGEP1)",
                         c.show(y1), c.v(Key::LGEP1), c.show(y2), c.v(Key::LGEP2), n2, n1, n2, n1));
}

void validate_into(const MaterialRecord& record, std::vector<Diagnostic>& out) {
  Checker c(record, out);
  check_bounds(c);
  check_densities(c);
  check_strain_rates(c);
  check_yield_growth(c, Key::Y1C, Key::Y2C);
  if (c.v(Key::Y1T) > 0.0) check_yield_growth(c, Key::Y1T, Key::Y2T);
}

// ---- parsing --------------------------------------------------------------------------

/// The row being read. A "broken" row had a syntax error (bad name, malformed pair, bad
/// line): its completeness is not checked. A "failed" row had any error.
struct Row {
  MaterialRecord record;
  std::array<bool, kKeyCount> given{};
  std::array<bool, kKeyCount> as_alias{};
  std::array<bool, kOptionCount> option_given{};
  int pairs = 0;
  bool active = false;
  bool broken = false;
  bool failed = false;
};

class Parser {
 public:
  explicit Parser(std::string_view file) : file_(file) {}
  bool full() const { return out_.errors.size() >= kMaxErrors; }
  void line(const vp_lex::Line& l);
  VpData finish();

 private:
  void error(int line, std::string key, std::string message);
  void bad_line(const vp_lex::Line& l, std::string message);
  void open_row(int line);
  void start_row(const vp_lex::Line& l);
  void continue_row(const vp_lex::Line& l);
  void close_row();
  void check_complete(Row& r);
  void add_pairs(std::string_view data, int line);
  void add_pair(const vp_lex::Pair& p, int line);
  void add_option(OptionKey key, const vp_lex::Pair& p, int line);
  std::string spelled(Key k, bool alias) const;

  std::string file_;
  Row row_;
  bool saw_row_ = false;
  std::map<std::string, int> names_;  // upper-case name -> line of its row
  VpData out_;
};

void Parser::error(int line, std::string key, std::string message) {
  row_.failed = true;
  if (full()) return;
  out_.errors.push_back(Diagnostic{file_, line, std::move(key), std::move(message)});
  if (full()) {
    out_.errors.push_back(
        Diagnostic{file_, line, "", fmt::format("too many errors ({}); stopping", kMaxErrors)});
  }
}

void Parser::line(const vp_lex::Line& l) {
  if (l.text.size() > vp_lex::kMaxLineLength) {
    return bad_line(l, fmt::format("line has {} bytes; allowed at most {}", l.text.size(),
                                   vp_lex::kMaxLineLength));
  }
  if (const auto bad = vp_lex::find_bad_byte(l.text)) {
    const auto byte = static_cast<unsigned char>(l.text[*bad]);
    return bad_line(l, fmt::format("non-printable or non-UTF-8 byte 0x{:02X} at column {}; "
                                   "expected printable ASCII, tabs or valid UTF-8",
                                   byte, *bad + 1));
  }
  switch (vp_lex::classify(l.text)) {
    case LineKind::kBlank:
    case LineKind::kComment:
      return;
    case LineKind::kRowStart:
      return start_row(l);
    case LineKind::kContinuation:
      return continue_row(l);
  }
}

/// A line that is not read at all; the row it belongs to (or starts) is broken.
void Parser::bad_line(const vp_lex::Line& l, std::string message) {
  const LineKind kind = vp_lex::classify(l.text);
  if (kind == LineKind::kRowStart) {
    close_row();
    open_row(l.number);
  } else if (kind == LineKind::kContinuation && !row_.active) {
    open_row(l.number);
  }
  if (kind == LineKind::kRowStart || kind == LineKind::kContinuation) row_.broken = true;
  error(l.number, "", std::move(message));
}

void Parser::open_row(int line) {
  row_ = Row{};
  row_.active = true;
  row_.record.file = file_;
  row_.record.first_line = line;
  saw_row_ = true;
}

void Parser::start_row(const vp_lex::Line& l) {
  close_row();
  open_row(l.number);
  const vp_lex::NameScan scan = vp_lex::scan_name(vp_lex::strip_inline_comment(l.text));
  if (!scan.error.empty()) {
    row_.broken = true;
    return error(l.number, "", scan.error);
  }
  row_.record.name = vp_lex::to_upper(scan.name);
  const auto [it, inserted] = names_.emplace(row_.record.name, l.number);
  if (!inserted) {
    error(l.number, "",
          fmt::format("material {} is defined twice: first on line {}, again on line {}; "
                      "expected each material name once",
                      row_.record.name, it->second, l.number));
  }
  add_pairs(scan.rest, l.number);
}

void Parser::continue_row(const vp_lex::Line& l) {
  if (!row_.active) {
    open_row(l.number);
    row_.broken = true;
    error(l.number, "",
          "continuation line (it starts with a blank) before any material row; expected a row "
          "that starts in column 1 with the material name");
  }
  add_pairs(vp_lex::strip_inline_comment(l.text), l.number);
}

void Parser::add_pairs(std::string_view data, int line) {
  const vp_lex::PairScan scan = vp_lex::scan_pairs(data);
  for (const vp_lex::Pair& p : scan.pairs) add_pair(p, line);
  if (!scan.malformed) return;
  row_.broken = true;
  std::string key = vp_lex::to_upper(scan.bad_key);
  if (const auto match = vp_lex::find_key(key)) key = info(match->key).name;
  error(line, std::move(key), "malformed pair: " + scan.error);
}

std::string Parser::spelled(Key k, bool alias) const {
  return alias ? fmt::format(" (as {})", info(k).alias) : std::string{};
}

void Parser::add_pair(const vp_lex::Pair& p, int line) {
  ++row_.pairs;
  const std::string upper = vp_lex::to_upper(p.key);
  const auto match = vp_lex::find_key(upper);
  if (!match) {
    if (const auto option = find_option(upper)) return add_option(*option, p, line);
    return error(line, upper,
                 fmt::format("unknown key {}; expected one of {} or the optional {}", upper,
                             vp_lex::all_key_names(), all_option_names()));
  }
  const KeyInfo& k = info(match->key);
  const std::size_t i = index(k.key);
  if (row_.given[i]) {
    return error(line, std::string(k.name),
                 fmt::format("key {} is given twice: first on line {}{}, again on line {}{}; "
                             "expected each key once per row",
                             k.name, row_.record.key_line[i], spelled(k.key, row_.as_alias[i]),
                             line, spelled(k.key, match->alias)));
  }
  row_.given[i] = true;
  row_.as_alias[i] = match->alias;
  row_.record.key_line[i] = line;
  const vp_lex::Number number = vp_lex::parse_number(p.value);
  if (number.error != NumberError::kNone) {
    return error(line, std::string(k.name), number_message(p.value, number.error, k));
  }
  row_.record.input[k.key] = number.value;
}

void Parser::add_option(OptionKey key, const vp_lex::Pair& p, int line) {
  const std::size_t i = static_cast<std::size_t>(key);
  const OptionInfo& o = kOptions[i];
  const std::string name(o.name);
  if (row_.option_given[i]) {
    return error(line, name,
                 fmt::format("key {} is given twice: first on line {}, again on line {}; "
                             "expected each key once per row",
                             name, row_.record.option_line[i], line));
  }
  row_.option_given[i] = true;
  row_.record.option_line[i] = line;
  const vp_lex::Number number = vp_lex::parse_number(p.value);
  if (number.error != NumberError::kNone)
    return error(line, name, fmt::format("value '{}' is not a number; {}", p.value, o.meaning));
  if (auto message = apply_option(key, number.value, row_.record.options))
    return error(line, name, std::move(*message));
}

void Parser::check_complete(Row& r) {
  const int first = r.record.first_line;
  if (r.pairs == 0) {
    return error(first, "",
                 fmt::format("material {} has no KEY = value pairs; expected the 27 keys {}",
                             r.record.name, vp_lex::all_key_names()));
  }
  for (const KeyInfo& k : kKeys) {
    if (r.given[index(k.key)]) continue;
    error(first, std::string(k.name),
          fmt::format("material {} lacks key {} ({}); expected a value in {}", r.record.name,
                      k.name, k.meaning, vp_lex::range_text(k)));
  }
}

void Parser::close_row() {
  if (!row_.active) return;
  if (!row_.broken) check_complete(row_);
  if (!row_.failed) {
    const std::size_t before = out_.errors.size();
    validate_into(row_.record, out_.errors);
    if (out_.errors.size() == before) out_.materials.push_back(std::move(row_.record));
  }
  row_ = Row{};
}

VpData Parser::finish() {
  close_row();
  if (!saw_row_ && out_.errors.empty()) {
    error(0, "", "the file holds no material row; expected rows of NAME KEY = value ...");
  }
  if (!out_.errors.empty()) out_.materials.clear();
  return std::move(out_);
}

VpData failure(std::string_view file, int line, std::string_view message) noexcept {
  VpData out;
  try {
    out.errors.push_back(Diagnostic{std::string(file), line, "", std::string(message)});
  } catch (...) {
    // nothing can be reported without memory; the result holds no material either way
  }
  return out;
}

/// For the catch blocks of the public functions: builds its message without throwing.
VpData internal_failure(std::string_view file, const std::exception* e) noexcept {
  try {
    const std::string what = e != nullptr ? e->what() : "unknown exception";
    return failure(file, 0, "internal error while reading VP_data: " + what);
  } catch (...) {
    return failure(file, 0, "internal error while reading VP_data");
  }
}

VpData parse_checked(std::string_view text, std::string_view file) {
  if (text.size() > vp_lex::kMaxFileSize) {
    return failure(file, 0,
                   fmt::format("the text has {} bytes; allowed at most {} (16 MiB)", text.size(),
                               vp_lex::kMaxFileSize));
  }
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte order mark
  Parser parser(file);
  vp_lex::LineReader reader(text);
  vp_lex::Line line;
  while (!parser.full() && reader.next(line)) parser.line(line);
  return parser.finish();
}

VpData read_checked(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    const std::string reason = ec ? ec.message() : "no such file";
    return failure(name, 0, fmt::format("cannot read VP_data file {}: {}", name, reason));
  }
  if (std::filesystem::is_directory(status)) {
    return failure(name, 0, fmt::format("cannot read VP_data file {}: it is a directory", name));
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const std::string reason = errno ? std::generic_category().message(errno) : "open failed";
    return failure(name, 0, fmt::format("cannot open VP_data file {}: {}", name, reason));
  }
  std::string text;
  std::string chunk(1 << 16, '\0');
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > vp_lex::kMaxFileSize) {
      return failure(name, 0,
                     fmt::format("VP_data file {} is larger than {} bytes (16 MiB)", name,
                                 vp_lex::kMaxFileSize));
    }
  }
  if (in.bad()) return failure(name, 0, fmt::format("error while reading VP_data file {}", name));
  return parse_checked(text, name);
}

}  // namespace

const MaterialRecord* VpData::find(std::string_view name) const {
  for (const MaterialRecord& m : materials) {
    if (vp_lex::equal_ci(m.name, name)) return &m;
  }
  return nullptr;
}

VpData parse_vp_data(std::string_view text, std::string_view file) {
  try {
    return parse_checked(text, file);
  } catch (const std::exception& e) {
    return internal_failure(file, &e);
  } catch (...) {
    return internal_failure(file, nullptr);
  }
}

VpData read_vp_data(const std::filesystem::path& path) {
  try {
    return read_checked(path);
  } catch (const std::exception& e) {
    return internal_failure(path.native(), &e);
  } catch (...) {
    return internal_failure(path.native(), nullptr);
  }
}

std::vector<Diagnostic> validate(const MaterialRecord& record) {
  std::vector<Diagnostic> out;
  try {
    validate_into(record, out);
  } catch (...) {
    try {
      out.push_back(Diagnostic{record.file, record.first_line, "", "internal error in validate"});
    } catch (...) {
      // without memory nothing more can be said; a failed validation leaves `out` non-empty
      // whenever it got as far as one diagnostic
    }
  }
  return out;
}

}  // namespace ver
