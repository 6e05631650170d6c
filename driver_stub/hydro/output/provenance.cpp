#include "driver_stub/hydro/output/provenance.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <fstream>
#include <random>
#include <sstream>

#include "driver_stub/hydro/input/deck_lexer.hpp"
#include "driver_stub/hydro/materials/material_kind.hpp"

namespace ver::hydro {

namespace {

std::string or_unknown(const std::string& s) {
  return s.empty() ? std::string("unknown") : s;
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

std::string trimmed_right(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) s.pop_back();
  return s;
}

}  // namespace

std::string new_run_id() {
  std::random_device device;
  const auto now = std::chrono::system_clock::now().time_since_epoch().count();
  unsigned long long h = fnv1a(fmt::format("{}:{}:{}:{}", now, ::getpid(), device(), device()));
  return fmt::format("{:016x}", h);
}

std::vector<VpRow> vp_rows(const Deck& deck, const std::filesystem::path& vp_data) {
  std::vector<VpRow> rows;
  const auto add = [&](const std::string& name) {
    for (const auto& r : rows)
      if (r.name == upper(name)) return;
    rows.push_back(VpRow{upper(name), 0, ""});
  };
  for (const auto& ep : deck.ep)
    if (const std::string row = ep.kind->vp_row(ep); !row.empty()) add(row);
  for (const auto& e : deck.eos)
    if (const std::string row = e.kind->vp_row(e); !row.empty()) add(row);
  if (rows.empty() || vp_data.empty()) return rows;
  std::ifstream in(vp_data);
  std::string line, current, text;
  int number = 0, start = 0;
  const auto close = [&] {
    for (auto& r : rows)
      if (r.name == current && r.checksum.empty()) {
        r.line = start;
        r.checksum = fmt::format("{:016x}", fnv1a(text));
      }
  };
  while (std::getline(in, line)) {
    ++number;
    line = trimmed_right(line);
    if (line.empty() || line.front() == '*') continue;
    if (std::isspace(static_cast<unsigned char>(line.front())) == 0) {  // a row's first line
      close();
      std::istringstream words(line);
      words >> current;
      current = upper(current);
      start = number;
      text.clear();
    }
    text += line + "\n";
  }
  close();
  return rows;
}

std::string provenance_comment(const Provenance& p, const std::string& resolved) {
  std::string out = fmt::format("# run_id {}; ver {} (commit {})\n", or_unknown(p.run_id),
                                or_unknown(p.version), or_unknown(p.commit));
  out += fmt::format("# command: {}\n", p.command_line.empty() ? "(library call)" : p.command_line);
  if (!p.vp_data.empty()) {
    out += fmt::format("# vp_data: {}", p.vp_data);
    for (const auto& r : p.rows)
      out += fmt::format("; row {} line {} fnv1a {}", r.name, r.line, or_unknown(r.checksum));
    out += '\n';
  }
  std::istringstream lines(resolved);
  for (std::string line; std::getline(lines, line);) out += "# deck| " + line + "\n";
  return out;
}

}  // namespace ver::hydro
